// Walls and wetting (paper Sec. III.A–IV): static contact angles against s_fs, their
// independence of resolution, and the sliding drop's Ca against Bo sin α.
// Bands from ../shared/physics.md ("Expected values", "Sliding drops").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/simulation.hpp"

using namespace fracsph::solver;

namespace {
void expect_wall_kept(const RunResult& r) {
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_EQ(r.scalars.at("fluid_below_wall"), 0.0) << "fluid passed through the wall";
}
}  // namespace

// The paper's protocol: one drop (R = 2 h, Bo = 0.5), s_fs lowered step by step from 0.05 to
// 0.005 (0.05, 0.04, 0.03, 0.02, 0.01, 0.005), θ measured at the end of each level.
TEST(ContactAngle, FallsAsSfsRisesAndLiesInTheBands) {
  const RunResult r = run_scene({"sessile_droplet",
                                 {{"droplet_radius_h", 2.0},
                                  {"bond", 0.5},
                                  {"wall.s_fs", 0.05},
                                  {"sweep.s_fs_step", 0.01},
                                  {"sweep.s_fs_min", 0.005},
                                  {"sweep.first_hold", 150.0},
                                  {"sweep.hold_time", 100.0},
                                  {"stop.end_time", 1e4},
                                  {"threads", 2.0}}});
  expect_wall_kept(r);
  EXPECT_EQ(r.texts.at("stop_reason"), "sweep_done");
  // The cap estimate exists at every level (a puddle at 0.05 is too flat for the hull fit).
  double theta[6];
  for (int k = 0; k < 6; ++k) {
    theta[k] = r.scalars.at("sweep_contact_angle_cap_deg_" + std::to_string(k));
    std::printf("s_fs = %.3f: theta cap = %.1f deg, hull fit = %.1f deg\n",
                r.scalars.at("sweep_s_fs_" + std::to_string(k)), theta[k],
                r.scalars.at("sweep_contact_angle_fit_deg_" + std::to_string(k)));
  }
  for (int k = 1; k < 6; ++k) EXPECT_GT(theta[k], theta[k - 1]) << "θ must fall as s_fs rises";
  EXPECT_GE(theta[0], 10.0);  // s_fs = 0.05: 10°–40°
  EXPECT_LE(theta[0], 40.0);
  EXPECT_GE(theta[2], 50.0);  // s_fs = 0.03: 50°–90°
  EXPECT_LE(theta[2], 90.0);
  EXPECT_GE(theta[4], 105.0);  // s_fs = 0.01: 105°–145°
  EXPECT_LE(theta[4], 145.0);
  // The hull fit agrees with the cap where both exist.
  for (int k = 1; k < 6; ++k)
    EXPECT_NEAR(r.scalars.at("sweep_contact_angle_fit_deg_" + std::to_string(k)), theta[k], 10.0) << k;
}

// Resolution: the same Bond number with two drop sizes gives θ within 10%.
TEST(ContactAngle, IndependentOfResolutionAtFixedBond) {
  double theta[2];
  const double radii[2] = {1.5, 2.0};
  for (int k = 0; k < 2; ++k) {
    const RunResult r = run_scene({"sessile_droplet",
                                   {{"droplet_radius_h", radii[k]},
                                    {"bond", 0.5},
                                    {"wall.s_fs", 0.03},
                                    {"stop.end_time", 700.0},
                                    {"threads", 2.0}}});
    expect_wall_kept(r);
    theta[k] = r.scalars.at("contact_angle_deg");
    std::printf("R = %.1f h: theta = %.1f deg (cap %.1f), stop %s at t = %.0f\n", radii[k], theta[k],
                r.scalars.at("contact_angle_cap_deg"), r.texts.at("stop_reason").c_str(), r.scalars.at("simulated_time"));
  }
  EXPECT_NEAR(theta[0], theta[1], 0.10 * theta[1]);
}

// Sliding drops (R = 2 h, s_fs = 0.03, μ = 0.03, zero-velocity wall, v∞ from the exponential
// fit): Ca/(Bo sin α) in the provisional band 0.028–0.048, and Ca linear in Bo sin α within 10%
// (the same ratio at Bo sin α = 0.25 and 0.87).
TEST(SlidingDrop, CapillaryNumberLinearInBondSinAlphaAndInBand) {
  const double bond[2] = {0.5, 1.0}, alpha[2] = {30.0, 60.0};
  double ratio[2];
  for (int k = 0; k < 2; ++k) {
    const RunResult r = run_scene({"inclined_wall",
                                   {{"droplet_radius_h", 2.0},
                                    {"bond", bond[k]},
                                    {"inclination_deg", alpha[k]},
                                    {"wall.s_fs", 0.03},
                                    {"ramp.s_fs_time", 60.0},
                                    {"relax.time", 100.0},
                                    {"ramp.gravity_time", 50.0},
                                    {"measure.min_fit_time", 250.0},
                                    {"stop.terminal_velocity_rel_tol", 0.03},
                                    {"stop.end_time", 900.0},
                                    {"threads", 2.0}}});
    expect_wall_kept(r);
    ratio[k] = r.scalars.at("ca_over_bo_sin_alpha");
    std::printf("Bo = %.2f, alpha = %.0f: v_inf = %.4f +- %.4f (last %.4f), tau = %.0f, Ca = %.4f, "
                "Ca/(Bo sin a) = %.4f, film %.3f, stop %s at t = %.0f\n",
                bond[k], alpha[k], r.scalars.at("front_velocity"), r.scalars.at("front_velocity_stderr"),
                r.scalars.at("last_velocity"), r.scalars.at("velocity_time_constant"), r.scalars.at("capillary_number"),
                ratio[k], r.scalars.at("film_fraction"), r.texts.at("stop_reason").c_str(),
                r.scalars.at("simulated_time"));
    EXPECT_GE(ratio[k], 0.028);
    EXPECT_LE(ratio[k], 0.048);
    EXPECT_LT(r.scalars.at("film_fraction"), 0.05);  // slides as one cluster
  }
  EXPECT_NEAR(ratio[0], ratio[1], 0.10 * ratio[1]);
}
