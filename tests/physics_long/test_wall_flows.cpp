// Wall validation against analytic flows (issue: "Walls and wetting"; Morris 1997):
// body-force Poiseuille flow between two walls and a Nusselt film on an inclined wall.
//
// Measured on physics version 3 (the long_range liquid, extrapolated walls, gap 4 h, μ = 1,
// t = 300, `fracsph simulate`, one thread; 4078 steps, 4046 fluid particles): g = 1e-4, where the
// pairwise-force liquid did not flow at all, mean speed −0.07% against the analytic one, profile
// within 0.8%, slip 0.006 h (the mean still rising by 0.1% over the last 20 time units);
// g = 1.6e-3: mean −0.21%, profile within 0.7%, slip 0.004 h, Mach 0.13. The Nusselt film: not
// run on version 3.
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

#include <cstdio>

#include "solver/simulation.hpp"

using namespace fracsph::solver;

namespace {
// The default liquid (long_range cohesion; walls of weight s_fs/s_ff = 1) with Adami's
// extrapolated wall velocity, μ = 1, gap 4 h: one viscous time H²/(π² ν) ≈ 64.
RunResult flow(const std::string& scene, double g, double end_time) {
  SceneSpec spec{scene,
                 {{"body_force", g},
                  {"wall.velocity_model", std::string("extrapolated")},
                  {"stop.end_time", end_time},
                  {"threads", 1.0}}};
  const RunResult r = run_scene(spec);
  if (r.status == "ok")
    std::printf("%s (g = %g): mean %.6f vs analytic %.6f (%+.1f%%), profile error %.1f%%, slip length %.3f h\n",
                scene.c_str(), g, r.scalars.at("mean_velocity"), r.scalars.at("analytic_mean_velocity"),
                100 * r.scalars.at("mean_velocity_rel_error"), 100 * r.scalars.at("profile_max_rel_error"),
                r.scalars.count("slip_length") ? r.scalars.at("slip_length") : -1.0);
  return r;
}
}  // namespace

// g = 1e-4: a wall stress ρ g H/2 = 0.008, where the pairwise-force liquid did not flow at all
// (−103%); g = 1.6e-3: sixteen times more.
TEST(WallFlows, PoiseuilleProfileWithinFivePercent) {
  for (double g : {1e-4, 1.6e-3}) {
    const RunResult r = flow("poiseuille_channel", g, 300.0);
    ASSERT_EQ(r.status, "ok") << r.reason;
    EXPECT_LT(r.scalars.at("profile_max_rel_error"), 0.05) << "g = " << g;
    EXPECT_NEAR(r.scalars.at("mean_velocity_rel_error"), 0.0, 0.05) << "g = " << g;
  }
}

TEST(WallFlows, NusseltFilmMeanSpeedWithinFivePercent) {
  const RunResult r = flow("nusselt_film", 2e-4, 300.0);
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_NEAR(r.scalars.at("mean_velocity_rel_error"), 0.0, 0.05);
}
