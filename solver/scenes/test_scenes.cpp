// Test-only scenes for the campaign engine's own tests (not physics):
//   test_fast  — a handful of particles for a few steps; echoes key `value` into a result scalar.
//   test_fault — misbehaves on purpose (mode: ok | segfault | abort | hang | sleep).
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <thread>
#include <vector>

#include "solver/integrator.hpp"
#include "solver/scene.hpp"

namespace fracsph::solver {
namespace {

class TestFast final : public Scene {
 public:
  std::string name() const override { return "test_fast"; }
  std::string summary() const override { return "for tests only: a tiny drop run for a few steps, echoes 'value'"; }
  std::vector<ParamDecl> parameters() const override {
    using D = ParamDecl;
    return {
        D::real("value", 0.0, -1e9, 1e9, "for tests only: echoed into the result scalar 'value'"),
        D::real("radius", 0.7, 0.2, 3.0, "for tests only: radius of the particle ball"),
        D::real("step_delay", 0.0, 0.0, 10.0, "for tests only: wall seconds slept per step (to make runs slow)"),
        D::real("stop.end_time", 2.0, 0.0, 1e8, "simulated time at which the run stops"),
        D::real("relax.time", 0.5, 0.0, 1e8, "set-up phase with velocity damping"),
        D::integer("output.sample_every", 5, 1, 1e9, "steps between time-series samples"),
    };
  }
  void build(const Params& prm, SimulationState& s) const override {
    const double c[3] = {0.0, 0.0, 0.0};
    add_lattice_sphere(s.particles, prm.real("radius"), s.time_step.spacing, c);
    for (int d = 0; d < 3; ++d) {
      s.domain.lo[d] = -20.0;
      s.domain.hi[d] = 20.0;
    }
  }
  void update_schedules(const Params& prm, SimulationState& s) const override {
    s.damping = s.time < prm.real("relax.time") ? prm.real("relax.damping") : 0.0;
    if (const double d = prm.real("step_delay"); d > 0) std::this_thread::sleep_for(std::chrono::duration<double>(d));
  }
  std::vector<std::string> sample_columns() const override { return {"value"}; }
  void sample(const Params& prm, const SimulationState&, std::vector<double>& row) const override {
    row.push_back(prm.real("value"));
  }
  void finish(const Params& prm, const SimulationState& s, RunResult& out) const override {
    out.scalars["value"] = prm.real("value");
    out.scalars["kinetic_energy_final"] = kinetic_energy(s.particles);
    out.texts["echo"] = "value=" + format_number(prm.real("value"));
  }
};

class TestFault final : public Scene {
 public:
  std::string name() const override { return "test_fault"; }
  std::string summary() const override { return "for tests only: crashes, aborts, hangs or sleeps on purpose"; }
  std::vector<ParamDecl> parameters() const override {
    using D = ParamDecl;
    return {
        D::choice("mode", "ok", {"ok", "segfault", "abort", "hang", "sleep", "allocate"},
                  "for tests only: how to misbehave"),
        D::real("megabytes", 512.0, 1.0, 1e6, "for tests only: how much mode 'allocate' allocates and touches"),
        D::real("seconds", 1.0, 0.0, 3600.0, "for tests only: how long mode 'sleep' sleeps"),
        D::real("value", 0.0, -1e9, 1e9, "for tests only: echoed into the result scalar 'value'"),
        D::real("stop.end_time", 0.5, 0.0, 1e8, "simulated time at which the run stops"),
        D::real("relax.time", 0.0, 0.0, 1e8, "set-up phase with velocity damping"),
    };
  }
  void build(const Params& prm, SimulationState& s) const override {
    const std::string& mode = prm.choice("mode");
    if (mode == "segfault") std::raise(SIGSEGV);
    if (mode == "abort") std::abort();
    if (mode == "hang")
      while (true) std::this_thread::sleep_for(std::chrono::seconds(1));
    if (mode == "sleep") std::this_thread::sleep_for(std::chrono::duration<double>(prm.real("seconds")));
    if (mode == "allocate") {
      std::vector<char> block(static_cast<std::size_t>(prm.real("megabytes") * 1024.0 * 1024.0), 1);
      s.scene_state["allocated"] = block[block.size() / 2];
    }
    const double c[3] = {0.0, 0.0, 0.0};
    add_lattice_sphere(s.particles, 0.6, s.time_step.spacing, c);
  }
  void update_schedules(const Params& prm, SimulationState& s) const override {
    s.damping = s.time < prm.real("relax.time") ? prm.real("relax.damping") : 0.0;
  }
  std::vector<std::string> sample_columns() const override { return {}; }
  void sample(const Params&, const SimulationState&, std::vector<double>&) const override {}
  void finish(const Params& prm, const SimulationState&, RunResult& out) const override {
    out.scalars["value"] = prm.real("value");
  }
};

}  // namespace

const Scene& test_fast_scene() {
  static const TestFast scene;
  return scene;
}
const Scene& test_fault_scene() {
  static const TestFault scene;
  return scene;
}

}  // namespace fracsph::solver
