#pragma once
// Guards that turn a diverging run into a verdict: status unstable with step, time, what
// diverged and which particle, never a silently wrong number.
#include <optional>
#include <string>

#include "solver/state.hpp"

namespace fracsph::solver {

struct Instability {
  long step = 0;
  double time = 0.0;
  std::string quantity;    // position | velocity | acceleration | density | time_step | domain
  long particle = -1;      // original particle id, -1 if not about one particle
  double value = 0.0;
  std::string detail;      // human-readable sentence
};

// Checks NaN/Inf in positions, velocities, accelerations and densities, a density beyond the
// EOS's trusted range, a fluid particle outside the domain, and dt below its floor.
std::optional<Instability> check_stability(const SimulationState& s);

std::string describe(const Instability& u);

}  // namespace fracsph::solver
