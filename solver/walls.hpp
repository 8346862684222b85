#pragma once
// Fixed wall particles (physics.md, "Walls"): the liquid lattice, at least one kernel support
// thick, never integrated; full SPH neighbours of the fluid ("dummy particles").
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

// The fixed wall–wall part of every wall particle's density (eq. 4 over wall neighbours, self
// included), computed once: walls never move.
void compute_wall_base_density(Particles& p, const Periodicity& box, int threads);

// Adami (2012) wall velocity for the viscous term: minus the kernel-weighted velocity of the fluid
// around each wall particle (zero where no fluid is near), so the no-slip condition holds at the
// wall surface rather than at the wall particles. Reads the fluid's predicted velocities
// (vsx…), writes the walls' vx… (which the force pass then takes as theirs).
void set_extrapolated_wall_velocity(Particles& p, const NeighborList& nl, int threads);

}  // namespace fracsph::solver
