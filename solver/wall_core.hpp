#pragma once
// A short-range wall core for walls that attract nearly as much as the liquid or more (the
// long_range model's wall weight w above w_c = 0.87, i.e. s_fs > 0.05 at the default s_ref on
// version 9, s_fs > 0.0633 under version 10's knee; FarAttraction::weight_at). The quintic kernel's SPH repulsion is
// bounded (W′(0) = 0), so a fluid particle pulled by such a wall sinks into the hollows of its top layer: measured
// without the core (studies/scenes/fully-wetting.yaml, R = 1.5 h, to t = 300), 0 particles deeper than a quarter
// spacing at s_fs 0.05, 1 at 0.0525, 14 at 0.055, 28 at 0.06, 405 of 515 at 0.1
// (docs/liquid-model.md, "Physics version 9"). This term is the Lennard-Jones boundary force of
// Monaghan (1994, J. Comput. Phys. 110, 399–406), per unit mass on fluid particle i from each
// wall particle j within r₀:
//   a_i = D [(r₀/r)^12 − (r₀/r)^4] r_ij / r²,   D = D₀ (w − w_c) for w > w_c, 0 otherwise,
// with w the wall's own weight (the attraction's at wall.s_fs, or a fixed fluid.far_wall_weight;
// scene.hpp: scene_wall_core_strength), constant over the run: switched on while the s_fs
// ramp passes w_c, it found particles already deep in the hollows and drove one through the
// wall (s_fs 0.055: unstable). Its potential, D [(r₀/r)^12/12 − (r₀/r)^4/4 + 1/6] per pair (zero
// at r₀, m = 1), enters the energy budget. No wall of w ≤ w_c (every wall of Fig. 4 and 5,
// s_fs ≤ 0.05) feels it: the pass is skipped, and those runs keep their bits. Walls are fixed or
// move rigidly, so the reaction on them is not integrated; wall_stress does not count it, so
// couette_flow refuses a wall the core acts on, and so does a sessile drop's s_fs sweep (its
// levels below the onset would keep the first level's core). r₀ < h (check_common_params).
#include "solver/neighbors.hpp"
#include "solver/particles.hpp"

namespace fracsph::solver {

// D = D₀ (w − w_c) for a wall of weight w above the onset w_c, else 0.
[[nodiscard]] inline double wall_core_strength(double d0, double wall_weight, double onset) {
  return wall_weight > onset ? d0 * (wall_weight - onset) : 0.0;
}

struct WallCore {
  double strength = 0.0;  // D (wall_core_strength of the wall's own s_fs: fixed over the run); 0 = off
  double range = 0.2944;  // r₀ (h): `fluid.wall_core_range` lattice spacings
};

// Adds the core's acceleration to ax, ay, az of the fluid particles, from the within-h lists
// of the density pass at the current positions (NeighborList::within). Nothing when D = 0.
void add_wall_core(Particles& p, const NeighborList& nl, const WallCore& c, int threads);

// Its potential energy (m = 1) over the fluid–wall pairs within range, from the full lists.
double wall_core_energy(const Particles& p, const NeighborList& nl, const WallCore& c);

}  // namespace fracsph::solver
