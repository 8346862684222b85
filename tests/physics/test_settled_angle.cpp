// Drops settle before gravity (issue "A liquid that flows like a liquid", deliverable 5): the
// static angle of an inclined-wall drop, measured at its settle time before gravity acts, agrees
// within 3° with a sessile drop of the same R on the same wall at Bo = 0. Both settle by the same
// rule (the drift of height and base radius ≤ settle.tolerance over settle.window: the sessile
// drop from physics version 6, the inclined one from version 7);
// the inclined wall is a periodic strip, the sessile wall a footprint, so this also checks that
// the strip does not change the drop.
//
// Physics version 5, R = 2 h, s_fs = 0.03, μ = 0.03 (the reduced Fig. 5 study's drop), measured
// 2026-12-23 with `fracsph simulate`: sessile 76.98° (hull fit, settled at t = 510), inclined
// 76.57° (settled at t = 513): 0.41° apart. Version 6 (the sessile drop settles by its base radius
// as well, at Bo = 0 the same settle time here, and is measured over the stop.window after it):
// sessile 76.36°, 0.21° apart. Physics version 11 (20 particles per h³): R = 2.5 h, the version-10
// drop's 1 357 particles (R = 2 h holds 691 there: sessile 77.51°, inclined 73.97°, 3.5° apart,
// measured 2026-12-25): sessile 79.61° (settled at t = 438), inclined 78.70° (t = 429), 0.91° apart.
// On physics version 2 inclined drops began to slide before they had
// spread: 117.8° against 71–75° for sessile drops.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <future>

#include "solver/simulation.hpp"

using namespace fracsph::solver;

TEST(Settle, InclinedDropStaticAngleWithinThreeDegreesOfSessileAtBondZero) {
  const std::map<std::string, ParamValue> common = {
      {"droplet_radius_h", 2.5}, {"bond", 0.0},   {"fluid.s_ff", 0.05}, {"fluid.viscosity", 0.03}, {"wall.s_fs", 0.03},
      {"stop.end_time", 900.0},  {"threads", 1.0}};
  SceneSpec sessile{"sessile_droplet", common}, inclined{"inclined_wall", common};
  inclined.values["inclination_deg"] = 60.0;
  inclined.values["wall.velocity_model"] = std::string("extrapolated");
  // One thread each, side by side (the results do not depend on the thread count).
  auto a = std::async(std::launch::async, [&] { return run_scene(sessile); });
  const RunResult on_slope = run_scene(inclined);
  const RunResult flat = a.get();
  ASSERT_EQ(flat.status, "ok") << flat.reason;
  ASSERT_EQ(on_slope.status, "ok") << on_slope.reason;
  ASSERT_EQ(flat.scalars.at("settled"), 1.0) << flat.texts.at("settle_reason");
  ASSERT_EQ(on_slope.scalars.at("settled"), 1.0) << on_slope.texts.at("settle_reason");
  const double sessile_deg = flat.scalars.at("contact_angle_deg");
  const double static_deg = on_slope.scalars.at("static_contact_angle_fit_deg");
  std::printf("sessile %.2f deg (settled t = %.0f), inclined static %.2f deg (settled t = %.0f)\n", sessile_deg,
              flat.scalars.at("settle_time"), static_deg, on_slope.scalars.at("settle_time"));
  EXPECT_NEAR(static_deg, sessile_deg, 3.0);
  // And the pair is a wetting drop at all (physics.md's band at s_fs = 0.03: 50–90°).
  EXPECT_GT(sessile_deg, 50.0);
  EXPECT_LT(sessile_deg, 90.0);
}
