// The method-of-planes normal stress (plane_normal_stress, far_attraction_plane_stress; the
// capillary bridge's pressure across its mid-plane): with a disk wider than the particles, the
// stress times the disk's area is the force along its normal that the particles on one side exert
// on those on the other (each of the three axes). Forces between particles on one side cancel (they are antisymmetric),
// so it equals the sum of the accelerations (m = 1) along that axis of the particles on the upper side, as the solver's
// own force passes compute them. This checks the crossing test, the sign and the pair force against the passes, the
// many-body factor 1 − g_i − g_j included; a narrow disk off the cloud sees nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "solver/diagnostics.hpp"
#include "solver/far_attraction.hpp"
#include "solver/forces.hpp"

using namespace fracsph::solver;

namespace {
constexpr double kPlane = 1.03;  // between particles (none lies on it)

void cloud(Particles& p) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 2.0);
  for (int i = 0; i < 250; ++i) p.add(ParticleKind::Fluid, u(rng), u(rng), u(rng));
  p.ax.assign(p.size(), 0.0), p.ay.assign(p.size(), 0.0), p.az.assign(p.size(), 0.0);
}

// The force (m = 1) along axis on the particles on the upper side of the plane at kPlane.
double force_on_the_upper_side(const Particles& p, int axis) {
  const std::vector<double>* pos[3] = {&p.x, &p.y, &p.z};
  const std::vector<double>* acc[3] = {&p.ax, &p.ay, &p.az};
  double f = 0.0;
  for (std::size_t i = 0; i < p.n_fluid(); ++i)
    if ((*pos[axis])[i] >= kPlane) f += (*acc[axis])[i];
  return f;
}
}  // namespace

TEST(PlaneStress, PairForcesTimesAreaEqualTheForceOnTheParticlesAbove) {
  Particles p;
  cloud(p);
  NeighborList nl;
  rebuild_neighbor_list(p, nl, 1, /*reorder=*/false);
  ForceModel m;
  m.viscosity = 0.0;             // the particles are at rest anyway; the stress is the conservative part
  m.eos.kind = EosKind::Linear;  // random clouds have density spikes the vdW pole cannot take
  m.eos.rho0 = 25.0;
  m.s_ff = 0.05;  // the pairwise force of eq. (3) beside the pressure
  compute_density(p, nl, m.eos, 1);
  compute_accelerations(p, nl, m, 1);
  const double r = 10.0, area = std::numbers::pi * r * r;
  for (int axis = 0; axis < 3; ++axis) {
    std::array<double, 3> c = {1.0, 1.0, 1.0};
    c[static_cast<std::size_t>(axis)] = kPlane;
    const double expected = force_on_the_upper_side(p, axis);
    ASSERT_GT(std::abs(expected), 1.0) << "axis " << axis;  // pressure-dominated: the halves push apart
    EXPECT_NEAR(plane_normal_stress(p, nl, m, c, r, axis) * area, expected, 1e-9 * std::abs(expected))
        << "axis " << axis;
  }
  // A disk beside the cloud is crossed by no pair.
  EXPECT_EQ(plane_normal_stress(p, nl, m, {20.0, 20.0, kPlane}, 1.0), 0.0);
}

TEST(PlaneStress, LongRangeAttractionWithManyBodyRepulsionEqualsTheForceOnTheParticlesAbove) {
  for (const double exponent : {0.0, 10.0}) {
    Particles p;
    cloud(p);
    NeighborList main, far;
    FarAttraction a;
    a.strength = 0.00097;
    a.range = 2.0;
    a.repulsion_exponent = exponent;
    a.repulsion_density = 31.0;  // the cloud's density: g of order one
    rebuild_neighbor_list(p, main, 1, false);
    update_far_list(p, main, far, a, 1);
    add_far_attraction(p, far, a, 1);
    const double r = 10.0, area = std::numbers::pi * r * r;
    for (int axis = 0; axis < 3; ++axis) {
      double c[3] = {1.0, 1.0, 1.0};
      c[axis] = kPlane;
      const double expected = force_on_the_upper_side(p, axis);
      ASSERT_GT(std::abs(expected), 1e-3) << "exponent " << exponent << ", axis " << axis;
      EXPECT_NEAR(far_attraction_plane_stress(p, far, a, c, r, axis) * area, expected, 1e-9 * std::abs(expected))
          << "exponent " << exponent << ", axis " << axis;
    }
  }
}
