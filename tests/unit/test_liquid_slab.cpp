// The planar film (liquid_slab): what it builds, what it refuses, and that a few steps give every
// result it promises; and the zero-gravity drop's core results, present only for a drop with a
// core. The film's physics (σ, its core at rest) is tests/physics/test_surface_tension.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "solver/simulation.hpp"

using namespace fracsph::solver;

TEST(LiquidSlab, BuildsAFilmOfWholeLayersInAPeriodicCellAndReportsItsResults) {
  const RunResult r =
      run_scene({"liquid_slab", {{"box_h", 4.4}, {"film_h", 7.4}, {"stop.end_time", 0.5}, {"threads", 1.0}}});
  ASSERT_EQ(r.status, "ok") << r.reason;
  const double dx = std::cbrt(1.0 / 20.0);  // fluid.number_density
  const long n = std::lround(4.4 / dx), layers = std::lround(7.4 / dx);
  EXPECT_EQ(r.scalars.at("n_particles"), static_cast<double>(n * n * layers));
  EXPECT_NEAR(r.scalars.at("film_thickness_built"), static_cast<double>(layers) * dx, 1e-12);
  for (const char* k :
       {"surface_tension", "pressure_normal_core", "pressure_tangential_core", "core_density", "film_thickness"})
    EXPECT_TRUE(r.scalars.count(k) && std::isfinite(r.scalars.at(k))) << k;
  // A lattice at rest before it relaxes: the film's thickness from its core density is the built one,
  // within the kernel sum's error on the lattice (the quintic's Σ W on the simple-cubic lattice of
  // 20 per h³ is 1.1% above 20: thickness 7.289 h against 7.368 h built; 0.1% at 39.2).
  EXPECT_NEAR(r.scalars.at("film_thickness"), r.scalars.at("film_thickness_built"),
              0.015 * r.scalars.at("film_thickness_built"));
}

TEST(LiquidSlab, ACellNarrowerThanTheAttractionsRangeIsRefusedNamingTheKey) {
  const RunResult r = run_scene({"liquid_slab", {{"box_h", 3.0}, {"stop.end_time", 0.5}}});
  EXPECT_EQ(r.status, "failed");
  EXPECT_NE(r.reason.find("box_h"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("2 (range + neighbors.skin)"), std::string::npos) << r.reason;
}

TEST(LiquidSlab, AFilmWithoutACoreIsRefusedNamingTheKeys) {
  // 5 h is below 2 measure.core_depth + 1 h = 7 h; with a core depth of 2 h (5 h needed) 5.5 h has a core.
  try {
    run_scene({"liquid_slab", {{"box_h", 4.4}, {"film_h", 5.0}, {"stop.end_time", 0.5}}});
    ADD_FAILURE() << "a 5 h film was accepted";
  } catch (const InvalidParameters& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors().front().key, "film_h");
    EXPECT_NE(e.errors().front().message.find("measure.core_depth = 3 h"), std::string::npos)
        << e.errors().front().message;
  }
  const RunResult ok = run_scene(
      {"liquid_slab", {{"box_h", 4.4}, {"film_h", 5.5}, {"measure.core_depth", 2.0}, {"stop.end_time", 0.5}}});
  EXPECT_EQ(ok.status, "ok") << ok.reason;
  EXPECT_TRUE(std::isfinite(ok.scalars.at("pressure_normal_core")));
}

TEST(ZeroGravityDroplet, CoreResultsOnlyForADropWithACore) {
  // R − measure.core_depth (3 h) below h/2: no core, no core results; R = 3.6 h one of 0.6 h.
  for (const double radius : {3.0, 3.6}) {
    const RunResult r = run_scene(
        {"zero_gravity_droplet", {{"droplet_radius_h", radius}, {"relax.time", 0.2}, {"stop.end_time", 0.5}}});
    ASSERT_EQ(r.status, "ok") << r.reason;
    EXPECT_EQ(r.scalars.count("surface_tension_core"), radius > 3.5 ? 1u : 0u) << radius;
    if (radius > 3.5) {
      EXPECT_NEAR(r.scalars.at("surface_tension_core"),
                  0.5 * r.scalars.at("droplet_radius") * r.scalars.at("virial_pressure_core"), 1e-12);
    }
  }
}
