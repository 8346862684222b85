// The non-affine displacement (Falk–Langer D²_min, nonaffine.hpp): zero for any affine map of a
// lattice (also a shear carried over many periods of a periodic axis), the expected value for
// independent random displacements, and not fooled by lattice planes sliding by a lattice vector.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/nonaffine.hpp"

using namespace fracsph::solver;

namespace {
constexpr double kSpacing = 0.2944;

struct Lattice {
  std::vector<double> x, y, z;
};
Lattice cube(int n) {
  Lattice l;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        l.x.push_back((i + 0.5) * kSpacing);
        l.y.push_back((j + 0.5) * kSpacing);
        l.z.push_back((k + 0.5) * kSpacing);
      }
  return l;
}
}  // namespace

TEST(NonAffine, AffineMapOfALatticeGivesZero) {
  const Lattice l = cube(9);
  const double f[3][3] = {{1.1, 0.3, -0.05}, {0.02, 0.95, 0.1}, {0.0, -0.2, 1.05}}, shift[3] = {0.7, -0.3, 2.0};
  const std::size_t n = l.x.size();
  std::vector<double> ux(n), uy(n), uz(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r[3] = {l.x[i], l.y[i], l.z[i]};
    double* u[3] = {&ux[i], &uy[i], &uz[i]};
    for (int a = 0; a < 3; ++a) *u[a] = f[a][0] * r[0] + f[a][1] * r[1] + f[a][2] * r[2] + shift[a] - r[a];
  }
  const NonAffineResult r = falk_langer_d2min(l.x, l.y, l.z, ux, uy, uz, Periodicity{}, 1.0, kSpacing, 2);
  EXPECT_EQ(r.particles, n);  // corners too: any 3-D neighbourhood of ≥ 4 sites
  EXPECT_LT(r.mean_d2min, 1e-12);
  EXPECT_LT(r.max_d2min, 1e-12);
}

TEST(NonAffine, ShearOverManyPeriodsOfAPeriodicAxisGivesZero) {
  // Couette-like: u_x = γ z on a box periodic in x and y, the top moving 7 periods; through the
  // particle store (unwrapped x from image_x), as the solver measures it.
  const int nx = 14, nz = 8;
  const double length = nx * kSpacing, height = nz * kSpacing;
  Particles p;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nx; ++j)
      for (int k = 0; k < nz; ++k)
        p.add(ParticleKind::Fluid, (i + 0.5) * kSpacing, (j + 0.5) * kSpacing, (k + 0.5) * kSpacing);
  Periodicity box;
  box.set(0, 0.0, length);
  box.set(1, 0.0, length);
  capture_nonaffine_reference(p, box);
  for (std::size_t i = 0; i < p.n_fluid(); ++i) {
    const double x = p.x[i] + 7.0 * length * p.z[i] / height;
    p.x[i] = x - length * std::floor(x / length);
    p.image_x[i] = static_cast<std::int32_t>(std::floor(x / length));
    p.y[i] = box.wrap(1, p.y[i] + 0.4 * length);  // and a translation across the y faces
  }
  const NonAffineResult r = nonaffine_displacement(p, box, kSpacing, 1);
  EXPECT_EQ(r.particles, p.n_fluid());
  EXPECT_LT(r.max_d2min, 1e-12);
}

TEST(NonAffine, RandomDisplacementsGiveTheirVariance) {
  // Independent Gaussian displacements of variance s² per axis on a periodic lattice (every
  // neighbourhood symmetric): E D²_i = 3 s² (1 − 3/(2 n)), in units of Δ².
  const int n = 14;
  const Lattice l = cube(n);
  Periodicity box;
  for (int d = 0; d < 3; ++d) box.set(d, 0.0, n * kSpacing);
  const double s = 0.05 * kSpacing;
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> g(0.0, s);
  const std::size_t m = l.x.size();
  std::vector<double> ux(m), uy(m), uz(m);
  for (std::size_t i = 0; i < m; ++i) ux[i] = g(rng), uy[i] = g(rng), uz[i] = g(rng);
  const NonAffineResult r = falk_langer_d2min(l.x, l.y, l.z, ux, uy, uz, box, 1.0, kSpacing, 2);
  ASSERT_EQ(r.particles, m);
  const double expected = 3.0 * (s / kSpacing) * (s / kSpacing) * (1.0 - 1.5 / r.mean_neighbors);
  EXPECT_NEAR(r.mean_d2min / expected, 1.0, 0.02) << r.mean_d2min << " vs " << expected;
  // The same with 1 thread: the same bits.
  const NonAffineResult one = falk_langer_d2min(l.x, l.y, l.z, ux, uy, uz, box, 1.0, kSpacing, 1);
  EXPECT_EQ(one.mean_d2min, r.mean_d2min);
}

TEST(NonAffine, PlanesSlidingByALatticeVectorAreNotAffine) {
  // The upper half slides by exactly one spacing along x: every site ends on a lattice site
  // (a structure measure of the end state alone sees a perfect lattice), but the
  // neighbourhoods cut by the slip plane did not deform affinely.
  const Lattice l = cube(10);
  const std::size_t m = l.x.size();
  std::vector<double> ux(m, 0.0), uy(m, 0.0), uz(m, 0.0);
  for (std::size_t i = 0; i < m; ++i)
    if (l.z[i] > 5 * kSpacing) ux[i] = kSpacing;
  const NonAffineResult r = falk_langer_d2min(l.x, l.y, l.z, ux, uy, uz, Periodicity{}, 1.0, kSpacing, 1);
  EXPECT_GT(r.mean_d2min, 0.01);
}
