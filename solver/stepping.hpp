#pragma once
// A run stepped by hand, for benchmarks: the state of a checkpoint with its scene's schedules,
// advanced by exactly the step run_scene takes (schedules, advance, time step), without samples,
// stability checks, stop rules or output. Schedules that decide on samples (a drop's settle
// decision) never decide here: start from a checkpoint past them.
#include <string>

#include "solver/simulation.hpp"
#include "solver/state.hpp"

namespace fracsph::solver {

class Scene;

// The liquid model, time-step rule, neighbour skin and long-range attraction of a scene's resolved
// parameters, set into s: what run_scene does before a scene builds its particles (benchmarks
// use it to step a scene's liquid without its particles).
void configure_model(const Params& prm, SimulationState& s);

class SteppedRun {
 public:
  // Throws InvalidParameters for a bad spec and std::runtime_error for a checkpoint that is not
  // this spec's (another scene, other parameters, another physics version).
  SteppedRun(const SceneSpec& spec, const std::string& checkpoint);
  void step();
  [[nodiscard]] const SimulationState& state() const { return s_; }

 private:
  const Scene* scene_ = nullptr;
  Params prm_;
  SimulationState s_;
};

}  // namespace fracsph::solver
