#include "solver/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/kernel.hpp"

namespace fracsph::solver {

std::array<double, 3> fluid_centre_of_mass(const Particles& p) {
  std::array<double, 3> c{0.0, 0.0, 0.0};
  const std::size_t nf = p.n_fluid();
  if (nf == 0) return c;
  for (std::size_t i = 0; i < nf; ++i) {
    c[0] += p.x[i];
    c[1] += p.y[i];
    c[2] += p.z[i];
  }
  for (double& v : c) v /= static_cast<double>(nf);
  return c;
}

DropSize drop_size(const Particles& p, const std::array<double, 3>& c) {
  DropSize out;
  const std::size_t nf = p.n_fluid();
  if (nf == 0) return out;
  double rg2 = 0.0;
  for (std::size_t i = 0; i < nf; ++i) {
    const double dx = p.x[i] - c[0], dy = p.y[i] - c[1], dz = p.z[i] - c[2];
    rg2 += dx * dx + dy * dy + dz * dz;
  }
  out.gyration_radius = std::sqrt(rg2 / static_cast<double>(nf));
  double radius = std::sqrt(5.0 / 3.0) * out.gyration_radius;
  for (int iter = 0; iter < 4; ++iter) {
    const double inner = radius - kernel_support;
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < nf; ++i) {
      const double dx = p.x[i] - c[0], dy = p.y[i] - c[1], dz = p.z[i] - c[2];
      if (dx * dx + dy * dy + dz * dz < inner * inner) {
        sum += p.rho[i];
        ++count;
      }
    }
    if (count == 0) break;  // a drop smaller than 1 h has no interior: keep the R_g estimate
    out.interior_density = sum / static_cast<double>(count);
    out.interior_count = count;
    radius = std::cbrt(3.0 * static_cast<double>(nf) / (4.0 * std::numbers::pi * out.interior_density));
  }
  out.radius = radius;
  return out;
}

double virial_pressure(const Particles& p, const NeighborList& nl, const ForceModel& m,
                       const std::array<double, 3>& c, double r_virial) {
  if (r_virial <= 0.0) return 0.0;
  const std::size_t nf = p.n_fluid();
  const double rv2 = r_virial * r_virial;
  double sum = 0.0;
  for (std::size_t i = 0; i < nf; ++i) {
    const double pi_rho2 = p.p[i] / (p.rho[i] * p.rho[i]);
    for (std::uint64_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = nl.index[k];
      if (j <= i || j >= nf) continue;  // each fluid pair once
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= 1.0) continue;
      const double mx = 0.5 * (p.x[i] + p.x[j]) - c[0], my = 0.5 * (p.y[i] + p.y[j]) - c[1],
                   mz = 0.5 * (p.z[i] + p.z[j]) - c[2];
      if (mx * mx + my * my + mz * mz >= rv2) continue;
      const double r = std::sqrt(r2);
      // r_ij · f_ij with f_ij along e_ij (m = 1): pressure part of eq. (1) and eq. (3).
      const double f = -(pi_rho2 + p.p[j] / (p.rho[j] * p.rho[j])) * kernel_dw(r) + m.s_ff * pairwise_force_shape(r);
      sum += r * f;
    }
  }
  const double volume = 4.0 / 3.0 * std::numbers::pi * r_virial * r_virial * r_virial;
  return sum / (3.0 * volume);
}

DensityRange fluid_density_range(const Particles& p) {
  DensityRange r;
  if (p.n_fluid() == 0) return r;
  r.min = r.max = p.rho[0];
  for (std::size_t i = 1; i < p.n_fluid(); ++i) {
    r.min = std::min(r.min, p.rho[i]);
    r.max = std::max(r.max, p.rho[i]);
  }
  return r;
}

}  // namespace fracsph::solver
