#pragma once
// The energy budget of a run, for the stability report: mechanical energy E = kinetic + EOS
// internal (Σ m u(ρ), u = ∫ P/ρ² dρ, eq. 5) + pair potential (eq. 3, φ = ∫_r^h F) + gravity
// potential, and the power of the viscous term (eq. 2), which only dissipates. With walls at
// rest and constant gravity and s_fs, E(t) + ∫ (−P_visc) dt is conserved up to the time-step
// error; its change is the energy drift. Diagnostics only: never in the hot loop.
#include "solver/state.hpp"

namespace fracsph::solver {

struct EnergyBudget {
  double kinetic = 0, internal = 0, pair = 0, gravity = 0;
  [[nodiscard]] double total() const { return kinetic + internal + pair + gravity; }
};

// At the state's positions, velocities and densities (after a density pass).
EnergyBudget energy_budget(const SimulationState& s);

// Σ_i m v_i · a_visc,i over fluid particles with the viscous acceleration of eq. (2) evaluated
// as the force pass does (v* of both particles, the wall's model velocity); ≤ 0 up to round-off.
double viscous_power(const SimulationState& s);

}  // namespace fracsph::solver
