// Plane Couette flow of the default liquid (long_range cohesion, walls of weight 0.77 at s_fs 0.05
// from physics version 10, 0.87 before; not yet rerun on 10), μ = 1, gap 3 h) at the lowest wall stress, μ U/H
// = 1e-3 (U = 0.002944): where the pairwise-force liquid had a yield stress (~0.008), this one must shear with the
// viscosity μ within 5% and a linear profile.
//
// Measured on physics version 8 (the jittered start, 2026-12-24): over t = 160–200 μ +0.5% from the
// profile's slope and +2.6% from U/H, profile linear within 2.0%, slip −0.03 h.
//
// Measured on physics version 5 (the many-body repulsion, walls counted in its smoothed density;
// one thread, 68 s): over t = 160–200 μ 0.994 from the profile's slope and 0.969 from U/H,
// profile linear within 1.6%, slip 0.04 h; the stress / (μ U/H) of the same liquid before it
// became the default: 1.02, 0.96, 0.94, 0.95, 0.96, 0.97 at t = 31, 49, 80, 120, 160, 200.
//
// Version 3–4 (the attraction alone, bulk held by the SPH pressure): the stress did not approach
// μ U/H monotonically as plain SPH's does (within 0.3% from t = 50, viscous time 8.5). It fell
// to 0.806e-3 at t = 80 (strain 0.08) and came back to 1.007e-3 at t = 173 (strain 0.18): a
// residual elasticity of the packing that yields at strains of ~0.1. Over t = 160–200: μ 0.997
// from U/H, 1.033 from the profile's slope, profile 1.3%, slip 0.05 h. At 1e-2 and 3e-2 the
// transient is gone by t = 49 and μ is within 0.3%
// (Couette.LiquidViscosityWithinFivePercentAtWallStress1e2).
#include <gtest/gtest.h>

#include "solver/simulation.hpp"
#include "tests/support/couette_checks.hpp"

using namespace fracsph::solver;

TEST(Couette, LiquidViscosityWithinFivePercentAtWallStress1e3AfterItsSlowTransient) {
  SceneSpec spec{"couette_flow",
                 {{"fluid.viscosity", 1.0},
                  {"wall_speed", 0.002944},
                  {"gap_h", 3.0},
                  {"stop.end_time", 200.0},
                  {"measure.window", 0.2},
                  {"threads", 1.0}}};
  const RunResult r = run_scene(spec);
  ASSERT_EQ(r.status, "ok") << r.reason;
  // μ from the profile's slope and from U/H within 5%, the profile linear within 5%.
  fracsph::testing::expect_couette_viscosity_within_five_percent(r, "long_range, 1e-3, t = 160-200");
}
