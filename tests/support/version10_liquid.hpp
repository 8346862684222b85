#pragma once
// The drop liquid of physics versions 7–10: 39.2 particles per h³ of mass 1, the van der Waals
// EOS, K = 0.0022 with its σ label 0.2505, and 5 wall layers. For tests of the machinery (stops,
// restarts, the wall core's switch) whose step counts and times were set on it: at particle mass 1
// the version-11 build gives its bits (docs/liquid-model.md, "Physics version 11").
#include <map>
#include <sstream>
#include <string>
#include <variant>

#include "solver/params.hpp"

namespace fracsph::testing {

inline const std::map<std::string, solver::ParamValue>& version10_liquid() {
  static const std::map<std::string, solver::ParamValue> keys = {{"fluid.number_density", 39.2},
                                                                 {"fluid.eos", std::string("van_der_waals")},
                                                                 {"fluid.far_attraction", 0.0022},
                                                                 {"fluid.surface_tension", 0.2505},
                                                                 {"wall.layers", 5.0}};
  return keys;
}

// Into a scene spec's values.
inline void use_version10_liquid(std::map<std::string, solver::ParamValue>& values) {
  for (const auto& [k, v] : version10_liquid()) values[k] = v;
}

// The same keys as top-level lines of a scene or study file.
inline std::string version10_liquid_yaml() {
  std::ostringstream out;
  for (const auto& [k, v] : version10_liquid()) {
    out << k << ": ";
    std::visit([&out](const auto& x) { out << x; }, v);
    out << "\n";
  }
  return out.str();
}

}  // namespace fracsph::testing
