#pragma once
// What the wall scenes (sessile_droplet, inclined_wall) share: the drop, the wall under it, the
// Bond-number scaling of eq. (8), and the set-up schedule of the paper — s_fs ramped from 0
// while velocities are damped, then gravity ramped up, then the measurement.
#include <vector>

#include "solver/params.hpp"
#include "solver/state.hpp"
#include "solver/walls.hpp"

namespace fracsph::solver {

std::vector<ParamDecl> drop_on_wall_parameters();

struct DropOnWall {
  double radius = 0.0;   // initial drop radius (h)
  double gravity = 0.0;  // |g| once ramped up
  double bond = 0.0;
  double volume = 0.0;   // N/ρ
  FlatWall wall;
};

// Eq. (8), Bo = ρ g V^(2/3) / σ, solved for g at the given radius (gravity_mode = by_g) or for
// the radius at the given g (by_radius, as the paper's transient runs).
double drop_radius_for(const Params& prm);
double gravity_for(const Params& prm, double volume);

// Builds drop and wall; `periodic_length_x` > 0 makes the wall periodic along x with a period of
// that length (rounded to whole lattice spacings); the footprint is otherwise as wide as the
// drop can reach. Sets domain, s_ff/s_fs (s_fs starts at 0), wall velocity model, and the
// scene_state entries gravity, wall_surface and volume.
DropOnWall build_drop_on_wall(const Params& prm, SimulationState& s, double periodic_length_x);

// s_fs ramp and damping during set-up, then gravity |g| ramped along `direction` (unit vector).
void drop_on_wall_schedule(const Params& prm, SimulationState& s, double gravity, const double direction[3]);

// Time at which set-up and gravity ramp are over.
double drop_on_wall_settled_time(const Params& prm);

}  // namespace fracsph::solver
