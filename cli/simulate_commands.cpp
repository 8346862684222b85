#include "cli/simulate_commands.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "campaign/document.hpp"
#include "campaign/exit_codes.hpp"
#include "campaign/result_files.hpp"
#include "campaign/scene_file.hpp"
#include "campaign/stop_signal.hpp"
#include "cli/cli.hpp"
#include "solver/simulation.hpp"

namespace fracsph::cli {

using namespace fracsph::campaign;

namespace {

// "key=value" from --set: numbers, true/false, or text.
solver::ParamValue parse_override_value(const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  return text;
}

struct SimulateArgs {
  std::string scene_file;
  std::string out_dir;
  std::vector<std::string> overrides;
  std::string restart;
  long checkpoint_every = 0;
  long stop_after = -1;
  bool quiet = false;
};

int simulate(const SimulateArgs& a) {
  solver::SceneSpec spec;
  try {
    spec = load_scene_file(a.scene_file);
    for (const auto& kv : a.overrides) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputError({"--set " + kv + ": expected KEY=VALUE, e.g. --set stop.end_time=50"});
      spec.values[kv.substr(0, eq)] = parse_override_value(kv.substr(eq + 1));
    }
    solver::Params check;
    const auto errors = solver::resolve_params(solver::scene_parameters(spec.scene), spec.values, check);
    if (!errors.empty()) {
      std::vector<std::string> msgs;
      for (const auto& e : errors) msgs.push_back("--set (or " + a.scene_file + "): key '" + e.key + "': " + e.message);
      throw InputError(msgs);
    }
    if (auto why = end_time_before_setup(spec.scene, check)) throw InputError({a.scene_file + ": " + *why});
    // Errors between keys (a height map that does not read, a relief below the lattice spacing).
    if (const auto between = solver::check_scene_params(spec.scene, check); !between.empty())
      throw solver::InvalidParameters(between);
  } catch (const InputError& e) {
    std::cerr << "fracsph: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const solver::InvalidParameters& e) {
    std::cerr << "fracsph: error: " << a.scene_file << ": " << e.what() << "\n";
    return kExitBadInput;
  }

  const std::string out = a.out_dir.empty() ? "out/" + std::filesystem::path(a.scene_file).stem().string() : a.out_dir;
  std::filesystem::create_directories(out);
  solver::RunOptions opt;
  opt.snapshot_dir = out + "/snapshots";
  opt.checkpoint_path = out + "/checkpoint.h5";
  opt.checkpoint_every_steps = a.checkpoint_every;
  opt.restart_from = a.restart;
  opt.interrupt = &stop_requested();
  opt.interrupt_after_steps = a.stop_after;
  // On a terminal one line redrawn with \r; into a file or pipe a line every 10 s of wall time.
  const bool tty = ::isatty(2) != 0;
  auto last_line = std::chrono::steady_clock::now();
  if (!a.quiet) {
    opt.progress = [tty, &last_line](const solver::Progress& p) {
      if (tty) {
        std::fprintf(stderr, "\r  step %ld  t = %.1f / %.1f   ", p.step, p.time, p.end_time);
        return;
      }
      const auto now = std::chrono::steady_clock::now();
      if (now - last_line < std::chrono::seconds(10)) return;
      last_line = now;
      std::fprintf(stderr, "  step %ld  t = %.1f / %.1f\n", p.step, p.time, p.end_time);
    };
  }
  install_stop_handlers();
  const solver::RunResult r = solver::run_scene(spec, opt);
  if (!a.quiet && tty) std::fprintf(stderr, "\n");
  write_result_files(out, spec, r);
  std::cout << "status: " << r.status << (r.reason.empty() ? "" : " (" + r.reason + ")") << "\n";
  for (const char* key : {"n_particles", "steps", "simulated_time", "wall_seconds", "surface_tension",
                          "virial_pressure", "droplet_radius", "mean_density"}) {
    auto it = r.scalars.find(key);
    if (it != r.scalars.end()) std::cout << "  " << key << " = " << it->second << "\n";
  }
  if (auto it = r.texts.find("dt_limit"); it != r.texts.end()) std::cout << "  dt_limit = " << it->second << "\n";
  std::cout << "result: " << out << "/result.json, series: " << out << "/series.csv\n";
  if (r.status == "ok") return kExitOk;
  if (r.status == "unstable") return kExitUnstable;
  if (r.status == "interrupted") return kExitInterrupted;
  return kExitFailed;
}

int list_scenes() {
  for (const auto& name : public_scene_names()) {
    std::cout << name << "\n";
    for (const auto& d : solver::scene_parameters(name)) {
      std::string def = d.type == solver::ParamType::Choice || d.type == solver::ParamType::File ? d.default_choice
                        : d.type == solver::ParamType::Boolean ? (d.default_number != 0 ? "true" : "false")
                                                               : solver::format_number(d.default_number);
      std::cout << "  " << d.key << " = " << def << "   (" << d.allowed() << ") " << d.doc << "\n";
    }
  }
  return kExitOk;
}

}  // namespace

struct SimulateCommands {
  SimulateArgs sim;
  CLI::App* cmd_sim = nullptr;
  CLI::App* cmd_scenes = nullptr;
};

std::shared_ptr<SimulateCommands> add_simulate_commands(CLI::App& app) {
  auto c = std::make_shared<SimulateCommands>();
  SimulateArgs& sim = c->sim;
  auto* cmd_sim = app.add_subcommand("simulate", "run one scene file; writes result.json, series.csv, snapshots");
  cmd_sim->add_option("scene", sim.scene_file, "scene file (YAML or JSON)")->required();
  cmd_sim->add_option("--out", sim.out_dir, "output directory (default out/<scene file name>)");
  cmd_sim->add_option("--set", sim.overrides, "override a scene key, KEY=VALUE (repeatable)");
  cmd_sim->add_option("--restart", sim.restart, "continue from a checkpoint written by an earlier run");
  cmd_sim->add_option("--checkpoint-every", sim.checkpoint_every, "write OUT/checkpoint.h5 every N steps")
      ->check(whole_number(0, 1000000000));
  cmd_sim->add_option("--stop-after-steps", sim.stop_after,
                      "stop after N steps as if interrupted (writes OUT/checkpoint.h5)");
  cmd_sim->add_flag("--quiet", sim.quiet, "no progress line");
  c->cmd_sim = cmd_sim;
  c->cmd_scenes = app.add_subcommand("scenes", "list the scenes and every key each accepts");
  return c;
}

std::optional<int> run_simulate_command(const SimulateCommands& c) {
  if (*c.cmd_sim) return simulate(c.sim);
  if (*c.cmd_scenes) return list_scenes();
  return std::nullopt;
}

}  // namespace fracsph::cli
