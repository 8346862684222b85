// Wall validation against analytic flows (issue: "Walls and wetting"; Morris 1997):
// body-force Poiseuille flow between two walls and a Nusselt film on an inclined wall. The
// Poiseuille flow at g = 1e-4 runs in CI (tests/physics/test_poiseuille.cpp).
//
// Measured on physics version 8 (2026-12-24; these scenes have version 7's bits): Poiseuille at
// g = 1.6e-3 mean −0.3%, profile 1.4%, slip 0.016 h (169 s); the Nusselt film (μ = 3, t = 500)
// mean +3.3%, profile 3.7%, slip 0.016 h (228 s).
//
// Measured on physics version 5 (extrapolated walls, gap 4 h, μ = 1, t = 300, one thread):
// Poiseuille at g = 1e-4 mean −0.4%, profile within 1.1%, slip 0.011 h; at g = 1.6e-3 mean −0.3%,
// profile 1.1%, slip 0.013 h. Version 3 (4078 steps, 4046 fluid particles): g = 1e-4 −0.07%,
// profile 0.8%, slip 0.006 h; g = 1.6e-3 −0.21%, profile 0.7%, Mach 0.13.
//
// The Nusselt film (film 4.1 h thick, α = 30°) is slower to develop than the channel: its slowest
// mode is a quarter wave, time constant 4 H²/(π² ν) ≈ 270 at μ = 1. Run to t = 300 (as this test
// did until 2026-12-21) it is at ~70% of its steady speed over the last quarter, whatever the
// liquid: mean −36% for plain SPH (s_ff = s_fs = 0), −33% for version 4, −36% for version 5. At
// μ = 3 (time constant 89) to t = 500 plain SPH comes within +0.8% (profile 1.0%, slip 0.005 h).
//
// Version 2 (the pairwise-force liquid; gap 4.12 h, μ = 1, g = 2e-4, t = 400 ≈ 6 viscous times,
// zero-velocity wall), for the record:
//  - with the pairwise force (s_ff = s_fs = 0.05) the profile is a plug: u ≈ 0.010 flat from
//    z = 0.8 h to 3.3 h against the parabola's 0.0166 maximum; mean speed −34%, profile error 40%.
//    The lattice liquid held together by the pairwise force resists shear like a solid and slides
//    on a slip layer at each wall — the same near-plug profile physics.md reports inside sliding
//    drops, and a candidate cause of their 10–15× excess speed.
//  - without it (s_ff = s_fs = 0: plain SPH with the same walls) the profile is parabolic but
//    17% too fast, slip length 0.17 h beyond the wall surface; mean speed +25%.
//  - the Nusselt film (H = 2.94 h, α = 30°, s_ff = s_fs = 0.05) never becomes a steady shear flow:
//    its mean speed falls from 0.0066 at t = 147 to 0.0027 at t = 298 against 0.0113 (−69% over
//    the last quarter), the first layer nearly at rest (0.0006) and the rest a slowly sliding block.
#include <gtest/gtest.h>

#include "tests/support/wall_flows.hpp"

// g = 1.6e-3: sixteen times the force at which the pairwise-force liquid did not flow.
TEST(WallFlows, PoiseuilleProfileWithinFivePercent) {
  const auto r = fracsph::testing::wall_flow("poiseuille_channel", 1.6e-3, 1.0, 300.0);
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_LT(r.scalars.at("profile_max_rel_error"), 0.05);
  EXPECT_NEAR(r.scalars.at("mean_velocity_rel_error"), 0.0, 0.05);
}

// μ = 3 to t = 500: 5.6 time constants of the film's slowest mode.
TEST(WallFlows, NusseltFilmMeanSpeedWithinFivePercent) {
  const auto r = fracsph::testing::wall_flow("nusselt_film", 2e-4, 3.0, 500.0);
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_NEAR(r.scalars.at("mean_velocity_rel_error"), 0.0, 0.05);
  EXPECT_LT(r.scalars.at("profile_max_rel_error"), 0.05);
}
