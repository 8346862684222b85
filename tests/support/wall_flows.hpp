#pragma once
// Test support: a run of the wall-flow scenes (solver/scenes/wall_flows.cpp) with the default
// liquid and Adami's extrapolated wall velocity, printing what the checks compare (tests/physics
// and physics_long).
#include <cstdio>
#include <string>

#include "solver/simulation.hpp"

namespace fracsph::testing {

inline solver::RunResult wall_flow(const std::string& scene, double g, double mu, double end_time) {
  solver::SceneSpec spec{scene,
                         {{"body_force", g},
                          {"fluid.viscosity", mu},
                          {"wall.velocity_model", std::string("extrapolated")},
                          {"stop.end_time", end_time},
                          {"threads", 1.0}}};
  const solver::RunResult r = solver::run_scene(spec);
  if (r.status == "ok")
    std::printf(
        "%s (g = %g, mu = %g): mean %.6f vs analytic %.6f (%+.1f%%), profile error %.1f%%, slip length "
        "%.3f h\n",
        scene.c_str(), g, mu, r.scalars.at("mean_velocity"), r.scalars.at("analytic_mean_velocity"),
        100 * r.scalars.at("mean_velocity_rel_error"), 100 * r.scalars.at("profile_max_rel_error"),
        r.scalars.count("slip_length") ? r.scalars.at("slip_length") : -1.0);
  return r;
}

}  // namespace fracsph::testing
