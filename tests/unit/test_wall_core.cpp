// The wall core (solver/wall_core.hpp): Monaghan's Lennard-Jones boundary force, minus the
// gradient of its energy, repulsive inside r₀ and zero beyond, acting only on walls of weight
// above the onset; a run on a wall below it keeps its bits.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/far_attraction.hpp"
#include "solver/forces.hpp"
#include "solver/neighbors.hpp"
#include "solver/params.hpp"
#include "solver/scene.hpp"
#include "solver/simulation.hpp"
#include "solver/wall_core.hpp"
#include "solver/walls.hpp"
#include "tests/support/bitwise_runs.hpp"
#include "tests/support/version10_liquid.hpp"

using namespace fracsph::solver;

namespace {
// One fluid particle at (x, 0.05, z) over one wall particle at the origin, with the density
// pass run (it writes the within-h lists the core reads).
struct Pair {
  Particles p;
  NeighborList nl;
  Pair(double x, double z) {
    p.add(ParticleKind::Fluid, x, 0.05, z);
    p.add(ParticleKind::Wall, 0.0, 0.0, 0.0);
    compute_wall_base_density(p, nl.box, 1);
    rebuild_neighbor_list(p, nl, 1, false);
    compute_density(p, nl, EquationOfState{}, 1);
    p.ax.assign(2, 0.0), p.ay.assign(2, 0.0), p.az.assign(2, 0.0);
  }
};
}  // namespace

TEST(WallCore, ForceIsMinusTheGradientOfItsEnergyRepulsiveInsideItsRangeOnly) {
  const double d = 0.004, r0 = 0.2944;
  auto energy_at = [&](double z) {
    Pair s(0.03, z);
    return wall_core_energy(s.p, s.nl, WallCore{d, r0});
  };
  for (double z : {0.12, 0.18, 0.25, 0.28}) {
    Pair s(0.03, z);
    add_wall_core(s.p, s.nl, WallCore{d, r0}, 1);
    const double h = 1e-7, fd = -(energy_at(z + h) - energy_at(z - h)) / (2 * h);
    EXPECT_NEAR(s.p.az[0], fd, 1e-6 * std::abs(fd) + 1e-10) << "z = " << z;
    EXPECT_GT(s.p.az[0], 0.0) << "pushes the fluid particle away from the wall at z = " << z;
    EXPECT_EQ(s.p.az[1], 0.0) << "the wall particle is not accelerated";
  }
  // At r ≥ r₀ nothing, energy 0 (continuous at r₀).
  Pair out(0.0, 0.30);
  add_wall_core(out.p, out.nl, WallCore{d, r0}, 1);
  EXPECT_EQ(out.p.az[0], 0.0);
  EXPECT_EQ(wall_core_energy(out.p, out.nl, WallCore{d, r0}), 0.0);
  // Just inside r₀ (r = r₀ − 1e-4 from the wall particle): small and positive, so the potential
  // is continuous at r₀ (its constant 1/6 right).
  const double inside = energy_at(std::sqrt((r0 - 1e-4) * (r0 - 1e-4) - 0.03 * 0.03 - 0.05 * 0.05));
  EXPECT_GT(inside, 0.0);
  EXPECT_LT(inside, 1e-8);
  // The analytic value at one point: a = D ((r₀/r)^12 − (r₀/r)^4) / r along the pair.
  Pair at(0.0, 0.2);
  add_wall_core(at.p, at.nl, WallCore{d, r0}, 1);
  const double r = std::hypot(0.05, 0.2), q = r0 / r;
  EXPECT_NEAR(at.p.az[0], d * (std::pow(q, 12) - std::pow(q, 4)) / r * (0.2 / r), 1e-12);
}

TEST(WallCore, StrengthGrowsFromTheOnsetAndIsZeroBelowIt) {
  // s_fs 0.05, the paper's most wetting wall, under the map of versions 5–9: 0.8696 < 0.87.
  EXPECT_EQ(wall_core_strength(0.01, 0.05 / 0.0575, 0.87), 0.0);
  EXPECT_NEAR(wall_core_strength(0.01, 0.1 / 0.0575, 0.87), 0.01 * (0.1 / 0.0575 - 0.87), 1e-15);
}

// A wall below the onset (s_fs 0.03) gives the same bits with the core's strength at its default
// and at 0 (D = 0 there); above it (s_fs 0.18, w = 1.74: s_fs 0.1 on versions 9, whose w is
// 1.14 from version 10, where this fast set-up drives a particle through the wall with the core's
// D = 0.0027 as it would have on version 9 at the same w) the core acts. That other scenes keep the bits of
// the version before the core was measured between builds (docs/liquid-model.md, "Physics
// version 9").
TEST(WallCore, AWallBelowTheOnsetKeepsItsBits) {
  auto spec = [](double s_fs, double core, double steps = 500.0) {
    SceneSpec s{"sessile_droplet",
                {{"droplet_radius_h", 1.2},
                 {"wall.s_fs", s_fs},
                 {"relax.time", 5.0},
                 {"ramp.s_fs_time", 5.0},
                 {"stop.end_time", 1e6},
                 {"stop.max_steps", steps},
                 {"output.sample_every", 50.0},
                 {"fluid.wall_core", core}}};
    fracsph::testing::use_version10_liquid(s.values);  // its step counts were set on it
    return s;
  };
  fracsph::testing::expect_identical(run_scene(spec(0.03, 0.01)), run_scene(spec(0.03, 0.0)));
  // 250 steps: the core's D is fixed from the start by the target s_fs (not by the ramp); without
  // it this fast set-up loses a particle through the wall at step 338.
  const RunResult on = run_scene(spec(0.18, 0.01, 250.0)), off = run_scene(spec(0.18, 0.0, 250.0));
  ASSERT_EQ(on.status, "ok") << on.reason;
  ASSERT_EQ(off.status, "ok") << off.reason;
  EXPECT_NE(on.series.rows.back(), off.series.rows.back());
}

// Where the core would be wrong, the scene refuses it, naming the key: a range beyond the within-h
// lists its force reads, Couette's wall stress (which does not count it), and a sessile s_fs sweep
// from a wall it acts on (its later levels would keep it).
TEST(WallCore, RefusesARangeBeyondHAndTheScenesThatCannotCountIt) {
  auto refused_key = [](const SceneSpec& spec) -> std::string {
    try {
      run_scene(spec);
    } catch (const InvalidParameters& e) {
      return e.errors().empty() ? "" : e.errors()[0].key;
    }
    return "(accepted)";
  };
  EXPECT_EQ(refused_key(SceneSpec{"sessile_droplet",
                                  {{"fluid.density", 12.0}, {"fluid.wall_core_range", 3.0}, {"stop.max_steps", 1.0}}}),
            "fluid.wall_core_range");
  EXPECT_EQ(refused_key(SceneSpec{"couette_flow", {{"wall.s_fs", 0.1}, {"stop.max_steps", 1.0}}}), "wall.s_fs");
  EXPECT_EQ(refused_key(SceneSpec{"sessile_droplet", {{"wall.s_fs", 0.1}, {"sweep.s_fs_step", 0.02}}}),
            "sweep.s_fs_step");
  // Without the core, or below its onset, both run.
  EXPECT_EQ(
      refused_key(SceneSpec{"couette_flow", {{"wall.s_fs", 0.1}, {"fluid.wall_core", 0.0}, {"stop.max_steps", 1.0}}}),
      "(accepted)");
  EXPECT_EQ(refused_key(SceneSpec{"couette_flow", {{"wall.s_fs", 0.05}, {"stop.max_steps", 1.0}}}), "(accepted)");
}

// Physics version 10's map from the paper's s_fs to the wall weight w (FarAttraction::weight_at):
// s_fs / s_ref up to the knee (the bits of versions 5–9), then knee_slope of that slope, so that
// w(0.05) = 0.04/0.0575 + 0.43 · 0.01/0.0575 = 0.7704 (θ near the paper's 25°, docs/liquid-model.md);
// a fixed weight overrides it. The scene keys reach it (wall_attraction_ratio).
TEST(WallWeight, LinearUpToTheKneeThenAtItsSlopeFraction) {
  FarAttraction a;
  for (double s : {0.0, 0.001, 0.01, 0.03, 0.032, 0.04}) EXPECT_EQ(a.weight_at(s), s / 0.0575) << s;
  EXPECT_NEAR(a.weight_at(0.05), 0.04 / 0.0575 + 0.43 * 0.01 / 0.0575, 1e-15);
  EXPECT_NEAR(a.weight_at(0.05), 0.770435, 1e-6);
  EXPECT_NEAR(a.weight_at(0.040001) - a.weight_at(0.04), 0.43 * 1e-6 / 0.0575, 1e-12);  // continuous
  // Every wall of the paper's range lies below the wall core's onset; its fully wetting case above.
  EXPECT_LT(a.weight_at(0.05), 0.87);
  EXPECT_GT(a.weight_at(0.18), 1.74);
  a.knee_slope = 1.0;  // versions 5–9
  EXPECT_NEAR(a.weight_at(0.05), 0.05 / 0.0575, 1e-15);
  a.fixed_wall_weight = 0.3;
  EXPECT_EQ(a.weight_at(0.05), 0.3);
  Params prm;
  ASSERT_TRUE(resolve_params(scene_parameters("sessile_droplet"),
                             {{"fluid.far_wall_s_knee", 0.03}, {"fluid.far_wall_knee_slope", 2.0}}, prm)
                  .empty());
  EXPECT_NEAR(wall_attraction_ratio(prm, 0.05), 0.03 / 0.0575 + 2.0 * 0.02 / 0.0575, 1e-15);
}
