// Rough walls (solver/rough_surface.hpp, wall.surface self_affine of the wall scenes): the
// surface has the requested RMS, is periodic on its box and the same for a seed, its height
// differences scale as r^H (self-affinity) below the roll-off, and a drop scene builds on it and
// reports the roughness it got.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "solver/rough_surface.hpp"
#include "solver/simulation.hpp"
#include "solver/walls.hpp"
#include "tests/support/run_fracsph.hpp"

using namespace fracsph::solver;

namespace {
// Least-squares slope of log S(r) against log r, S(r) = <(h(x + r) - h(x))^2> along x over
// the whole periodic grid, for r = k Δ, k in [k0, k1].
double structure_slope(const SelfAffineSurface& s, long k0, long k1) {
  std::vector<double> lx, ly;
  for (long k = k0; k <= k1; ++k) {
    double sum = 0.0;
    for (long i = 0; i < s.nx(); ++i)
      for (long j = 0; j < s.ny(); ++j) {
        const double d = s.at((i + k) % s.nx(), j) - s.at(i, j);
        sum += d * d;
      }
    lx.push_back(std::log(static_cast<double>(k)));
    ly.push_back(std::log(sum / static_cast<double>(s.nx() * s.ny())));
  }
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) mx += lx[i] / lx.size(), my += ly[i] / ly.size();
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) sxx += (lx[i] - mx) * (lx[i] - mx), sxy += (lx[i] - mx) * (ly[i] - my);
  return sxy / sxx;
}
}  // namespace

TEST(RoughSurface, HasTheRequestedRmsIsPeriodicAndFixedBySeed) {
  SelfAffineSpec spec;
  spec.rms = 0.7;
  spec.rolloff = 6.0;
  spec.seed = 42;
  const SelfAffineSurface a(spec, 40, 30, 0.25);
  const RoughnessStats st = roughness_of(a.heights(), 40, 30, 0.25);
  EXPECT_NEAR(st.rms, 0.7, 1e-12);
  EXPECT_NEAR(st.mean, 0.0, 1e-12);
  EXPECT_GT(st.ratio, 1.0);
  // The grid is the surface sampled at the column centres, and the surface is periodic on the box.
  const double lx = 40 * 0.25, ly = 30 * 0.25;
  for (long i : {0L, 7L, 39L})
    for (long j : {0L, 11L, 29L}) {
      const double x = (i + 0.5) * 0.25, y = (j + 0.5) * 0.25;
      EXPECT_NEAR(a.height(x, y), a.at(i, j), 1e-9);
      EXPECT_NEAR(a.height(x + lx, y), a.at(i, j), 1e-9);
      EXPECT_NEAR(a.height(x, y - ly), a.at(i, j), 1e-9);
    }
  // The same seed gives the same bits; another seed another surface.
  EXPECT_EQ(SelfAffineSurface(spec, 40, 30, 0.25).heights(), a.heights());
  spec.seed = 43;
  EXPECT_NE(SelfAffineSurface(spec, 40, 30, 0.25).heights(), a.heights());
}

TEST(RoughSurface, HeightDifferencesScaleWithTheHurstExponentBelowTheRolloff) {
  // <(h(x + r) - h(x))^2> ∝ r^{2H} for lattice spacing << r << roll-off. On a finite band the
  // local exponent is biased low, the more so as H nears 1: the spectrum's own expectation,
  // S(r) = Σ_modes 4 A² (1 - cos kx r), fitted between 2 Δ and 16 Δ on a 256 × 256 grid (roll-off
  // 128 Δ), gives H_eff = 0.495 for H = 0.5 and 0.698 for H = 0.8. Checked: that expectation is
  // within 0.11 of H, and the surfaces generated (3 seeds) give it within 0.03 (their random
  // phases); a generator whose exponent were off by 0.25 would give 0.53 or 0.82 for H = 0.8.
  const long n = 256;
  for (double hurst : {0.5, 0.8}) {
    std::vector<double> lx, ly;
    const double two_pi = 2.0 * std::acos(-1.0), q0 = two_pi / 128.0;
    for (long k = 2; k <= 16; ++k) {
      double sum = 0.0;
      for (long m = 0; 2 * m < n; ++m)
        for (long j = -(n - 1) / 2; 2 * j < n; ++j) {
          if (m == 0 && j <= 0) continue;
          const double kx = two_pi * m / n, q = std::max(std::hypot(kx, two_pi * j / n), q0);
          sum += 4.0 * std::pow(q, -2.0 * (1.0 + hurst)) * (1.0 - std::cos(kx * k));
        }
      lx.push_back(std::log(static_cast<double>(k)));
      ly.push_back(std::log(sum));
    }
    double mx = 0, my = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < lx.size(); ++i) mx += lx[i] / lx.size(), my += ly[i] / ly.size();
    for (std::size_t i = 0; i < lx.size(); ++i) sxx += (lx[i] - mx) * (lx[i] - mx), sxy += (lx[i] - mx) * (ly[i] - my);
    const double expected = 0.5 * sxy / sxx;
    EXPECT_NEAR(expected, hurst, 0.11) << "H = " << hurst;
    double measured = 0.0;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      SelfAffineSpec spec;
      spec.hurst = hurst;
      spec.rms = 1.0;
      spec.rolloff = 128.0;
      spec.seed = seed;
      measured += 0.5 * structure_slope(SelfAffineSurface(spec, n, n, 1.0), 2, 16) / 3.0;
    }
    EXPECT_NEAR(measured, expected, 0.03) << "H = " << hurst;
  }
}

TEST(RoughSurface, AWallWithReliefFollowsItsColumnsTopsAndIsSolidUnderThem) {
  FlatWall w;
  w.x0 = -1.5;
  w.x1 = 1.5;
  w.y0 = -1.0;
  w.y1 = 1.0;
  w.spacing = 0.25;
  w.layers = 3;
  const long nx = 12, ny = 8;
  // All shifts zero: add_flat_wall's particles, bit for bit, in its order.
  Particles flat, zero;
  add_flat_wall(flat, w);
  add_wall_with_relief(zero, w, std::vector<long>(nx * ny, 0));
  ASSERT_EQ(flat.size(), zero.size());
  for (std::size_t k = 0; k < flat.size(); ++k) {
    EXPECT_EQ(flat.x[k], zero.x[k]);
    EXPECT_EQ(flat.y[k], zero.y[k]);
    EXPECT_EQ(flat.z[k], zero.z[k]);
  }
  // A relief with steps of up to 5 sites between neighbours (more than the 3 layers).
  std::vector<long> shift(nx * ny);
  for (long i = 0; i < nx; ++i)
    for (long j = 0; j < ny; ++j) shift[i * ny + j] = (i * 7 + j * 3) % 6 - 2;
  Particles rough;
  add_wall_with_relief(rough, w, shift);
  for (long i = 0; i < nx; ++i)
    for (long j = 0; j < ny; ++j) {
      const double x = w.x0 + (i + 0.5) * w.spacing, y = w.y0 + (j + 0.5) * w.spacing;
      std::vector<long> sites;  // the column's sites, in spacings from z_top
      for (std::size_t k = 0; k < rough.size(); ++k)
        if (std::abs(rough.x[k] - x) < 1e-9 && std::abs(rough.y[k] - y) < 1e-9)
          sites.push_back(std::lround((rough.z[k] - w.z_top) / w.spacing));
      ASSERT_FALSE(sites.empty());
      std::sort(sites.begin(), sites.end());
      EXPECT_EQ(sites.back(), shift[i * ny + j]) << "column " << i << ", " << j;  // its top
      for (std::size_t k = 1; k < sites.size(); ++k) EXPECT_EQ(sites[k] - sites[k - 1], 1);  // no gap
      long low = shift[i * ny + j];
      for (long di : {-1L, 1L}) low = std::min(low, shift[((i + di + nx) % nx) * ny + j]);
      if (j > 0) low = std::min(low, shift[i * ny + j - 1]);
      if (j + 1 < ny) low = std::min(low, shift[i * ny + j + 1]);
      EXPECT_EQ(sites.front(), low - (w.layers - 1)) << "column " << i << ", " << j;  // solid under it
    }
}

TEST(RoughSurface, ADropSceneBuildsOnARoughWallAndReportsItsRoughness) {
  SceneSpec spec{"sessile_droplet",
                 {{"droplet_radius_h", 1.5},
                  {"wall.surface", std::string("self_affine")},
                  {"wall.roughness_rms_h", 0.6},
                  {"wall.rolloff_h", 6.0},
                  {"stop.max_steps", 3.0}}};
  const RunResult r = run_scene(spec);
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_NEAR(r.scalars.at("wall_roughness_rms"), 0.6, 1e-9);
  EXPECT_GT(r.scalars.at("wall_roughness_ratio"), 1.01);
  // The built tops follow the surface to within the lattice's rounding (±Δ/2: RMS error ≤ Δ/√12).
  EXPECT_NEAR(r.scalars.at("wall_roughness_rms_lattice"), 0.6, std::cbrt(1.0 / 20.0) / std::sqrt(12.0) + 0.02);
  // A flat wall reports no roughness.
  spec.values["wall.surface"] = std::string("flat");
  EXPECT_EQ(run_scene(spec).scalars.count("wall_roughness_ratio"), 0u);
  // A relief below the lattice spacing is refused before anything runs, naming the key and the
  // bound (a study checks every job with the same check).
  spec.values["wall.surface"] = std::string("self_affine");
  spec.values["wall.roughness_rms_h"] = 0.1;
  try {
    run_scene(spec);
    ADD_FAILURE() << "a relief below the lattice spacing was accepted";
  } catch (const InvalidParameters& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors()[0].key, "wall.roughness_rms_h");
    EXPECT_NE(e.errors()[0].message.find("at least the lattice spacing 0.3684"), std::string::npos)
        << e.errors()[0].message;
  }
}

TEST(RoughSurface, AStudyWithAReliefBelowTheLatticeSpacingIsRefusedBeforeAnythingRuns) {
  const auto dir = fracsph::testing::scratch_dir("fracsph_rough", "study");
  std::ofstream(dir / "s.yaml") << "study: rough\nscene: sessile_droplet\nwall.surface: self_affine\n"
                                   "grid:\n  wall.roughness_rms_h: [0.6, 0.2]\n";
  const auto r = fracsph::testing::run_fracsph("run " + (dir / "s.yaml").string() + " --dir " + (dir / "c").string());
  EXPECT_EQ(r.code, 2) << r.output;  // bad input, nothing written
  EXPECT_NE(r.output.find("job #2 (wall.roughness_rms_h=0.2): 'wall.roughness_rms_h' must be at least the lattice"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "c" / "campaign.db"));
  std::filesystem::remove_all(dir);
}
