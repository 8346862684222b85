#pragma once
// The force the fluid exerts on walls (plane Couette flow: the wall shear stress). The sum over
// the fluid–wall pairs of the force pass's own terms, from the state the last force pass left
// (within-h lists, P/ρ², 1/ρ, predicted velocities v*, the walls' viscous-term velocities): the
// pressure part of eq. (1) and the pair force of eq. (3) (central_pair_force, forces.hpp), Morris's
// viscous term (eq. 2), and the long-range attraction's wall part when it is on. Not included:
// density_difference's own pass (its wall term), which no Couette study uses.
#include "solver/far_attraction.hpp"
#include "solver/forces.hpp"
#include "solver/neighbors.hpp"
#include "solver/particles.hpp"

namespace fracsph::solver {

struct WallForces {
  // Σ of the forces by the fluid on the wall particles with z < split and with z ≥ split (times the particle mass m: a
  // force, not per unit mass).
  double below[3] = {0.0, 0.0, 0.0};
  double above[3] = {0.0, 0.0, 0.0};
};

// Serial, fluid particles in index order, pairs in list order (deterministic).
WallForces forces_on_walls(const Particles& p, const NeighborList& nl, const ForceModel& model,
                           const FarAttraction& far, const NeighborList& far_nl, double split);

}  // namespace fracsph::solver
