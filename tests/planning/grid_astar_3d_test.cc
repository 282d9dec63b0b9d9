#include "planning/grid_astar_3d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/rng.h"

namespace volohm::planning {
namespace {

using core::Cell3;
using core::Grid3;

// An edge of the brute force, stated on its own: neighbours differ by at most
// one in every coordinate, every cell of their bounding box is free (6: they
// differ in one coordinate only), and the step costs the Euclidean distance.
double EdgeCost(const Grid3<uint8_t>& blocked, Cell3 a, Cell3 b,
                Connectivity3d connectivity) {
  const int dl = b.layer - a.layer, dr = b.row - a.row, dc = b.col - a.col;
  if (std::max({std::abs(dl), std::abs(dr), std::abs(dc)}) != 1) return -1;
  const int axes = (dl != 0) + (dr != 0) + (dc != 0);
  if (connectivity == Connectivity3d::kSix && axes != 1) return -1;
  for (int l = std::min(a.layer, b.layer); l <= std::max(a.layer, b.layer); ++l)
    for (int r = std::min(a.row, b.row); r <= std::max(a.row, b.row); ++r)
      for (int c = std::min(a.col, b.col); c <= std::max(a.col, b.col); ++c)
        if (blocked.at({l, r, c}) != 0) return -1;
  return std::sqrt(static_cast<double>(axes));
}

// Bellman-Ford over every pair of cells: the shortest distance to each.
std::vector<double> BruteForce(const Grid3<uint8_t>& blocked, Cell3 start,
                               Connectivity3d connectivity) {
  const int n = blocked.size();
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  if (blocked.at(start) != 0) return d;
  d[blocked.Index(start)] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(d[i])) continue;
      for (int j = 0; j < n; ++j) {
        const double w = EdgeCost(blocked, blocked.CellOf(i), blocked.CellOf(j),
                                  connectivity);
        if (w > 0 && d[i] + w < d[j] - 1e-12) {
          d[j] = d[i] + w;
          changed = true;
        }
      }
    }
  }
  return d;
}

Grid3<uint8_t> RandomGrid(core::Rng& rng, double density) {
  Grid3<uint8_t> g(1 + static_cast<int>(rng.UniformInt(4)),
                   2 + static_cast<int>(rng.UniformInt(4)),
                   2 + static_cast<int>(rng.UniformInt(4)), 0);
  for (int i = 0; i < g.size(); ++i) g[i] = rng.Bernoulli(density);
  return g;
}

TEST(GridAStar3d, MatchesABruteForceShortestPathOnRandomSmallGrids) {
  core::Rng rng(20);
  int found = 0, unreachable = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const Grid3<uint8_t> blocked = RandomGrid(rng, 0.3);
    const int n = blocked.size();
    const Cell3 start = blocked.CellOf(static_cast<int>(rng.UniformInt(n)));
    const Cell3 goal = blocked.CellOf(static_cast<int>(rng.UniformInt(n)));
    for (const Connectivity3d k :
         {Connectivity3d::kSix, Connectivity3d::kTwentySix}) {
      SCOPED_TRACE("trial " + std::to_string(trial) +
                   (k == Connectivity3d::kSix ? " (6)" : " (26)"));
      const double truth = BruteForce(blocked, start, k)[blocked.Index(goal)];
      const GridPath3dResult r = GridAStar3d(blocked, start, goal, k);
      ASSERT_EQ(r.found, std::isfinite(truth));
      if (!r.found) {
        EXPECT_TRUE(r.path.empty());
        ++unreachable;
        continue;
      }
      ++found;
      EXPECT_NEAR(r.length, truth, 1e-9);
      // The path is made of edges and costs its length.
      ASSERT_EQ(r.path.front(), start);
      ASSERT_EQ(r.path.back(), goal);
      double cost = 0;
      for (size_t i = 1; i < r.path.size(); ++i) {
        const double w = EdgeCost(blocked, r.path[i - 1], r.path[i], k);
        ASSERT_GT(w, 0) << r.path[i - 1] << " -> " << r.path[i];
        cost += w;
      }
      EXPECT_NEAR(cost, r.length, 1e-9);
    }
  }
  // Both outcomes were exercised.
  EXPECT_GT(found, 100);
  EXPECT_GT(unreachable, 10);
}

TEST(GridAStar3d, FliesTheBodyDiagonalOfAnEmptyCube) {
  const Grid3<uint8_t> empty(5, 5, 5, 0);
  const GridPath3dResult r = GridAStar3d(empty, {0, 0, 0}, {4, 4, 4});
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.length, 4 * std::sqrt(3.0), 1e-12);
  EXPECT_EQ(r.path.size(), 5u);
  const GridPath3dResult six =
      GridAStar3d(empty, {0, 0, 0}, {4, 4, 4}, Connectivity3d::kSix);
  EXPECT_NEAR(six.length, 12, 1e-12);
}

TEST(GridAStar3d, DoesNotCutAnEdgeOrACorner) {
  // Two cells that touch only along an edge, and two that touch only at a
  // corner, with every other cell of the 2x2x2 block blocked.
  Grid3<uint8_t> edge(2, 2, 2, 1);
  edge.at({0, 0, 0}) = edge.at({1, 1, 0}) = 0;
  EXPECT_FALSE(GridAStar3d(edge, {0, 0, 0}, {1, 1, 0}).found);
  Grid3<uint8_t> corner(2, 2, 2, 1);
  corner.at({0, 0, 0}) = corner.at({1, 1, 1}) = 0;
  EXPECT_FALSE(GridAStar3d(corner, {0, 0, 0}, {1, 1, 1}).found);
  // Open the block and the diagonal is flown.
  const Grid3<uint8_t> open(2, 2, 2, 0);
  EXPECT_NEAR(GridAStar3d(open, {0, 0, 0}, {1, 1, 1}).length, std::sqrt(3.0),
              1e-12);
}

TEST(GridAStar3d, BlockedOrOutsideEndsAreNotFound) {
  Grid3<uint8_t> g(2, 3, 3, 0);
  g.at({1, 2, 2}) = 1;
  EXPECT_FALSE(GridAStar3d(g, {0, 0, 0}, {1, 2, 2}).found);
  EXPECT_FALSE(GridAStar3d(g, {0, 0, 0}, {2, 0, 0}).found);
  const GridPath3dResult same = GridAStar3d(g, {1, 1, 1}, {1, 1, 1});
  ASSERT_TRUE(same.found);
  EXPECT_EQ(same.length, 0);
  EXPECT_EQ(same.path.size(), 1u);
}

}  // namespace
}  // namespace volohm::planning
