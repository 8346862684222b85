// Walls: lattice, base density, and what the wall scenes build.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/forces.hpp"
#include "solver/kernel.hpp"
#include "solver/scene.hpp"
#include "solver/walls.hpp"

using namespace fracsph::solver;

TEST(Walls, BaseDensityIsLiquidDeepInsideAndAboutHalfAtTheSurface) {
  Particles p;
  FlatWall w;
  w.spacing = std::cbrt(1.0 / 39.2);
  w.x0 = w.y0 = 0.0;
  w.x1 = w.y1 = 20 * w.spacing;  // periodic 20 × 20 sites
  w.layers = 9;
  add_flat_wall(p, w);
  ASSERT_EQ(p.n_wall(), 9u * 400u);
  Periodicity box;
  box.set(0, 0.0, w.x1);
  box.set(1, 0.0, w.y1);
  compute_wall_base_density(p, box, 1);
  double top = 0.0, middle = 0.0;
  int nt = 0, nm = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (std::abs(p.z[i] - w.z_top) < 1e-9) top += p.rho_wall_base[i], ++nt;
    if (std::abs(p.z[i] - (w.z_top - 4 * w.spacing)) < 1e-9) middle += p.rho_wall_base[i], ++nm;
  }
  // Expected from the kernel directly: the lattice sum over the half space k ≤ 0 (the layer
  // itself and those below), and over the whole lattice four layers deep.
  double half_space = 0.0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      for (int k = -4; k <= 0; ++k) half_space += kernel_w(w.spacing * std::sqrt(double(i * i + j * j + k * k)));
  EXPECT_NEAR(middle / nm, 39.2, 0.05);
  EXPECT_NEAR(top / nt, half_space, 1e-9);
  EXPECT_GT(top / nt, 0.5 * 39.2);  // more than half: the layer's own plane counts in full
}

TEST(Walls, SessileSceneBuildsFootprintAndNoFluidBelowTheWall) {
  // A run of zero steps: the build only.
  const RunResult r = run_scene({"sessile_droplet", {{"droplet_radius_h", 1.5}, {"stop.end_time", 0.0}}});
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_GT(r.scalars.at("n_wall_particles"), 5.0 * 100);
  EXPECT_EQ(r.scalars.at("fluid_below_wall"), 0.0);
  EXPECT_EQ(r.scalars.at("fluid_in_wall"), 0.0);
  EXPECT_GT(r.scalars.at("gravity"), 0.0);
  // Eq. (8): Bo = ρ g V^(2/3) / σ with ρ = fluid.density 39.2 and V = N/n (fluid.number_density 20).
  const double n = r.scalars.at("n_particles"), v = n / 20.0;
  EXPECT_NEAR(39.2 * r.scalars.at("gravity") * std::cbrt(v * v) / 0.2482, 0.5, 1e-9);  // fluid.surface_tension
}

TEST(Walls, GravityModeByRadiusDerivesTheRadiusFromBond) {
  // The paper's transient runs: g = 1.139e-4, Bo from 0.14 to 1.5 gives R ≈ 1.76 … 5.85 h (σ = 0.25).
  const RunResult r = run_scene({"sessile_droplet",
                                 {{"gravity_mode", std::string("by_radius")}, {"bond", 0.14},
                                  {"fluid.surface_tension", 0.25}, {"stop.end_time", 0.0}}});
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_NEAR(r.scalars.at("droplet_radius"), 1.76, 0.05);
  EXPECT_NEAR(r.scalars.at("gravity"), 1.139e-4, 1e-12);
}

TEST(Walls, CouetteWallsShareNoPairAcrossTheGapAndAreRefusedWhenTheyWould) {
  // Two walls moving oppositely keep their fixed wall–wall densities only if no wall–wall pair
  // spans the gap (walls_apart_across); the couette_flow scene checks it at build.
  Particles p;
  FlatWall w;
  w.spacing = std::cbrt(1.0 / 39.2);
  w.x0 = w.y0 = 0.0;
  w.x1 = w.y1 = 14 * w.spacing;
  w.layers = 5;
  w.z_top = -0.5 * w.spacing;
  add_flat_wall(p, w);
  FlatWall top = w;
  top.z_top = 2.0 * w.spacing + 0.5 * w.spacing + 4 * w.spacing;  // inner layers 3 spacings apart: < h
  add_flat_wall(p, top);
  Periodicity box;
  box.set(0, 0.0, w.x1);
  box.set(1, 0.0, w.y1);
  EXPECT_FALSE(walls_apart_across(p, box, w.spacing));
  Particles q;
  add_flat_wall(q, w);
  top.z_top = 5.0 * w.spacing + 0.5 * w.spacing + 4 * w.spacing;  // 6 spacings = 1.77 h apart
  add_flat_wall(q, top);
  EXPECT_TRUE(walls_apart_across(q, box, 2.5 * w.spacing));
}
