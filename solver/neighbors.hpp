#pragma once
// Verlet neighbour lists with a skin, built from a cell-linked list (cell edge = h + skin).
// A rebuild also reorders the particles by cell, so that neighbours are near in memory.
// Lists are built from the reference positions (x_ref: positions at the build), which are part
// of the checkpoint, so a restarted run rebuilds the very same lists in the same order and
// the per-particle summation order (and with it every bit of the result) is unchanged.
#include <cstdint>
#include <limits>
#include <vector>

#include "solver/particles.hpp"

namespace fracsph::solver {

// Periodic axes: positions live in [lo, lo + length) and pair distances use the nearest image.
// nearest_image() is branch-free and leaves a non-periodic axis bit-for-bit untouched
// (half = +inf, length = 0), so one code path serves every scene.
struct Periodicity {
  bool periodic[3] = {false, false, false};
  double lo[3] = {0.0, 0.0, 0.0};
  double length[3] = {0.0, 0.0, 0.0};
  double half[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};

  void set(int axis, double lo_, double length_) {
    periodic[axis] = true;
    lo[axis] = lo_;
    length[axis] = length_;
    half[axis] = 0.5 * length_;
  }
  [[nodiscard]] bool any() const { return periodic[0] || periodic[1] || periodic[2]; }
  void nearest_image(double& dx, double& dy, double& dz) const {
    dx += static_cast<double>(dx < -half[0]) * length[0] - static_cast<double>(dx > half[0]) * length[0];
    dy += static_cast<double>(dy < -half[1]) * length[1] - static_cast<double>(dy > half[1]) * length[1];
    dz += static_cast<double>(dz < -half[2]) * length[2] - static_cast<double>(dz > half[2]) * length[2];
  }
  // Maps a coordinate back into [lo, lo + length) on a periodic axis.
  [[nodiscard]] double wrap(int axis, double v) const {
    if (!periodic[axis]) return v;
    if (v >= lo[axis] + length[axis]) return v - length[axis];
    if (v < lo[axis]) return v + length[axis];
    return v;
  }
};

struct NeighborList {
  Periodicity box;      // set by the scene; the lists and every pair loop respect it
  double cutoff = 1.0;  // interaction range (h)
  double skin = 0.2;    // extra range so the list stays valid while particles move < skin/2
  // CSR lists. Fluid particles list fluid and wall neighbours within cutoff + skin; wall
  // particles list fluid neighbours only (walls never move, their wall–wall part is fixed).
  std::vector<std::uint64_t> offsets;
  std::vector<std::uint32_t> index;
  std::uint64_t builds = 0;  // number of builds so far (part of the checkpoint)

  // Indices in [offsets[i], offsets[i+1]).
  [[nodiscard]] std::uint64_t begin(std::size_t i) const { return offsets[i]; }
  [[nodiscard]] std::uint64_t end(std::size_t i) const { return offsets[i + 1]; }
};

// Is a rebuild needed (some fluid particle moved more than skin/2 since the last build)?
bool neighbor_list_stale(const Particles& p, const NeighborList& nl);

// Rebuild: x_ref := x, reorder particles by cell (fluid and walls separately), build lists.
void rebuild_neighbor_list(Particles& p, NeighborList& nl, int threads, bool reorder = true);

// Build lists from the stored x_ref without touching the particle order (used after restoring
// a checkpoint: reproduces the lists of the run that wrote it).
void build_lists_from_reference(Particles& p, NeighborList& nl, int threads);

// Brute-force O(N²) reference: neighbours of i (j ≠ i) with |x_i − x_j| < r (nearest image),
// sorted. For tests.
std::vector<std::uint32_t> brute_force_neighbors(const Particles& p, const Periodicity& box, std::size_t i, double r);

}  // namespace fracsph::solver
