#include "solver/forces.hpp"

#include <algorithm>
#include <cmath>

#include "solver/kernel.hpp"

namespace fracsph::solver {

// Both pair loops share one shape (profiled hot spots; see bench/README.md):
//  - full lists, each particle's sum written by exactly one thread, so the result does not
//    depend on the thread count (no scattered writes, no atomics);
//  - a list is walked kPairLanes entries at a time; entry k always feeds lane (k − begin) mod
//    kPairLanes and the lanes are added in lane order at the end. The chunk loop has a fixed trip
//    count and no branches (lanes past the list end or beyond h are masked by a select), so the
//    compiler turns it into SIMD gathers; and since the entry → lane map depends on nothing but
//    the list, 1 thread, 2 threads and a restart add the very same numbers in the same order;
//  - neighbour data comes from the packed copy nl.packed (one cache line per neighbour).
namespace {

void pack_positions(const Particles& p, NeighborList& nl, int threads) {
  const std::size_t n = p.size();
  if (nl.packed.size() != n) nl.packed.resize(n);  // only when the particle count changes
  PackedParticle* __restrict q = nl.packed.data();
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    q[i].x = p.x[i];
    q[i].y = p.y[i];
    q[i].z = p.z[i];
  }
}

}  // namespace

void compute_density(Particles& p, NeighborList& nl, const EquationOfState& eos, int threads) {
  const std::size_t n = p.size(), nf = p.n_fluid();
  pack_positions(p, nl, threads);
  // The within-h list of this pass (see NeighborList::within): same regions as the candidate
  // lists; all its entries are valid particle indices at all times, so masked lanes may read
  // any of them.
  // The index only grows (build_lists_from_reference), so after the first builds this is a
  // no-op; growth zero-fills only the new tail (the re-fill's memset was 5.8% of the profiled
  // benchmark process, set-up included).
  // A new particle count starts afresh, so no stale index ≥ n survives.
  if (nl.within_count.size() != n) {
    nl.within_count.assign(n, 0u);
    nl.within.assign(nl.index.size(), 0u);
  } else if (nl.within.size() < nl.index.size()) {
    nl.within.reserve(nl.index.size());  // exactly: resize alone would double the capacity
    nl.within.resize(nl.index.size(), 0u);
  }
  const PackedParticle* __restrict q = nl.packed.data();
  const std::uint32_t* __restrict idx = nl.index.data();
  const std::uint64_t* __restrict off = nl.offsets.data();
  std::uint32_t* __restrict within = nl.within.data();
  std::uint32_t* __restrict within_count = nl.within_count.data();
  const double self = kernel_w(0.0);
  const Periodicity box = nl.box;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = q[i].x, yi = q[i].y, zi = q[i].z;
    const std::uint64_t b = off[i], e = off[i + 1];
    double lane[kPairLanes] = {};
    std::uint64_t c = b;  // next free slot of i's within-h list
    std::uint32_t discard = 0;
    for (std::uint64_t k0 = b; k0 < e; k0 += kPairLanes) {
      std::uint32_t jl[kPairLanes];
      int keep[kPairLanes];
#pragma omp simd
      for (int l = 0; l < kPairLanes; ++l) {
        const std::uint64_t k = k0 + static_cast<std::uint64_t>(l);
        const std::uint32_t j = idx[k];  // past e: the next list or the padding, masked below
        double dx = xi - q[j].x, dy = yi - q[j].y, dz = zi - q[j].z;
        box.nearest_image(dx, dy, dz);
        const double r2 = dx * dx + dy * dy + dz * dz;
        const double w = kernel_w(std::sqrt(std::min(r2, 1.0)));  // W(r ≥ h) = 0 by itself
        lane[l] += k < e ? w : 0.0;
        jl[l] = j;
        keep[l] = (k < e) & (r2 < 1.0);
      }
      // Compaction, branch-free (about 60% are kept: a branch would be mispredicted often);
      // a dropped entry goes to a dummy so that no store lands past i's region.
      for (int l = 0; l < kPairLanes; ++l) {
        std::uint32_t* dst = keep[l] ? within + c : &discard;
        *dst = jl[l];
        c += static_cast<std::uint64_t>(keep[l]);
      }
    }
    within_count[i] = static_cast<std::uint32_t>(c - b);
    // Fluid: self-contribution; walls: their precomputed wall–wall sum (which includes self).
    double rho = i < nf ? self : p.rho_wall_base[i];
    for (int l = 0; l < kPairLanes; ++l) rho += lane[l];
    p.rho[i] = rho;
    p.p[i] = eos.pressure(rho);
    // Per-particle factors of the force pass, so its pair loop divides as little as possible.
    p.p_rho2[i] = p.p[i] / (rho * rho);
    p.inv_rho[i] = 1.0 / rho;
  }
}

void compute_accelerations(Particles& p, NeighborList& nl, const ForceModel& m, int threads) {
  const std::size_t n = p.size(), nf = p.n_fluid();
  if (nl.packed.size() != n) nl.packed.resize(n);
  {
    PackedParticle* __restrict w = nl.packed.data();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      w[i] = PackedParticle{p.x[i], p.y[i], p.z[i], p.vsx[i], p.vsy[i], p.vsz[i], p.p_rho2[i], p.inv_rho[i]};
  }
  const PackedParticle* __restrict q = nl.packed.data();
  // The density pass's within-h lists: ~60% of the candidates, the same order.
  const std::uint32_t* __restrict idx = nl.within.data();
  const std::uint64_t* __restrict off = nl.offsets.data();
  const std::uint32_t* __restrict cnt = nl.within_count.data();
  // s_ij by the kind of j (i is fluid): fluid occupies [0, nf), walls [nf, n), so a compare of
  // the index selects s without loading the kind.
  const double s_ff = m.s_ff, s_fs = m.s_fs;
  const std::uint32_t nf32 = static_cast<std::uint32_t>(nf);
  const double two_mu = 2.0 * m.viscosity;
  const double eps2 = m.visc_eps2;
  const Periodicity box = nl.box;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < nf; ++i) {
    const double xi = q[i].x, yi = q[i].y, zi = q[i].z;
    const double vxi = q[i].vx, vyi = q[i].vy, vzi = q[i].vz;
    const double pi_rho2 = q[i].p_rho2;
    const double two_mu_inv_rhoi = two_mu * q[i].inv_rho;
    const std::uint64_t b = off[i], e = b + cnt[i];
    double lx[kPairLanes] = {}, ly[kPairLanes] = {}, lz[kPairLanes] = {};
    for (std::uint64_t k0 = b; k0 < e; k0 += kPairLanes) {
#pragma omp simd
      for (int l = 0; l < kPairLanes; ++l) {
        const std::uint64_t k = k0 + static_cast<std::uint64_t>(l);
        const std::uint32_t j = idx[k];
        double dx = xi - q[j].x, dy = yi - q[j].y, dz = zi - q[j].z;
        box.nearest_image(dx, dy, dz);
        const double r2 = dx * dx + dy * dy + dz * dz;
        const bool in = (k < e) & (r2 < 1.0);
        const double r = std::sqrt(std::min(r2, 1.0));
        const double dw = kernel_dw(r);
        const double s = j < nf32 ? s_ff : s_fs;
        // Eq. (1) pressure (W′ < 0: repulsive) and eq. (3) pairwise force, along e_ij.
        const double radial = central_pair_force(pi_rho2, q[j].p_rho2, s, r, dw);
        const double inv_r = r > 0.0 ? 1.0 / r : 0.0;
        // Eq. (2) (Morris 1997): m_j 2μ/(ρ_i ρ_j) · r W′/(r² + ε²) · (v*_i − v*_j).
        const double visc = two_mu_inv_rhoi * q[j].inv_rho * r * dw / (r2 + eps2);
        const double fr = in ? radial * inv_r : 0.0, fv = in ? visc : 0.0;
        lx[l] += fr * dx + fv * (vxi - q[j].vx);
        ly[l] += fr * dy + fv * (vyi - q[j].vy);
        lz[l] += fr * dz + fv * (vzi - q[j].vz);
      }
    }
    double fx = 0.0, fy = 0.0, fz = 0.0;
    for (int l = 0; l < kPairLanes; ++l) {
      fx += lx[l];
      fy += ly[l];
      fz += lz[l];
    }
    p.ax[i] = fx + m.gravity[0];
    p.ay[i] = fy + m.gravity[1];
    p.az[i] = fz + m.gravity[2];
  }
}

}  // namespace fracsph::solver
