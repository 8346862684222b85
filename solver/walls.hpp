#pragma once
// Wall particles (physics.md, "Walls"): the liquid lattice, at least one kernel support thick;
// full SPH neighbours of the fluid ("dummy particles"). Fixed, or (SimulationState::moving_walls)
// moving rigidly at their prescribed velocity Particles::wall_vx… (plane Couette flow).
#include <vector>

#include "solver/neighbors.hpp"
#include "solver/particles.hpp"

namespace fracsph::solver {

struct FlatWall {
  double x0 = 0.0, x1 = 0.0;  // lattice sites with x in [x0, x1)
  double y0 = 0.0, y1 = 0.0;  // and y in [y0, y1)
  double z_top = 0.0;         // centre of the top layer
  int layers = 5;             // 5 layers = 4 Δ = 1.18 h: nothing beyond h interacts
  double spacing = 0.2944;
  // The plane the fluid sees as the wall surface: half a spacing above the top layer.
  [[nodiscard]] double surface() const { return z_top + 0.5 * spacing; }
};

void add_flat_wall(Particles& p, const FlatWall& w);

// The same wall with a relief: the top site of column (i, j) (x index i, y index j, in the
// order add_flat_wall fills them) raised by SHIFT[i * ny + j] lattice spacings (lowered when
// negative), down to w.layers - 1 sites below the lowest top of it and its 4 neighbours (periodic
// along x), so the wall is solid. All shifts 0: add_flat_wall's particles, in its order.
void add_wall_with_relief(Particles& p, const FlatWall& w, const std::vector<long>& shift);

// The fixed wall–wall part of every wall particle's density (eq. 4 over wall neighbours, self
// included), computed once. It stays valid while walls are fixed, or move as rigid bodies that
// share no wall–wall pair within h with another wall moving differently (the caller checks:
// wall_gap_exceeds_support).
void compute_wall_base_density(Particles& p, const Periodicity& box, int threads);

// True when no particle of the walls selected by `first` (wall index predicate on z: z < split)
// lies within h of one of the others, i.e. the two wall groups below and above z = split share no
// wall–wall pair: then each may move rigidly at its own velocity without changing
// rho_wall_base. Brute force over wall pairs (nearest image): set-up only.
bool walls_apart_across(const Particles& p, const Periodicity& box, double split);

// Adami (2012) wall velocity for the viscous term: 2 u_w minus the kernel-weighted velocity of
// the fluid around each wall particle (u_w where no fluid is near), so the no-slip condition holds
// at the wall surface rather than at the wall particles; u_w is the wall's prescribed velocity
// (wall_vx…) with moving walls, else 0 (then exactly the fixed-wall expression). Reads the
// fluid's predicted velocities (vsx…), writes the walls' vx… (which the force pass then takes as
// theirs).
void set_extrapolated_wall_velocity(Particles& p, const NeighborList& nl, int threads, bool moving_walls = false);

}  // namespace fracsph::solver
