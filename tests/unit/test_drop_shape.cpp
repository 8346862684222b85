// The contact-angle measures of solver/diagnostics.hpp on bodies of known shape, filled on the
// liquid's simple-cubic lattice as a drop's particles are: a spherical cap (sessile_drop_shape's
// circle fit, and equal front and rear angles), and a drop whose front and rear are caps of
// different angles joined at its axis (sliding_drop_edge_angles: the advancing and receding
// angles a sliding drop records).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <vector>

#include "solver/diagnostics.hpp"
#include "solver/particles.hpp"

using namespace fracsph::solver;

namespace {
const double kSpacing = std::cbrt(1.0 / 39.2);
constexpr double kDeg = std::numbers::pi / 180.0;

// Lattice sites above the wall z = 0 (first layer half a spacing up) inside the sphere of the cap
// with angle theta_front for x ≥ 0 and theta_rear for x < 0, both of apex height `height`
// (cos θ = −z_c/r, height = r (1 − cos θ)). The lattice is offset by OFFSET spacings in x and y.
void cap_drop(Particles& p, double theta_front, double theta_rear, double height, double offset = 0.0,
              unsigned seed = 0) {
  auto sphere = [&](double theta) {
    const double r = height / (1.0 - std::cos(theta * kDeg));
    return std::pair{r, -r * std::cos(theta * kDeg)};  // radius, centre height
  };
  const auto [rf, zf] = sphere(theta_front);
  const auto [rr, zr] = sphere(theta_rear);
  std::vector<std::array<double, 3>> sites;
  const int n = static_cast<int>(std::ceil(std::max(rf, rr) / kSpacing)) + 2;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = 0; k <= n; ++k) {
        // A disordered liquid's sites: each displaced by up to ±0.3 spacings per axis (seeded).
        auto jitter = [&](int axis) {
          if (seed == 0) return 0.0;
          std::uint64_t h = seed * 0x9E3779B97F4A7C15ull ^ (static_cast<std::uint64_t>(i + 1000) << 40) ^
                            (static_cast<std::uint64_t>(j + 1000) << 20) ^ static_cast<std::uint64_t>(k * 3 + axis);
          h ^= h >> 33, h *= 0xff51afd7ed558ccdull, h ^= h >> 33, h *= 0xc4ceb9fe1a85ec53ull, h ^= h >> 33;
          return 0.6 * (static_cast<double>(h >> 11) / 9007199254740992.0 - 0.5);
        };
        const double x = (i + offset + jitter(0)) * kSpacing, y = (j + offset + jitter(1)) * kSpacing,
                     z = (k + 0.5 + (k == 0 ? 0.0 : jitter(2))) * kSpacing;
        const auto [r, zc] = x >= 0.0 ? std::pair{rf, zf} : std::pair{rr, zr};
        if (x * x + y * y + (z - zc) * (z - zc) < r * r) sites.push_back({x, y, z});
      }
  p.resize(sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i) {
    p.x[i] = sites[i][0];
    p.y[i] = sites[i][1];
    p.z[i] = sites[i][2];
    p.kind[i] = static_cast<std::int32_t>(ParticleKind::Fluid);
  }
  p.set_fluid_count(sites.size());
}
}  // namespace

// The mean over 10 disordered fillings (as a run's samples average over its window) of the
// front, rear and sessile angles and the largest single-filling deviation of front or rear.
struct Measured {
  double front = 0.0, rear = 0.0, sessile = 0.0, worst = 0.0;
};
Measured measure(double theta_front, double theta_rear, double reach = 100.0) {
  Measured m;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Particles p;
    cap_drop(p, theta_front, theta_rear, 3.5, 0.0, seed);
    const EdgeAngles e = sliding_drop_edge_angles(p, p.x, 0.0, kSpacing, reach);
    m.front += e.front / 10;
    m.rear += e.rear / 10;
    m.sessile += sessile_drop_shape(p, p.x, 0.0, kSpacing).contact_angle_fit / 10;
    m.worst = std::max({m.worst, std::abs(e.front - theta_front), std::abs(e.rear - theta_rear)});
  }
  std::printf("caps %g/%g: front %.2f rear %.2f sessile %.2f, one filling off by up to %.1f deg\n", theta_front,
              theta_rear, m.front, m.rear, m.sessile, m.worst);
  return m;
}

// Caps of apex height 3.5 h (a base radius of 2-6 h, 12 slabs): the mean of 10 disordered
// fillings measured within 1.2 deg of the cap's angle at 60, 90 and 120 deg for front and rear,
// within 1.7 deg for the sessile fit (tolerance 2.5 deg); one filling alone is off by up to 4.5 deg
// (printed), which a run's window of samples averages out. On the perfect lattice (offset 0.37) within 5 deg.
TEST(DropShape, ACapsFrontAndRearAnglesAreItsContactAngle) {
  for (const double theta : {60.0, 90.0, 120.0}) {
    const Measured m = measure(theta, theta);
    EXPECT_NEAR(m.front, theta, 2.5);
    EXPECT_NEAR(m.rear, theta, 2.5);
    EXPECT_NEAR(m.sessile, theta, 2.5);
    Particles p;
    cap_drop(p, theta, theta, 3.5, 0.37);
    const EdgeAngles e = sliding_drop_edge_angles(p, p.x, 0.0, kSpacing, 100.0);
    EXPECT_NEAR(e.front, theta, 5.0) << theta << " deg cap on the lattice";
    EXPECT_NEAR(e.rear, theta, 5.0) << theta << " deg cap on the lattice";
    EXPECT_GE(e.front_points, 8);
  }
}

TEST(DropShape, AnAsymmetricDropsAdvancingAndRecedingAnglesAreItsTwoCaps) {
  // Advancing 100 deg, receding 70 deg (hysteresis 30 deg), and the mirror image: each side its own
  // cap. Measured 98.3 / 70.2 and 70.9 / 97.8 (the smooth-top condition puts the axis within a
  // fraction of a spacing of the caps' own; the sessile fit all around gives 71.6 and 71.4, seeing
  // neither side); tolerance 3 deg.
  const Measured m = measure(100.0, 70.0);
  EXPECT_NEAR(m.front, 100.0, 3.0);
  EXPECT_NEAR(m.rear, 70.0, 3.0);
  EXPECT_NEAR(m.front - m.rear, 30.0, 3.0);
  const Measured mirror = measure(70.0, 100.0);
  EXPECT_NEAR(mirror.front, 70.0, 3.0);
  EXPECT_NEAR(mirror.rear, 100.0, 3.0);
}

TEST(DropShape, FluidBeyondTheReachIsNotTheDropsRear) {
  // A film left behind: a row of particles on the wall far behind the drop. Within reach it
  // drags the rear's lowest slabs back; beyond it, the rear angle is the cap's.
  Particles p;
  cap_drop(p, 80.0, 80.0, 3.0, 0.37);
  const std::size_t n = p.size();
  p.resize(n + 40);
  for (std::size_t k = 0; k < 40; ++k) {
    p.x[n + k] = -12.0 - 0.3 * static_cast<double>(k);
    p.y[n + k] = 0.0;
    p.z[n + k] = 1.5 * kSpacing;
    p.kind[n + k] = static_cast<std::int32_t>(ParticleKind::Fluid);
  }
  p.set_fluid_count(n + 40);
  const EdgeAngles near = sliding_drop_edge_angles(p, p.x, 0.0, kSpacing, 8.0);
  EXPECT_NEAR(near.rear, 80.0, 5.0);
  const EdgeAngles far = sliding_drop_edge_angles(p, p.x, 0.0, kSpacing, 100.0);
  EXPECT_GT(std::abs(far.rear - 80.0), 10.0) << "the film within reach moves the rear";
}
