// wall.jitter (the wall scenes, issue 13): every wall site displaced per axis by a seeded uniform
// amount within ±jitter lattice spacings, an amorphous wall instead of the cubic lattice. The
// fluid, the footprint and the mean surface stay; the same key gives the same wall on any build.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "solver/scene.hpp"
#include "solver/simulation.hpp"
#include "solver/walls.hpp"

using namespace fracsph::solver;

namespace {
std::unique_ptr<SimulationState> build(const std::string &scene, std::map<std::string, ParamValue> values) {
  Params prm;
  EXPECT_TRUE(resolve_params(scene_parameters(scene), values, prm).empty());
  EXPECT_TRUE(check_scene_params(scene, prm).empty());
  auto s = std::make_unique<SimulationState>();
  s->time_step.spacing = lattice_spacing(prm);
  find_scene(scene)->build(prm, *s);
  return s;
}
}  // namespace

// On the periodic inclined wall: the same sites as the lattice wall, each within 0.2 spacings of
// its lattice site per axis (across the period, x wrapped into it), with displacements of mean ~0
// and RMS 0.2/√3 spacings (a uniform distribution; 5% on ~4000 sites per axis), the fluid and
// the diagnostics' wall_surface unchanged. A wall left on the lattice, or displaced beyond the
// amplitude or off its period, fails.
TEST(WallJitter, DisplacesEveryWallSiteWithinItsAmplitudeAroundItsLatticeSite) {
  const auto lattice_state = build("inclined_wall", {{"droplet_radius_h", 2.0}});
  const auto jittered_state = build("inclined_wall", {{"droplet_radius_h", 2.0}, {"wall.jitter", 0.2}});
  const SimulationState &lattice = *lattice_state, &jittered = *jittered_state;
  const Particles &a = lattice.particles, &b = jittered.particles;
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.n_fluid(), b.n_fluid());
  EXPECT_EQ(lattice.scene_state.at("wall_surface"), jittered.scene_state.at("wall_surface"));
  for (std::size_t i = 0; i < a.n_fluid(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]);
    ASSERT_EQ(a.z[i], b.z[i]);
  }
  const double dx = lattice.time_step.spacing, period = lattice.neighbors.box.length[0];
  const double lo = lattice.neighbors.box.lo[0];
  ASSERT_TRUE(lattice.neighbors.box.periodic[0]);
  double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
  const std::size_t n = a.size() - a.n_fluid();
  ASSERT_GT(n, 3000u);
  for (std::size_t i = a.n_fluid(); i < a.size(); ++i) {
    const double d[3] = {std::remainder(b.x[i] - a.x[i], period), b.y[i] - a.y[i], b.z[i] - a.z[i]};
    EXPECT_GE(b.x[i], lo);
    EXPECT_LT(b.x[i], lo + period);
    for (int k = 0; k < 3; ++k) {
      ASSERT_LE(std::abs(d[k]), 0.2 * dx * (1 + 1e-12)) << "site " << i << " axis " << k;
      sum[k] += d[k] / dx;
      sum2[k] += d[k] * d[k] / (dx * dx);
    }
  }
  for (int k = 0; k < 3; ++k) {
    const double mean = sum[k] / static_cast<double>(n), rms = std::sqrt(sum2[k] / static_cast<double>(n));
    EXPECT_LT(std::abs(mean), 0.01) << "axis " << k;
    EXPECT_NEAR(rms, 0.2 / std::sqrt(3.0), 0.05 * 0.2 / std::sqrt(3.0)) << "axis " << k;
  }
}

// The displacements come from a counter-based hash of the seed and the site: the same wall on
// every build, another one for another wall.jitter_seed. On the sessile drop's wall too (no period).
TEST(WallJitter, IsTheSameWallForOneSeedAndAnotherForAnotherSeed) {
  const std::map<std::string, ParamValue> one = {{"droplet_radius_h", 1.5}, {"wall.jitter", 0.1}};
  auto other = one;
  other["wall.jitter_seed"] = 2.0;
  const auto sa = build("sessile_droplet", one), sb = build("sessile_droplet", one),
             sc = build("sessile_droplet", other);
  const SimulationState &a = *sa, &b = *sb, &c = *sc;
  ASSERT_EQ(a.particles.size(), c.particles.size());
  std::size_t same = 0, differs = 0;
  for (std::size_t i = a.particles.n_fluid(); i < a.particles.size(); ++i) {
    same += a.particles.z[i] == b.particles.z[i] && a.particles.x[i] == b.particles.x[i];
    differs += a.particles.z[i] != c.particles.z[i];
  }
  const std::size_t n = a.particles.size() - a.particles.n_fluid();
  EXPECT_EQ(same, n);
  EXPECT_GT(differs, n - n / 100);  // a hash collision may leave a site where it was, not many
}

// Between the two walls of a fracture both are amorphous (the upper one too, after its mirroring),
// and every wall site's fixed wall–wall density is that of the displaced sites: computed after the
// jitter, as a recomputation on the built state gives it to the bit.
TEST(WallJitter, MovesBothWallsOfAFractureBeforeTheirWallDensity) {
  const std::map<std::string, ParamValue> lattice = {{"droplet_radius_h", 1.5}, {"fracture.aperture_h", 6.0}};
  auto amorphous = lattice;
  amorphous["wall.jitter"] = 0.15;
  const auto sa = build("fracture", lattice), sb = build("fracture", amorphous);
  const Particles &a = sa->particles;
  Particles &b = sb->particles;
  ASSERT_EQ(a.size(), b.size());
  const double upper_first = sb->scene_state.at("upper_wall_first_id");
  std::size_t moved_lower = 0, moved_upper = 0, upper = 0;
  for (std::size_t i = b.n_fluid(); i < b.size(); ++i) {
    const bool moved = a.z[i] != b.z[i];
    if (static_cast<double>(b.id[i]) >= upper_first) {
      ++upper;
      moved_upper += moved;
    } else {
      moved_lower += moved;
    }
  }
  ASSERT_GT(upper, 1000u);
  EXPECT_GT(moved_upper, upper - upper / 100);
  EXPECT_GT(moved_lower, b.size() - b.n_fluid() - upper - (b.size() - b.n_fluid() - upper) / 100);
  const std::vector<double> built(b.rho_wall_base.begin(), b.rho_wall_base.end());
  compute_wall_base_density(b, sb->neighbors.box, 1);
  for (std::size_t i = b.n_fluid(); i < b.size(); ++i) ASSERT_EQ(built[i], b.rho_wall_base[i]) << "site " << i;
}
