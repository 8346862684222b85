// Plane Couette flow between moving walls (couette_flow): plain SPH (no pair force, s_ff =
// s_fs = 0) with Adami walls at μ = 1 must give the viscosity within 5% from the wall stress
// (force on the walls per area) over the profile's slope and over U/H, the linear profile within
// 5%, and walls that travelled exactly ∫U dt. Started from rest, the flow develops from the wall
// motion alone (the deviation is antisymmetric about the mid-plane: it decays at 4π²ν/H², time
// constant 8.9 at H = 2.9 h; averaged from t = 49); a wall not moved, or moved at another speed,
// or a stress measure off by a factor, fails. Measured on physics version 8 (the jittered start):
// viscosity +1.6% (profile slope) and +1.2% (U/H), profile 0.40%, slip 0.006 h; from the lattice
// (version 7): +0.05% and −0.25%, profile 0.18%, slip 0.004 h; 942 steps, 20 s on one core.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "solver/simulation.hpp"
#include "tests/support/couette_checks.hpp"

using namespace fracsph::solver;

namespace {
RunResult couette(bool liquid, double wall_speed) {
  SceneSpec spec{"couette_flow",
                 {{"fluid.viscosity", 1.0},
                  {"wall_speed", wall_speed},
                  {"gap_h", 3.0},
                  {"stop.end_time", 70.0},
                  {"measure.window", 0.3},
                  {"threads", 1.0}}};
  if (!liquid) {  // plain SPH: no cohesion at all
    spec.values["fluid.cohesion"] = std::string("pairwise_spline");
    spec.values["fluid.s_ff"] = 0.0;
    spec.values["wall.s_fs"] = 0.0;
    spec.values["period_h"] = 3.6;
  }
  return run_scene(spec);
}
}  // namespace

TEST(Couette, PlainSphViscosityAndProfileWithinFivePercent) {
  const RunResult r = couette(false, 0.04);
  ASSERT_EQ(r.status, "ok") << r.reason;
  const auto& s = r.scalars;
  std::printf(
      "couette: tau %.6g (analytic %.6g), shear rate %.6g (U/H %.6g), mu from profile %.4f, from U/H %.4f, "
      "profile error %.2f%%, slip %.4f h, travel error %.2g, nonaffine %.4g, %.1f s\n",
      s.at("wall_stress"), s.at("analytic_wall_stress"), s.at("shear_rate"), s.at("nominal_shear_rate"),
      s.at("viscosity_from_profile"), s.at("viscosity_from_stress"), 100 * s.at("profile_max_rel_error"),
      s.at("slip_length"), s.at("wall_travel_rel_error"), s.at("nonaffine_msd"), s.at("wall_seconds"));
  EXPECT_NEAR(s.at("wall_travel_rel_error"), 0.0, 1e-9);
  EXPECT_NEAR(s.at("viscosity_rel_error"), 0.0, 0.05);
  EXPECT_NEAR(s.at("viscosity_from_stress_rel_error"), 0.0, 0.05);
  EXPECT_LT(s.at("profile_max_rel_error"), 0.05);
}

// The default liquid (long_range cohesion, walls of weight 0.77 at s_fs 0.05 from physics version 10,
// 0.87 before; version 10: μ 1.005 / 1.009, profile 1.0%, slip −0.006 h) ten times above the
// issue's lowest wall stress, μ U/H = 1e-2 (U = 0.02944): where the pairwise-force liquid was
// a plug (yield stress ~0.008), this one must shear with the viscosity μ within 5%. Measured on
// physics version 8 (the jittered start): μ 1.006 from the profile's slope, 1.011 from U/H,
// profile linear within 1.4%, slip −0.007 h; version 7 (from the lattice): 0.989, 0.990, 0.8%;
// version 5: μ 0.997 from the profile's slope, 0.995 from U/H, profile linear within
// 0.4%, slip 0.003 h (26 s). Version 3: 0.997, 0.998, 0.4%, slip −0.002 h (and at 3e-2: 1.000,
// 1.000).
TEST(Couette, LiquidViscosityWithinFivePercentAtWallStress1e2) {
  const RunResult r = couette(true, 0.02944);
  ASSERT_EQ(r.status, "ok") << r.reason;
  // μ from the profile's slope and from U/H within 5%, the profile linear within 5%.
  fracsph::testing::expect_couette_viscosity_within_five_percent(r, "long_range, 1e-2");
}

// The same liquid at the lowest wall stress, 1e-3, needs a run to t = 200 (13 min on a
// loaded core): tests/physics_long/test_couette_low_stress.cpp.

// A short flow curve of the default liquid: the wall stress μ U/H at 1e-3, then 2e-3, then back
// at 1e-3, 100 time units each (ramp.levels 2), from rest on the jittered lattice (the scene's
// default initial.jitter 0.2). A Newtonian liquid has τ / (μ γ̇) = 1 at every level both ways; a
// yield stress or an elastic packing does not. Measured on physics version 8 (2026-12-24, one
// thread, ~110 s): 0.988, 0.993, 1.010. The same start and protocol fail version 4's elastic
// liquid (K 0.0011, no repulsion): 0.934, 0.974, 1.038; and the pair force of eq. (3): 3.2, 4.8,
// 8.9 (a yield stress).
//
// Disabled on physics version 7, which started from the perfect lattice: 0.9387, 0.9689, 0.9767.
// Started so, the version-7 liquid slides in layers across the 3 h gap, and its wall stress
// swings around 0.965 μ γ̇ by ±3.5% with a period of ≈ 0.27 in strain (levels of 300: 0.936 →
// 0.995 → 0.929 over the first); from the jittered lattice it stays within 0.985–1.006 over the
// same level, and two seeds agree within 0.4% (docs/liquid-model.md, "Physics version 8").
TEST(Couette, LiquidFlowCurveUpAndDownWithinFivePercentOfMu) {
  SceneSpec spec{"couette_flow",
                 {{"fluid.viscosity", 1.0},
                  {"gap_h", 3.0},
                  {"wall_speed", 0.005888},
                  {"ramp.levels", 2.0},
                  {"ramp.min_speed", 0.002944},
                  {"ramp.level_time", 100.0},
                  {"ramp.window", 0.5},
                  {"stop.end_time", 300.0},
                  {"threads", 1.0}}};
  const RunResult r = run_scene(spec);
  ASSERT_EQ(r.status, "ok") << r.reason;
  ASSERT_EQ(r.scalars.at("flow_curve_levels_done"), 3.0);
  for (int l = 0; l < 3; ++l) {
    const std::string k = "level_" + std::to_string(l) + "_";
    std::printf("level %d: wall stress %.6g, shear rate %.6g, viscosity / mu %.4f\n", l,
                r.scalars.at(k + "wall_stress"), r.scalars.at(k + "shear_rate"), r.scalars.at(k + "viscosity"));
    EXPECT_NEAR(r.scalars.at(k + "viscosity"), 1.0, 0.05) << "level " << l;
  }
}
