#include "solver/neighbors.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include <omp.h>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace fracsph::solver {

namespace {

struct CellGrid {
  double lo[3]{};
  double edge[3]{1.0, 1.0, 1.0};
  long n[3]{1, 1, 1};
  bool periodic[3]{false, false, false};
  [[nodiscard]] long coord(double v, int d) const {
    long c = static_cast<long>(std::floor((v - lo[d]) / edge[d]));
    return std::clamp(c, 0L, n[d] - 1);
  }
  [[nodiscard]] long cell(double px, double py, double pz) const {
    return (coord(px, 0) * n[1] + coord(py, 1)) * n[2] + coord(pz, 2);
  }
  [[nodiscard]] long count() const { return n[0] * n[1] * n[2]; }
};

CellGrid make_grid(const Particles& p, const Periodicity& box, double edge) {
  CellGrid g;
  double hi[3];
  for (int d = 0; d < 3; ++d) {
    g.lo[d] = std::numeric_limits<double>::infinity();
    hi[d] = -std::numeric_limits<double>::infinity();
  }
  const std::vector<double>* xs[3] = {&p.x_ref, &p.y_ref, &p.z_ref};
  for (int d = 0; d < 3; ++d)
    for (double v : *xs[d]) {
      g.lo[d] = std::min(g.lo[d], v);
      hi[d] = std::max(hi[d], v);
    }
  long total = 1;
  for (int d = 0; d < 3; ++d) {
    if (!std::isfinite(g.lo[d]) || !std::isfinite(hi[d]))
      throw std::runtime_error("non-finite particle position in neighbour search");
    if (box.periodic[d]) {
      // Whole cells tile the period: at least 3, so that the 27 cells around a particle are
      // distinct and no neighbour is visited twice through the wrap, or else one cell spanning
      // the period (axis_cells lists it once). A period of at least 2 (cutoff + skin) keeps
      // every neighbour within range to one image.
      g.periodic[d] = true;
      g.lo[d] = box.lo[d];
      if (box.length[d] < 2.0 * edge)
        throw std::invalid_argument("periodic length " + std::to_string(box.length[d]) +
                                    " is shorter than 2 (interaction range + skin) = " + std::to_string(2 * edge));
      g.n[d] = std::max(1L, static_cast<long>(std::floor(box.length[d] / edge)));
      if (g.n[d] < 3) g.n[d] = 1;
      g.edge[d] = box.length[d] / static_cast<double>(g.n[d]);
    } else {
      g.edge[d] = edge;
      g.n[d] = std::max(1L, static_cast<long>(std::floor((hi[d] - g.lo[d]) / edge)) + 1);
    }
    total *= g.n[d];
  }
  // A particle far away would make a huge empty grid; the stability guard (domain box) stops
  // such runs before this point, so this is a programming error, not a physics outcome.
  if (total > 64L * static_cast<long>(p.size()) + 4096)
    throw std::runtime_error("neighbour grid too sparse: a particle is far from the others");
  return g;
}

// Particles [first, last) of one kind bucketed by cell (counting sort, stable): the particles
// of cell c are order[start[c]] … order[start[c+1] − 1], in increasing index. Correct for any
// particle order; after a reorder by cell, order is the identity and the lists are local.
struct CellRanges {
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> order;
  std::size_t order_first = 0;  // the kind's first particle index
};

void fill_ranges(const Particles& p, const CellGrid& g, std::size_t first, std::size_t last,
                 CellRanges& r) {
  const std::size_t cells = static_cast<std::size_t>(g.count());
  std::vector<std::size_t> cell_of(last - first);
  r.start.assign(cells + 1, 0);
  r.order_first = first;
  for (std::size_t i = first; i < last; ++i) {
    cell_of[i - first] = static_cast<std::size_t>(g.cell(p.x_ref[i], p.y_ref[i], p.z_ref[i]));
    ++r.start[cell_of[i - first] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) r.start[c + 1] += r.start[c];
  r.order.resize(last - first);
  std::vector<std::uint32_t> fill(r.start.begin(), r.start.end() - 1);
  for (std::size_t i = first; i < last; ++i) r.order[fill[cell_of[i - first]]++] = static_cast<std::uint32_t>(i);
}

// Permutation that sorts [first, last) by cell, stable (ties keep their current order): the
// counting sort of fill_ranges (O(N), where a comparison sort was the larger part of a rebuild).
void sort_by_cell(const Particles& p, const CellGrid& g, std::size_t first, std::size_t last,
                  std::vector<std::uint32_t>& perm) {
  CellRanges r;
  fill_ranges(p, g, first, last, r);
  std::copy(r.order.begin(), r.order.end(), perm.begin() + static_cast<std::ptrdiff_t>(first));
}

// Neighbouring cells of c along one axis: c−1, c, c+1, wrapped on a periodic axis (a periodic
// axis of one cell: that cell once).
int axis_cells(const CellGrid& g, int d, long c, long out[3]) {
  if (g.periodic[d] && g.n[d] == 1) {
    out[0] = 0;
    return 1;
  }
  int k = 0;
  for (long o = -1; o <= 1; ++o) {
    long v = c + o;
    if (g.periodic[d]) v = (v + g.n[d]) % g.n[d];
    else if (v < 0 || v >= g.n[d]) continue;
    out[k++] = v;
  }
  return k;
}

// Positions of one kind in cell order (x[k] = x_ref[order[k]]), so that a cell's candidates are
// contiguous and their distance check vectorises; padded by kCandidateBlock entries (copies of
// the last one) so that a block may read past a range's end.
inline constexpr std::uint32_t kCandidateBlock = 16;

struct CellPositions {
  std::vector<double> x, y, z;
  std::vector<std::uint32_t> index;  // order, padded like the positions
  std::vector<std::uint64_t> slot;   // slot[i − first] = k with order[k] = i (to skip i itself)
};

void fill_positions(const Particles& p, const CellRanges& r, CellPositions& c, int threads) {
  const std::size_t m = r.order.size(), padded = m + kCandidateBlock;
  c.x.resize(padded);
  c.y.resize(padded);
  c.z.resize(padded);
  c.index.resize(padded);
  c.slot.resize(m);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t k = 0; k < m; ++k) c.slot[r.order[k] - r.order_first] = k;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t k = 0; k < padded; ++k) {
    const std::uint32_t j = m == 0 ? 0u : r.order[std::min(k, m - 1)];
    c.index[k] = j;
    c.x[k] = m == 0 ? 0.0 : p.x_ref[j];
    c.y[k] = m == 0 ? 0.0 : p.y_ref[j];
    c.z[k] = m == 0 ? 0.0 : p.z_ref[j];
  }
}

// Appends to out[c…] the candidates j ≠ i of the 27 cells around i that lie within r2max, in the
// fixed order cell by cell, then by position in the cell; returns the new count. Each cell's
// range goes kCandidateBlock at a time: the distance check is a branch-free SIMD loop (it was
// scalar, with the kept/dropped decision on a data-dependent store, 17% of the whole-step
// profile), then the kept indices are compacted (AVX-512: one compress per block). Needs
// kCandidateBlock spare entries after the longest possible list in out.
template <unsigned kAxes>
std::size_t list_candidates(const Periodicity& box, const CellGrid& g, const CellRanges& ranges,
                            const CellPositions& cp, double xi, double yi, double zi, std::uint64_t self,
                            double r2max, std::uint32_t* __restrict out, std::size_t c) {
  long cx[3], cy[3], cz[3];
  const int nx = axis_cells(g, 0, g.coord(xi, 0), cx), ny = axis_cells(g, 1, g.coord(yi, 1), cy),
            nz = axis_cells(g, 2, g.coord(zi, 2), cz);
  const double* __restrict px = cp.x.data();
  const double* __restrict py = cp.y.data();
  const double* __restrict pz = cp.z.data();
  const std::uint32_t* __restrict pj = cp.index.data();
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b)
      for (int c3 = 0; c3 < nz; ++c3) {
        const std::size_t cell = static_cast<std::size_t>((cx[a] * g.n[1] + cy[b]) * g.n[2] + cz[c3]);
        const std::uint32_t k1 = ranges.start[cell + 1];
        for (std::uint32_t k0 = ranges.start[cell]; k0 < k1; k0 += kCandidateBlock) {
          // 64-bit flags and indices only: the vector loop then runs at the width of the doubles
          // (with 8-bit flags GCC chose 2-lane vectors).
          alignas(64) std::int64_t keep[kCandidateBlock];
#pragma omp simd
          for (std::uint64_t l = 0; l < kCandidateBlock; ++l) {
            const std::uint64_t k = k0 + l;  // past k1: the padding, dropped below
            double dx = xi - px[k], dy = yi - py[k], dz = zi - pz[k];
            box.nearest_image_on<kAxes>(dx, dy, dz);
            keep[l] = static_cast<std::int64_t>((dx * dx + dy * dy + dz * dz < r2max) & (k != self) & (k < k1));
          }
#if defined(__AVX512F__)
          const __m512i zero = _mm512_setzero_si512();
          const auto mask = static_cast<__mmask16>(
              _mm512_cmpneq_epi64_mask(_mm512_load_si512(keep), zero) |
              (static_cast<unsigned>(_mm512_cmpneq_epi64_mask(_mm512_load_si512(keep + 8), zero)) << 8));
          // Compress in a register, then one plain store (a compress straight to memory is
          // microcoded and slow on AMD Zen 4); the lanes past the kept ones are overwritten later.
          const __m512i kept = _mm512_maskz_compress_epi32(mask, _mm512_loadu_si512(pj + k0));
          _mm512_storeu_si512(out + c, kept);
          c += static_cast<std::size_t>(__builtin_popcount(mask));
#else
          for (std::uint32_t l = 0; l < kCandidateBlock; ++l) {
            out[c] = pj[k0 + l];
            c += static_cast<std::size_t>(keep[l]);
          }
#endif
        }
      }
  return c;
}

// NeighborList::image_axes from x_ref, at cutoff + 2 skin: the distance its argument starts from
// (it also means the box is at least 2 (cutoff + 2 skin) long on an axis where a bit can be
// clear). The argument needs every reference position inside the box on a periodic axis (the
// integrator wraps them; a scene must build them so): checked here, to rounding.
void set_image_axes(const Particles& p, NeighborList& nl, int threads) {
  const std::size_t n = p.size();
  nl.image_axes.resize(n);
  const double margin = (nl.cutoff + nl.skin) + nl.skin;  // the list range plus one skin
  const std::vector<double>* xs[3] = {&p.x_ref, &p.y_ref, &p.z_ref};
  int outside = 0;  // bit d: some particle lies outside the box along axis d
#pragma omp parallel for num_threads(threads) schedule(static) reduction(| : outside)
  for (std::size_t i = 0; i < n; ++i) {
    unsigned axes = 0;
    for (int d = 0; d < 3; ++d) {
      const double v = (*xs[d])[i] - nl.box.lo[d], len = nl.box.length[d], tol = 1e-9 * len;
      const bool periodic = nl.box.periodic[d];
      axes |= static_cast<unsigned>(periodic && (v < margin || v > len - margin)) << d;
      outside |= static_cast<int>(periodic && (v < -tol || v > len + tol)) << d;
    }
    nl.image_axes[i] = static_cast<std::uint8_t>(axes);
  }
  if (outside == 0) return;
  const char* names[3] = {"x", "y", "z"};
  std::string along;
  for (int d = 0; d < 3; ++d)
    if ((outside >> d) & 1) along += std::string(along.empty() ? "" : ", ") + names[d];
  throw std::invalid_argument("neighbour lists: a particle lies outside the periodic box along " + along +
                              " (the scene placed it there; positions must lie in [lo, lo + length))");
}

}  // namespace

bool neighbor_list_stale(const Particles& p, const NeighborList& nl, int threads, bool walls_move) {
  if (nl.offsets.size() != p.size() + 1) return true;
  const double lim2 = 0.25 * nl.skin * nl.skin;
  const std::size_t nf = p.n_fluid();
  // Every step: parallel, and without an early exit so the loop vectorises (the answer, an
  // "any", does not depend on the order).
  int stale = 0;
#pragma omp parallel for num_threads(threads) schedule(static) reduction(| : stale)
  for (std::size_t i = 0; i < nf; ++i) {
    double dx = p.x[i] - p.x_ref[i], dy = p.y[i] - p.y_ref[i], dz = p.z[i] - p.z_ref[i];
    nl.box.nearest_image(dx, dy, dz);
    stale |= dx * dx + dy * dy + dz * dz > lim2;
  }
  if (walls_move) {
    const std::size_t n = p.size();
#pragma omp parallel for num_threads(threads) schedule(static) reduction(| : stale)
    for (std::size_t i = nf; i < n; ++i) {
      double dx = p.x[i] - p.x_ref[i], dy = p.y[i] - p.y_ref[i], dz = p.z[i] - p.z_ref[i];
      nl.box.nearest_image(dx, dy, dz);
      stale |= dx * dx + dy * dy + dz * dz > lim2;
    }
  }
  return stale != 0;
}

void build_lists_from_reference(Particles& p, NeighborList& nl, int threads) {
  const std::size_t n = p.size(), nf = p.n_fluid();
  const double range = nl.cutoff + nl.skin;
  const double r2max = range * range;
  nl.offsets.assign(n + 1, 0);
  set_image_axes(p, nl, threads);
  if (n == 0) {
    nl.index.assign(kPairLanes, 0u);
    return;
  }
  const CellGrid g = make_grid(p, nl.box, range);
  CellRanges fluid, wall;
  fill_ranges(p, g, 0, nf, fluid);
  fill_ranges(p, g, nf, n, wall);
  CellPositions fluid_pos, wall_pos;
  fill_positions(p, fluid, fluid_pos, threads);
  fill_positions(p, wall, wall_pos, threads);
  // One distance pass (there were two: count, then fill), parallel: each thread lists its
  // static block of particles into its own buffer, then copies it into place. Each particle's list is in the fixed order cell by
  // cell, index by index, so the result does not depend on the thread count.
  NeighborList::BuildScratch& sc = nl.scratch;
  sc.counts.resize(n);
  if (sc.per_thread.size() < static_cast<std::size_t>(threads)) sc.per_thread.resize(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
  {
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num()), nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t lo = n * t / nt, hi = n * (t + 1) / nt;
    // Thread 0's block starts at offset 0: it writes straight into the index (so one thread
    // needs no second copy of the lists); the others copy theirs in place after the scan.
    std::vector<std::uint32_t>& buf = t == 0 ? nl.index : sc.per_thread[t];
    std::size_t used = 0;
    for (std::size_t i = lo; i < hi; ++i) {
      // Room for any list (at most n entries) before writing one, so the store below needs no
      // check; the buffer keeps its size from build to build. A buffer too small (the first
      // build) grows to this thread's total extrapolated from its fluid lists so far (growing by
      // the slack alone copied it ~50 times: memmove was 16% of a benchmark process). Fluid
      // only: the walls come after it and list only fluid, most of them nothing.
      if (buf.size() < used + n + kCandidateBlock) {
        const double fluid_done = static_cast<double>(i - lo);
        const double fluid_in_block = static_cast<double>(std::clamp(nf, lo, hi) - lo);
        const auto expected = static_cast<std::size_t>(
            i < nf && fluid_done > 0 ? static_cast<double>(used) * fluid_in_block / fluid_done : 0.0);
        grow_with_slack(buf, std::max(used, expected) + n + kCandidateBlock);
      }
      std::uint32_t* out = buf.data() + used;
      const double xi = p.x_ref[i], yi = p.y_ref[i], zi = p.z_ref[i];
      // i's own slot among its kind (the other kind's lists cannot hold i: ~0 matches no slot).
      const std::uint64_t self_fluid = i < nf ? fluid_pos.slot[i] : ~std::uint64_t{0};
      const std::uint64_t self_wall = i < nf ? ~std::uint64_t{0} : wall_pos.slot[i - nf];
      // Far from the faces of a periodic axis (its bit of image_axes[i] clear), every candidate
      // within range has its plain difference on that axis as the nearest image, and every
      // other one is at least as far in plain terms, so skipping the image keeps the same entries.
      auto list = [&](const CellRanges& r, const CellPositions& cp, std::uint64_t self, std::size_t c0) {
        return with_image_axes(nl.image_axes[i], [&](auto axes) {
          return list_candidates<axes()>(nl.box, g, r, cp, xi, yi, zi, self, r2max, out, c0);
        });
      };
      std::size_t c = list(fluid, fluid_pos, self_fluid, 0);
      if (i < nf) c = list(wall, wall_pos, self_wall, c);
      sc.counts[i] = static_cast<std::uint32_t>(c);
      used += c;
    }
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i) nl.offsets[i + 1] = nl.offsets[i] + sc.counts[i];
      // Padding: a lane-chunk may read up to kPairLanes − 1 entries past the last list; index 0
      // is a valid particle, and the pair loops mask such lanes out.
      // The index never shrinks (thread 0 grows it as its buffer; shrinking would make the next
      // build zero-fill the regrown part): entries past the padding are stale and never read.
      const std::size_t used_size = nl.offsets[n] + kPairLanes;
      // With slack: with 2 threads, thread 0's buffer holds only its half, so an exact fit
      // would change the size at every build (and with it the within-h lists', forces.cpp).
      grow_with_slack(nl.index, used_size);
      std::fill(nl.index.begin() + static_cast<std::ptrdiff_t>(nl.offsets[n]),
                nl.index.begin() + static_cast<std::ptrdiff_t>(used_size), 0u);
    }  // implicit barrier
    if (t > 0 && lo < hi) std::copy(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(used), nl.index.begin() + static_cast<std::ptrdiff_t>(nl.offsets[lo]));
  }
}

void rebuild_neighbor_list(Particles& p, NeighborList& nl, int threads, bool reorder) {
  const std::size_t n = p.size(), nf = p.n_fluid();
  p.x_ref = p.x;
  p.y_ref = p.y;
  p.z_ref = p.z;
  if (reorder && n > 0) {
    const CellGrid g = make_grid(p, nl.box, nl.cutoff + nl.skin);
    std::vector<std::uint32_t> perm(n);
    sort_by_cell(p, g, 0, nf, perm);
    sort_by_cell(p, g, nf, n, perm);
    p.permute(perm);
  }
  build_lists_from_reference(p, nl, threads);
  ++nl.builds;
}

std::vector<std::uint32_t> brute_force_neighbors(const Particles& p, const Periodicity& box, std::size_t i,
                                                 double r) {
  std::vector<std::uint32_t> out;
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (j == i) continue;
    double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
    box.nearest_image(dx, dy, dz);
    if (dx * dx + dy * dy + dz * dz < r * r) out.push_back(static_cast<std::uint32_t>(j));
  }
  return out;
}

}  // namespace fracsph::solver
