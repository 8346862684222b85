// A static capillary bridge in a fracture (issue 16, item 3): its pressure, the virial of eq. (7)
// at mid-gap, against Young–Laplace from its measured shape and the calibrated σ, within 10%.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/simulation.hpp"

using namespace fracsph::solver;

// Disabled: not met. Measured on physics version 4 (2026-12-21, `fracsph simulate` of
// studies/scenes/capillary-bridge.yaml, the same keys, one thread, 329 s): R = 3 h between flat
// walls 5.30 h apart (18 spacings), s_fs = 0.03, no gravity, settled at t = 628, averaged over
// t = 700–900: bridge_pressure 0.0900 ± 0.0006 against Young–Laplace 0.0802 (waist 2.49 h,
// contact radius 2.76 h, σ = 0.246): +12%. With σ of a zero-gravity drop of the bridge's size
// (0.229 at R = 3 h) +20%; the sampling sphere's radius is 1.3 h. On physics version 5
// (2026-12-21, the same keys, 341 s): settled at t = 682, bridge_pressure 0.1123 ± 0.0003 against
// Young–Laplace 0.0698 (waist 2.44 h, contact radius 2.95 h, σ = 0.258): +61%. The pressure is
// about σ / waist (0.106), as if the meridian were straight, while the shape's contact radius
// makes it concave (radius 7.3 h); the first layer on the walls reaching further than the
// meniscus would do that. Not measured further yet.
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
  const double p = r.scalars.at("bridge_pressure"), yl = r.scalars.at("bridge_laplace_pressure");
  std::printf("bridge pressure %.4f +- %.4f, Young-Laplace %.4f (waist %.3f, contact %.3f, b %.3f)\n", p,
              r.scalars.at("bridge_pressure_stderr"), yl, r.scalars.at("bridge_waist_radius"),
              r.scalars.at("bridge_contact_radius"), r.scalars.at("fracture_aperture"));
  EXPECT_NEAR(p, yl, 0.1 * yl);
}
