#include "solver/far_attraction.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "solver/cohesion.hpp"
#include "solver/pair_lanes.hpp"

namespace fracsph::solver {

namespace {
// Calls pair(j, dx, dy, dz, r2) for each neighbour j of i in far's list within the range
// (nearest image), in list order.
template <class Pair>
void for_each_far_pair(const Particles& p, const NeighborList& far, double h2, std::size_t i, Pair&& pair) {
  for (std::uint64_t k = far.begin(i); k < far.end(i); ++k) {
    const std::uint32_t j = far.index[k];
    double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
    far.box.nearest_image(dx, dy, dz);
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (r2 < h2) pair(j, dx, dy, dz, r2);
  }
}
}  // namespace

void update_far_list(Particles& p, const NeighborList& main, NeighborList& far, const FarAttraction& a, int threads) {
  if (!a.on() || (far.builds == main.builds && !far.offsets.empty())) return;
  far.box = main.box;
  far.cutoff = a.range;
  far.skin = main.skin;
  build_lists_from_reference(p, far, threads);
  far.builds = main.builds;
}

// The lists exist for these particles (after a restart they are built by restore(); a list of
// another particle count is never walked).
bool far_list_ready(const Particles& p, const NeighborList& far) { return far.offsets.size() == p.size() + 1; }

namespace {
// The sum over i's far list [b, e) of −w_ij K ψ_H′(r) e_ij, in the lane scheme of forces.cpp
// (entry k feeds lane (k − b) mod 8, lanes added in order; past e and beyond H masked by a
// select), so 1 thread, 2 threads and a restart add the same numbers in the same order. With
// kManyBody, fluid pairs carry the factor 1 − g_i − g_j of the many-body repulsion (g in the
// packed records' vx slot).
template <unsigned kAxes, bool kManyBody>
void far_sum(const PackedParticle* __restrict q, const std::uint32_t* __restrict idx, std::uint64_t b, std::uint64_t e,
             const Periodicity& box, std::size_t i, std::uint32_t nf, double inv_h2, double c, double w_wall,
             double w_rep, double f[3]) {
  const double xi = q[i].x, yi = q[i].y, zi = q[i].z, gi = q[i].vx;
  double lx[kPairLanes] = {}, ly[kPairLanes] = {}, lz[kPairLanes] = {};
  for (std::uint64_t k0 = b; k0 < e; k0 += kPairLanes) {
    NeighbourLanes nb;
    load_neighbours<kManyBody ? 4 : 3>(q, idx + k0, nb);
#pragma omp simd
    for (int l = 0; l < kPairLanes; ++l) {
      const std::uint64_t k = k0 + static_cast<std::uint64_t>(l);
      double dx = xi - nb.f[0][l], dy = yi - nb.f[1][l], dz = zi - nb.f[2][l];
      box.nearest_image_on<kAxes>(dx, dy, dz);
      const double t = 1.0 - (dx * dx + dy * dy + dz * dz) * inv_h2;
      double w;
      if constexpr (kManyBody)
        w = idx[k] < nf ? c * (1.0 - gi - nb.f[3][l]) : c * (w_wall - w_rep * gi);
      else
        w = idx[k] < nf ? c : c * w_wall;
      const bool in = (k < e) & (t > 0.0);
      const double fr = in ? -w * t * t : 0.0;  // F/r = −w c t², attractive
      lx[l] += fr * dx;
      ly[l] += fr * dy;
      lz[l] += fr * dz;
    }
  }
  add_lanes(lx, ly, lz, f);
}

// Σ over i's far list [b, e) of (1 − r²/H²)³, fluid neighbours weighted 1 and walls w_rep, in the
// same lane scheme.
template <unsigned kAxes>
double far_density_sum(const PackedParticle* __restrict q, const std::uint32_t* __restrict idx, std::uint64_t b,
                       std::uint64_t e, const Periodicity& box, std::size_t i, std::uint32_t nf, double inv_h2,
                       double w_rep) {
  const double xi = q[i].x, yi = q[i].y, zi = q[i].z;
  double lanes[kPairLanes] = {};
  for (std::uint64_t k0 = b; k0 < e; k0 += kPairLanes) {
    NeighbourLanes nb;
    load_neighbours<3>(q, idx + k0, nb);
#pragma omp simd
    for (int l = 0; l < kPairLanes; ++l) {
      const std::uint64_t k = k0 + static_cast<std::uint64_t>(l);
      double dx = xi - nb.f[0][l], dy = yi - nb.f[1][l], dz = zi - nb.f[2][l];
      box.nearest_image_on<kAxes>(dx, dy, dz);
      const double t = 1.0 - (dx * dx + dy * dy + dz * dz) * inv_h2;
      const bool in = (k < e) & (t > 0.0);
      lanes[l] += in ? (idx[k] < nf ? 1.0 : w_rep) * t * t * t : 0.0;
    }
  }
  double sum = 0.0;
  for (int l = 0; l < kPairLanes; ++l) sum += lanes[l];
  return sum;
}

// ñ_i = ψ_H(0) + Σ_fluid j ψ_H(r_ij) + w_r Σ_wall j ψ_H(r_ij) of every fluid particle.
void smoothed_density(const Particles& p, const NeighborList& far, const FarAttraction& a, int threads,
                      std::vector<double>& out) {
  const std::size_t nf = p.n_fluid();
  out.resize(nf);
  const double inv_h2 = 1.0 / (a.range * a.range), norm = poly6_norm(a.range);
  const PackedParticle* __restrict q = far.packed.data();
  const Periodicity box = far.box;
  const auto nf32 = static_cast<std::uint32_t>(nf);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < nf; ++i)
    with_image_axes(far.image_axes[i], [&](auto axes) {
      out[i] = norm * (1.0 + far_density_sum<axes()>(q, far.index.data(), far.offsets[i], far.offsets[i + 1], box, i,
                                                     nf32, inv_h2, a.repulsion_wall_weight));
    });
}
}  // namespace

void add_far_attraction(Particles& p, NeighborList& far, const FarAttraction& a, int threads) {
  if (!far_list_ready(p, far)) throw std::logic_error("add_far_attraction: the far list was not built");
  const std::size_t nf = p.n_fluid();
  pack_positions(p, far, threads);
  const double inv_h2 = 1.0 / (a.range * a.range);
  // −dφ/dr = w K ψ_H′(r), ψ_H′ = N (−6 r/H²)(1 − r²/H²)².
  const double c = a.strength * poly6_norm(a.range) * 6.0 * inv_h2;
  const PackedParticle* __restrict q = far.packed.data();
  const std::uint32_t* __restrict idx = far.index.data();
  const std::uint64_t* __restrict off = far.offsets.data();
  const std::uint8_t* __restrict image_axes = far.image_axes.data();
  const Periodicity box = far.box;
  const auto nf32 = static_cast<std::uint32_t>(nf);
  const double w_wall = a.wall_weight, w_rep = a.repulsion_wall_weight;
  const bool many = a.many_body();
  if (many) {  // g_i into the records' vx slot (walls: 0, never read)
    smoothed_density(p, far, a, threads, far.smoothed);
    PackedParticle* __restrict w = far.packed.data();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::size_t i = 0; i < p.size(); ++i) w[i].vx = i < nf ? a.repulsion_weight(far.smoothed[i]) : 0.0;
  }
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < nf; ++i) {
    double f[3];
    with_image_axes(image_axes[i], [&](auto axes) {
      if (many)
        far_sum<axes(), true>(q, idx, off[i], off[i + 1], box, i, nf32, inv_h2, c, w_wall, w_rep, f);
      else
        far_sum<axes(), false>(q, idx, off[i], off[i + 1], box, i, nf32, inv_h2, c, w_wall, 0.0, f);
    });
    p.ax[i] += f[0];
    p.ay[i] += f[1];
    p.az[i] += f[2];
  }
}

namespace {
// g_i = e′(ñ_i)/K of every fluid particle for the diagnostics (ñ summed in list order, so not the
// force pass's bits); empty without the many-body repulsion.
std::vector<double> repulsion_weights(const Particles& p, const NeighborList& far, const FarAttraction& a) {
  std::vector<double> g;
  if (!a.many_body()) return g;
  const std::size_t nf = p.n_fluid();
  const double h2 = a.range * a.range, norm = poly6_norm(a.range);
  g.resize(nf);
  for (std::size_t i = 0; i < nf; ++i) {
    double sum = 1.0;
    for_each_far_pair(p, far, h2, i, [&](std::uint32_t j, double, double, double, double r2) {
      const double t = 1.0 - r2 / h2;
      sum += (j < nf ? 1.0 : a.repulsion_wall_weight) * t * t * t;
    });
    g[i] = a.repulsion_weight(norm * sum);
  }
  return g;
}
}  // namespace

double far_attraction_virial(const Particles& p, const NeighborList& far, const FarAttraction& a, const double c[3],
                             double r_virial) {
  if (!a.on() || r_virial <= 0.0 || !far_list_ready(p, far)) return 0.0;
  const std::size_t nf = p.n_fluid();
  const double h2 = a.range * a.range, rv2 = r_virial * r_virial;
  const double k = a.strength * poly6_norm(a.range) * 6.0 / h2;
  // The many-body repulsion's factor 1 − g_i − g_j in a loop of its own: the default one is left
  // exactly as it was, since any change to it changes how the compiler contracts its arithmetic
  // into fused multiply-adds, and so the last bits of the default model's virial pressure.
  const std::vector<double> g = repulsion_weights(p, far, a);
  double sum = 0.0;
  if (!g.empty()) {
    for (std::size_t i = 0; i < nf; ++i)
      for_each_far_pair(p, far, h2, i, [&](std::uint32_t j, double dx, double dy, double dz, double r2) {
        if (j <= i || j >= nf) return;
        const double mx = p.x[i] - 0.5 * dx - c[0], my = p.y[i] - 0.5 * dy - c[1], mz = p.z[i] - 0.5 * dz - c[2];
        if (mx * mx + my * my + mz * mz >= rv2) return;
        const double t = 1.0 - r2 / h2;
        sum += -k * t * t * r2 * (1.0 - g[i] - g[j]);
      });
    return sum / (3.0 * 4.0 / 3.0 * std::numbers::pi * rv2 * r_virial);
  }
  for (std::size_t i = 0; i < nf; ++i)
    for_each_far_pair(p, far, h2, i, [&](std::uint32_t j, double dx, double dy, double dz, double r2) {
      if (j <= i || j >= nf) return;  // each fluid pair once
      const double mx = p.x[i] - 0.5 * dx - c[0], my = p.y[i] - 0.5 * dy - c[1], mz = p.z[i] - 0.5 * dz - c[2];
      if (mx * mx + my * my + mz * mz >= rv2) return;
      const double t = 1.0 - r2 / h2;
      sum += -k * t * t * r2;  // r · f with f = −k r t² (attractive)
    });
  return sum / (3.0 * 4.0 / 3.0 * std::numbers::pi * rv2 * r_virial);
}

double far_attraction_plane_stress(const Particles& p, const NeighborList& far, const FarAttraction& a,
                                   const double c[3], double r_disk, int axis) {
  if (!a.on() || r_disk <= 0.0 || !far_list_ready(p, far)) return 0.0;
  const std::size_t nf = p.n_fluid();
  const double h2 = a.range * a.range, rd2 = r_disk * r_disk;
  const double k = a.strength * poly6_norm(a.range) * 6.0 / h2;
  const std::vector<double> g = repulsion_weights(p, far, a);
  const std::vector<double>* pos[3] = {&p.x, &p.y, &p.z};
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  double sum = 0.0;
  for (std::size_t i = 0; i < nf; ++i) {
    const double ni = (*pos[axis])[i];
    if (ni < c[axis]) continue;  // i on the upper side, j on the lower
    for_each_far_pair(p, far, h2, i, [&](std::uint32_t j, double dx, double dy, double dz, double r2) {
      const double d[3] = {dx, dy, dz};
      if (j >= nf || d[axis] <= 0.0 || ni - d[axis] >= c[axis]) return;
      const double t = (ni - c[axis]) / d[axis];
      const double u = (*pos[a1])[i] - t * d[a1] - c[a1], v = (*pos[a2])[i] - t * d[a2] - c[a2];
      if (u * u + v * v >= rd2) return;
      const double w = 1.0 - r2 / h2;
      // f_ij = −k w² r (1 − g_i − g_j) along e_ij (attractive); its normal component.
      sum += -k * w * w * d[axis] * (g.empty() ? 1.0 : 1.0 - g[i] - g[j]);
    });
  }
  return sum / (std::numbers::pi * rd2);
}

void add_far_attraction_virial_profile(const Particles& p, const NeighborList& far, const FarAttraction& a, int axis,
                                       double lo, double width, std::vector<std::array<double, 3>>& bins) {
  if (!a.on() || !far_list_ready(p, far)) return;
  const std::size_t nf = p.n_fluid();
  const double h2 = a.range * a.range;
  const double k = a.strength * poly6_norm(a.range) * 6.0 / h2;
  const std::vector<double> g = repulsion_weights(p, far, a);
  const std::vector<double>* pos[3] = {&p.x, &p.y, &p.z};
  for (std::size_t i = 0; i < nf; ++i)
    for_each_far_pair(p, far, h2, i, [&](std::uint32_t j, double dx, double dy, double dz, double r2) {
      if (j <= i || j >= nf) return;  // each fluid pair once
      const double d[3] = {dx, dy, dz};
      const double b = std::floor(((*pos[axis])[i] - 0.5 * d[axis] - lo) / width);
      if (!(b >= 0.0 && b < static_cast<double>(bins.size()))) return;  // outside, or NaN
      const double w = 1.0 - r2 / h2;
      // f_ij = −k w² r (1 − g_i − g_j) along e_ij: (r_ij)_a (f_ij)_a = −k w² (1 − g_i − g_j) d_a².
      const double f = -k * w * w * (g.empty() ? 1.0 : 1.0 - g[i] - g[j]);
      std::array<double, 3>& out = bins[static_cast<std::size_t>(b)];
      for (int c = 0; c < 3; ++c) out[c] += f * d[c] * d[c];
    });
}

double far_attraction_energy(const Particles& p, const NeighborList& far, const FarAttraction& a) {
  if (!a.on() || !far_list_ready(p, far)) return 0.0;
  const std::size_t nf = p.n_fluid();
  const double h2 = a.range * a.range, norm = poly6_norm(a.range);
  const bool many_body = a.many_body();
  // One walk of the far list for the attraction's energy and for the ñ_i of the repulsion (the
  // sums of repulsion_weights, term for term in the same order: the same bits, one walk fewer).
  std::vector<double> g(many_body ? nf : 0);
  double e = 0.0;
  for (std::size_t i = 0; i < nf; ++i) {
    double sum = 1.0;
    for_each_far_pair(p, far, h2, i, [&](std::uint32_t j, double, double, double, double r2) {
      const double t = 1.0 - r2 / h2;
      e -= (j < nf ? 0.5 : a.wall_weight) * a.strength * norm * t * t * t;  // fluid pairs are listed twice
      if (many_body) sum += (j < nf ? 1.0 : a.repulsion_wall_weight) * t * t * t;
    });
    if (many_body) g[i] = a.repulsion_weight(norm * sum);
  }
  // The many-body repulsion Σ e(ñ_i), e = (K/2) n_ref/(γ+1) (ñ/n_ref)^(γ+1) = K g ñ/(γ+1).
  for (std::size_t i = 0; i < g.size(); ++i)
    e += a.strength * g[i] * a.repulsion_density * std::pow(2.0 * g[i], 1.0 / a.repulsion_exponent) /
         (a.repulsion_exponent + 1.0);
  return e;
}

}  // namespace fracsph::solver
