#pragma once
// The lane-chunk loader shared by the SIMD pair loops (forces.cpp, far_attraction.cpp): a
// list is walked kPairLanes entries at a time, each chunk's neighbour records transposed to
// field-major lanes. Internal to the solver.
#include <cstdint>

#include "solver/neighbors.hpp"
#include "solver/particles.hpp"

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace fracsph::solver {

// The 8 packed records of a lane-chunk's neighbours, field-major: f[field][lane] (fields in
// PackedParticle order: x, y, z, vx, vy, vz, p_rho2, inv_rho). The arithmetic loops then read
// contiguous lanes instead of gathering. With AVX2 the records are loaded as 256-bit halves and
// transposed 4×4, which replaced 64 scalar loads-and-inserts (GCC does not use vgatherdpd on
// AMD); otherwise plain loads. Both give the same values, so the same sums.
struct NeighbourLanes {
  alignas(64) double f[8][kPairLanes];
};
static_assert(sizeof(PackedParticle) == 8 * sizeof(double) && kPairLanes == 8);

// fields: how many leading fields are needed (3: positions only, 8: all; the AVX2 path fills
// fields in groups of 4).
template <int fields>
inline void load_neighbours(const PackedParticle* __restrict q, const std::uint32_t* __restrict j, NeighbourLanes& out) {
#if defined(__AVX2__)
  // 4×4 transposes of 256-bit halves (the arithmetic loops run on 256-bit vectors: a 512-bit
  // store read back as two 256-bit halves stalls store forwarding).
  const double* base = &q[0].x;
  for (int half = 0; half < 8; half += 4) {      // field groups 0–3 and 4–7
    if (half == 4 && fields <= 4) break;
    for (int g = 0; g < 8; g += 4) {              // lanes 0–3 and 4–7
      __m256d r0 = _mm256_load_pd(base + 8 * static_cast<std::size_t>(j[g + 0]) + half);
      __m256d r1 = _mm256_load_pd(base + 8 * static_cast<std::size_t>(j[g + 1]) + half);
      __m256d r2 = _mm256_load_pd(base + 8 * static_cast<std::size_t>(j[g + 2]) + half);
      __m256d r3 = _mm256_load_pd(base + 8 * static_cast<std::size_t>(j[g + 3]) + half);
      const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);  // f0 f0 f2 f2 / f1 f1 f3 f3
      const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
      _mm256_store_pd(out.f[half + 0] + g, _mm256_permute2f128_pd(t0, t2, 0x20));
      _mm256_store_pd(out.f[half + 1] + g, _mm256_permute2f128_pd(t1, t3, 0x20));
      _mm256_store_pd(out.f[half + 2] + g, _mm256_permute2f128_pd(t0, t2, 0x31));
      _mm256_store_pd(out.f[half + 3] + g, _mm256_permute2f128_pd(t1, t3, 0x31));
    }
  }
#else
  for (int l = 0; l < 8; ++l) {
    const PackedParticle& n = q[j[l]];
    const double v[8] = {n.x, n.y, n.z, n.vx, n.vy, n.vz, n.p_rho2, n.inv_rho};
    for (int f = 0; f < fields; ++f) out.f[f][l] = v[f];
  }
#endif
}

// The lanes of one particle's sums, added in lane order into f (the fixed order that makes the
// sums independent of the thread count).
inline void add_lanes(const double* lx, const double* ly, const double* lz, double f[3]) {
  double fx = 0.0, fy = 0.0, fz = 0.0;
  for (int l = 0; l < kPairLanes; ++l) {
    fx += lx[l];
    fy += ly[l];
    fz += lz[l];
  }
  f[0] = fx;
  f[1] = fy;
  f[2] = fz;
}

// Positions into nl.packed (the fields a positions-only pass reads).
inline void pack_positions(const Particles& p, NeighborList& nl, int threads) {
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

}  // namespace fracsph::solver
