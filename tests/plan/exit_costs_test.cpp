// The multi-target search against one A* per pair (the same cost model), and
// its truncation: unsettled targets cost at least the radius.
#include "climbcover/plan/exit_costs.hpp"

#include <gtest/gtest.h>

#include <limits>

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
