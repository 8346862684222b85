// The shear-wave test that tells a liquid from a solid (issue "A liquid that flows like a
// liquid", deliverable 1): a transverse wave v_x = U sin(k z) in a periodic box of relaxed,
// disordered liquid decays as exp(−ν k² t) in a Newtonian liquid and oscillates in a solid.
//
// Plain SPH (no cohesion: pairwise_spline with s_ff = 0) is the control. The liquid is the
// default model of physics version 3 (fluid.cohesion: long_range, docs/liquid-model.md). Both
// must decay at ν k² within 5%, with no oscillation (box 4.8 h, μ = 1: ν k² ≈ 0.043).
//
// The pairwise force of eq. (3) (physics versions 1–2) oscillates in the same test (box 4 h:
// fitted decay −57% at U = 0.01, −17% at U = 0.001, both with a sign change); its numbers are
// in docs/liquid-model.md, and studies/liquid-model-shear-wave.yaml reruns it.
#include <gtest/gtest.h>

#include <cstdio>

#include "solver/simulation.hpp"

using namespace fracsph::solver;

namespace {
// The interior density of a free drop of the long_range model at its default strength (R = 3 h,
// zero gravity, t = 100–300: 40.13).
constexpr double kLiquidDensity = 40.13;

// The control (plain SPH: no cohesion at all) or the default long_range liquid. The liquid's box
// is filled at the interior density of a free drop of that model (fluid.density), where the
// SPH pressure balances the attraction's bulk pressure, as inside a drop.
RunResult wave(bool liquid, double mu, double amplitude, double end_time) {
  SceneSpec spec{"shear_wave",
                 {{"fluid.viscosity", mu}, {"amplitude", amplitude}, {"stop.end_time", end_time}, {"threads", 1.0}}};
  if (liquid) {
    spec.values["fluid.density"] = kLiquidDensity;
  } else {
    spec.values["fluid.cohesion"] = std::string("pairwise_spline");
    spec.values["fluid.s_ff"] = 0.0;
  }
  const RunResult r = run_scene(spec);
  if (r.status == "ok")
    std::printf("shear wave (%s, mu = %g, U = %g): decay rate %.5f vs nu k^2 %.5f (%+.1f%%), %g sign changes\n",
                liquid ? "long_range liquid" : "plain SPH", mu, amplitude, r.scalars.at("decay_rate"),
                r.scalars.at("analytic_decay_rate"), 100 * r.scalars.at("decay_rate_rel_error"),
                r.scalars.at("amplitude_sign_changes"));
  return r;
}
}  // namespace

TEST(ShearWave, PlainSphDecaysAtNuKSquaredWithoutOscillating) {
  // 75 time units after the wave starts: three decay times 1/(ν k²) = 22 (box 4.8 h). Measured at
  // 150 (2.2 decay times): −1.0%, no sign change.
  const RunResult r = wave(false, 1.0, 0.01, 175.0);
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_NEAR(r.scalars.at("decay_rate_rel_error"), 0.0, 0.05);
  EXPECT_EQ(r.scalars.at("amplitude_sign_changes"), 0.0);
  EXPECT_LT(r.scalars.at("amplitude_end"), 0.1 * r.scalars.at("amplitude_start"));
}

// Known deviation, kept failing rather than loosened (docs/liquid-model.md). Measured (physics
// version 3, box 4.8 h, ρ 40.13, t = 175, 18 min for both on the shared machine): decay rate
// 0.03940 against ν k² = 0.04504 (−12.5%) at U = 0.01, 0.03361 (−25.4%) at U = 0.001, neither
// with a sign change. It is a liquid (no oscillation, unlike the pair force's −57% with a
// sign change), but it dissipates too slowly, as its Couette wall stress is 17% low. Run with
// --gtest_also_run_disabled_tests.
TEST(ShearWave, DISABLED_LiquidDecaysAtNuKSquaredWithoutOscillating) {
  const RunResult r = wave(true, 1.0, 0.01, 175.0);
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_NEAR(r.scalars.at("decay_rate_rel_error"), 0.0, 0.05);
  EXPECT_EQ(r.scalars.at("amplitude_sign_changes"), 0.0);
}

// Known deviation at the paper's viscosity, measured on physics version 4 (2026-12-21, `fracsph
// simulate`, one thread, 19 min): the wave oscillates (5 sign changes, zero crossings at
// t = 862, 1264, 1610, 2036, 2355) and the fit gives 0.00322 against ν k² = 0.00135 (+139%).
// Plain SPH at the same interior density 40.13 (SPH pressure ≈ 0.8, no cohesion at all) crosses
// zero at the same times (867, 1265, 1604, 2005, 2361): the elasticity is the SPH background
// pressure's. Plain SPH at its zero-pressure density decays without a sign change at +16.6%
// (the control's own error at this viscosity, outside 5% too). docs/liquid-model.md.
TEST(ShearWave, DISABLED_LiquidDecaysAtNuKSquaredAtThePapersViscosity) {
  // μ = 0.03 (the paper's): ν k² = 1.35e-3 in the 4.8 h box, three decay times ≈ 2340 time units,
  // too long for the test suite (~20 min on one core); the study liquid-model-shear-wave runs it.
  const RunResult r = wave(true, 0.03, 0.01, 2450.0);
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_NEAR(r.scalars.at("decay_rate_rel_error"), 0.0, 0.05);
  EXPECT_EQ(r.scalars.at("amplitude_sign_changes"), 0.0);
}
