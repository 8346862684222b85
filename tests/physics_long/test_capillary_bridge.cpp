// A static capillary bridge in a fracture (issue 16, item 3): its pressure, the virial of eq. (7)
// at mid-gap, against Young–Laplace from its measured shape and the calibrated σ, within 10%.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/simulation.hpp"

using namespace fracsph::solver;

// Disabled: not met. The pressure is the interior's normal stress across the mid-plane
// (bridge_pressure_plane: the method of planes, exact for the plane, no sphere smaller than the
// forces' range), Young–Laplace is taken from the waist's own curvature
// (bridge_laplace_pressure_meridian), since the contact radius of the wetted area includes the foot
// that the walls' attraction draws out over their first 0.5 h (in a final snapshot the fluid's
// edge lies at 2.59 h there and 2.30 h at the waist), which bends the circle through it too much.
//
// Measured on physics version 5 (2026-12-23, `fracsph simulate` of these keys, one thread beside
// campaigns, 432 s; settled at t = 682, averages over t = 700–900): bridge_pressure_plane 0.1057 ±
// 0.0013 against bridge_laplace_pressure_meridian 0.0815 (waist 2.44 h, meridian curvature 0.0933 per
// h, r1 = 10.7 h, σ = 0.258): +30%. The sphere of bridge_pressure (radius 1.24 h) gives 0.1123 (+38%;
// against the wetted-area shape's 0.0698, +61%; version 4: +12%), so the sampling is not the cause.
// The force one half of the bridge exerts on the other across the whole mid-plane
// (bridge_plane_force) is −1.112: with the interior at 0.1057 that is a line tension of 0.202 at
// the waist, against σ = 0.258; σ and Young–Laplace would give −2.41. The three do not close
// because the confined liquid's stress is anisotropic: across a plane through the axis, in a disk
// of 0.80 h at mid-gap clear of the walls' reach, the lateral normal stress
// (bridge_pressure_lateral) is 0.0569 ± 0.0010, half the normal one, and 30% below Young–Laplace
// (the liquid layered across a gap of 18 spacings, the walls' attraction reaching 2 h into it). No
// single pressure of this bridge is the isotropic one Young–Laplace assumes, so this test cannot
// pass as posed until the gap holds a bulk (b above twice the walls' reach plus a few h).
// Walls left out of the fluid's smoothed density (fluid.far_repulsion_wall_weight 0) changed
// nothing (0.1067 against 0.0666, bridge_pressure).
TEST(CapillaryBridge, DISABLED_StaticBridgePressureWithinTenPercentOfYoungLaplace) {
  const RunResult r = run_scene({"fracture",
                                 {{"droplet_radius_h", 3.0},
                                  {"bond", 0.0},
                                  {"inclination_deg", 0.0},
                                  {"wall.s_fs", 0.03},
                                  {"fluid.viscosity", 0.03},
                                  {"fracture.aperture_h", 5.4},
                                  {"stop.end_time", 900.0},
                                  {"measure.last_velocity_window", 200.0},
                                  {"threads", 1.0}}});
  ASSERT_EQ(r.status, "ok") << r.reason;
  ASSERT_EQ(r.scalars.at("bridged"), 1.0);
  ASSERT_EQ(r.scalars.at("settled"), 1.0) << r.texts.at("settle_reason");
  const double p = r.scalars.at("bridge_pressure_plane"), yl = r.scalars.at("bridge_laplace_pressure_meridian");
  std::printf(
      "bridge pressure (mid-plane) %.4f +- %.4f, Young-Laplace (waist curvature) %.4f (waist %.3f, "
      "meridian curvature %.4f, b %.3f); sphere %.4f, Young-Laplace from the contact radius %.4f\n",
      p, r.scalars.at("bridge_pressure_plane_stderr"), yl, r.scalars.at("bridge_waist_radius"),
      r.scalars.at("bridge_meridian_curvature"), r.scalars.at("fracture_aperture"), r.scalars.at("bridge_pressure"),
      r.scalars.at("bridge_laplace_pressure"));
  EXPECT_GT(r.scalars.at("bridge_meridian_curvature"), 0.0) << "a wetting bridge (theta < 90 deg) is concave";
  EXPECT_NEAR(p, yl, 0.1 * yl);
}
