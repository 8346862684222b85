// Body-force Poiseuille flow between two walls (Morris 1997) at the force where the
// pairwise-force liquid of physics versions 1–2 did not flow at all (issue "A liquid that flows
// like a liquid": g = 1e-4, a wall stress ρ g H/2 = 0.008; mean speed −103%). The default liquid
// with Adami's extrapolated walls, gap 4 h, μ = 1 (one viscous time H²/(π² ν) ≈ 64), to t = 300.
// The same at g = 1.6e-3 and the Nusselt film are in tests/physics_long/test_wall_flows.cpp.
//
// Measured on physics version 5 (one thread): mean −0.4% against the analytic u = g H²/(12 ν),
// profile within 1.1%, slip 0.011 h; version 3–4: −0.07% and 0.8%.
#include <gtest/gtest.h>

#include "tests/support/wall_flows.hpp"

TEST(WallFlows, PoiseuilleAtTheYieldStressOfThePairForceWithinFivePercent) {
  const auto r = fracsph::testing::wall_flow("poiseuille_channel", 1e-4, 1.0, 300.0);
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_LT(r.scalars.at("profile_max_rel_error"), 0.05);
  EXPECT_NEAR(r.scalars.at("mean_velocity_rel_error"), 0.0, 0.05);
}
