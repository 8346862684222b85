#include "solver/nonaffine.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/kernel.hpp"

namespace fracsph::solver {

namespace {
// v reduced to the nearest image on a periodic axis (any number of periods away).
double nearest(const Periodicity& box, int d, double v) {
  return box.periodic[d] ? v - box.length[d] * std::round(v / box.length[d]) : v;
}
// A coordinate back into [lo, lo + length) on a periodic axis, from any distance.
double into_box(const Periodicity& box, int d, double v) {
  if (!box.periodic[d]) return v;
  const double w = v - box.length[d] * std::floor((v - box.lo[d]) / box.length[d]);
  return w >= box.lo[d] + box.length[d] ? w - box.length[d] : w;
}
}  // namespace

NonAffineResult falk_langer_d2min(const std::vector<double>& x0, const std::vector<double>& y0,
                                  const std::vector<double>& z0, const std::vector<double>& ux,
                                  const std::vector<double>& uy, const std::vector<double>& uz, const Periodicity& box,
                                  double cutoff, double spacing, int threads) {
  const std::size_t n = x0.size();
  if (y0.size() != n || z0.size() != n || ux.size() != n || uy.size() != n || uz.size() != n)
    throw std::invalid_argument("falk_langer_d2min: arrays of different lengths");
  NonAffineResult out;
  if (n == 0) return out;
  // The neighbours at the reference: the solver's own list build (cell grid, nearest image) on a
  // copy at the reference positions, in the box, with no skin; filtered to r < cutoff below.
  Particles ref;
  for (std::size_t i = 0; i < n; ++i)
    ref.add(ParticleKind::Fluid, into_box(box, 0, x0[i]), into_box(box, 1, y0[i]), into_box(box, 2, z0[i]));
  NeighborList nl;
  nl.box = box;
  nl.cutoff = cutoff;
  nl.skin = 0.0;
  rebuild_neighbor_list(ref, nl, threads, /*reorder=*/false);

  const double c2 = cutoff * cutoff, inv_d2 = 1.0 / (spacing * spacing);
  std::vector<double> d2(n, 0.0);
  std::vector<std::uint32_t> count(n, 0u);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double y[3][3] = {}, x[3][3] = {};
    std::uint32_t m = 0;
    auto each = [&](auto&& pair) {
      for (auto k = nl.begin(i); k < nl.end(i); ++k) {
        const std::uint32_t j = nl.index[k];
        const double r0[3] = {nearest(box, 0, x0[j] - x0[i]), nearest(box, 1, y0[j] - y0[i]),
                              nearest(box, 2, z0[j] - z0[i])};
        if (r0[0] * r0[0] + r0[1] * r0[1] + r0[2] * r0[2] >= c2) continue;
        const double r1[3] = {r0[0] + (ux[j] - ux[i]), r0[1] + (uy[j] - uy[i]), r0[2] + (uz[j] - uz[i])};
        pair(r0, r1);
      }
    };
    each([&](const double* r0, const double* r1) {
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          y[a][b] += r0[a] * r0[b];
          x[a][b] += r1[a] * r0[b];
        }
      ++m;
    });
    if (m < 4) continue;
    // Y⁻¹ by the adjugate; a (near-)singular Y (a planar or linear neighbourhood) is skipped.
    const double cof[3][3] = {{y[1][1] * y[2][2] - y[1][2] * y[2][1], y[0][2] * y[2][1] - y[0][1] * y[2][2],
                               y[0][1] * y[1][2] - y[0][2] * y[1][1]},
                              {y[1][2] * y[2][0] - y[1][0] * y[2][2], y[0][0] * y[2][2] - y[0][2] * y[2][0],
                               y[0][2] * y[1][0] - y[0][0] * y[1][2]},
                              {y[1][0] * y[2][1] - y[1][1] * y[2][0], y[0][1] * y[2][0] - y[0][0] * y[2][1],
                               y[0][0] * y[1][1] - y[0][1] * y[1][0]}};
    const double det = y[0][0] * cof[0][0] + y[0][1] * cof[1][0] + y[0][2] * cof[2][0];
    const double tr = (y[0][0] + y[1][1] + y[2][2]) / 3.0;
    if (!(det > 1e-6 * tr * tr * tr)) continue;
    double j_map[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        double v = 0.0;
        for (int c = 0; c < 3; ++c) v += x[a][c] * cof[c][b];
        j_map[a][b] = v / det;
      }
    double sum = 0.0;
    each([&](const double* r0, const double* r1) {
      for (int a = 0; a < 3; ++a) {
        const double e = r1[a] - (j_map[a][0] * r0[0] + j_map[a][1] * r0[1] + j_map[a][2] * r0[2]);
        sum += e * e;
      }
    });
    d2[i] = sum / (2.0 * m) * inv_d2;
    count[i] = m;
  }
  double sum = 0.0, neighbours = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (count[i] == 0) continue;
    sum += d2[i];
    neighbours += count[i];
    out.max_d2min = std::max(out.max_d2min, d2[i]);
    ++out.particles;
  }
  if (out.particles > 0) {
    out.mean_d2min = sum / static_cast<double>(out.particles);
    out.mean_neighbors = neighbours / static_cast<double>(out.particles);
  }
  return out;
}

void capture_nonaffine_reference(Particles& p, const Periodicity& box) {
  const double lx = box.periodic[0] ? box.length[0] : 0.0;
  for (std::size_t i = 0; i < p.n_fluid(); ++i) {
    p.x_window[i] = p.x[i] + lx * p.image_x[i];
    p.y_window[i] = p.y[i];
    p.z_window[i] = p.z[i];
  }
}

NonAffineResult nonaffine_displacement(const Particles& p, const Periodicity& box, double spacing, int threads) {
  const std::size_t nf = p.n_fluid();
  const double lx = box.periodic[0] ? box.length[0] : 0.0;
  std::vector<double> x0(p.x_window.begin(), p.x_window.begin() + static_cast<std::ptrdiff_t>(nf));
  std::vector<double> y0(p.y_window.begin(), p.y_window.begin() + static_cast<std::ptrdiff_t>(nf));
  std::vector<double> z0(p.z_window.begin(), p.z_window.begin() + static_cast<std::ptrdiff_t>(nf));
  std::vector<double> ux(nf), uy(nf), uz(nf);
  for (std::size_t i = 0; i < nf; ++i) {
    ux[i] = p.x[i] + lx * p.image_x[i] - x0[i];
    uy[i] = nearest(box, 1, p.y[i] - y0[i]);
    uz[i] = nearest(box, 2, p.z[i] - z0[i]);
  }
  return falk_langer_d2min(x0, y0, z0, ux, uy, uz, box, kernel_support, spacing, threads);
}

}  // namespace fracsph::solver
