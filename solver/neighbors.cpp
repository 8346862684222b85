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
      // Whole cells tile the period; at least 3, so that the 27 cells around a particle are
      // distinct and no neighbour is visited twice through the wrap.
      g.periodic[d] = true;
      g.lo[d] = box.lo[d];
      g.n[d] = static_cast<long>(std::floor(box.length[d] / edge));
      if (g.n[d] < 3)
        throw std::invalid_argument("periodic length " + std::to_string(box.length[d]) +
                                    " is shorter than 3 (h + skin) = " + std::to_string(3 * edge));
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

// Neighbouring cells of c along one axis: c−1, c, c+1, wrapped on a periodic axis.
int axis_cells(const CellGrid& g, int d, long c, long out[3]) {
  int k = 0;
  for (long o = -1; o <= 1; ++o) {
    long v = c + o;
    if (g.periodic[d]) v = (v + g.n[d]) % g.n[d];
    else if (v < 0 || v >= g.n[d]) continue;
    out[k++] = v;
  }
  return k;
}

template <class Visit>
void for_candidates(const Particles& p, const Periodicity& box, const CellGrid& g, const CellRanges& ranges,
                    std::size_t i, double r2max, Visit&& visit) {
  const double xi = p.x_ref[i], yi = p.y_ref[i], zi = p.z_ref[i];
  long cx[3], cy[3], cz[3];
  const int nx = axis_cells(g, 0, g.coord(xi, 0), cx), ny = axis_cells(g, 1, g.coord(yi, 1), cy),
            nz = axis_cells(g, 2, g.coord(zi, 2), cz);
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b)
      for (int c3 = 0; c3 < nz; ++c3) {
        const std::size_t c = static_cast<std::size_t>((cx[a] * g.n[1] + cy[b]) * g.n[2] + cz[c3]);
        for (std::uint32_t k = ranges.start[c]; k < ranges.start[c + 1]; ++k) {
          const std::uint32_t j = ranges.order[k];
          if (j == i) continue;
          double dx = xi - p.x_ref[j], dy = yi - p.y_ref[j], dz = zi - p.z_ref[j];
          box.nearest_image(dx, dy, dz);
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
    double dx = p.x[i] - p.x_ref[i], dy = p.y[i] - p.y_ref[i], dz = p.z[i] - p.z_ref[i];
    nl.box.nearest_image(dx, dy, dz);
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
  const CellGrid g = make_grid(p, nl.box, range);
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
    for_candidates(p, nl.box, g, fluid, i, r2max, count);
    if (i < nf) for_candidates(p, nl.box, g, wall, i, r2max, count);
    counts[i] = c;
  }
  for (std::size_t i = 0; i < n; ++i) nl.offsets[i + 1] = nl.offsets[i] + counts[i];
  nl.index.resize(nl.offsets[n]);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t k = nl.offsets[i];
    auto put = [&](std::uint32_t j) { nl.index[k++] = j; };
    for_candidates(p, nl.box, g, fluid, i, r2max, put);
    if (i < nf) for_candidates(p, nl.box, g, wall, i, r2max, put);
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
