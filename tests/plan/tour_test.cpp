// The GTSP solver of --order optimized against the exact optimum (Held-Karp
// over subsets x cluster x option) on small instances from random grids,
// and its lower bound against that optimum.
#include "climbcover/plan/tour.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "climbcover/plan/area.hpp"
#include "climbcover/plan/inspection_segment.hpp"
#include "climbcover/plan/optimized_order.hpp"
#include "climbcover/plan/traversability.hpp"
#include "test_grids.hpp"

using namespace climbcover;
using namespace climbcover::testing;

namespace {

// A random problem straight from numbers (no grid): asymmetric costs.
TourProblem randomProblem(std::mt19937& rng, std::size_t clusters, bool fixed_start) {
  TourProblem p;
  p.portals = clusters * 4;
  std::uniform_real_distribution<double> cost(1.0, 100.0);
  p.cost.resize(p.portals * p.portals);
  for (double& c : p.cost) c = cost(rng);
  if (fixed_start) {
    p.start_cost.resize(p.portals);
    for (double& c : p.start_cost) c = cost(rng);
  }
  p.clusters.resize(clusters);
  for (std::size_t c = 0; c < clusters; ++c) {
    const int base = int(4 * c);
    // Corners 0..3; option o enters at corner o and leaves at corner 3 - o,
    // so every option has its reverse.
    for (int o = 0; o < 4; ++o) p.clusters[c][std::size_t(o)] = {base + o, base + 3 - o, cost(rng) / 10};
  }
  return p;
}

void expectValidTour(const TourProblem& p, const Tour& t) {
  ASSERT_EQ(t.order.size(), p.clusters.size());
  std::vector<int> seen(p.clusters.size(), 0);
  for (int c : t.order) ++seen[std::size_t(c)];
  for (int s : seen) EXPECT_EQ(s, 1);
  EXPECT_NEAR(t.cost, tourCost(p, t), 1e-9 * (1 + t.cost));
}

}  // namespace

TEST(Tour, ReversedOptionSwapsEntryAndExit) {
  std::mt19937 rng(1);
  const TourProblem p = randomProblem(rng, 3, false);
  for (std::size_t c = 0; c < 3; ++c)
    for (int o = 0; o < 4; ++o) {
      const int r = p.reversedOption(c, o);
      ASSERT_GE(r, 0);
      EXPECT_EQ(p.clusters[c][std::size_t(r)].entry, p.clusters[c][std::size_t(o)].exit);
      EXPECT_EQ(p.clusters[c][std::size_t(r)].exit, p.clusters[c][std::size_t(o)].entry);
    }
}

TEST(Tour, RandomMatricesGiveValidToursAndBounds) {
  // Random asymmetric matrices have no geometry (no triangle inequality), so
  // heuristics are far from their optimum; this asks for valid tours, never
  // below the optimum, and a bound never above it.
  std::mt19937 rng(7);
  for (int n = 0; n < 60; ++n) {
    const TourProblem p = randomProblem(rng, 2 + std::size_t(n % 6), n % 2 == 1);
    const Tour exact = exactTour(p), t = solveTour(p, {}, TourSettings{});
    expectValidTour(p, exact);
    expectValidTour(p, t);
    EXPECT_GE(t.cost, exact.cost - 1e-9);
    EXPECT_LE(tourLowerBound(p), exact.cost + 1e-9) << "case " << n;
  }
}

// The lower bound counts each cluster's successor and predecessor once (the
// assignment relaxation): here clusters A and B both have their cheap edge
// into C, and D its cheap edges into both A and B. Counting each
// cluster's cheapest edge alone gives 3; any tour pays 100 once (102), and
// the bound says so.
TEST(Tour, LowerBoundCountsEachSuccessorOnce) {
  enum { A, B, C, D };
  TourProblem p;
  p.portals = 16;
  p.cost.assign(p.portals * p.portals, 100.0);
  p.clusters.resize(4);
  for (int c = 0; c < 4; ++c)
    for (int o = 0; o < 4; ++o) p.clusters[std::size_t(c)][std::size_t(o)] = {4 * c + o, 4 * c + 3 - o, 0.0};
  const auto cheap = [&](int from, int to) {
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) p.cost[std::size_t(4 * from + a) * p.portals + std::size_t(4 * to + b)] = 1.0;
  };
  cheap(A, C);
  cheap(B, C);
  cheap(D, A);
  cheap(D, B);
  const Tour exact = exactTour(p);
  EXPECT_NEAR(exact.cost, 102.0, 1e-9);
  EXPECT_NEAR(tourLowerBound(p), 102.0, 1e-9);
}

TEST(Tour, IterationBudgetIsCountedAndDeterministic) {
  std::mt19937 rng(3);
  const TourProblem p = randomProblem(rng, 12, false);
  TourSettings s;
  s.max_iterations = 500;
  TourReport r1, r2;
  const Tour a = solveTour(p, {}, s, &r1), b = solveTour(p, {}, s, &r2);
  EXPECT_EQ(r1.iterations, 500u);
  EXPECT_FALSE(r1.converged);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.option, b.option);
  EXPECT_EQ(a.cost, b.cost);
  expectValidTour(p, a);
}

TEST(Tour, LargerBudgetContinuesTheSameSearch) {
  // The budget cuts one fixed sequence of candidate moves: a run with budget
  // b evaluates exactly min(b, what the free run evaluates), and as moves
  // and kicks are only kept when they gain, the tour it returns never costs
  // more than with a smaller budget. Every cut point is tried on a stretch
  // of budgets, so a candidate counted twice or not at all shows up.
  std::mt19937 rng(5);
  for (int n = 0; n < 4; ++n) {
    const TourProblem p = randomProblem(rng, 14 + std::size_t(n) * 3, n % 2 == 1);
    TourSettings s;
    s.kicks = 3;
    s.max_iterations = std::size_t(-1);
    TourReport free_run;
    const Tour full = solveTour(p, {}, s, &free_run);
    ASSERT_TRUE(free_run.converged);
    double last = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b <= free_run.iterations + 3; b += 1 + b / 64) {
      s.max_iterations = b;
      TourReport r;
      const Tour t = solveTour(p, {}, s, &r);
      expectValidTour(p, t);
      EXPECT_EQ(r.iterations, std::min(b, free_run.iterations)) << "budget " << b;
      if (b != free_run.iterations) {
        EXPECT_EQ(r.converged, b > free_run.iterations) << "budget " << b;
      }
      EXPECT_LE(t.cost, last) << "budget " << b;
      last = t.cost;
      if (b >= free_run.iterations) {
        EXPECT_EQ(t.order, full.order);
      }
    }
  }
}

TEST(Tour, SeedIsNeverBeaten) {
  // The seed order (Algorithm 1's in the planner) with its best options is
  // a starting point, so the result can only be as cheap or cheaper.
  std::mt19937 rng(11);
  for (int n = 0; n < 20; ++n) {
    const TourProblem p = randomProblem(rng, 10, n % 2 == 0);
    std::vector<int> seed(10);
    for (int k = 0; k < 10; ++k) seed[std::size_t(k)] = k;
    Tour s;
    s.order = seed;
    double best_seed = 1e300;
    // Best options for the seed order, by brute force over 4^10 is too many:
    // the option DP is exact, so compare with any fixed options instead.
    s.option.assign(10, 0);
    best_seed = tourCost(p, s);
    const Tour t = solveTour(p, seed, TourSettings{});
    EXPECT_LE(t.cost, best_seed + 1e-9);
  }
}

// The oracle: 200 random small grids (<= 8 areas in the start's
// region), the model the planner builds (full matrix: every search runs to
// the end), solver against Held-Karp.
TEST(Tour, RandomGridsMatchTheExactOptimum) {
  int cases = 0, matches = 0, tried = 0;
  double worst = 1.0;
  OrderSettings full;
  full.exact_matrix = true;  // every pair exact
  for (unsigned seed = 1; cases < 200 && seed < 5000; ++seed) {
    std::mt19937 rng(seed);
    const int rows = 20 + int(rng() % 20), cols = 24 + int(rng() % 40);
    const GridAssets a = randomAssets(seed, rows, cols, 2 + int(rng() % 4));
    const int dj = 1 + int(rng() % 2);
    const Traversability t = computeTraversability(a, dj);
    if (t.regions == 0) continue;
    const std::vector<InspectionSegment> segments = sampleSegments(t);
    const AreaDecomposition areas = decomposeAreas(segments, t);
    const int region = t.largestRegion();
    std::optional<CellIndex> start;
    if (seed % 4 == 0) {
      for (int k = 0; k < 1000 && !start; ++k) {
        const CellIndex c{int(rng() % std::uint32_t(rows)), int(rng() % std::uint32_t(cols))};
        if (t.isFree(c) && t.regionAt(c) == region) start = c;
      }
    }
    ++tried;
    const OrderModel m = buildOrderModel(segments, areas, t, region, start, full);
    const std::size_t n = m.problem.clusters.size();
    if (n < 2 || n > 8) continue;
    ++cases;
    const Tour exact = exactTour(m.problem);
    std::vector<int> identity(n);
    for (std::size_t k = 0; k < n; ++k) identity[k] = int(k);
    const Tour tour = solveTour(m.problem, identity, TourSettings{});
    expectValidTour(m.problem, tour);
    ASSERT_GE(tour.cost, exact.cost - 1e-9 * (1 + exact.cost));
    const double ratio = exact.cost > 0 ? tour.cost / exact.cost : 1.0;
    worst = std::max(worst, ratio);
    matches += ratio <= 1.0 + 1e-9;
    EXPECT_LE(ratio, 1.05) << "seed " << seed;
    EXPECT_LE(tourLowerBound(m.problem), exact.cost + 1e-9 * (1 + exact.cost)) << "seed " << seed;
  }
  ASSERT_EQ(cases, 200) << "only " << cases << " small instances in " << tried << " grids";
  EXPECT_GE(matches, 190) << "matches the optimum in " << matches << " of 200; worst ratio " << worst;
  std::printf("[ tour ] exact optimum in %d of %d random grids, worst ratio %.4f\n", matches, cases, worst);
}
