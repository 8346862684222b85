// The method-of-planes normal stress (plane_normal_stress, far_attraction_plane_stress; the
// capillary bridge's pressure across its mid-plane): with a disk wider than the particles, the
// stress times the disk's area is the force along its normal that the particles on one side exert
// on those on the other (each of the three axes). Forces between particles on one side cancel (they are antisymmetric),
// so it equals the sum of the accelerations (m = 1) along that axis of the particles on the upper side, as the solver's
// own force passes compute them. This checks the crossing test, the sign and the pair force against the passes, the
// many-body factor 1 − g_i − g_j included; a narrow disk off the cloud sees nothing.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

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

// The long-range attraction of the default liquid (with the many-body repulsion when exponent > 0,
// about the cloud's density 31, so that g is of order one) applied to p by its own pass.
FarAttraction far_attraction_on(Particles& p, NeighborList& far, double exponent) {
  NeighborList main;
  FarAttraction a;
  a.strength = 0.00097;
  a.range = 2.0;
  a.repulsion_exponent = exponent;
  a.repulsion_density = 31.0;
  rebuild_neighbor_list(p, main, 1, false);
  update_far_list(p, main, far, a, 1);
  add_far_attraction(p, far, a, 1);
  return a;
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
    NeighborList far;
    const FarAttraction a = far_attraction_on(p, far, exponent);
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

TEST(PlaneStress, ACrossingPairCountsWhereItCrossesThePlaneNotAtItsMidpoint) {
  // One pair, i above and j below the plane z = 1.2, along a tilted segment: it crosses at
  // t = (1.4 − 1.2)/0.8 = 1/4 of the way from i, at (0.175, 0.075); its midpoint projects to
  // (0.05, 0.05), 0.127 away. A disk of radius 0.05 about the crossing point holds the pair's
  // whole z-force (= i's acceleration, the only pair), one about the midpoint nothing; the same
  // across the plane x = 0.175 and y = 0.075 is checked through the axis mapping, and periodic
  // images: the pair placed across the periodic end of a box along x gives the same.
  for (const bool periodic : {false, true}) {
    const double shift = periodic ? 4.9 : 0.0;  // in a box [0, 5) along x: i at 0.2, j at 4.7
    Particles p;
    p.add(ParticleKind::Fluid, std::fmod(0.3 + shift, 5.0), 0.1, 1.4);
    p.add(ParticleKind::Fluid, periodic ? std::fmod(-0.2 + shift, 5.0) : -0.2, 0.0, 0.6);
    p.ax.assign(2, 0.0), p.ay.assign(2, 0.0), p.az.assign(2, 0.0);
    NeighborList nl, far;
    if (periodic) nl.box.set(0, 0.0, 5.0);
    rebuild_neighbor_list(p, nl, 1, false);
    ForceModel m;
    m.viscosity = 0.0;
    m.eos.kind = EosKind::Linear;
    m.eos.rho0 = 0.5;  // a positive pressure at the pair's own density
    m.s_ff = 0.05;
    compute_density(p, nl, m.eos, 1);
    compute_accelerations(p, nl, m, 1);
    const double xc = std::fmod(0.175 + shift, 5.0), r = 0.05, area = std::numbers::pi * r * r;
    ASSERT_GT(std::abs(p.az[0]), 1e-6);
    EXPECT_NEAR(plane_normal_stress(p, nl, m, {xc, 0.075, 1.2}, r) * area, p.az[0], 1e-12) << periodic;
    EXPECT_EQ(plane_normal_stress(p, nl, m, {std::fmod(0.05 + shift, 5.0), 0.05, 1.2}, r), 0.0) << periodic;
    // Across x = const (i on the larger-x side) and y = const: the crossing point of the same segment.
    if (!periodic) {
      const double tx = (0.3 - 0.175) / 0.5, zx = 1.4 - tx * 0.8, yx = 0.1 - tx * 0.1;
      EXPECT_NEAR(plane_normal_stress(p, nl, m, {0.175, yx, zx}, r, 0) * area, p.ax[0], 1e-12);
      const double ty = (0.1 - 0.075) / 0.1, zy = 1.4 - ty * 0.8, xy = 0.3 - ty * 0.5;
      EXPECT_NEAR(plane_normal_stress(p, nl, m, {xy, 0.075, zy}, r, 1) * area, p.ay[0], 1e-12);
    }
    // The long-range attraction, the same geometry.
    FarAttraction a;
    a.strength = 0.00097;
    a.range = 2.0;
    p.ax.assign(2, 0.0), p.ay.assign(2, 0.0), p.az.assign(2, 0.0);
    far.box = nl.box;
    update_far_list(p, nl, far, a, 1);
    add_far_attraction(p, far, a, 1);
    const double c[3] = {xc, 0.075, 1.2}, off[3] = {std::fmod(0.05 + shift, 5.0), 0.05, 1.2};
    ASSERT_LT(p.az[0], 0.0);  // attractive: i is pulled down
    EXPECT_NEAR(far_attraction_plane_stress(p, far, a, c, r) * area, p.az[0], 1e-15) << periodic;
    EXPECT_EQ(far_attraction_plane_stress(p, far, a, off, r), 0.0) << periodic;
  }
}

// The binned static virial (add_virial_profile, add_far_attraction_virial_profile; the liquid
// film's Kirkwood–Buff surface tension): summed over bins that hold every pair, W_aa equals
// Σ_i x_i,a F_i,a over the particles with the forces of the solver's own passes (for a cloud with
// no periodic images, Σ_pairs (r_ij)_a (f_ij)_a = Σ_i (r_i)_a F_i,a), each axis on its own.
namespace {
double virial_of_the_passes(const Particles& p, int axis) {
  const std::vector<double>* pos[3] = {&p.x, &p.y, &p.z};
  const std::vector<double>* acc[3] = {&p.ax, &p.ay, &p.az};
  double w = 0.0;
  for (std::size_t i = 0; i < p.n_fluid(); ++i) w += (*pos[axis])[i] * (*acc[axis])[i];
  return w;
}

// The pressure (a linear EOS about rho0) and the pair force of eq. (3) on particles at rest, by
// the solver's own passes (accelerations in p).
ForceModel pair_forces_at_rest(Particles& p, NeighborList& nl, double rho0) {
  rebuild_neighbor_list(p, nl, 1, false);
  ForceModel m;
  m.viscosity = 0.0;
  m.eos.kind = EosKind::Linear;
  m.eos.rho0 = rho0;
  m.s_ff = 0.05;
  compute_density(p, nl, m.eos, 1);
  compute_accelerations(p, nl, m, 1);
  return m;
}
}  // namespace

TEST(VirialProfile, SummedOverItsBinsItIsTheVirialOfTheForcePasses) {
  Particles p;
  cloud(p);
  NeighborList nl;
  const ForceModel m = pair_forces_at_rest(p, nl, 25.0);
  // Four bins along z over [−0.5, 2.5): every midpoint of the cloud in [0, 2)³ is in one.
  std::vector<VirialDiagonal> bins(4, VirialDiagonal{});
  add_virial_profile(p, nl, m, 2, -0.5, 0.75, bins);
  for (int a = 0; a < 3; ++a) {
    double sum = 0.0;
    for (const auto& b : bins) sum += b[static_cast<std::size_t>(a)];
    const double expected = virial_of_the_passes(p, a);
    ASSERT_GT(std::abs(expected), 1.0) << "axis " << a;
    EXPECT_NEAR(sum, expected, 1e-9 * std::abs(expected)) << "axis " << a;
  }
  // The inner bins hold the most pairs, and a bin beside the cloud none.
  EXPECT_GT(std::abs(bins[1][2]), std::abs(bins[0][2]));
  std::vector<VirialDiagonal> beside(1, VirialDiagonal{});
  add_virial_profile(p, nl, m, 2, 5.0, 1.0, beside);
  EXPECT_EQ(beside[0][0] + beside[0][1] + beside[0][2], 0.0);
}

TEST(VirialProfile, LongRangeAttractionWithManyBodyRepulsionIsTheVirialOfItsPass) {
  for (const double exponent : {0.0, 10.0}) {
    Particles p;
    cloud(p);
    NeighborList far;
    const FarAttraction a = far_attraction_on(p, far, exponent);
    std::vector<std::array<double, 3>> bins(3, std::array<double, 3>{});
    add_far_attraction_virial_profile(p, far, a, 0, -1.0, 1.5, bins);  // along x this time
    for (int axis = 0; axis < 3; ++axis) {
      double sum = 0.0;
      for (const auto& b : bins) sum += b[static_cast<std::size_t>(axis)];
      const double expected = virial_of_the_passes(p, axis);
      ASSERT_GT(std::abs(expected), 1e-4) << "exponent " << exponent << ", axis " << axis;
      EXPECT_NEAR(sum, expected, 1e-9 * std::abs(expected)) << "exponent " << exponent << ", axis " << axis;
    }
  }
}

TEST(VirialProfile, APairCountsInTheBinOfItsMidpointWithItsOwnComponents) {
  // i at z 1.4, j at 0.6 (midpoint z 1.0, in bin 1 of width 0.5 from 0.1, away from its edges);
  // d = (0.5, 0.1, 0.8).
  Particles p;
  p.add(ParticleKind::Fluid, 0.3, 0.1, 1.4);
  p.add(ParticleKind::Fluid, -0.2, 0.0, 0.6);
  p.ax.assign(2, 0.0), p.ay.assign(2, 0.0), p.az.assign(2, 0.0);
  NeighborList nl;
  const ForceModel m = pair_forces_at_rest(p, nl, 0.5);  // a positive pressure at the pair's own density
  std::vector<VirialDiagonal> bins(4, VirialDiagonal{});
  add_virial_profile(p, nl, m, 2, 0.1, 0.5, bins);
  const double d[3] = {0.5, 0.1, 0.8}, f[3] = {p.ax[0], p.ay[0], p.az[0]};
  for (std::size_t b = 0; b < bins.size(); ++b)
    for (int a = 0; a < 3; ++a) {
      const double expected = b == 1 ? d[a] * f[a] : 0.0;
      EXPECT_NEAR(bins[b][static_cast<std::size_t>(a)], expected, 1e-12) << "bin " << b << ", axis " << a;
    }
  ASSERT_NE(f[2], 0.0);
}
