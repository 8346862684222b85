#include "cli/cli.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "campaign/exit_codes.hpp"
#include "campaign/scene_file.hpp"
#include "cli/analysis_commands.hpp"
#include "cli/campaign_commands.hpp"
#include "cli/simulate_commands.hpp"
#include "cli/slurm_commands.hpp"
#include "solver/version.hpp"

namespace fracsph::cli {

CLI::Validator whole_number(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        long long v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (text.empty() || ec == std::errc::invalid_argument || ptr != end)
          return "'" + text + "' is not a whole number";
        if (ec == std::errc::result_out_of_range || v < lo || v > hi)
          return text + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        return {};
      },
      "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]");
}

int run_cli(int argc, char** argv) {
  CLI::App app{"fracsph: pairwise-force SPH for droplets and rivulets in rock fractures, and campaigns of it"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("fracsph ") + code_version + " (physics version " +
                                        std::to_string(physics_version) + ", " + build_type + ")");
  const auto simulate_cmds = add_simulate_commands(app);
  const auto campaign_cmds = add_campaign_commands(app);
  const auto slurm_cmds = add_slurm_commands(app);
  const auto analysis_cmds = add_analysis_commands(app);

  // An unknown subcommand: say so and list them (CLI11 would only say that one is required).
  if (argc > 1 && argv[1][0] != '-') {
    const std::string name = argv[1];
    std::vector<std::string> names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      known |= sub->check_name(name);
      if (!sub->get_group().empty()) names.push_back(sub->get_name());
    }
    if (!known) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      std::cerr << "fracsph: error: unknown subcommand '" << name << "'" << campaign::did_you_mean(names, name)
                << "; subcommands: " << list << " (fracsph --help describes them)\n";
      return campaign::kExitBadInput;
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? campaign::kExitOk : campaign::kExitBadInput;
  }
  if (auto code = run_simulate_command(*simulate_cmds)) return *code;
  if (auto code = run_campaign_command(*campaign_cmds)) return *code;
  if (auto code = run_slurm_command(*slurm_cmds)) return *code;
  if (auto code = run_analysis_command(*analysis_cmds)) return *code;
  return campaign::kExitBadInput;
}

}  // namespace fracsph::cli
