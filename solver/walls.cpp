#include "solver/walls.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/forces.hpp"
#include "solver/kernel.hpp"

namespace fracsph::solver {

void add_flat_wall(Particles& p, const FlatWall& w) {
  const long nx = std::lround((w.x1 - w.x0) / w.spacing), ny = std::lround((w.y1 - w.y0) / w.spacing);
  for (int layer = 0; layer < w.layers; ++layer)
    for (long i = 0; i < nx; ++i)
      for (long j = 0; j < ny; ++j)
        p.add(ParticleKind::Wall, w.x0 + (static_cast<double>(i) + 0.5) * w.spacing,
              w.y0 + (static_cast<double>(j) + 0.5) * w.spacing, w.z_top - layer * w.spacing);
}

void add_wall_with_relief(Particles& p, const FlatWall& w, const std::vector<long>& shift) {
  const long nx = std::lround((w.x1 - w.x0) / w.spacing), ny = std::lround((w.y1 - w.y0) / w.spacing);
  if (shift.size() != static_cast<std::size_t>(nx * ny))
    throw std::invalid_argument("add_wall_with_relief: " + std::to_string(shift.size()) + " shifts for " +
                                std::to_string(nx * ny) + " columns");
  // Each column down to w.layers - 1 sites below the lowest top of itself and its 4 neighbours
  // (periodic along x, the wall's edge along y): no opening under a column that stands higher
  // than its neighbour by more than the thickness.
  auto top = [&](long i, long j) { return shift[static_cast<std::size_t>(((i % nx + nx) % nx) * ny + j)]; };
  std::vector<long> depth(shift.size());
  long deepest = 0;
  for (long i = 0; i < nx; ++i)
    for (long j = 0; j < ny; ++j) {
      long low = top(i, j);
      low = std::min({low, top(i - 1, j), top(i + 1, j)});
      if (j > 0) low = std::min(low, top(i, j - 1));
      if (j + 1 < ny) low = std::min(low, top(i, j + 1));
      const long d = top(i, j) - low + w.layers;
      depth[static_cast<std::size_t>(i * ny + j)] = d;
      deepest = std::max(deepest, d);
    }
  // Layer by layer from the top, as add_flat_wall (whose particles and order all-zero shifts give).
  for (long layer = 0; layer < deepest; ++layer)
    for (long i = 0; i < nx; ++i)
      for (long j = 0; j < ny; ++j)
        if (layer < depth[static_cast<std::size_t>(i * ny + j)])
          p.add(ParticleKind::Wall, w.x0 + (static_cast<double>(i) + 0.5) * w.spacing,
                w.y0 + (static_cast<double>(j) + 0.5) * w.spacing,
                w.z_top + static_cast<double>(top(i, j) - layer) * w.spacing);
}

void compute_wall_base_density(Particles& p, const Periodicity& box, int threads) {
  // The walls alone, as if they were fluid, in the same order: one density pass gives their
  // wall–wall sums.
  Particles walls;
  for (std::size_t i = p.n_fluid(); i < p.size(); ++i) walls.add(ParticleKind::Fluid, p.x[i], p.y[i], p.z[i]);
  NeighborList nl;
  nl.box = box;
  rebuild_neighbor_list(walls, nl, threads, /*reorder=*/false);
  compute_density(walls, nl, EquationOfState{}, threads);
  for (std::size_t k = 0; k < walls.size(); ++k) p.rho_wall_base[p.n_fluid() + k] = walls.rho[k];
}

bool walls_apart_across(const Particles& p, const Periodicity& box, double split) {
  for (std::size_t i = p.n_fluid(); i < p.size(); ++i) {
    if (p.z[i] >= split) continue;
    for (std::size_t j = p.n_fluid(); j < p.size(); ++j) {
      if (p.z[j] < split) continue;
      double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      box.nearest_image(dx, dy, dz);
      if (dx * dx + dy * dy + dz * dz < kernel_support * kernel_support) return false;
    }
  }
  return true;
}

void set_extrapolated_wall_velocity(Particles& p, const NeighborList& nl, int threads, bool moving_walls) {
  const std::size_t n = p.size(), nf = p.n_fluid();
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = nf; i < n; ++i) {
    double wsum = 0.0, ux = 0.0, uy = 0.0, uz = 0.0;
    for (auto k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = nl.index[k];
      double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      nl.box.nearest_image(dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= 1.0) continue;
      const double w = kernel_w(std::sqrt(r2));
      wsum += w;
      ux += w * p.vsx[j];
      uy += w * p.vsy[j];
      uz += w * p.vsz[j];
    }
    const double inv = wsum > 0.0 ? -1.0 / wsum : 0.0;
    if (moving_walls) {  // 2 u_w − ṽ (u_w alone where no fluid is near)
      const double k = wsum > 0.0 ? 2.0 : 1.0;
      p.vx[i] = ux * inv + k * p.wall_vx[i];
      p.vy[i] = uy * inv + k * p.wall_vy[i];
      p.vz[i] = uz * inv + k * p.wall_vz[i];
    } else {
      p.vx[i] = ux * inv;
      p.vy[i] = uy * inv;
      p.vz[i] = uz * inv;
    }
  }
}

}  // namespace fracsph::solver
