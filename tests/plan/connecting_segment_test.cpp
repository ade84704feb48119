#include "climbcover/plan/connecting_segment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <queue>

#include "test_grids.hpp"

using namespace climbcover;
using namespace climbcover::testing;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The oracle: plain Dijkstra over the same graph (free cells, 8 neighbours,
// rows not wrapped), cost w(row of the cell entered) * step length.
std::vector<double> dijkstra(const GridGeometry& g, const std::vector<std::uint8_t>& free, CellIndex from) {
  std::vector<double> dist(g.cells(), kInf);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  dist[g.index(from)] = 0;
  q.push({0, g.index(from)});
  while (!q.empty()) {
    const auto [d, k] = q.top();
    q.pop();
    if (d > dist[k]) continue;
    const CellIndex c = g.cell(k);
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        const int i = c.i + di, j = c.j + dj;
        if ((di == 0 && dj == 0) || !g.inside(i, j) || !free[g.index(i, j)]) continue;
        const double w = 1 + std::fabs(std::cos(g.theta(i)));
        const double nd = d + w * ((di && dj) ? std::sqrt(2.0) : 1.0);
        if (nd < dist[g.index(i, j)]) {
          dist[g.index(i, j)] = nd;
          q.push({nd, g.index(i, j)});
        }
      }
  }
  return dist;
}

// The returned path is a chain of distinct free 8-neighbours, never across
// the seam, whose step costs add up to the reported cost.
void expectValidPath(const GridGeometry& g, const std::vector<std::uint8_t>& free, const ConnectionPlanner& a,
                     CellIndex from, CellIndex to, const std::vector<CellIndex>& between, double cost) {
  std::vector<CellIndex> chain{from};
  chain.insert(chain.end(), between.begin(), between.end());
  chain.push_back(to);
  double sum = 0;
  for (std::size_t n = 1; n < chain.size(); ++n) {
    const CellIndex p = chain[n - 1], q = chain[n];
    ASSERT_TRUE(free[g.index(q)]);
    ASSERT_TRUE(std::abs(p.i - q.i) <= 1 && std::abs(p.j - q.j) <= 1 && p != q) << "not 8-neighbours";
    ASSERT_FALSE(g.crossesSeam(p.i, q.i));
    sum += a.stepCost(p, q);
  }
  EXPECT_NEAR(sum, cost, 1e-9);
}

}  // namespace

TEST(ConnectionPlanner, WeightFollowsGravity) {
  const GridGeometry g = makeGeometry(100, 10);
  const ConnectionPlanner a(g, std::vector<std::uint8_t>(g.cells(), 1));
  // Row 75 is just past theta = +pi/2 (top), row 24 just before -pi/2 (bottom),
  // row 50 just past theta = 0 (the side).
  EXPECT_NEAR(a.weight(75), 1 + std::fabs(std::cos(g.theta(75))), 1e-15);
  EXPECT_LT(a.weight(75), 1.04);
  EXPECT_LT(a.weight(24), 1.04);
  EXPECT_GT(a.weight(50), 1.99);
  EXPECT_DOUBLE_EQ(a.stepCost({50, 0}, {50, 1}), a.weight(50));
  EXPECT_DOUBLE_EQ(a.stepCost({50, 0}, {51, 1}), a.weight(51) * std::sqrt(2.0));
}

class CostsEqualDijkstra : public ::testing::TestWithParam<ConnectionPlanner::Heuristic> {};

TEST_P(CostsEqualDijkstra, OnRandomGrids) {
  int pairs = 0, unreachable = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const GridGeometry g = makeGeometry(24 + int(seed * 5 % 40), 20 + int(seed * 11 % 50));
    const auto free = randomMask(seed, g, 0.15 + 0.2 * (seed % 3));
    ConnectionPlanner a(g, free, GetParam());  // one planner for all queries: stamps are reused
    std::mt19937 rng(seed);
    std::vector<CellIndex> cells;
    for (std::size_t k = 0; k < g.cells(); ++k)
      if (free[k]) cells.push_back(g.cell(k));
    for (int q = 0; q < 30; ++q) {
      const CellIndex from = cells[rng() % cells.size()], to = cells[rng() % cells.size()];
      const std::vector<double> dist = dijkstra(g, free, from);
      std::vector<CellIndex> between;
      double cost = -1;
      const bool found = a.connect(from, to, between, cost);
      ++pairs;
      if (std::isinf(dist[g.index(to)])) {
        ++unreachable;
        EXPECT_FALSE(found);
        EXPECT_TRUE(between.empty());
        continue;
      }
      ASSERT_TRUE(found);
      EXPECT_NEAR(cost, dist[g.index(to)], 1e-9) << "seed " << seed << " query " << q;
      if (from == to) {
        EXPECT_TRUE(between.empty());
        continue;
      }
      expectValidPath(g, free, a, from, to, between, cost);
    }
  }
  EXPECT_EQ(pairs, 360);
  EXPECT_GT(unreachable, 0);  // the dense grids must exercise the failure case
  EXPECT_LT(unreachable, pairs / 2);
}

INSTANTIATE_TEST_SUITE_P(BothHeuristics, CostsEqualDijkstra,
                         ::testing::Values(ConnectionPlanner::Heuristic::euclidean, ConnectionPlanner::Heuristic::rows));

TEST(ConnectionPlanner, RowBoundExpandsFewerNodes) {
  // Same costs, less work: the row bound is what makes the connections of
  // --order none affordable on large grids.
  // The typical long connection of --order none: from the top of one
  // column back to the bottom of the next, past an obstacle.
  const GridGeometry g = makeGeometry(120, 200);
  std::vector<std::uint8_t> free(g.cells(), 1);
  for (int i = 40; i < 70; ++i)
    for (int j = 95; j < 120; ++j) free[g.index(i, j)] = 0;
  ConnectionPlanner euclid(g, free, ConnectionPlanner::Heuristic::euclidean), rows(g, free);
  std::vector<CellIndex> p1, p2;
  double c1 = 0, c2 = 0;
  const CellIndex from{119, 100}, to{0, 110};
  ASSERT_TRUE(euclid.connect(from, to, p1, c1));
  ASSERT_TRUE(rows.connect(from, to, p2, c2));
  EXPECT_NEAR(c1, c2, 1e-9);
  EXPECT_LT(3 * rows.expanded(), euclid.expanded());
  std::cout << "expanded: " << rows.expanded() << " (rows) vs " << euclid.expanded() << " (euclidean)\n";
}

TEST(ConnectionPlanner, NeverStepsAcrossTheSeam) {
  // Rows 0 and 29 touch on the aircraft, but the way between them must go
  // around the fuselage through all the rows in between.
  const GridGeometry g = makeGeometry(30, 5);
  const std::vector<std::uint8_t> free(g.cells(), 1);
  ConnectionPlanner a(g, free);
  std::vector<CellIndex> between;
  double cost = 0;
  ASSERT_TRUE(a.connect({0, 2}, {29, 2}, between, cost));
  EXPECT_EQ(between.size(), 28u);
  expectValidPath(g, free, a, {0, 2}, {29, 2}, between, cost);
  EXPECT_NEAR(cost, dijkstra(g, free, {0, 2})[g.index(29, 2)], 1e-9);
}

TEST(ConnectionPlanner, PrefersTheLowGravityRows) {
  // A wall across the grid with two gaps equally far from both ends: one on
  // the side of the fuselage (row 20, theta near 0, w near 2) and one on top
  // (row 30, theta near pi/2, w near 1). The path takes the top one.
  const GridGeometry g = makeGeometry(40, 21);
  std::vector<std::uint8_t> free(g.cells(), 1);
  for (int i = 0; i < 40; ++i)
    if (i != 20 && i != 30) free[g.index(i, 10)] = 0;
  ConnectionPlanner a(g, free);
  std::vector<CellIndex> between;
  double cost = 0;
  ASSERT_TRUE(a.connect({25, 5}, {25, 15}, between, cost));
  EXPECT_NEAR(cost, dijkstra(g, free, {25, 5})[g.index(25, 15)], 1e-9);
  int crossing = -1;
  for (CellIndex c : between)
    if (c.j == 10) crossing = c.i;
  EXPECT_EQ(crossing, 30);
}

TEST(ConnectionPlanner, AdjacentAndIdenticalCells) {
  const GridGeometry g = makeGeometry(10, 10);
  ConnectionPlanner a(g, std::vector<std::uint8_t>(g.cells(), 1));
  std::vector<CellIndex> between{{1, 1}};
  double cost = 0;
  ASSERT_TRUE(a.connect({3, 3}, {4, 4}, between, cost));
  EXPECT_TRUE(between.empty());
  EXPECT_DOUBLE_EQ(cost, a.stepCost({3, 3}, {4, 4}));
  ASSERT_TRUE(a.connect({3, 3}, {3, 3}, between, cost));
  EXPECT_TRUE(between.empty());
  EXPECT_EQ(cost, 0);
}

TEST(ConnectionPlanner, RepeatedSearchesAreDeterministic) {
  const GridGeometry g = makeGeometry(50, 60);
  const auto free = randomMask(99, g, 0.2);
  ConnectionPlanner reused(g, free);
  std::mt19937 rng(5);
  std::vector<CellIndex> cells;
  for (std::size_t k = 0; k < g.cells(); ++k)
    if (free[k]) cells.push_back(g.cell(k));
  for (int q = 0; q < 50; ++q) {
    const CellIndex from = cells[rng() % cells.size()], to = cells[rng() % cells.size()];
    ConnectionPlanner fresh(g, free);
    std::vector<CellIndex> p1, p2;
    double c1 = 0, c2 = 0;
    const bool f1 = reused.connect(from, to, p1, c1), f2 = fresh.connect(from, to, p2, c2);
    EXPECT_EQ(f1, f2);
    EXPECT_EQ(p1, p2);
    EXPECT_EQ(c1, c2);
  }
}

TEST(ConnectionPlanner, RejectsNonFreeEnds) {
  const GridGeometry g = makeGeometry(10, 10);
  std::vector<std::uint8_t> free(g.cells(), 1);
  free[g.index(2, 2)] = 0;
  ConnectionPlanner a(g, free);
  std::vector<CellIndex> between;
  double cost = 0;
  EXPECT_THROW(a.connect({2, 2}, {5, 5}, between, cost), std::invalid_argument);
  EXPECT_THROW(a.connect({5, 5}, {10, 5}, between, cost), std::invalid_argument);
}
