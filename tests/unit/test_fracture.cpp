// The fracture scene (solver/scenes/fracture.cpp): two walls at aperture b, the upper one a copy
// of the lower one's relief (matched, optionally shifted) or flat; a drop wider than the gap
// starts as a bridge. Geometry as built, the refusal of touching walls, and what a short run
// reports on each wall.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

#include "solver/scene.hpp"
#include "solver/simulation.hpp"
#include "solver/state.hpp"

using namespace fracsph::solver;

namespace {
const double kSpacing = std::cbrt(1.0 / 20.0);  // fluid.number_density

void build(const std::map<std::string, ParamValue>& values, SimulationState& s) {
  Params prm;
  const auto errors = resolve_params(scene_parameters("fracture"), values, prm);
  ASSERT_TRUE(errors.empty()) << errors.front().message;
  s.time_step.spacing = kSpacing;
  find_scene("fracture")->build(prm, s);
}

// Per wall column (x, y rounded to sites): the lower wall's top and the upper wall's lowest site.
struct Column {
  double lower_top = -1e300, upper_bottom = 1e300;
};
std::map<std::pair<long, long>, Column> columns(const SimulationState& s) {
  const Particles& p = s.particles;
  const double mid = 0.5 * (s.scene_state.at("wall_surface") + s.scene_state.at("upper_surface"));
  std::map<std::pair<long, long>, Column> c;
  for (std::size_t i = p.n_fluid(); i < p.size(); ++i) {
    Column& col = c[{std::lround(2.0 * p.x[i] / kSpacing), std::lround(2.0 * p.y[i] / kSpacing)}];
    if (p.z[i] < mid)
      col.lower_top = std::max(col.lower_top, p.z[i]);
    else
      col.upper_bottom = std::min(col.upper_bottom, p.z[i]);
  }
  return c;
}
}  // namespace

TEST(Fracture, FlatWallsStandAtTheApertureInWholeSpacingsWithTheFluidBetween) {
  SimulationState s;
  build({{"droplet_radius_h", 1.5}, {"fracture.aperture_h", 6.0}}, s);
  const double b = s.scene_state.at("aperture");
  EXPECT_NEAR(b, std::round(6.0 / kSpacing) * kSpacing, 1e-12);  // 16 spacings = 5.894 h
  const auto cols = columns(s);
  ASSERT_FALSE(cols.empty());
  for (const auto& [k, c] : cols) {
    ASSERT_EQ(c.lower_top, 0.0);
    ASSERT_NEAR(c.upper_bottom - c.lower_top, b + kSpacing, 1e-9);
  }
  // Both walls have the same particles (the upper one is the lower one mirrored), told apart by id.
  const auto first_upper = static_cast<std::int64_t>(s.scene_state.at("upper_wall_first_id"));
  std::size_t lower_n = 0, upper_n = 0;
  for (std::size_t i = s.particles.n_fluid(); i < s.particles.size(); ++i)
    (s.particles.id[i] < first_upper ? lower_n : upper_n) += 1;
  EXPECT_EQ(lower_n, upper_n);
  // A drop of radius 1.5 h in a gap of 6 h sits on the lower wall, clear of the upper one.
  const Particles& p = s.particles;
  double top = -1e300, bottom = 1e300;
  for (std::size_t i = 0; i < p.n_fluid(); ++i) top = std::max(top, p.z[i]), bottom = std::min(bottom, p.z[i]);
  EXPECT_NEAR(bottom, kSpacing, 1e-12);
  EXPECT_LT(top, b - 2.0);
}

TEST(Fracture, ADropWiderThanTheGapStartsAsABridgeOneSpacingFromEachWall) {
  SimulationState wide, free;
  build({{"droplet_radius_h", 2.0}, {"fracture.aperture_h", 3.0}}, wide);
  build({{"droplet_radius_h", 2.0}, {"fracture.aperture_h", 8.0}}, free);
  EXPECT_LT(wide.particles.n_fluid(), free.particles.n_fluid());  // the cap above the gap is left out
  const double upper_site = wide.scene_state.at("upper_surface") + 0.5 * kSpacing;
  double top = -1e300;
  for (std::size_t i = 0; i < wide.particles.n_fluid(); ++i) top = std::max(top, wide.particles.z[i]);
  EXPECT_NEAR(upper_site - top, kSpacing, 1e-9);
  // The volume that sets g is the drop's as built.
  EXPECT_NEAR(wide.scene_state.at("volume"), static_cast<double>(wide.particles.n_fluid()) / 20.0, 1e-12);
}

TEST(Fracture, MatchedRoughWallsKeepTheLocalApertureAndShiftedOnesVaryIt) {
  const std::map<std::string, ParamValue> rough = {{"droplet_radius_h", 1.5},
                                                   {"fracture.aperture_h", 6.0},
                                                   {"wall.surface", std::string("self_affine")},
                                                   {"wall.roughness_rms_h", 0.6},
                                                   {"wall.rolloff_h", 6.0}};
  // The spread of the local gap (upper wall's lowest site − lower wall's top) over the columns.
  auto gap_spread = [](const SimulationState& s) {
    double lo = 1e300, hi = -1e300;
    for (const auto& [k, c] : columns(s)) {
      lo = std::min(lo, c.upper_bottom - c.lower_top);
      hi = std::max(hi, c.upper_bottom - c.lower_top);
    }
    return hi - lo;
  };
  SimulationState matched;
  build(rough, matched);
  EXPECT_NEAR(gap_spread(matched), 0.0, 1e-9) << "a matched copy keeps the gap";
  auto shifted_values = rough;
  shifted_values["fracture.shift_h"] = 3.0;
  SimulationState shifted;
  build(shifted_values, shifted);
  EXPECT_GT(gap_spread(shifted), 2.0 * kSpacing) << "a shifted copy opens and closes the gap";
  // The mean aperture is the same (a cyclic shift keeps the mean relief).
  EXPECT_NEAR(shifted.scene_state.at("aperture"), matched.scene_state.at("aperture"), 1e-9);
}

TEST(Fracture, OnRoughWallsAtASmallApertureEveryUpperWallSiteLiesAboveTheLowerWallOfItsColumn) {
  // Valleys of the upper wall reach below mid-gap here: the walls are told apart by id, and the
  // relief keeps them apart column by column.
  SimulationState s;
  build({{"droplet_radius_h", 1.5},
         {"fracture.aperture_h", 2.0},
         {"wall.surface", std::string("self_affine")},
         {"wall.roughness_rms_h", 0.6},
         {"wall.rolloff_h", 6.0}},
        s);
  const Particles& p = s.particles;
  const auto first_upper = static_cast<std::int64_t>(s.scene_state.at("upper_wall_first_id"));
  const double mid = 0.5 * (s.scene_state.at("wall_surface") + s.scene_state.at("upper_surface"));
  std::map<std::pair<long, long>, Column> cols;
  std::size_t upper_below_mid = 0;
  for (std::size_t i = p.n_fluid(); i < p.size(); ++i) {
    Column& c = cols[{std::lround(2.0 * p.x[i] / kSpacing), std::lround(2.0 * p.y[i] / kSpacing)}];
    if (p.id[i] < first_upper) {
      c.lower_top = std::max(c.lower_top, p.z[i]);
    } else {
      c.upper_bottom = std::min(c.upper_bottom, p.z[i]);
      upper_below_mid += p.z[i] < mid;
    }
  }
  EXPECT_GT(upper_below_mid, 0u) << "the case should have upper-wall valleys below mid-gap";
  for (const auto& [k, c] : cols) EXPECT_GE(c.upper_bottom - c.lower_top, 2.0 * kSpacing - 1e-9);
}

TEST(Fracture, WallsThatWouldTouchAreRefusedNamingTheAperture) {
  SimulationState s;
  Params prm;
  ASSERT_TRUE(resolve_params(scene_parameters("fracture"),
                             {{"droplet_radius_h", 1.5},
                              {"fracture.aperture_h", 1.0},
                              {"fracture.shift_h", 4.0},
                              {"wall.surface", std::string("self_affine")},
                              {"wall.roughness_rms_h", 1.5},
                              {"wall.rolloff_h", 8.0}},
                             prm)
                  .empty());
  s.time_step.spacing = kSpacing;
  try {
    find_scene("fracture")->build(prm, s);
    ADD_FAILURE() << "touching walls were built";
  } catch (const InvalidParameters& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors()[0].key, "fracture.aperture_h");
    EXPECT_NE(e.errors()[0].message.find("leaves the walls touching"), std::string::npos) << e.errors()[0].message;
  }
}

TEST(Fracture, AShortRunReportsTheBridgeOnBothWallsAndAFreeDropOnOne) {
  // A short set-up (damped 5, settle window 5): enough for the wetted areas, not for physics.
  const std::map<std::string, ParamValue> quick = {{"droplet_radius_h", 1.5},
                                                   {"relax.time", 5.0},
                                                   {"ramp.s_fs_time", 5.0},
                                                   {"settle.window", 5.0},
                                                   {"ramp.gravity_time", 5.0},
                                                   {"stop.end_time", 30.0},
                                                   {"bond", 0.5},
                                                   {"inclination_deg", 0.0},
                                                   {"measure.last_velocity_window", 10.0}};
  auto bridge = quick;
  bridge["fracture.aperture_h"] = 2.4;
  const RunResult b = run_scene(SceneSpec{"fracture", bridge});
  ASSERT_EQ(b.status, "ok") << b.reason;
  EXPECT_EQ(b.scalars.at("bridged"), 1.0);
  EXPECT_GT(b.scalars.at("wetted_area_lower"), 1.0);
  EXPECT_GT(b.scalars.at("wetted_area_upper"), 1.0);
  ASSERT_TRUE(b.scalars.count("bridge_laplace_pressure"));
  EXPECT_TRUE(std::isfinite(b.scalars.at("bridge_laplace_pressure")));
  EXPECT_GT(b.scalars.at("bridge_waist_radius"), 0.5);
  EXPECT_NEAR(b.scalars.at("fracture_aperture"), std::round(2.4 / kSpacing) * kSpacing, 1e-12);
  // A side profile's front and rear angles mean nothing for a bridge: left out, saying why.
  for (const auto& [k, v] : b.scalars)
    for (const char* edge : {"contact_angle_advancing", "contact_angle_receding", "contact_angle_hysteresis",
                             "contact_angle_edge_samples"})
      EXPECT_EQ(k.find(edge), std::string::npos) << k;
  EXPECT_EQ(b.texts.at("contact_angle_edges"), "not measured: the drop touches both walls");
  auto apart = quick;
  apart["fracture.aperture_h"] = 6.0;
  const RunResult f = run_scene(SceneSpec{"fracture", apart});
  ASSERT_EQ(f.status, "ok") << f.reason;
  EXPECT_EQ(f.scalars.at("bridged"), 0.0);
  EXPECT_GT(f.scalars.at("wetted_area_lower"), 1.0);
  EXPECT_EQ(f.scalars.at("wetted_area_upper"), 0.0);
  EXPECT_EQ(f.scalars.count("bridge_pressure"), 0u);
  // A drop on one wall is not told it touches both (this short run ends before its drop has
  // settled, so it has no edge-angle results to keep).
  EXPECT_EQ(f.texts.count("contact_angle_edges"), 0u);
}

TEST(Fracture, AnUnwrappedCoordinateManyPeriodsOutWrapsIntoTheBox) {
  // The bridge's axis is the mean of the unwrapped x: after sliding 1.5 periods and more it must
  // still land in the box (Periodicity::wrap takes off one period only).
  Periodicity box;
  box.set(0, -5.0, 10.0);
  for (const auto& [v, want] :
       {std::pair{3.0, 3.0}, std::pair{17.0, -3.0}, std::pair{123.5, 3.5}, std::pair{-26.0, 4.0}, std::pair{5.0, -5.0}})
    EXPECT_NEAR(box.wrap_any(0, v), want, 1e-12) << v;
  EXPECT_EQ(box.wrap_any(1, 123.5), 123.5);  // not periodic
}
