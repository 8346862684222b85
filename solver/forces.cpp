#include "solver/forces.hpp"

#include <algorithm>
#include <cmath>

#include "solver/kernel.hpp"
#include "solver/pair_lanes.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace fracsph::solver {

// Both pair loops share one shape (profiled hot spots; see bench/README.md):
//  - full lists, each particle's sum written by exactly one thread, so the result does not
//    depend on the thread count (no scattered writes, no atomics);
//  - a list is walked kPairLanes entries at a time; entry k always feeds lane (k − begin) mod
//    kPairLanes and the lanes are added in lane order at the end. The chunk loop has a fixed trip
//    count and no branches (lanes past the list end or beyond h are masked by a select), so the
//    compiler vectorises it; and since the entry → lane map depends on nothing but the list,
//    1 thread, 2 threads and a restart add the very same numbers in the same order;
//  - neighbour data comes from the packed copy nl.packed (one cache line per neighbour), loaded
//    by load_neighbours() (pair_lanes.hpp).
namespace {

// The sums of one particle i over its list [b, e). kAxes: the axes on which its pairs may need
// the periodic nearest image (NeighborList::image_axes; on the others nearest_image() would add
// exactly 0, so skipping it changes no bit). Free functions with __restrict parameters: as
// lambdas capturing by reference, GCC lost the no-alias facts and one copy did not vectorise.

// Density pass: rho0 + Σ_j W(r_ij) (lanes added in lane order to rho0), and i's within-h list
// written to within[b, b + kept).
template <unsigned kAxes>
double density_sum(const PackedParticle* __restrict q, const std::uint32_t* __restrict idx, std::uint64_t b,
                   std::uint64_t e, std::uint32_t* __restrict within, const Periodicity& box, std::size_t i,
                   double rho0, std::uint64_t& kept) {
  const double xi = q[i].x, yi = q[i].y, zi = q[i].z;
  double lane[kPairLanes] = {};
  std::uint64_t c = b;  // next free slot of i's within-h list
  std::uint32_t discard = 0;
  for (std::uint64_t k0 = b; k0 < e; k0 += kPairLanes) {
    // Past e: the next list or the padding (valid indices), masked below.
    NeighbourLanes nb;
    load_neighbours<3>(q, idx + k0, nb);
    std::uint32_t jl[kPairLanes];
    int keep[kPairLanes];
#pragma omp simd
    for (int l = 0; l < kPairLanes; ++l) {
      const std::uint64_t k = k0 + static_cast<std::uint64_t>(l);
      const std::uint32_t j = idx[k];
      double dx = xi - nb.f[0][l], dy = yi - nb.f[1][l], dz = zi - nb.f[2][l];
      box.nearest_image_on<kAxes>(dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double w = kernel_w(std::sqrt(std::min(r2, 1.0)));  // W(r ≥ h) = 0 by itself
      lane[l] += k < e ? w : 0.0;
      jl[l] = j;
      keep[l] = (k < e) & (r2 < 1.0);
    }
    // Compaction, branch-free (about 60% are kept: a branch would be mispredicted often).
#if defined(__AVX512F__) && defined(__AVX512VL__)
    // A whole chunk inside i's list: compress in a register and store all 8 (c ≤ k0, so the
    // lanes past the kept ones land inside i's region and are overwritten by later chunks, or
    // read only by masked lanes of the force pass; maskz makes them index 0, a valid particle,
    // as that requires).
    // A compress straight to memory is microcoded on Zen 4 (tried: slower than the loop below).
    if (k0 + kPairLanes <= e) {
      const __m256i zero = _mm256_setzero_si256();
      const __mmask8 mask = _mm256_cmpneq_epi32_mask(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(keep)), zero);
      const __m256i kept_j =
          _mm256_maskz_compress_epi32(mask, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(jl)));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(within + c), kept_j);
      c += static_cast<std::uint64_t>(__builtin_popcount(mask));
      continue;
    }
#endif
    // A dropped entry goes to a dummy so that no store lands past i's region.
    for (int l = 0; l < kPairLanes; ++l) {
      std::uint32_t* dst = keep[l] ? within + c : &discard;
      *dst = jl[l];
      c += static_cast<std::uint64_t>(keep[l]);
    }
  }
  kept = c - b;
  double rho = rho0;
  for (int l = 0; l < kPairLanes; ++l) rho += lane[l];
  return rho;
}

struct PairTerms {
  double s_ff, s_fs;      // eq. (3) strengths; s_ij by the kind of j (i is fluid): fluid occupies
  std::uint32_t n_fluid;  // [0, n_fluid), walls after, so a compare of the index selects s
  double two_mu, eps2;    // Morris's 2μ and ε²
  Cohesion cohesion;      // the shape of eq. (3)
};

// Force pass: Σ_j of eqs. (1)–(3) for fluid particle i over its within-h list [b, e), into f.
template <unsigned kAxes, CohesionKind kCohesion>
void pair_acceleration(const PackedParticle* __restrict q, const std::uint32_t* __restrict idx, std::uint64_t b,
                       std::uint64_t e, const Periodicity& box, std::size_t i, const PairTerms t, double f[3]) {
  const double xi = q[i].x, yi = q[i].y, zi = q[i].z;
  const double vxi = q[i].vx, vyi = q[i].vy, vzi = q[i].vz;
  const double pi_rho2 = q[i].p_rho2;
  const double two_mu_inv_rhoi = t.two_mu * q[i].inv_rho;
  const double s_ff = t.s_ff, s_fs = t.s_fs, eps2 = t.eps2;
  const std::uint32_t nf32 = t.n_fluid;
  double lx[kPairLanes] = {}, ly[kPairLanes] = {}, lz[kPairLanes] = {};
  for (std::uint64_t k0 = b; k0 < e; k0 += kPairLanes) {
    NeighbourLanes nb;
    load_neighbours<8>(q, idx + k0, nb);
#pragma omp simd
    for (int l = 0; l < kPairLanes; ++l) {
      const std::uint64_t k = k0 + static_cast<std::uint64_t>(l);
      const std::uint32_t j = idx[k];
      double dx = xi - nb.f[0][l], dy = yi - nb.f[1][l], dz = zi - nb.f[2][l];
      box.nearest_image_on<kAxes>(dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      const bool in = (k < e) & (r2 < 1.0);
      const double r = std::sqrt(std::min(r2, 1.0));
      const double dw = kernel_dw(r);
      const double s = j < nf32 ? s_ff : s_fs;
      // Eq. (1) pressure (W′ < 0: repulsive) and eq. (3) pairwise force, along e_ij.
      const double radial = central_pair_force<kCohesion>(t.cohesion, pi_rho2, nb.f[6][l], s, r, dw);
      const double inv_r = r > 0.0 ? 1.0 / r : 0.0;
      // Eq. (2) (Morris 1997): m_j 2μ/(ρ_i ρ_j) · r W′/(r² + ε²) · (v*_i − v*_j).
      const double visc = two_mu_inv_rhoi * nb.f[7][l] * r * dw / (r2 + eps2);
      const double fr = in ? radial * inv_r : 0.0, fv = in ? visc : 0.0;
      lx[l] += fr * dx + fv * (vxi - nb.f[3][l]);
      ly[l] += fr * dy + fv * (vyi - nb.f[4][l]);
      lz[l] += fr * dz + fv * (vzi - nb.f[5][l]);
    }
  }
  add_lanes(lx, ly, lz, f);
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
    // Exactly the index's size, which changes only when the lists outgrow its slack.
    nl.within.reserve(nl.index.size());
    nl.within.resize(nl.index.size(), 0u);
  }
  const PackedParticle* __restrict q = nl.packed.data();
  const std::uint32_t* __restrict idx = nl.index.data();
  const std::uint64_t* __restrict off = nl.offsets.data();
  std::uint32_t* __restrict within = nl.within.data();
  std::uint32_t* __restrict within_count = nl.within_count.data();
  const double self = kernel_w(0.0);
  const Periodicity box = nl.box;
  const std::uint8_t* __restrict image_axes = nl.image_axes.data();
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    // Fluid: self-contribution; walls: their precomputed wall–wall sum (which includes self).
    const double rho0 = i < nf ? self : p.rho_wall_base[i];
    std::uint64_t kept = 0;
    const double rho = with_image_axes(image_axes[i], [&](auto axes) {
      return density_sum<axes()>(q, idx, off[i], off[i + 1], within, box, i, rho0, kept);
    });
    within_count[i] = static_cast<std::uint32_t>(kept);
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
  const Periodicity box = nl.box;
  const std::uint8_t* __restrict image_axes = nl.image_axes.data();
  const PairTerms t{m.s_ff, m.s_fs, static_cast<std::uint32_t>(nf), 2.0 * m.viscosity, m.visc_eps2, m.cohesion};
  const CohesionKind kind = m.cohesion.kind;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < nf; ++i) {
    double f[3];
    with_image_axes(image_axes[i], [&](auto axes) {
      const std::uint64_t b = off[i], e = off[i] + cnt[i];
      switch (kind) {
        case CohesionKind::LongRange:  // cohesion in far_attraction.cpp's pass
          pair_acceleration<axes(), CohesionKind::LongRange>(q, idx, b, e, box, i, t, f);
          break;
        case CohesionKind::PairwiseSpline:
          pair_acceleration<axes(), CohesionKind::PairwiseSpline>(q, idx, b, e, box, i, t, f);
          break;
        case CohesionKind::VdwPair: pair_acceleration<axes(), CohesionKind::VdwPair>(q, idx, b, e, box, i, t, f); break;
        case CohesionKind::KernelDifference:
          pair_acceleration<axes(), CohesionKind::KernelDifference>(q, idx, b, e, box, i, t, f);
          break;
        case CohesionKind::DensityDifference:  // its own pass (density_difference.cpp)
          pair_acceleration<axes(), CohesionKind::DensityDifference>(q, idx, b, e, box, i, t, f);
          break;
      }
    });
    p.ax[i] = f[0] + m.gravity[0];
    p.ay[i] = f[1] + m.gravity[1];
    p.az[i] = f[2] + m.gravity[2];
  }
}

}  // namespace fracsph::solver
