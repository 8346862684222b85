#pragma once
// The drop liquid of physics versions 7–10: 39.2 particles per h³ of mass 1, the van der Waals
// EOS, K = 0.0022 with its σ label 0.2505, and 5 wall layers. For tests of the machinery (stops,
// restarts, the wall core's switch) whose step counts and times were set on it: at particle mass 1
// the version-11 build gives its bits (docs/liquid-model.md, "Physics version 11").
#include <map>
#include <string>

#include "solver/simulation.hpp"

namespace fracsph::testing {

inline void use_version10_liquid(std::map<std::string, solver::ParamValue>& values) {
  values["fluid.number_density"] = 39.2;
  values["fluid.eos"] = std::string("van_der_waals");
  values["fluid.far_attraction"] = 0.0022;
  values["fluid.surface_tension"] = 0.2505;
  values["wall.layers"] = 5.0;
}

}  // namespace fracsph::testing
