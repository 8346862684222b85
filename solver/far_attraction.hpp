#pragma once
// The cohesion of the long_range model (cohesion.hpp, docs/liquid-model.md; replaces the
// attraction of eq. 3): a pair potential φ_ij = −w_ij K ψ_H(r) over the normalised poly6 kernel
// ψ_H = 315/(64π H³) (1 − r²/H²)³ of support H (up to 3 h), on a neighbour list of its own (built
// from the same reference positions as the main one, so valid as long as it is). w_ij = 1
// between fluid particles, s_fs/s_fs_ref towards walls. Off (K = 0) under the other cohesion models.
#include "solver/neighbors.hpp"
#include "solver/particles.hpp"

namespace fracsph::solver {

struct FarAttraction {
  double strength = 0.0;     // K
  double range = 2.0;        // H
  double wall_weight = 0.0;  // w towards walls (s_fs/s_fs_ref, or fixed_wall_weight when ≥ 0)
  double fixed_wall_weight = -1.0;
  double s_fs_ref = 0.0575;  // the s_fs at which a wall attracts like the liquid (w = 1)
  // w at this s_fs (which may ramp).
  [[nodiscard]] double weight_at(double s_fs) const {
    return fixed_wall_weight >= 0.0 ? fixed_wall_weight : s_fs_ref > 0.0 ? s_fs / s_fs_ref : 0.0;
  }
  [[nodiscard]] bool on() const { return strength > 0.0; }
};

// Rebuilds far's lists from x_ref when the main list was rebuilt since (far.builds follows
// main.builds).
void update_far_list(Particles& p, const NeighborList& main, NeighborList& far, const FarAttraction& a, int threads);

// Adds the attraction to ax, ay, az of the fluid particles (far.packed: its scratch).
void add_far_attraction(Particles& p, NeighborList& far, const FarAttraction& a, int threads);

// Its part of the virial pressure of eq. (7): 1/(3V) Σ r_ij·f_ij over fluid pairs i < j with
// midpoint within r_virial of centre, V = (4/3)π r_virial³ (diagnostics.hpp: virial_pressure).
double far_attraction_virial(const Particles& p, const NeighborList& far, const FarAttraction& a,
                             const double centre[3], double r_virial);

// Its potential energy (each pair once).
double far_attraction_energy(const Particles& p, const NeighborList& far, const FarAttraction& a);

}  // namespace fracsph::solver
