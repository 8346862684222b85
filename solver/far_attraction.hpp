#pragma once
// The cohesion of the long_range model (cohesion.hpp, docs/liquid-model.md; replaces the
// attraction of eq. 3): a pair potential φ_ij = −w_ij K ψ_H(r) over the normalised poly6 kernel
// ψ_H = 315/(64π H³) (1 − r²/H²)³ of support H (up to 3 h), on a neighbour list of its own (built
// from the same reference positions as the main one, so valid as long as it is). w_ij = 1
// between fluid particles, w = weight_at(s_fs) towards walls (s_fs/s_fs_ref up to the knee). Off (K = 0) under the
// other cohesion models.
#include <array>
#include <cmath>
#include <vector>

#include "solver/neighbors.hpp"
#include "solver/particles.hpp"

namespace fracsph::solver {

// With repulsion_exponent γ > 0 (`fluid.far_repulsion`, 10 by default from physics version 5,
// docs/liquid-model.md): a many-body repulsion on the same kernel carries the attraction's bulk
// pressure instead of the SPH pressure, whose background pressure makes the particle packing
// elastic (versions 3–4: the shear wave oscillates at μ = 0.03). E_rep =
// Σ_fluid e(ñ_i), ñ_i = ψ_H(0) + Σ_fluid j ψ_H(r_ij) (the fluid's number density smoothed over H),
// e′(ñ) = (K/2)(ñ/n_ref)^γ: fluid pairs then interact by −K (1 − g_i − g_j) ψ_H, g = e′/K, which
// vanishes in a uniform bulk at n_ref (where the cut EOS is pressure-free too), attracts where ñ
// falls (at a surface) and repels above n_ref; the mean-field bulk pressure is
// (K n²/2)((n/n_ref)^γ − 1). Walls attract as before; with repulsion_wall_weight w_r > 0 they also
// count in the fluid's ñ (weight w_r), so that a fluid particle next to a wall is not at a free
// surface (w_r = 1 by default from version 5): E_rep is still Σ_fluid e(ñ_i), and a fluid–wall
// pair carries K (w − w_r g_i).
struct FarAttraction {
  double strength = 0.0;            // K
  double repulsion_exponent = 0.0;  // γ; 0 = no many-body repulsion (physics versions 3–4)
  double repulsion_density = 0.0;   // n_ref
  double repulsion_wall_weight = 0.0;  // w_r of wall particles in ñ (0: walls not counted)
  double range = 2.0;        // H
  double wall_weight = 0.0;  // w towards walls (weight_at(s_fs), or fixed_wall_weight when ≥ 0)
  double fixed_wall_weight = -1.0;
  double s_fs_ref = 0.0575;  // the s_fs at which the line s_fs/s_fs_ref reaches w = 1
  // Above s_fs_knee, w grows at knee_slope of 1/s_fs_ref (physics version 10: the static angle at
  // s_fs 0.05 calibrated to the paper's 25°; below the knee, the map of versions 5–9 unchanged).
  double s_fs_knee = 0.04;
  double knee_slope = 0.43;
  // w at this s_fs (which may ramp): the calibration of the paper's s_fs to this model's wall.
  [[nodiscard]] double weight_at(double s_fs) const {
    if (fixed_wall_weight >= 0.0) return fixed_wall_weight;
    if (!(s_fs_ref > 0.0)) return 0.0;
    if (s_fs <= s_fs_knee) return s_fs / s_fs_ref;
    return s_fs_knee / s_fs_ref + knee_slope * (s_fs - s_fs_knee) / s_fs_ref;
  }
  [[nodiscard]] bool on() const { return strength > 0.0; }
  [[nodiscard]] bool many_body() const { return on() && repulsion_exponent > 0.0 && repulsion_density > 0.0; }
  // g = e′(ñ)/K of a fluid particle whose smoothed density is ñ.
  [[nodiscard]] double repulsion_weight(double n_smoothed) const {
    return 0.5 * std::pow(n_smoothed / repulsion_density, repulsion_exponent);
  }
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

// Its part of plane_normal_stress (diagnostics.hpp): the fluid pairs crossing the plane normal to
// axis through c within r_disk of c, per disk area.
double far_attraction_plane_stress(const Particles& p, const NeighborList& far, const FarAttraction& a,
                                   const double c[3], double r_disk, int axis = 2);

// Its part of add_virial_profile (diagnostics.hpp): the fluid pairs' W_aa binned by midpoint along axis.
void add_far_attraction_virial_profile(const Particles& p, const NeighborList& far, const FarAttraction& a, int axis,
                                       double lo, double width, std::vector<std::array<double, 3>>& bins);

// Its potential energy (each pair once).
double far_attraction_energy(const Particles& p, const NeighborList& far, const FarAttraction& a);

}  // namespace fracsph::solver
