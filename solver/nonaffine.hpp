#pragma once
// Non-affine displacement (Falk & Langer 1998, D²_min): a structure measure that tells a flowing
// liquid from a solid and that planes of a lattice sliding over each other cannot fool (they
// renew neighbour pairs, but a neighbourhood cut by a slip plane does not deform affinely).
//
// For each fluid particle i, the neighbours j within h at the window start (reference vectors
// d⁰_ij, nearest image) and their vectors at the end d_ij = d⁰_ij + u_j − u_i (u: each particle's
// displacement over the window); J is the affine map of least squares, J = X Y⁻¹ with
// X = Σ_j d_ij ⊗ d⁰_ij, Y = Σ_j d⁰_ij ⊗ d⁰_ij, and
//     D²_i = Σ_j |d_ij − J d⁰_ij|² / (2 n_i)
// the mean-square non-affine displacement per neighbour, halved so that independent random
// displacements of variance s² per axis give D²_i ≈ 3 s² (exactly 3 s² (1 − 3/(2 n_i)) for a
// neighbourhood with Σ_j d⁰_ij = 0: J absorbs 3 of every component's n_i degrees of freedom).
// The result is the mean over the fluid particles with at least 4 neighbours and a well
// conditioned Y, in units of Δ². Translations, rotations, uniform shear and any affine map give 0.
#include <cstddef>
#include <vector>

#include "solver/neighbors.hpp"
#include "solver/particles.hpp"

namespace fracsph::solver {

struct NonAffineResult {
  double mean_d2min = 0.0;      // ⟨D²_i⟩ over the counted particles, in units of Δ²
  double max_d2min = 0.0;       // the largest D²_i, in units of Δ²
  double mean_neighbors = 0.0;  // ⟨n_i⟩ over the counted particles
  std::size_t particles = 0;    // particles counted (n_i ≥ 4, Y invertible)
};

// The core, on plain arrays (n particles): reference positions x0, y0, z0 (x may be unwrapped on
// a periodic x axis: reference vectors are reduced to the nearest image on every periodic axis),
// displacements ux, uy, uz over the window, neighbours within `cutoff` at the reference.
// Deterministic: the per-particle values are computed in parallel and added in index order.
NonAffineResult falk_langer_d2min(const std::vector<double>& x0, const std::vector<double>& y0,
                                  const std::vector<double>& z0, const std::vector<double>& ux,
                                  const std::vector<double>& uy, const std::vector<double>& uz, const Periodicity& box,
                                  double cutoff, double spacing, int threads);

// Stores the fluid's current positions (x unwrapped: x + image_x L) as the window start in
// Particles::x_window… (checkpointed with the particles, so a restart measures the same window).
void capture_nonaffine_reference(Particles& p, const Periodicity& box);

// D²_min of the fluid from the window start stored by capture_nonaffine_reference to now, with
// neighbours within h (kernel support). Displacements: x from the unwrapped x (any distance), y
// and z as the nearest image of y − y_window (valid while they stay below half a period).
NonAffineResult nonaffine_displacement(const Particles& p, const Periodicity& box, double spacing, int threads);

}  // namespace fracsph::solver
