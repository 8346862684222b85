// Verlet lists from the cell-linked list equal brute force, including particles on cell faces.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

#include "solver/neighbors.hpp"

using namespace fracsph::solver;

namespace {
std::vector<std::uint32_t> listed_within(const Particles& p, const NeighborList& nl, std::size_t i, double r) {
  std::vector<std::uint32_t> out;
  for (auto k = nl.begin(i); k < nl.end(i); ++k) {
    const auto j = nl.index[k];
    double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
    nl.box.nearest_image(dx, dy, dz);
    if (dx * dx + dy * dy + dz * dz < r * r) out.push_back(j);
  }
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST(Neighbors, EqualBruteForceOnRandomCloudWithFaceParticles) {
  Particles p;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 6.0);
  for (int i = 0; i < 1500; ++i) p.add(ParticleKind::Fluid, u(rng), u(rng), u(rng));
  // Particles exactly on cell faces and corners (cell edge 1.2 from the minimum at 0).
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) p.add(ParticleKind::Fluid, 1.2 * i, 1.2 * j, 2.4);
  p.add(ParticleKind::Fluid, 0.0, 0.0, 0.0);
  NeighborList nl;
  rebuild_neighbor_list(p, nl, 1);
  ASSERT_EQ(nl.offsets.size(), p.size() + 1);
  std::size_t total = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto expect = brute_force_neighbors(p, nl.box, i, nl.cutoff + nl.skin);
    EXPECT_EQ(listed_within(p, nl, i, nl.cutoff + nl.skin), expect) << "particle " << i;
    total += expect.size();
  }
  EXPECT_GT(total, 10000u);  // the cloud is dense enough for the test to mean something
}

TEST(Neighbors, WallsListFluidOnlyAndFluidListsWalls) {
  Particles p;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 3.0);
  for (int i = 0; i < 300; ++i) p.add(ParticleKind::Fluid, u(rng), u(rng), 0.3 + u(rng));
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) p.add(ParticleKind::Wall, 0.3 * i, 0.3 * j, 0.0);
  NeighborList nl;
  rebuild_neighbor_list(p, nl, 2);
  // Reordering keeps fluid before walls.
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_EQ(p.kind[i], i < p.n_fluid() ? 0 : 1);
  const double r = nl.cutoff + nl.skin;
  for (std::size_t i = 0; i < p.size(); ++i) {
    auto expect = brute_force_neighbors(p, nl.box, i, r);
    if (i >= p.n_fluid())
      std::erase_if(expect, [&](std::uint32_t j) { return j >= p.n_fluid(); });
    EXPECT_EQ(listed_within(p, nl, i, r), expect) << "particle " << i;
  }
}

TEST(Neighbors, ThreadCountDoesNotChangeLists) {
  auto build = [](int threads) {
    Particles p;
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 5.0);
    for (int i = 0; i < 2000; ++i) p.add(ParticleKind::Fluid, u(rng), u(rng), u(rng));
    NeighborList nl;
    rebuild_neighbor_list(p, nl, threads);
    // The lists are index[0, offsets[n]); the vector may be longer (it keeps its size from
    // build to build, see build_lists_from_reference).
    std::vector<std::uint32_t> lists(nl.index.begin(), nl.index.begin() + static_cast<std::ptrdiff_t>(nl.offsets.back()));
    return std::make_tuple(nl.offsets, lists, std::vector<double>(p.x));
  };
  EXPECT_EQ(build(1), build(2));
}

TEST(Neighbors, StaleAfterHalfSkinDisplacement) {
  Particles p;
  p.add(ParticleKind::Fluid, 0, 0, 0);
  p.add(ParticleKind::Fluid, 0.5, 0, 0);
  NeighborList nl;
  rebuild_neighbor_list(p, nl, 1);
  EXPECT_FALSE(neighbor_list_stale(p, nl));
  p.x[0] += 0.49 * nl.skin;
  EXPECT_FALSE(neighbor_list_stale(p, nl));
  p.x[0] += 0.02 * nl.skin;
  EXPECT_TRUE(neighbor_list_stale(p, nl));
}

TEST(Neighbors, MovingWallsCountInTheRebuildCriterion) {
  // A wall particle that moved more than skin/2 makes the lists stale only when walls move
  // (fixed walls are never displaced, so the fluid alone decides for them).
  Particles p;
  p.add(ParticleKind::Fluid, 0, 0, 0);
  p.add(ParticleKind::Wall, 0.5, 0, 0);
  NeighborList nl;
  rebuild_neighbor_list(p, nl, 1);
  p.x[1] += 0.49 * nl.skin;
  EXPECT_FALSE(neighbor_list_stale(p, nl, 1, true));
  p.x[1] += 0.02 * nl.skin;
  EXPECT_FALSE(neighbor_list_stale(p, nl, 1, false));
  EXPECT_TRUE(neighbor_list_stale(p, nl, 1, true));
}

TEST(Neighbors, EqualBruteForceWithoutReordering) {
  // The lists must not depend on the particles being sorted by cell (e.g. the particle order
  // restored from a checkpoint, or a caller that keeps its own order).
  Particles p;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 4.0);
  for (int i = 0; i < 1200; ++i) p.add(ParticleKind::Fluid, u(rng), u(rng), u(rng));
  const std::vector<double> x_before = p.x;
  NeighborList nl;
  rebuild_neighbor_list(p, nl, 1, /*reorder=*/false);
  ASSERT_EQ(p.x, x_before);
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_EQ(listed_within(p, nl, i, nl.cutoff + nl.skin), brute_force_neighbors(p, nl.box, i, nl.cutoff + nl.skin)) << i;
}

TEST(Neighbors, PeriodicAxesUseTheNearestImage) {
  // Periodic in x and y (length 4.0 and 3.6 = 3 (h + skin), three cells each), open in z.
  Particles p;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> ux(0.0, 4.0), uy(0.0, 3.6), uz(0.0, 3.0);
  for (int i = 0; i < 1500; ++i) p.add(ParticleKind::Fluid, ux(rng), uy(rng), uz(rng));
  p.add(ParticleKind::Fluid, 0.0, 0.0, 1.0);  // on the periodic faces
  p.add(ParticleKind::Fluid, 3.999, 3.599, 1.0);
  NeighborList nl;
  nl.box.set(0, 0.0, 4.0);
  nl.box.set(1, 0.0, 3.6);
  rebuild_neighbor_list(p, nl, 2);
  std::size_t across = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto expect = brute_force_neighbors(p, nl.box, i, nl.cutoff + nl.skin);
    EXPECT_EQ(listed_within(p, nl, i, nl.cutoff + nl.skin), expect) << "particle " << i;
    for (auto j : expect) across += std::abs(p.x[i] - p.x[j]) > 2.0;
  }
  EXPECT_GT(across, 100u);  // pairs that only the wrap makes neighbours were found
}

TEST(Neighbors, APeriodShorterThanThreeCellsIsOneCell) {
  // Between 2 and 3 (h + skin) the period is one cell, listed once (not three times through
  // the wrap); below 2 (h + skin) a neighbour could be in range through two images: refused.
  Particles p;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(0.0, 2.9), uy(0.0, 4.0);
  for (int i = 0; i < 900; ++i) p.add(ParticleKind::Fluid, ux(rng), uy(rng), uy(rng));
  NeighborList nl;
  nl.box.set(0, 0.0, 2.9);
  rebuild_neighbor_list(p, nl, 2);
  std::size_t across = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto expect = brute_force_neighbors(p, nl.box, i, nl.cutoff + nl.skin);
    EXPECT_EQ(listed_within(p, nl, i, nl.cutoff + nl.skin), expect) << "particle " << i;
    for (auto j : expect) across += std::abs(p.x[i] - p.x[j]) > 1.45;
  }
  EXPECT_GT(across, 100u);
  Particles q;
  for (int i = 0; i < 50; ++i) q.add(ParticleKind::Fluid, 0.04 * i, 0.1 * i, 0.0);
  NeighborList too_short;
  too_short.box.set(0, 0.0, 2.3);
  EXPECT_THROW(rebuild_neighbor_list(q, too_short, 1), std::invalid_argument);
}

TEST(Neighbors, ParticleOutsideThePeriodicBoxIsAnError) {
  // The periodic image is skipped on the axes where a particle is far from the faces
  // (NeighborList::image_axes); that argument needs every position inside the box.
  Particles p;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 4.0);
  for (int i = 0; i < 300; ++i) p.add(ParticleKind::Fluid, u(rng), u(rng), u(rng));
  NeighborList nl;
  nl.box.set(1, 0.0, 4.0);
  rebuild_neighbor_list(p, nl, 1);  // inside: fine
  p.add(ParticleKind::Fluid, 2.0, 4.5, 2.0);
  try {
    rebuild_neighbor_list(p, nl, 1);
    FAIL() << "a particle outside the periodic box was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("outside the periodic box along y"), std::string::npos) << e.what();
  }
}

TEST(Neighbors, ListBufferIsSizedForTheFluidListsNotForTheWallCount) {
  // Walls come after the fluid and list only fluid (most of them nothing): the first build's
  // extrapolation of the list length must not count them, or the index and the within-h lists
  // would be sized for n fluid lists. Bound: the lists, room for one more list, 1/8 slack, and a
  // margin for the estimate from the first lists.
  Particles p;
  const double d = 0.3;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) p.add(ParticleKind::Fluid, 6.0 + i * d, 6.0 + j * d, 0.3 + k * d);
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j)
      for (int k = 0; k < 2; ++k) p.add(ParticleKind::Wall, i * d, j * d, -k * d);
  NeighborList nl;
  rebuild_neighbor_list(p, nl, 1);
  const std::size_t n = p.size();
  ASSERT_GT(nl.offsets[n], 100000u);
  EXPECT_LT(static_cast<double>(nl.index.size()), 1.5 * static_cast<double>(nl.offsets[n] + n + 16));
}
