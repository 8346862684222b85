#include "solver/energy.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <vector>

#include "solver/diagnostics.hpp"
#include "solver/integrator.hpp"
#include "solver/kernel.hpp"

namespace fracsph::solver {

namespace {

// φ(r) per unit s on a fine table (the quadrature is too slow per pair); linear interpolation
// is within 1e-7 of the quadrature for 4096 intervals.
constexpr int kPotentialTable = 4096;
std::vector<double> potential_table(const Cohesion& c) {
  std::vector<double> v(kPotentialTable + 1);
  for (int k = 0; k <= kPotentialTable; ++k) v[k] = cohesion_potential_shape(c, kernel_support * k / kPotentialTable);
  return v;
}

double pair_potential(const std::vector<double>& t, double r) {
  const double q = r / kernel_support * kPotentialTable;
  if (!(q < kPotentialTable)) return 0.0;  // beyond the support, or NaN (a position gone bad)
  const int k = static_cast<int>(q);
  const double f = q - k;
  return t[k] * (1.0 - f) + t[k + 1] * f;
}

}  // namespace

EnergyBudget energy_budget(const SimulationState& s) {
  const Particles& p = s.particles;
  const std::size_t nf = p.n_fluid();
  EnergyBudget e;
  e.kinetic = kinetic_energy(p);
  for (std::size_t i = 0; i < nf; ++i) e.internal += s.model.eos.internal_energy(p.rho[i]);  // m = 1
  const std::vector<double> xs = unwrapped_x(p, s.neighbors.box);
  const auto& g = s.model.gravity;
  for (std::size_t i = 0; i < nf; ++i) e.gravity -= g[0] * xs[i] + g[1] * p.y[i] + g[2] * p.z[i];
  // Pairs from the fluid particles' lists: fluid–fluid pairs appear twice (full lists).
  const NeighborList& nl = s.neighbors;
  const double s_of_kind[2] = {s.model.s_ff, s.model.s_fs};
  // The table of the last cohesion model seen (one per run in practice).
  thread_local Cohesion cached{};
  thread_local std::vector<double> table;
  thread_local bool table_zero = false;
  const Cohesion& c = s.model.cohesion;
  if (table.empty() || cached.kind != c.kind || cached.kernel != c.kernel ||
      !std::equal(std::begin(c.c), std::end(c.c), std::begin(cached.c))) {
    table = potential_table(c);
    table_zero = std::all_of(table.begin(), table.end(), [](double v) { return v == 0.0; });
    cached = c;
  }
  // A model without a pair potential on the kernel (long_range, density_difference: their table
  // is all zero): every term would be ±0 (s is finite) and +0 + ±0 = +0, so the sum is +0
  // without walking the list.
  double pair = 0.0;
  for (std::size_t i = 0; i < nf && !table_zero; ++i)
    for (std::uint64_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = nl.index[k];
      double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      nl.box.nearest_image(dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= 1.0) continue;
      pair += (j < nf ? 0.5 : 1.0) * s_of_kind[p.kind[j]] * pair_potential(table, std::sqrt(r2));
    }
  e.pair = pair + far_attraction_energy(p, s.far_neighbors, s.far_attraction) + density_difference_energy(p, s.model);
  e.pair += wall_core_energy(p, nl, s.wall_core);  // 0 unless the wall core acts
  return e;
}

double viscous_power(const SimulationState& s) {
  const Particles& p = s.particles;
  const NeighborList& nl = s.neighbors;
  const std::size_t nf = p.n_fluid();
  const double two_mu = 2.0 * s.model.viscosity, eps2 = s.model.visc_eps2;
  double power = 0.0;
  for (std::size_t i = 0; i < nf; ++i) {
    double ax = 0, ay = 0, az = 0;
    for (std::uint64_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = nl.index[k];
      double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      nl.box.nearest_image(dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= 1.0) continue;
      const double r = std::sqrt(r2);
      // Eq. (2), as in compute_accelerations.
      const double visc = two_mu * p.inv_rho[i] * p.inv_rho[j] * r * kernel_dw(r) / (r2 + eps2);
      ax += visc * (p.vsx[i] - p.vsx[j]);
      ay += visc * (p.vsy[i] - p.vsy[j]);
      az += visc * (p.vsz[i] - p.vsz[j]);
    }
    power += p.vx[i] * ax + p.vy[i] * ay + p.vz[i] * az;
  }
  return power;
}

}  // namespace fracsph::solver
