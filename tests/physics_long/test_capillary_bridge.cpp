// A static capillary bridge in a fracture (issue 16, item 3): its pressure, the virial of eq. (7)
// in its core at mid-gap, against Young–Laplace from its measured shape and the model's σ, within 10%.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/simulation.hpp"

using namespace fracsph::solver;

// Met on physics version 10 (−7.6%); it was not on version 6 (−13%). Young–Laplace is taken with the model's own σ, the
// planar film's (liquid_slab, Kirkwood–Buff; tests/physics_long/test_surface_tension.cpp), and the
// waist's own curvature (bridge_laplace_pressure_meridian / fluid.surface_tension = 1/w − k); the
// pressure is the core's (bridge_pressure_core: the virial sphere at mid-gap of radius
// min(w, b/2) − 3 h, beyond the surface zone). The gap is wide enough to hold a bulk (b = 9.13 h > 4 H).
//
// What was measured (docs/liquid-model.md, "Surface tension"; README, "Fractures"):
//  - Physics version 9 (= 10 for this wall, s_fs 0.03 below the wall weight's knee), the run of
//    this test (`fracsph simulate`, one thread, 13 730 s beside other runs, 2026-12-24): bridged,
//    settled, waist 4.141 h, meridian curvature 0.0407 per h, b = 9.126 h; core pressure
//    0.04647 ± 0.00008 against Young–Laplace with the film's σ 0.25048 (liquid_slab, t = 300):
//    0.25048 × (1/4.141 − 0.0407) = 0.05030, so −7.6%, within 10%. The mid-plane force balance
//    gives σ = 0.234 (−6.4%); the energy drift 8.1e-7.
//  - Physics version 6, R = 5 h, b = 9.13 h, s_fs = 0.03, Bo 0, t = 1400 (`fracsph simulate`, one
//    thread, 6942 s; waist 4.16 h, meridian curvature 0.042 per h). Within 1.5 h of the axis the
//    bridge is an isotropic bulk (final state): normal stresses across planes normal to z and to
//    x and y, 15 disks of 1 h along the axis from z = −3.5 to +3.5 h about mid-gap, average
//    0.0192 ± 0.0003 and 0.0199 ± 0.0001; the virial in spheres of 1.5 h there 0.0188.
//    Young–Laplace with the film's σ 0.110: 0.110 × 0.198 = 0.0218, so the core (0.019) is 13%
//    low. The force balance across the mid-plane (bridge_plane_force −1.574 = P_core π w² −
//    2π w σ) gives σ = 0.100. An interface
//    about 3 h thick on a waist of 4.16 h is not thin, so corrections of order δ/w are expected.
//  - The earlier finding that the bridge's liquid is anisotropic (normal stress about twice the
//    lateral one, at b = 5.3 h and 9.13 h) was the measurement: both disks reached into the
//    surface zone, where the stress tangential to the surface is first far above the core's
//    (+0.09 at 1.5–2 h inside the edge) and then below it (−0.1 in the outer 1 h). The narrow
//    bridge (R = 3 h, b = 5.3 h, waist 2.44 h) has no core at all.
TEST(CapillaryBridge, StaticBridgeCorePressureWithinTenPercentOfYoungLaplace) {
  const RunResult film = run_scene({"liquid_slab", {{"stop.end_time", 300.0}, {"threads", 1.0}}});
  ASSERT_EQ(film.status, "ok") << film.reason;
  const double sigma = film.scalars.at("surface_tension");
  const RunResult r = run_scene({"fracture",
                                 {{"droplet_radius_h", 5.0},
                                  {"bond", 0.0},
                                  {"inclination_deg", 0.0},
                                  {"wall.s_fs", 0.03},
                                  {"fluid.viscosity", 0.03},
                                  {"fracture.aperture_h", 9.0},
                                  {"stop.end_time", 1400.0},
                                  {"measure.last_velocity_window", 200.0},
                                  {"threads", 1.0}}});
  ASSERT_EQ(r.status, "ok") << r.reason;
  ASSERT_EQ(r.scalars.at("bridged"), 1.0);
  ASSERT_EQ(r.scalars.at("settled"), 1.0) << r.texts.at("settle_reason");
  ASSERT_TRUE(r.scalars.count("bridge_pressure_core"));
  const double p = r.scalars.at("bridge_pressure_core"), waist = r.scalars.at("bridge_waist_radius"),
               k = r.scalars.at("bridge_meridian_curvature"), yl = sigma * (1.0 / waist - k);
  std::printf(
      "bridge core pressure %.4f +- %.4f, Young-Laplace with the film's sigma %.4f: %.4f (waist %.3f, "
      "meridian curvature %.4f, b %.3f); sigma from the mid-plane force balance %.4f\n",
      p, r.scalars.at("bridge_pressure_core_stderr"), sigma, yl, waist, k, r.scalars.at("fracture_aperture"),
      r.scalars.at("bridge_surface_tension_balance"));
  EXPECT_GT(k, 0.0) << "a wetting bridge (theta < 90 deg) is concave";
  EXPECT_NEAR(p, yl, 0.1 * yl);
}
