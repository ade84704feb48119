// The multi-target search against one A* per pair (the same cost model),
// forwards and backwards; its truncation (unsettled targets cost at least
// the radius); and the neighbours it joins with two searches in all.
#include "climbcover/plan/exit_costs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <utility>
#include <random>

#include "climbcover/plan/connecting_segment.hpp"
#include "climbcover/plan/traversability.hpp"
#include "test_grids.hpp"

using namespace climbcover;
using namespace climbcover::testing;

TEST(MultiTargetSearch, CostsEqualAStarPerPair) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const GridAssets a = randomAssets(seed, 40 + int(seed % 5) * 7, 50 + int(seed % 3) * 11, 6);
    const Traversability t = computeTraversability(a, 1);
    if (t.regions == 0) continue;
    std::mt19937 rng(seed);
    std::vector<CellIndex> free_cells;
    for (int i = 0; i < t.geometry.i_max; ++i)
      for (int j = 0; j < t.geometry.j_max; ++j)
        if (t.isFree(i, j)) free_cells.push_back({i, j});
    std::shuffle(free_cells.begin(), free_cells.end(), rng);
    const std::size_t n = std::min<std::size_t>(free_cells.size(), 24);
    std::vector<CellIndex> targets(free_cells.begin(), free_cells.begin() + std::ptrdiff_t(n));
    std::vector<int> groups(n);
    for (std::size_t k = 0; k < n; ++k) groups[k] = int(k / 3);
    MultiTargetSearch search(t.geometry, t.free);
    search.setTargets(targets, groups);
    ConnectionPlanner astar(t.geometry, t.free);
    MultiTargetSearch::Result r;
    std::vector<CellIndex> between;
    for (std::size_t s = 0; s < n; s += 5) {
      search.search(targets[s], groups[s], 0, r);
      EXPECT_TRUE(r.complete);
      for (std::size_t k = 0; k < n; ++k) {
        double cost = 0;
        const bool reachable = astar.connect(targets[s], targets[k], between, cost);
        if (!reachable) {
          EXPECT_EQ(r.cost[k], std::numeric_limits<double>::infinity());
          EXPECT_NE(t.regionAt(targets[s]), t.regionAt(targets[k]));
        } else {
          EXPECT_NEAR(r.cost[k], cost, 1e-9 * (1 + cost)) << "seed " << seed << " " << s << " -> " << k;
        }
      }
      // Truncated: exact where settled, at least the radius elsewhere.
      MultiTargetSearch::Result cut;
      search.search(targets[s], groups[s], 2, cut);
      EXPECT_LE(cut.expanded, r.expanded);
      for (std::size_t k = 0; k < n; ++k) {
        if (cut.cost[k] != std::numeric_limits<double>::infinity())
          EXPECT_EQ(cut.cost[k], r.cost[k]);
        else
          EXPECT_GE(r.cost[k], cut.radius - 1e-9);
      }
    }
  }
}

TEST(MultiTargetSearch, RejectsBadTargets) {
  const GridAssets a = cylinder(10, 10);
  const Traversability t = computeTraversability(a, 1);
  MultiTargetSearch search(t.geometry, t.free);
  EXPECT_THROW(search.setTargets({{1, 1}, {1, 1}}, {0, 1}), std::invalid_argument);
  EXPECT_THROW(search.setTargets({{1, 1}}, {-1}), std::invalid_argument);
  EXPECT_THROW(search.setTargets({{1, 1}}, {0, 1}), std::invalid_argument);
}

namespace {

struct RandomTargets {
  Traversability t;
  std::vector<CellIndex> cells;
  std::vector<int> groups;
};

RandomTargets randomTargets(unsigned seed, std::size_t count) {
  RandomTargets r;
  const GridAssets a = randomAssets(seed, 40 + int(seed % 5) * 7, 50 + int(seed % 3) * 11, 6);
  r.t = computeTraversability(a, 1);
  std::mt19937 rng(seed);
  std::vector<CellIndex> free_cells;
  for (int i = 0; i < r.t.geometry.i_max; ++i)
    for (int j = 0; j < r.t.geometry.j_max; ++j)
      if (r.t.isFree(i, j)) free_cells.push_back({i, j});
  std::shuffle(free_cells.begin(), free_cells.end(), rng);
  const std::size_t n = std::min(free_cells.size(), count);
  r.cells.assign(free_cells.begin(), free_cells.begin() + std::ptrdiff_t(n));
  for (std::size_t k = 0; k < n; ++k) r.groups.push_back(int(k / 3));
  return r;
}

}  // namespace

TEST(MultiTargetSearch, JoinedNeighboursAreRealPathsThatConnectEachRegion) {
  // Every joined pair costs at least its exact cost (a real path); the
  // pairs joined link every target of a region to every other (chains of
  // them, Floyd-Warshall), and never two regions; and some pairs are exact.
  std::size_t joined = 0, exact = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const RandomTargets x = randomTargets(seed, 30);
    const std::size_t n = x.cells.size();
    if (n == 0) continue;
    MultiTargetSearch search(x.t.geometry, x.t.free);
    search.setTargets(x.cells, x.groups);
    std::vector<double> pairs;
    search.joinNeighbours(pairs);
    ASSERT_EQ(pairs.size(), n * n);
    // The list form (the matrix is filled from it): each finite pair once,
    // sorted by (from, to).
    std::vector<MultiTargetSearch::Join> joins;
    search.joinNeighbours(joins);
    std::size_t finite = 0;
    for (std::size_t k = 0; k < n * n; ++k) finite += pairs[k] != std::numeric_limits<double>::infinity();
    EXPECT_EQ(joins.size(), finite) << "seed " << seed;
    for (std::size_t k = 1; k < joins.size(); ++k)
      EXPECT_LT(std::make_pair(joins[k - 1].from, joins[k - 1].to), std::make_pair(joins[k].from, joins[k].to));
    std::vector<double> chain = pairs;
    for (std::size_t a = 0; a < n; ++a) chain[a * n + a] = 0;
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b) chain[a * n + b] = std::min(chain[a * n + b], chain[a * n + k] + chain[k * n + b]);
    MultiTargetSearch::Result r;
    for (std::size_t a = 0; a < n; ++a) {
      search.search(x.cells[a], x.groups[a], 0, r);
      for (std::size_t b = 0; b < n; ++b) {
        const bool same = x.t.regionAt(x.cells[a]) == x.t.regionAt(x.cells[b]);
        EXPECT_EQ(chain[a * n + b] != std::numeric_limits<double>::infinity(), same) << "seed " << seed;
        if (a == b || pairs[a * n + b] == std::numeric_limits<double>::infinity()) continue;
        ++joined;
        EXPECT_GE(pairs[a * n + b], r.cost[b] - 1e-9 * (1 + r.cost[b])) << "seed " << seed;
        exact += pairs[a * n + b] <= r.cost[b] + 1e-9 * (1 + r.cost[b]);
      }
    }
  }
  EXPECT_GT(joined, 100u);
  EXPECT_GT(exact, joined / 2) << exact << " of " << joined << " joined pairs exact";
}

TEST(MultiTargetSearch, NewTargetsAfterASearchAnswerAsAFreshSearch) {
  // The per-cell state is built on the first search and then kept: targets
  // set again afterwards (and the flood, which does not use that state)
  // must answer exactly as a search made for them alone.
  std::size_t checked = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const RandomTargets x = randomTargets(seed, 30);
    if (x.cells.size() < 2) continue;
    // Other targets on the same grid: every second free cell from the 20th on.
    RandomTargets y;
    for (int i = 0; i < x.t.geometry.i_max; ++i)
      for (int j = 0; j < x.t.geometry.j_max; ++j)
        if (x.t.isFree(i, j) && (i * 7 + j * 3 + int(seed)) % 23 == 0) y.cells.push_back({i, j});
    for (std::size_t k = 0; k < y.cells.size(); ++k) y.groups.push_back(int(k % 5));
    if (y.cells.size() < 2) continue;
    MultiTargetSearch reused(x.t.geometry, x.t.free), fresh(x.t.geometry, x.t.free);
    reused.setTargets(x.cells, x.groups);
    MultiTargetSearch::Result a, b;
    reused.search(x.cells[0], x.groups[0], 0, a);
    reused.setTargets(y.cells, y.groups);
    fresh.setTargets(y.cells, y.groups);
    for (std::size_t s = 0; s < y.cells.size(); s += 7) {
      reused.search(y.cells[s], y.groups[s], 0, a);
      fresh.search(y.cells[s], y.groups[s], 0, b);
      EXPECT_EQ(a.cost, b.cost) << "seed " << seed;
      EXPECT_EQ(a.expanded, b.expanded);
    }
    std::vector<double> pa, pb;
    reused.joinNeighbours(pa);
    MultiTargetSearch flood_only(x.t.geometry, x.t.free);
    flood_only.setTargets(y.cells, y.groups);
    flood_only.joinNeighbours(pb);
    EXPECT_EQ(pa, pb) << "seed " << seed;
    ++checked;
  }
  EXPECT_GE(checked, 4u);
}
