#pragma once
// Verlet neighbour lists with a skin, built from a cell-linked list (cell edge = h + skin).
// A rebuild also reorders the particles by cell, so that neighbours are near in memory.
// Lists are built from the reference positions (x_ref: positions at the build), which are part
// of the checkpoint, so a restarted run rebuilds the very same lists in the same order and
// the per-particle summation order (and with it every bit of the result) is unchanged.
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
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
  void nearest_image(double& dx, double& dy, double& dz) const { nearest_image_on<7u>(dx, dy, dz); }
  // The same on the axes of the bit mask kAxes only (bit d: axis d); an axis left out must be
  // one where nearest_image() would add exactly 0 (see NeighborList::image_axes).
  template <unsigned kAxes>
  void nearest_image_on(double& dx, double& dy, double& dz) const {
    if constexpr ((kAxes & 1u) != 0)
      dx += static_cast<double>(dx < -half[0]) * length[0] - static_cast<double>(dx > half[0]) * length[0];
    if constexpr ((kAxes & 2u) != 0)
      dy += static_cast<double>(dy < -half[1]) * length[1] - static_cast<double>(dy > half[1]) * length[1];
    if constexpr ((kAxes & 4u) != 0)
      dz += static_cast<double>(dz < -half[2]) * length[2] - static_cast<double>(dz > half[2]) * length[2];
  }
  // Maps a coordinate back into [lo, lo + length) on a periodic axis (from at most one period out).
  [[nodiscard]] double wrap(int axis, double v) const {
    if (!periodic[axis]) return v;
    if (v >= lo[axis] + length[axis]) return v - length[axis];
    if (v < lo[axis]) return v + length[axis];
    return v;
  }
  // The same from any number of periods out (an unwrapped coordinate, e.g. a centre of mass).
  [[nodiscard]] double wrap_any(int axis, double v) const {
    if (!periodic[axis]) return v;
    const double w = v - length[axis] * std::floor((v - lo[axis]) / length[axis]);
    return w >= lo[axis] + length[axis] ? w - length[axis] : w;  // floor's rounding at the top edge
  }
};

// What the pair loops read of a neighbour j, packed into one 64-byte cache line, so that a
// lane-chunk of 8 neighbours touches 8 lines instead of 8 per field (the SoA arrays stay the
// store; this is a per-pass copy, see forces.cpp).
struct alignas(64) PackedParticle {
  double x, y, z;     // position
  double vx, vy, vz;  // predicted velocity v* (force pass)
  double p_rho2;      // P/ρ²
  double inv_rho;     // 1/ρ
};

// Pair loops process each particle's list in chunks of kPairLanes entries with a fixed
// entry → lane mapping (lane = (k − begin) mod kPairLanes), then add the lanes in a fixed order:
// SIMD without reassociation that depends on alignment or thread count.
inline constexpr int kPairLanes = 8;

struct NeighborList {
  Periodicity box;      // set by the scene; the lists and every pair loop respect it
  double cutoff = 1.0;  // interaction range (h)
  double skin = 0.2;    // extra range so the list stays valid while particles move < skin/2
  // CSR lists. Fluid particles list fluid and wall neighbours within cutoff + skin; wall
  // particles list fluid neighbours only (their wall–wall part is fixed: walls are fixed or move
  // rigidly, see compute_wall_base_density).
  std::vector<std::uint64_t> offsets;
  // index[0, offsets[n]) are the lists, followed by kPairLanes padding entries (index 0); the
  // vector keeps its size from build to build (entries past the padding are stale, never read).
  std::vector<std::uint32_t> index;
  std::uint64_t builds = 0;  // number of builds so far (part of the checkpoint)
  // image_axes[i]: the periodic axes (bit d: axis d) on which a pair of i may need the nearest
  // image while these lists live. Bit d is clear when at the build i lay at least cutoff + 2 skin
  // from both faces of axis d. Then no particle within cutoff + skin of i lies through those
  // faces, so the build lists the same candidates from plain differences; a listed neighbour
  // lay at least skin from the faces, and as no particle moves more than skin/2 before a
  // rebuild (walls are fixed, or moving walls count in the rebuild criterion), neither is
  // wrapped on that axis and their plain difference (below cutoff + 2 skin, at most half the
  // box) is the nearest image. The pair loops skip
  // nearest_image() on such axes, where it would add exactly 0 (open axes: always). Set by every
  // build, from x_ref; it needs every x_ref inside the box on a periodic axis, which the build
  // checks (it throws otherwise).
  std::vector<std::uint8_t> image_axes;

  // Scratch of the pair loops, kept here so a step allocates nothing (resized only when the
  // particle count changes). Not state: recomputed by every pass.
  std::vector<PackedParticle> packed;
  // The far list's: ñ of the fluid for the many-body repulsion (far_attraction.hpp).
  std::vector<double> smoothed;
  // The neighbours within h at the current positions, written by the density pass for the
  // force pass at the same positions (so the force pass skips the ~40% of candidates in the
  // skin): particle i's are within[offsets[i], offsets[i] + within_count[i]), in list order.
  std::vector<std::uint32_t> within;
  std::vector<std::uint32_t> within_count;
  // Scratch of the list build (per-particle counts, one list buffer per thread), kept so that
  // a rebuild reuses its memory.
  struct BuildScratch {
    std::vector<std::uint32_t> counts;
    std::vector<std::vector<std::uint32_t>> per_thread;
  } scratch;

  // Indices in [offsets[i], offsets[i+1]).
  [[nodiscard]] std::uint64_t begin(std::size_t i) const { return offsets[i]; }
  [[nodiscard]] std::uint64_t end(std::size_t i) const { return offsets[i + 1]; }
};

// Grows v to at least `needed` entries, zero-filling the new tail, with 1/8 slack so that the
// size stays put over the next builds (reserve first: a bare resize past the capacity doubles
// it). Never shrinks. A list buffer whose size changed at every build made the density pass
// reallocate its within-h lists (~100 MB, page faults and all) after every rebuild with 2 threads.
inline void grow_with_slack(std::vector<std::uint32_t>& v, std::size_t needed) {
  if (v.size() >= needed) return;
  const std::size_t target = needed + needed / 8;
  v.reserve(target);
  v.resize(target, 0u);
}

// Calls call(std::integral_constant<unsigned, axes>{}) for a run-time axis mask (0…7), so a pair
// loop can be instantiated per mask (template <unsigned kAxes>) and dispatched per particle.
template <unsigned kAxes = 0, class Call>
decltype(auto) with_image_axes(unsigned axes, Call&& call) {
  if constexpr (kAxes == 7u) {
    return call(std::integral_constant<unsigned, 7u>{});
  } else {
    if (axes == kAxes) return call(std::integral_constant<unsigned, kAxes>{});
    return with_image_axes<kAxes + 1u>(axes, call);
  }
}

// Is a rebuild needed (some fluid particle moved more than skin/2 since the last build)? With
// walls_move (moving walls, SimulationState::moving_walls), wall particles count as well: a pair
// then approaches by at most skin/2 + skin/2, so the lists stay valid as for fluid pairs.
bool neighbor_list_stale(const Particles& p, const NeighborList& nl, int threads = 1, bool walls_move = false);

// Rebuild: x_ref := x, reorder particles by cell (fluid and walls separately), build lists.
void rebuild_neighbor_list(Particles& p, NeighborList& nl, int threads, bool reorder = true);

// Build lists from the stored x_ref without touching the particle order (used after restoring
// a checkpoint: reproduces the lists of the run that wrote it).
void build_lists_from_reference(Particles& p, NeighborList& nl, int threads);

// Brute-force O(N²) reference: neighbours of i (j ≠ i) with |x_i − x_j| < r (nearest image),
// sorted. For tests.
std::vector<std::uint32_t> brute_force_neighbors(const Particles& p, const Periodicity& box, std::size_t i, double r);

}  // namespace fracsph::solver
