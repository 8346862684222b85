#pragma once
// Velocity Verlet (kick–drift–kick) with the adaptive time step of physics.md.
#include <string>

#include "solver/state.hpp"

namespace fracsph::solver {

struct TimeStepChoice {
  double dt = 0.0;
  std::string limit;  // sound_speed | viscous | acceleration | fixed
  double c_max = 0.0;
  double v_max = 0.0;
};

// dt = C · min( Δ/(c_max + |v|_max), 0.5 ρ₀ Δ²/μ, √(Δ/|a|_max) ) over the fluid particles.
TimeStepChoice choose_time_step(const SimulationState& s);

// Density and accelerations at the current positions, with the velocities predicted to the
// force time, v* = v^(n+½) + ½ dt a^n (the viscous term needs a velocity at t^(n+1); the
// kick-drift-kick scheme only has the half-step one). Rebuilds the neighbour list if stale.
void evaluate_forces(SimulationState& s, double dt_pred);

// One step of size s.dt: kick ½dt, drift dt, forces, kick ½dt; then the set-up damping
// v ← v(1 − λ_d dt) when active; advances step and time. The caller checks stability.
void advance(SimulationState& s);

// Kinetic energy ½ Σ m v² of the fluid (m = 1), summed in index order (deterministic).
double kinetic_energy(const Particles& p);

}  // namespace fracsph::solver
