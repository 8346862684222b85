#include "solver/neighbors.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace fracsph::solver {

namespace {

struct CellGrid {
  double lo[3]{};
  double edge = 1.0;
  long n[3]{1, 1, 1};
  [[nodiscard]] long coord(double v, int d) const {
    long c = static_cast<long>(std::floor((v - lo[d]) / edge));
    return std::clamp(c, 0L, n[d] - 1);
  }
  [[nodiscard]] long cell(double px, double py, double pz) const {
    return (coord(px, 0) * n[1] + coord(py, 1)) * n[2] + coord(pz, 2);
  }
  [[nodiscard]] long count() const { return n[0] * n[1] * n[2]; }
};

CellGrid make_grid(const Particles& p, double edge) {
  CellGrid g;
  g.edge = edge;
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
    g.n[d] = std::max(1L, static_cast<long>(std::floor((hi[d] - g.lo[d]) / edge)) + 1);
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
};

void fill_ranges(const Particles& p, const CellGrid& g, std::size_t first, std::size_t last,
                 CellRanges& r) {
  const std::size_t cells = static_cast<std::size_t>(g.count());
  std::vector<std::size_t> cell_of(last - first);
  r.start.assign(cells + 1, 0);
  for (std::size_t i = first; i < last; ++i) {
    cell_of[i - first] = static_cast<std::size_t>(g.cell(p.x_ref[i], p.y_ref[i], p.z_ref[i]));
    ++r.start[cell_of[i - first] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) r.start[c + 1] += r.start[c];
  r.order.resize(last - first);
  std::vector<std::uint32_t> fill(r.start.begin(), r.start.end() - 1);
  for (std::size_t i = first; i < last; ++i) r.order[fill[cell_of[i - first]]++] = static_cast<std::uint32_t>(i);
}

// Permutation that sorts [first, last) by cell, stable (ties keep their current order).
void sort_by_cell(const Particles& p, const CellGrid& g, std::size_t first, std::size_t last,
                  std::vector<std::uint32_t>& perm) {
  std::vector<long> cell(last - first);
  for (std::size_t i = first; i < last; ++i) cell[i - first] = g.cell(p.x_ref[i], p.y_ref[i], p.z_ref[i]);
  std::vector<std::uint32_t> order(last - first);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return cell[a] < cell[b]; });
  for (std::size_t k = 0; k < order.size(); ++k) perm[first + k] = static_cast<std::uint32_t>(first + order[k]);
}

template <class Visit>
void for_candidates(const Particles& p, const CellGrid& g, const CellRanges& ranges, std::size_t i,
                    double r2max, Visit&& visit) {
  const double xi = p.x_ref[i], yi = p.y_ref[i], zi = p.z_ref[i];
  const long cx = g.coord(xi, 0), cy = g.coord(yi, 1), cz = g.coord(zi, 2);
  for (long ix = std::max(0L, cx - 1); ix <= std::min(g.n[0] - 1, cx + 1); ++ix)
    for (long iy = std::max(0L, cy - 1); iy <= std::min(g.n[1] - 1, cy + 1); ++iy)
      for (long iz = std::max(0L, cz - 1); iz <= std::min(g.n[2] - 1, cz + 1); ++iz) {
        const std::size_t c = static_cast<std::size_t>((ix * g.n[1] + iy) * g.n[2] + iz);
        for (std::uint32_t k = ranges.start[c]; k < ranges.start[c + 1]; ++k) {
          const std::uint32_t j = ranges.order[k];
          if (j == i) continue;
          const double dx = xi - p.x_ref[j], dy = yi - p.y_ref[j], dz = zi - p.z_ref[j];
          if (dx * dx + dy * dy + dz * dz < r2max) visit(j);
        }
      }
}

}  // namespace

bool neighbor_list_stale(const Particles& p, const NeighborList& nl) {
  if (nl.offsets.size() != p.size() + 1) return true;
  const double lim2 = 0.25 * nl.skin * nl.skin;
  const std::size_t nf = p.n_fluid();
  for (std::size_t i = 0; i < nf; ++i) {
    const double dx = p.x[i] - p.x_ref[i], dy = p.y[i] - p.y_ref[i], dz = p.z[i] - p.z_ref[i];
    if (dx * dx + dy * dy + dz * dz > lim2) return true;
  }
  return false;
}

void build_lists_from_reference(Particles& p, NeighborList& nl, int threads) {
  const std::size_t n = p.size(), nf = p.n_fluid();
  const double range = nl.cutoff + nl.skin;
  const double r2max = range * range;
  nl.offsets.assign(n + 1, 0);
  if (n == 0) {
    nl.index.clear();
    return;
  }
  const CellGrid g = make_grid(p, range);
  CellRanges fluid, wall;
  fill_ranges(p, g, 0, nf, fluid);
  fill_ranges(p, g, nf, n, wall);
  // Two passes (count, then fill) keep the build parallel and its result independent of the
  // thread count: each particle's list is in the fixed order cell by cell, index by index.
  std::vector<std::uint32_t> counts(n, 0);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t c = 0;
    auto count = [&c](std::uint32_t) { ++c; };
    for_candidates(p, g, fluid, i, r2max, count);
    if (i < nf) for_candidates(p, g, wall, i, r2max, count);
    counts[i] = c;
  }
  for (std::size_t i = 0; i < n; ++i) nl.offsets[i + 1] = nl.offsets[i] + counts[i];
  nl.index.resize(nl.offsets[n]);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t k = nl.offsets[i];
    auto put = [&](std::uint32_t j) { nl.index[k++] = j; };
    for_candidates(p, g, fluid, i, r2max, put);
    if (i < nf) for_candidates(p, g, wall, i, r2max, put);
  }
}

void rebuild_neighbor_list(Particles& p, NeighborList& nl, int threads, bool reorder) {
  const std::size_t n = p.size(), nf = p.n_fluid();
  p.x_ref = p.x;
  p.y_ref = p.y;
  p.z_ref = p.z;
  if (reorder && n > 0) {
    const CellGrid g = make_grid(p, nl.cutoff + nl.skin);
    std::vector<std::uint32_t> perm(n);
    sort_by_cell(p, g, 0, nf, perm);
    sort_by_cell(p, g, nf, n, perm);
    p.permute(perm);
  }
  build_lists_from_reference(p, nl, threads);
  ++nl.builds;
}

std::vector<std::uint32_t> brute_force_neighbors(const Particles& p, std::size_t i, double r) {
  std::vector<std::uint32_t> out;
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (j == i) continue;
    const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
    if (dx * dx + dy * dy + dz * dz < r * r) out.push_back(static_cast<std::uint32_t>(j));
  }
  return out;
}

}  // namespace fracsph::solver
