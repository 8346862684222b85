#pragma once
// The complete state of a running simulation. Everything here that is not derivable from the
// particle fields is written to checkpoints (see simulation.cpp: save/restore).
#include <map>
#include <string>

#include "solver/far_attraction.hpp"
#include "solver/forces.hpp"
#include "solver/neighbors.hpp"
#include "solver/particles.hpp"
#include "solver/series.hpp"
#include "solver/wall_core.hpp"

namespace fracsph::solver {

// Axis-aligned box a fluid particle must stay in; leaving it is an instability.
struct Domain {
  double lo[3] = {-1e9, -1e9, -1e9};
  double hi[3] = {1e9, 1e9, 1e9};
};

struct TimeStepControl {
  double cfl = 0.25;        // C of physics.md
  double spacing = 0.2944;  // lattice spacing Δ
  double fixed_dt = 0.0;    // > 0: use this dt (for time-step series and the stiff test)
  double dt_floor = 1e-5;   // a dt below this is a collapse: the run is unstable
};

struct SimulationState {
  Particles particles;
  NeighborList neighbors;
  ForceModel model;
  FarAttraction far_attraction;  // a candidate cohesion term (off by default)
  NeighborList far_neighbors;    // its lists (built from the same x_ref as neighbors)
  WallCore wall_core;            // walls of weight above 0.87 only (s_fs above 0.0633 from version 10)
  Domain domain;
  TimeStepControl time_step;
  int threads = 1;

  long step = 0;
  double time = 0.0;
  double dt = 0.0;            // the step to take next
  std::string dt_limit;       // which limit set dt: sound_speed | viscous | acceleration | fixed
  double damping = 0.0;       // λ_d of the set-up damping in force this step (0 = none)
  // Wall particles move at their prescribed velocity (Particles::wall_vx…): the integrator
  // advects them, the neighbour upkeep counts them, and the viscous term sees it (walls.hpp).
  // Set by the scene's build(); checkpointed. False: walls are fixed, as in every scene but Couette.
  bool moving_walls = false;

  // The set-up stage output this run started from (RunOptions::restart_from_setup), empty if
  // none: provenance only (result text started_from_setup), checkpointed.
  std::string started_from_setup;

  // Wall time of the earlier attempts this run continues, up to the checkpoint it restored
  // (checkpointed as run.wall_seconds; 0 for a fresh run and for one started from a set-up's
  // output, whose time is the set-up job's). Provenance only: no result depends on it.
  double wall_seconds_earlier = 0.0;

  // The scene's own state (schedules, stop rule), checkpointed with everything else.
  std::map<std::string, double> scene_state;
  TimeSeries series;
};

}  // namespace fracsph::solver
