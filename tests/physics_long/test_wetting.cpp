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

// Static contact angles against s_fs: one drop (R = 1.5 h, Bo = 0.5) per s_fs, each spreading
// from the sphere to its stationary state (an advancing contact line, as the paper's first level).
// The one-drop protocol of the paper (sessile_droplet's sweep.*, s_fs lowered step by step) is
// not used here: receding from the puddle of s_fs = 0.05 overshoots and oscillates (measured,
// R = 2 h, 100 time units a level: 9.5°, 11.9°, 104°, 88°, 114°, 126° for s_fs = 0.05 … 0.005),
// i.e. this model has contact-angle hysteresis between the advancing and the receding angle.
TEST(ContactAngle, FallsAsSfsRisesAndLiesInTheBands) {
  const double s_fs[5] = {0.005, 0.01, 0.02, 0.03, 0.05};
  double theta[5];
  for (int k = 0; k < 5; ++k) {
    const RunResult r = run_scene({"sessile_droplet",
                                   {{"droplet_radius_h", 1.5},
                                    {"bond", 0.5},
                                    {"wall.s_fs", s_fs[k]},
                                    {"stop.end_time", 700.0},
                                    {"threads", 1.0}}});
    expect_wall_kept(r);
    theta[k] = r.scalars.at("contact_angle_deg");
    std::printf("s_fs = %.3f: theta = %.1f deg (%s; cap %.1f), stop %s at t = %.0f\n", s_fs[k], theta[k],
                r.texts.at("contact_angle_estimate_used").c_str(), r.scalars.at("contact_angle_cap_deg"),
                r.texts.at("stop_reason").c_str(), r.scalars.at("simulated_time"));
  }
  for (int k = 1; k < 5; ++k) EXPECT_LT(theta[k], theta[k - 1]) << "θ must fall as s_fs rises";
  EXPECT_GE(theta[1], 105.0);  // s_fs = 0.01: 105°–145°
  EXPECT_LE(theta[1], 145.0);
  EXPECT_GE(theta[3], 50.0);  // s_fs = 0.03: 50°–90°
  EXPECT_LE(theta[3], 90.0);
  EXPECT_GE(theta[4], 10.0);  // s_fs = 0.05: 10°–40°
  EXPECT_LE(theta[4], 40.0);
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
                                    {"threads", 1.0}}});
    expect_wall_kept(r);
    theta[k] = r.scalars.at("contact_angle_deg");
    std::printf("R = %.1f h: theta = %.1f deg (cap %.1f), stop %s at t = %.0f\n", radii[k], theta[k],
                r.scalars.at("contact_angle_cap_deg"), r.texts.at("stop_reason").c_str(), r.scalars.at("simulated_time"));
  }
  EXPECT_NEAR(theta[0], theta[1], 0.10 * theta[1]);
}

// Sliding drops (R = 2 h, s_fs = 0.03, μ = 0.03, zero-velocity wall, Ca from the measured
// velocity_last since issue 13, before from v∞ of the exponential fit): Ca/(Bo sin α) in the provisional band
// 0.028–0.048, and Ca linear in Bo sin α within 10% (the same ratio at Bo sin α = 0.25 and 0.87).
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
                                    {"threads", 1.0}}});
    expect_wall_kept(r);
    ratio[k] = r.scalars.at("ca_over_bo_sin_alpha");
    std::printf(
        "Bo = %.2f, alpha = %.0f: v_last = %.4f +- %.4f (v_inf %.4f), tau = %.0f, Ca = %.4f, "
        "Ca/(Bo sin a) = %.4f, film %.3f, steady %.0f, settled at %.0f, stop %s at t = %.0f\n",
        bond[k], alpha[k], r.scalars.at("velocity_last"), r.scalars.at("velocity_last_stderr"),
        r.scalars.count("velocity_terminal") ? r.scalars.at("velocity_terminal") : -1.0,
        r.scalars.at("velocity_time_constant"), r.scalars.at("capillary_number"), ratio[k],
        r.scalars.at("film_fraction"), r.scalars.at("steady"),
        r.scalars.count("settle_time") ? r.scalars.at("settle_time") : -1.0, r.texts.at("stop_reason").c_str(),
        r.scalars.at("simulated_time"));
    EXPECT_GE(ratio[k], 0.028);
    EXPECT_LE(ratio[k], 0.048);
    EXPECT_LT(r.scalars.at("film_fraction"), 0.05);  // slides as one cluster
  }
  EXPECT_NEAR(ratio[0], ratio[1], 0.10 * ratio[1]);
}
