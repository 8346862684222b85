#include "solver/forces.hpp"

#include <cmath>

#include "solver/kernel.hpp"

namespace fracsph::solver {

void compute_density(Particles& p, const NeighborList& nl, const EquationOfState& eos, int threads) {
  const std::size_t n = p.size(), nf = p.n_fluid();
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  const std::uint32_t* __restrict idx = nl.index.data();
  const double self = kernel_w(0.0);
  const Periodicity box = nl.box;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    // Fluid: self-contribution; walls: their precomputed wall–wall sum (which includes self).
    double rho = i < nf ? self : p.rho_wall_base[i];
    const double xi = x[i], yi = y[i], zi = z[i];
    for (std::uint64_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = idx[k];
      double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
      box.nearest_image(dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 < 1.0) rho += kernel_w(std::sqrt(r2));
    }
    p.rho[i] = rho;
    p.p[i] = eos.pressure(rho);
    // Per-particle factors of the force pass, so its pair loop divides as little as possible.
    p.p_rho2[i] = p.p[i] / (rho * rho);
    p.inv_rho[i] = 1.0 / rho;
  }
}

void compute_accelerations(Particles& p, const NeighborList& nl, const ForceModel& m, int threads) {
  const std::size_t nf = p.n_fluid();
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  const double* __restrict vx = p.vsx.data();
  const double* __restrict vy = p.vsy.data();
  const double* __restrict vz = p.vsz.data();
  const double* __restrict p_rho2 = p.p_rho2.data();
  const double* __restrict inv_rho = p.inv_rho.data();
  const std::int32_t* __restrict kind = p.kind.data();
  const std::uint32_t* __restrict idx = nl.index.data();
  // s_ij by the kind of j (i is fluid): a table look-up instead of a branch in the hot loop.
  const double s_of_kind[2] = {m.s_ff, m.s_fs};
  const double two_mu = 2.0 * m.viscosity;
  const double eps2 = m.visc_eps2;
  const Periodicity box = nl.box;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < nf; ++i) {
    const double xi = x[i], yi = y[i], zi = z[i];
    const double vxi = vx[i], vyi = vy[i], vzi = vz[i];
    const double pi_rho2 = p_rho2[i];
    const double two_mu_inv_rhoi = two_mu * inv_rho[i];
    double fx = 0.0, fy = 0.0, fz = 0.0;
    for (std::uint64_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = idx[k];
      double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
      box.nearest_image(dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= 1.0) continue;
      const double r = std::sqrt(r2);
      const double dw = kernel_dw(r);
      // Eq. (1) pressure (W′ < 0: repulsive) and eq. (3) pairwise force, along e_ij.
      const double radial = central_pair_force(pi_rho2, p_rho2[j], s_of_kind[kind[j]], r, dw);
      const double inv_r = r > 0.0 ? 1.0 / r : 0.0;
      // Eq. (2) (Morris 1997): m_j 2μ/(ρ_i ρ_j) · r W′/(r² + ε²) · (v*_i − v*_j).
      const double visc = two_mu_inv_rhoi * inv_rho[j] * r * dw / (r2 + eps2);
      fx += radial * dx * inv_r + visc * (vxi - vx[j]);
      fy += radial * dy * inv_r + visc * (vyi - vy[j]);
      fz += radial * dz * inv_r + visc * (vzi - vz[j]);
    }
    p.ax[i] = fx + m.gravity[0];
    p.ay[i] = fy + m.gravity[1];
    p.az[i] = fz + m.gravity[2];
  }
}

}  // namespace fracsph::solver
