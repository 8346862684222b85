// The cohesion models of solver/cohesion.hpp (fluid.cohesion) and the repulsive vdW term of
// eq. (5) they pair with: each pair force is minus the derivative of its potential, the vdw_pair
// attraction summed over the liquid lattice is the vdW attraction −a n² it stands for, and the
// default model is eq. (3) exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/cohesion.hpp"
#include "solver/eos.hpp"
#include "solver/far_attraction.hpp"
#include "solver/forces.hpp"
#include "solver/neighbors.hpp"
#include "solver/simulation.hpp"

using namespace fracsph::solver;

namespace {
Cohesion model(CohesionKind k, AttractionKernel ker = AttractionKernel::Poly6) {
  Cohesion c;
  c.kind = k;
  c.kernel = ker;
  c.strength = 0.02;
  const EquationOfState e;
  c.configure(e.a, e.p_s, e.rho_s);
  return c;
}
}  // namespace

TEST(Cohesion, DefaultIsTheTwoSplineForceOfEq3) {
  const Cohesion c;
  EXPECT_EQ(c.kind, CohesionKind::PairwiseSpline);
  for (double r = 0.0; r < 1.0; r += 0.037) EXPECT_EQ(cohesion_force_shape_any(c, r), pairwise_force_shape(r));
  EXPECT_EQ(cohesion_potential_shape(c, 0.3), pairwise_potential_shape(0.3));
}

TEST(Cohesion, EachForceIsMinusTheDerivativeOfItsPotential) {
  for (auto k : {CohesionKind::PairwiseSpline, CohesionKind::VdwPair, CohesionKind::KernelDifference})
    for (auto ker : {AttractionKernel::Poly6, AttractionKernel::WendlandC2, AttractionKernel::Quartic2}) {
      const Cohesion c = model(k, ker);
      EXPECT_NEAR(cohesion_potential_shape(c, 1.0), 0.0, 1e-15);
      EXPECT_EQ(cohesion_force_shape_any(c, 1.0), 0.0);
      for (double r = 0.05; r < 0.95; r += 0.07) {
        const double d = 1e-5;
        const double fd = -(cohesion_potential_shape(c, r + d) - cohesion_potential_shape(c, r - d)) / (2 * d);
        EXPECT_NEAR(fd, cohesion_force_shape_any(c, r), 1e-5 * (1.0 + std::abs(fd))) << "r = " << r;
      }
    }
}

TEST(Cohesion, VdwPairPotentialIsMinusKPsiOverSref) {
  // φ per unit s is −(K/s_ref) ψ(r): the force polynomial c[] is the derivative of the kernel ψ
  // that density_difference sums (attraction_kernel_value).
  const EquationOfState e;
  const double k = 2.0 * e.p_s * e.a / (e.rho_s * e.rho_s) / vdw_pair_s_ref;
  for (auto ker : {AttractionKernel::Poly6, AttractionKernel::WendlandC2, AttractionKernel::Quartic2}) {
    const Cohesion c = model(CohesionKind::VdwPair, ker);
    for (double r = 0.0; r < 1.0; r += 0.09)
      EXPECT_NEAR(cohesion_potential_shape(c, r), -k * attraction_kernel_value(c, r), 1e-9) << r;
  }
}

TEST(Cohesion, DensityDifferenceForceIsMinusTheGradientOfItsEnergy) {
  // Five fluid particles within h of each other: −dE/dx of E = (κ/2) Σ d_i² by central
  // differences against add_density_difference_force, on every particle and axis.
  const double pos[5][3] = {{0, 0, 0}, {0.31, 0.05, -0.1}, {-0.2, 0.33, 0.12}, {0.1, -0.27, 0.3}, {0.45, 0.4, 0.2}};
  ForceModel m;
  m.cohesion = model(CohesionKind::DensityDifference);
  m.cohesion.strength = 0.01;
  m.cohesion.configure(m.eos.a, m.eos.p_s, m.eos.rho_s);
  auto state = [&](int moved, int axis, double shift, Particles& p, NeighborList& nl) {
    for (int i = 0; i < 5; ++i)
      p.add(ParticleKind::Fluid, pos[i][0] + (i == moved && axis == 0 ? shift : 0.0),
            pos[i][1] + (i == moved && axis == 1 ? shift : 0.0), pos[i][2] + (i == moved && axis == 2 ? shift : 0.0));
    rebuild_neighbor_list(p, nl, 1, false);
    compute_density(p, nl, m.eos, 1);
    compute_density_difference(p, nl, m, 1);
  };
  Particles p;
  NeighborList nl;
  state(-1, 0, 0.0, p, nl);
  p.ax.assign(5, 0.0), p.ay.assign(5, 0.0), p.az.assign(5, 0.0);
  add_density_difference_force(p, nl, m, 1);
  for (int i = 0; i < 5; ++i)
    for (int axis = 0; axis < 3; ++axis) {
      const double d = 1e-6;
      Particles pp, pm;
      NeighborList lp, lm;
      state(i, axis, d, pp, lp);
      state(i, axis, -d, pm, lm);
      const double fd = -(density_difference_energy(pp, m) - density_difference_energy(pm, m)) / (2 * d);
      const double f = axis == 0 ? p.ax[static_cast<std::size_t>(i)] : axis == 1 ? p.ay[static_cast<std::size_t>(i)] : p.az[static_cast<std::size_t>(i)];
      EXPECT_NEAR(f, fd, 1e-6 + 1e-5 * std::abs(fd)) << "particle " << i << " axis " << axis;
    }
}

TEST(Cohesion, VdwPairIsAttractiveEverywhereAndVanishesSmoothlyAtH) {
  for (auto ker : {AttractionKernel::Poly6, AttractionKernel::WendlandC2, AttractionKernel::Quartic2}) {
    const Cohesion c = model(CohesionKind::VdwPair, ker);
    for (double r = 0.01; r < 1.0; r += 0.01) EXPECT_LT(cohesion_force_shape_any(c, r), 0.0) << r;
    EXPECT_NEAR(cohesion_force_shape<CohesionKind::VdwPair>(c, 1.0, 0.0), 0.0, 1e-15);
  }
}

TEST(Cohesion, VdwPairLatticeSumIsTheVanDerWaalsAttraction) {
  // Σ_j φ_ij / 2 over the simple-cubic liquid lattice (s_ij = s_ref) against the vdW attraction
  // energy per particle −a_eff ρ, a_eff = P_s a/ρ_s² (the continuum value); the lattice sum of a
  // smooth kernel over 170 neighbours is within 1%.
  const EquationOfState e;
  const double a_eff = e.p_s * e.a / (e.rho_s * e.rho_s), spacing = std::cbrt(1.0 / 39.2);
  for (auto ker : {AttractionKernel::Poly6, AttractionKernel::WendlandC2, AttractionKernel::Quartic2}) {
    const Cohesion c = model(CohesionKind::VdwPair, ker);
    double sum = cohesion_potential_shape(c, 0.0);  // the self term, as in the density sum
    for (int i = -4; i <= 4; ++i)
      for (int j = -4; j <= 4; ++j)
        for (int k = -4; k <= 4; ++k) {
          const double r = spacing * std::sqrt(double(i * i + j * j + k * k));
          if (r > 0.0) sum += cohesion_potential_shape(c, r);
        }
    EXPECT_NEAR(0.05 * sum / 2.0, -a_eff * 39.2, 0.01 * a_eff * 39.2);
  }
}

TEST(Cohesion, KernelDifferenceHasNoBulkCohesion) {
  // φ = −K(ψ − W): zero integral, so the lattice sum (with self terms) vanishes to the lattice
  // error of the two kernel sums.
  const Cohesion c = model(CohesionKind::KernelDifference);
  const double spacing = std::cbrt(1.0 / 39.2);
  double sum = cohesion_potential_shape(c, 0.0), scale = 0.0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      for (int k = -4; k <= 4; ++k) {
        const double r = spacing * std::sqrt(double(i * i + j * j + k * k));
        if (r > 0.0) sum += cohesion_potential_shape(c, r), scale += std::abs(cohesion_potential_shape(c, r));
      }
  EXPECT_LT(std::abs(sum), 0.01 * scale);
}

TEST(Eos, RepulsiveVanDerWaalsTermIsEq5WithoutItsAttraction) {
  EquationOfState rep;
  rep.kind = EosKind::VanDerWaalsRepulsive;
  EquationOfState full;
  full.rho0 = full.liquid_zero_pressure_density();  // as configure() sets it (39.206)
  for (double rho : {10.0, 30.0, 39.2, 41.0}) {
    const double n = rho / rep.rho_s;
    EXPECT_NEAR(rep.pressure(rho) - rep.p_s * rep.a * n * n,
                rho >= full.rho0 ? full.pressure(rho) : rep.pressure(rho) - rep.p_s * rep.a * n * n, 1e-9)
        << rho;
    EXPECT_GT(rep.pressure(rho), 0.0);
    const double d = 1e-5;
    EXPECT_NEAR(rep.sound_speed2(rho), (rep.pressure(rho + d) - rep.pressure(rho - d)) / (2 * d), 1e-5) << rho;
  }
  // The internal energy integrates P/ρ² both ways from ρ₀ (no cut).
  rep.rho0 = full.rho0;
  EXPECT_LT(rep.internal_energy(30.0), 0.0);
  EXPECT_GT(rep.internal_energy(41.0), 0.0);
}

TEST(Cohesion, VdwPairRefusesAnotherEquationOfStateNamingTheKey) {
  SceneSpec spec{"zero_gravity_droplet",
                 {{"fluid.cohesion", std::string("vdw_pair")},
                  {"fluid.eos", std::string("linear")},
                  {"fluid.number_density", 39.2},  // particle mass 1, where vdw_pair is defined
                  {"stop.end_time", 1.0}}};
  try {
    run_scene(spec);
    FAIL() << "accepted vdw_pair with a linear EOS";
  } catch (const InvalidParameters& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors()[0].key, "fluid.eos");
    EXPECT_NE(e.errors()[0].message.find("van_der_waals"), std::string::npos);
  }
}

TEST(FarAttraction, ForceIsMinusTheGradientOfItsEnergy) {
  // Two particles at distance r in free space: the acceleration of the first equals −dE/dx by
  // central differences of far_attraction_energy, is attractive, and is equal and opposite.
  FarAttraction a;
  a.strength = 0.002;
  a.range = 2.0;
  auto energy_at = [&](double x) {
    Particles p;
    p.add(ParticleKind::Fluid, x, 0.1, 0.0);
    p.add(ParticleKind::Fluid, 0.0, 0.0, 0.0);
    NeighborList main, far;
    rebuild_neighbor_list(p, main, 1, false);
    update_far_list(p, main, far, a, 1);
    return far_attraction_energy(p, far, a);
  };
  for (double x : {0.3, 0.9, 1.5, 1.95}) {
    Particles p;
    p.add(ParticleKind::Fluid, x, 0.1, 0.0);
    p.add(ParticleKind::Fluid, 0.0, 0.0, 0.0);
    p.ax.assign(2, 0.0), p.ay.assign(2, 0.0), p.az.assign(2, 0.0);
    NeighborList main, far;
    rebuild_neighbor_list(p, main, 1, false);
    update_far_list(p, main, far, a, 1);
    add_far_attraction(p, far, a, 1);
    const double d = 1e-6, fd = -(energy_at(x + d) - energy_at(x - d)) / (2 * d);
    EXPECT_NEAR(p.ax[0], fd, 1e-9 + 1e-6 * std::abs(fd)) << "x = " << x;
    EXPECT_LT(p.ax[0], 0.0) << "attractive at x = " << x;
    EXPECT_NEAR(p.ax[0], -p.ax[1], 1e-15) << "momentum";
  }
}

TEST(FarAttraction, ManyBodyRepulsionForceIsMinusTheGradientOfTheTotalEnergy) {
  // A small disordered cluster (5 particles within H of each other, so that ñ differs from
  // particle to particle) with the many-body repulsion on: each particle's acceleration equals
  // −∂E/∂x by central differences of far_attraction_energy (pair attraction plus Σ e(ñ)), which
  // checks the g_i + g_j of the pair force; momentum is conserved. Two n_ref: g of about 0.1-1.1
  // over the five particles (attraction and repulsion of the same order) and a larger g (net
  // repulsive).
  // A third case adds two fixed wall particles that attract (weight 0.4) and count in ñ (w_r = 1):
  // the fluid's forces are still −∇E (walls do not move, so momentum is not conserved there).
  const double pos[5][3] = {{0.0, 0.0, 0.0}, {0.7, 0.1, -0.2}, {-0.4, 0.6, 0.3}, {0.2, -0.5, 0.8}, {1.1, 0.9, 0.4}};
  const double wall[2][3] = {{0.5, -0.6, -0.9}, {-0.3, 0.2, -1.0}};
  for (const double n_ref : {0.45, 0.3, 0.5}) {
    const bool walls = n_ref == 0.5;
    FarAttraction a;
    a.strength = 0.002;
    a.range = 2.0;
    a.repulsion_exponent = 4.0;
    a.repulsion_density = n_ref;
    a.wall_weight = walls ? 0.4 : 0.0;
    a.repulsion_wall_weight = walls ? 1.0 : 0.0;
    auto build = [&](Particles& p, NeighborList& main, NeighborList& far, int moved, int axis, double d) {
      for (int i = 0; i < 5; ++i) {
        double x[3] = {pos[i][0], pos[i][1], pos[i][2]};
        if (i == moved) x[axis] += d;
        p.add(ParticleKind::Fluid, x[0], x[1], x[2]);
      }
      if (walls) {
        for (const auto& w : wall) p.add(ParticleKind::Wall, w[0], w[1], w[2]);
      }
      p.ax.assign(p.size(), 0.0), p.ay.assign(p.size(), 0.0), p.az.assign(p.size(), 0.0);
      rebuild_neighbor_list(p, main, 1, false);
      update_far_list(p, main, far, a, 1);
    };
    Particles p;
    NeighborList main, far;
    build(p, main, far, -1, 0, 0.0);
    add_far_attraction(p, far, a, 1);
    double total[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < 5; ++i) {
      const double acc[3] = {p.ax[static_cast<std::size_t>(i)], p.ay[static_cast<std::size_t>(i)],
                             p.az[static_cast<std::size_t>(i)]};
      for (int axis = 0; axis < 3; ++axis) {
        const double d = 1e-6;
        auto energy = [&](double shift) {
          Particles q;
          NeighborList m, f;
          build(q, m, f, i, axis, shift);
          return far_attraction_energy(q, f, a);
        };
        const double fd = -(energy(d) - energy(-d)) / (2 * d);
        EXPECT_NEAR(acc[axis], fd, 1e-9 + 1e-5 * std::abs(fd))
            << "particle " << i << " axis " << axis << " n_ref " << n_ref;
        total[axis] += acc[axis];
      }
    }
    if (!walls) {
      for (double t : total) EXPECT_NEAR(t, 0.0, 1e-14);
    }
  }
}
