#include "climbcover/plan/border_pass.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "climbcover/plan/planner.hpp"
#include "climbcover/plan/sensor_footprint.hpp"
#include "test_grids.hpp"

using namespace climbcover;
using namespace climbcover::testing;

namespace {

// A barrel with a hatch and a wing root across the seam, as on an airliner.
GridAssets hatchAndWing() {
  GridAssets a = cylinder(80, 90, 2.0, 0.24);
  paintRect(a, 20, 20, 10, 6, label::kHatch);
  paintRect(a, 75, 50, 12, 25, label::kWing);  // rows 75..79 and 0..6
  return a;
}

// Skin distance from the robot at cell c (its radius) to cell o, around the ring.
double skinDistance(const GridAssets& a, CellIndex c, CellIndex o) {
  const GridGeometry& g = a.geometry;
  const int rows = std::min(std::abs(c.i - o.i), g.i_max - std::abs(c.i - o.i));
  const double u = a.radius[g.index(c)] * g.dtheta * rows, v = g.dz * (c.j - o.j);
  return std::sqrt(u * u + v * v);
}

}  // namespace

TEST(BorderPass, ScanTheMarginTheSweepLeaves) {
  const GridAssets a = hatchAndWing();
  const Plan p = plan(a, PlannerSettings{});
  ASSERT_FALSE(p.borders.empty());
  const GridGeometry& g = a.geometry;
  // The sweep alone (inspection waypoints) leaves margin cells farther than
  // half the sensor from any of them; with the border passes every
  // traversable cell has a scanning waypoint within half the sensor width.
  std::size_t missed_by_sweep = 0, missed = 0;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      if (!p.grids.traversable[g.index(i, j)]) continue;
      double sweep = 1e9, any = 1e9;
      for (const Waypoint& w : p.waypoints) {
        if (w.kind == WaypointKind::connect) continue;
        const double d = skinDistance(a, w.cell, {i, j});
        any = std::min(any, d);
        if (w.kind == WaypointKind::inspect) sweep = std::min(sweep, d);
      }
      missed_by_sweep += sweep > 0.4;
      missed += any > 0.4;
    }
  EXPECT_GT(missed_by_sweep, 20u);
  EXPECT_EQ(missed, 0u);
  // The planner's own model agrees: all of the traversable skin is scanned.
  EXPECT_EQ(p.stats.model_scanned_cells, p.stats.model_traversable_cells);
  EXPECT_GT(p.stats.model_mean_multiplicity, 1.0);
  EXPECT_LT(p.stats.model_mean_multiplicity, 1.5);
}

TEST(BorderPass, FollowTheBorderAtTheClearance) {
  const GridAssets a = hatchAndWing();
  const Plan p = plan(a, PlannerSettings{});
  const GridGeometry& g = a.geometry;
  std::size_t traced = 0;
  for (const BorderPass& b : p.borders) {
    ASSERT_FALSE(b.cells.empty());
    for (std::size_t n = 0; n < b.cells.size(); ++n) {
      const CellIndex c = b.cells[n];
      ASSERT_TRUE(p.grids.isFree(c));
      ASSERT_EQ(p.grids.regionAt(c), p.start_region);
      if (n > 0) {
        const CellIndex u = b.cells[n - 1];
        ASSERT_TRUE(u != c && std::abs(u.i - c.i) <= 1 && std::abs(u.j - c.j) <= 1);
        ASSERT_FALSE(g.crossesSeam(u.i, c.i));
      }
    }
    if (b.cells.size() <= 2) continue;  // reach passes: two cells beside a pocket
    ++traced;
    // Every cell of a traced pass lies on the free boundary: beside a cell
    // within the clearance of an obstacle, so at most one cell farther.
    for (CellIndex c : b.cells) {
      bool beside = false;
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj)
          if (g.inside(c.i + di, c.j + dj) && !p.grids.isFree(c.i + di, c.j + dj)) beside = true;
      EXPECT_TRUE(beside) << c.i << "," << c.j;
    }
  }
  EXPECT_GE(traced, 2u);  // around the hatch and along the wing root
}

TEST(BorderPass, AddLittleConnectingTravel) {
  // The passes go where they cost least: the connecting length grows by
  // less than the passes' own length would cost as separate trips.
  const GridAssets a = hatchAndWing();
  const Plan p = plan(a, PlannerSettings{});
  // Straight-line travel between the runs' ends, with and without the passes.
  double segments_only = 0;
  CellIndex here = p.start;
  for (const RunRef& r : p.route) {
    if (r.border) continue;
    const InspectionSegment& k = p.segments[std::size_t(r.index)];
    segments_only += (a.point(here.i, here.j) - a.point(k.begin().i, k.begin().j)).norm();
    here = k.end();
  }
  double with_passes = 0;
  here = p.start;
  for (const RunRef& r : p.route) {
    const CellIndex b = r.border ? p.borders[std::size_t(r.index)].begin() : p.segments[std::size_t(r.index)].begin();
    const CellIndex e = r.border ? p.borders[std::size_t(r.index)].end() : p.segments[std::size_t(r.index)].end();
    with_passes += (a.point(here.i, here.j) - a.point(b.i, b.j)).norm();
    here = e;
  }
  EXPECT_LT(with_passes - segments_only, 0.5 * p.stats.border_length_m + 1.0);
  for (const BorderPass& b : p.borders) EXPECT_GE(b.area, 0);
}

TEST(BorderPass, PaperSpacingHasNone) {
  PlannerSettings s;
  s.spacing = PlanSpacing::paper;
  const Plan p = plan(hatchAndWing(), s);
  EXPECT_TRUE(p.borders.empty());
  for (const Waypoint& w : p.waypoints) EXPECT_NE(w.kind, WaypointKind::border);
}

namespace {

// The cheapest insertion as first written (every pass against every
// position of the order, P x R), the oracle for the indexed one.
double ringless(const GridAssets& a, CellIndex p, CellIndex q) {  // the planner's metric: no wrap
  const GridGeometry& g = a.geometry;
  const double rp = a.radius[g.index(p)], rq = a.radius[g.index(q)];
  const double u = 0.5 * (rp + rq) * g.dtheta * (p.i - q.i), v = g.dz * (p.j - q.j);
  return std::sqrt(u * u + v * v);
}

void bruteForceInsertion(const GridAssets& a, const std::vector<InspectionSegment>& segments,
                         std::vector<BorderPass>& passes, std::vector<RunRef>& route) {
  const auto first = [&](const RunRef& r) { return runBegin(segments, passes, r); };
  const auto last = [&](const RunRef& r) { return runEnd(segments, passes, r); };
  for (std::size_t b = 0; b < passes.size(); ++b) {
    BorderPass& p = passes[b];
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_at = route.size(), best_rotate = 0;
    bool best_reverse = false;
    const std::size_t len = p.cells.size();
    for (std::size_t n = 1; n <= route.size(); ++n) {
      const CellIndex x = last(route[n - 1]);
      const bool has_next = n < route.size();
      const CellIndex y = has_next ? first(route[n]) : x;
      const double base = has_next ? ringless(a, x, y) : 0;
      if (p.closed) {
        for (std::size_t r = 0; r < len; r += std::max<std::size_t>(1, len / 16)) {
          const double cost = ringless(a, x, p.cells[r]) + (has_next ? ringless(a, p.cells[(r + len - 1) % len], y) : 0) - base;
          if (cost < best) best = cost, best_at = n, best_rotate = r, best_reverse = false;
        }
        continue;
      }
      for (bool reverse : {false, true}) {
        const CellIndex in = reverse ? p.end() : p.begin(), out = reverse ? p.begin() : p.end();
        const double cost = ringless(a, x, in) + (has_next ? ringless(a, out, y) : 0) - base;
        if (cost < best) best = cost, best_at = n, best_reverse = reverse;
      }
    }
    if (p.closed) std::rotate(p.cells.begin(), p.cells.begin() + std::ptrdiff_t(best_rotate), p.cells.end());
    if (best_reverse) std::reverse(p.cells.begin(), p.cells.end());
    route.insert(route.begin() + std::ptrdiff_t(best_at), RunRef{true, int(b)});
  }
}

}  // namespace

// The indexed insertion (linear in the runs) chooses exactly what trying
// every pass at every position of the order chooses: on random orders with
// long jumps between areas, open passes and loops, and radii that differ
// per cell (so that no two insertions cost the same).
TEST(BorderPass, InsertionMatchesTryingEveryPosition) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    std::mt19937 rng(seed);
    GridAssets a = cylinder(60, 300, 2.0, 0.24);
    std::uniform_real_distribution<float> radius(1.0f, 2.5f);
    for (float& r : a.radius) r = radius(rng);
    const GridGeometry& g = a.geometry;
    // Each pass in a block of 5 columns of its own, the segments in the
    // other blocks: no pass begins or ends where another run does, so the
    // junction trimming keeps every cell; the passes lie across the
    // junctions between the segments around them.
    std::vector<int> blocks(60);
    for (int n = 0; n < 60; ++n) blocks[std::size_t(n)] = 5 * n;
    std::shuffle(blocks.begin(), blocks.end(), rng);
    std::vector<InspectionSegment> segments;
    std::vector<int> area_of;
    const int count = 20 + int(seed * 7);
    for (int k = 0; k < count; ++k) {
      InspectionSegment s;
      s.j = blocks[15 + rng() % 45] + int(rng() % 5);
      s.i_first = int(rng() % 40);
      s.i_last = s.i_first + int(rng() % 20);
      s.reversed = rng() % 2;
      segments.push_back(s);
      area_of.push_back(k / 5);
    }
    std::vector<RunRef> route;
    for (int k = 0; k < count; ++k) route.push_back({false, k});
    if (seed % 2)
      std::shuffle(route.begin() + 1, route.end(), rng);  // long jumps between runs
    else  // along the axis: short junctions, as in a sweep
      std::sort(route.begin(), route.end(), [&](const RunRef& x, const RunRef& y) {
        return segments[std::size_t(x.index)].j < segments[std::size_t(y.index)].j;
      });
    std::vector<BorderPass> passes;
    for (int b = 0; b < 15; ++b) {
      BorderPass p;
      CellIndex c{int(rng() % 52), blocks[std::size_t(b)] + int(rng() % 2)};
      if (b % 4 == 0) {  // a loop round a 3 x 3 block
        for (int di = 0; di < 4; ++di) p.cells.push_back({c.i + di, c.j});
        for (int dj = 1; dj < 4; ++dj) p.cells.push_back({c.i + 3, c.j + dj});
        for (int di = 2; di >= 0; --di) p.cells.push_back({c.i + di, c.j + 3});
        for (int dj = 2; dj >= 1; --dj) p.cells.push_back({c.i, c.j + dj});
        p.closed = true;
      } else {  // a walk along i, one column
        for (int n = 0, len = 1 + int(rng() % 8); n < len; ++n) p.cells.push_back({c.i + n, c.j});
      }
      for (const CellIndex& q : p.cells) ASSERT_TRUE(g.inside(q.i, q.j));
      passes.push_back(p);
    }
    std::vector<BorderPass> expected_passes = passes;
    std::vector<RunRef> expected_route = route;
    bruteForceInsertion(a, segments, expected_passes, expected_route);
    insertBorderPasses(a, segments, area_of, passes, route);
    // insertBorderPasses renumbers the passes in travel order.
    ASSERT_EQ(route.size(), expected_route.size()) << seed;
    int area = -1;
    for (std::size_t n = 0; n < route.size(); ++n) {
      ASSERT_EQ(route[n].border, expected_route[n].border) << seed << " at " << n;
      if (!route[n].border) {
        EXPECT_EQ(route[n].index, expected_route[n].index) << seed << " at " << n;
        area = area_of[std::size_t(route[n].index)];
        continue;
      }
      const BorderPass &got = passes[std::size_t(route[n].index)], &want = expected_passes[std::size_t(expected_route[n].index)];
      EXPECT_EQ(got.cells, want.cells) << seed << " at " << n;
      EXPECT_EQ(got.area, area) << seed << " at " << n;
    }
  }
}

namespace {

// A barrel that tapers along the axis from 2 m to a 3 mm tip (where the
// whole ring is shorter than the sensor line and a diagonal line winds
// round it), the radius jittered per cell when `noisy` (so that a robot
// cell's metric differs from its target's), with random hatches and
// windows.
GridAssets taperedWithHatches(unsigned seed, bool noisy, double dz = 0.24, float spread = 0.1f, int rows = 0) {
  GridAssets a = randomAssets(seed, rows ? rows : 48 + int(seed % 3) * 8, dz < 0.2 ? 140 : 70, 6);
  a.geometry.dz = dz;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(1 - spread, 1 + spread);
  const GridGeometry& g = a.geometry;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j)
      a.radius[g.index(i, j)] = float(2.0 * std::pow(0.0015, double(j) / (g.j_max - 1))) * (noisy ? jitter(rng) : 1.0f);
  return a;
}

// The reach search as first written, the oracle for the fast one: every
// cell of the region within l_sensor / 2 of the target (in the target's
// metric), nearest first, each direction's line traced.
void bruteForceReach(const Traversability& t, int region, SensorFootprint& fp, std::vector<std::uint16_t>& scanned,
                     const std::vector<std::uint8_t>& target, std::vector<BorderPass>& passes) {
  const GridGeometry& g = t.geometry;
  const double h = fp.width() / 2;
  struct Candidate {
    double d;
    CellIndex f;
  };
  std::vector<Candidate> near;
  for (int j = 0; j < g.j_max; ++j)
    for (int i = 0; i < g.i_max; ++i) {
      const std::size_t k = g.index(i, j);
      if (!target[k] || scanned[k] || t.free[k]) continue;
      const double rm = fp.rowMetres(k), cm = fp.columnMetres(k);
      const int rows = std::min(g.i_max / 2, int(std::ceil(h / rm))), cols = int(std::ceil(h / cm));
      near.clear();
      for (int dj = -cols; dj <= cols; ++dj) {
        const int jj = j + dj;
        if (jj < 0 || jj >= g.j_max) continue;
        for (int di = -rows; di <= rows; ++di) {
          const int ii = g.wrapRow(i + di);
          if (t.region[g.index(ii, jj)] != region) continue;
          const double u = di * rm, v = dj * cm;
          if (u * u + v * v <= h * h) near.push_back({std::sqrt(u * u + v * v), {ii, jj}});
        }
      }
      std::stable_sort(near.begin(), near.end(), [](const Candidate& a, const Candidate& b) { return a.d < b.d; });
      bool placed = false;
      for (const Candidate& c : near) {
        const std::size_t kf = g.index(c.f);
        const double frm = fp.rowMetres(kf), fcm = fp.columnMetres(kf);
        int off_i = i - c.f.i;
        if (off_i > g.i_max / 2) off_i -= g.i_max;
        if (off_i < -g.i_max / 2) off_i += g.i_max;
        const double ou = off_i * frm, ov = (j - c.f.j) * fcm, slack = 0.5 * (frm + fcm) + 1e-9;
        const bool ring_short = g.i_max * frm <= fp.width() + 2 * frm;
        for (int si = -1; si <= 1 && !placed; ++si)
          for (int sj = -1; sj <= 1 && !placed; ++sj) {
            const CellIndex n{c.f.i + si, c.f.j + sj};
            if ((!si && !sj) || !g.inside(n.i, n.j) || t.region[g.index(n)] != region) continue;
            const double tu = si * frm, tv = sj * fcm;
            if (!ring_short && std::abs(ou * tu + ov * tv) > slack * std::sqrt(tu * tu + tv * tv)) continue;
            bool hit = false;
            fp.line(c.f, si, sj, [&](std::size_t q) { hit = hit || q == k; });
            if (!hit) continue;
            BorderPass p;
            p.cells = {c.f, n};
            fp.addRun(p.cells, scanned);
            passes.push_back(std::move(p));
            placed = true;
          }
        if (placed) break;
      }
    }
}

}  // namespace

// SensorFootprint::covers answers exactly what tracing the line answers,
// for every direction, on a tapered, jittered skin whose tip ring is
// shorter than the line (the line winds round it) and across the seam.
TEST(BorderPass, LineTestMatchesTheTracedLine) {
  std::size_t on = 0, asked = 0, wrong = 0;
  std::string first;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const GridAssets a = taperedWithHatches(seed, seed % 2 == 1);
    const GridGeometry& g = a.geometry;
    const SensorFootprint fp(a, 0.8);
    std::vector<std::uint8_t> visited(g.cells());
    for (std::size_t at = seed; at < g.cells(); at += 37) {
      const CellIndex c = g.cell(at);
      for (int si = -1; si <= 1; ++si)
        for (int sj = -1; sj <= 1; ++sj) {
          if (!si && !sj) continue;
          std::vector<std::size_t> line;
          fp.line(c, si, sj, [&](std::size_t q) { visited[q] = 1, line.push_back(q); });
          for (int j = std::max(0, c.j - 5); j < std::min(g.j_max, c.j + 6); ++j)
            for (int i = 0; i < g.i_max; ++i) {
              const std::size_t k = g.index(i, j);
              if (fp.covers(c, si, sj, k) != (visited[k] != 0) && wrong++ == 0)
                first = "seed " + std::to_string(seed) + " at " + std::to_string(c.i) + "," + std::to_string(c.j) +
                        " dir " + std::to_string(si) + "," + std::to_string(sj) + " cell " + std::to_string(i) + "," +
                        std::to_string(j);
              on += visited[k];
              ++asked;
            }
          for (std::size_t q : line) visited[q] = 0;
        }
    }
  }
  EXPECT_EQ(wrong, 0u) << "first: " << first;
  EXPECT_GT(on, asked / 50);  // not a grid of misses
}

// The reach search along the lines through each target places exactly the
// passes the search over the whole disc places, in the same order: on
// tapered skins down to a tip where the ring is shorter than the line,
// uniform around the ring and jittered per cell, after a sparse sweep that
// leaves many targets.
TEST(BorderPass, ReachSearchMatchesTheDisc) {
  std::size_t placed = 0;
  for (unsigned seed = 1; seed <= 11; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    // Fine columns (dz 0.06 m: a disc 15 columns wide) on two seeds. Seeds
    // 9 to 11: a grid fine both ways (160 rows, dz 0.03 m), where the disc
    // is larger than the lines and the lines are searched, with R jittered
    // by up to 60, 30 and 5 % from cell to cell: a diagonal line from a robot cell
    // then runs at a slope of its own metric, not the target's, and near the
    // tip it winds round the ring (the diagonal bands of addReachPasses).
    const bool rough = seed > 8;
    const GridAssets a = rough ? taperedWithHatches(seed, true, 0.03, std::array<float, 3>{0.6f, 0.3f, 0.05f}[seed - 9], 160)
                               : taperedWithHatches(seed, seed % 2 == 0, seed <= 2 ? 0.06 : 0.24);
    const Plan p = plan(a, PlannerSettings{});
    const GridGeometry& g = a.geometry;
    SensorFootprint fp(a, p.sensor_width);
    std::vector<std::uint16_t> scanned(g.cells(), 0);
    // Every third segment only: the rest of the skin is the targets'.
    for (std::size_t n = 0; n < p.segments.size(); n += 3) {
      const InspectionSegment& s = p.segments[n];
      if (p.grids.regionAt(s.begin()) != p.start_region) continue;
      std::vector<CellIndex> cells;
      for (int m = 0; m < s.cells(); ++m) cells.push_back(s.at(m));
      fp.addRun(cells, scanned);
    }
    std::vector<std::uint16_t> want_scanned = scanned, got_scanned = scanned;
    std::vector<BorderPass> want, got;
    bruteForceReach(p.grids, p.start_region, fp, want_scanned, p.grids.traversable, want);
    addReachPasses(p.grids, p.start_region, fp, got_scanned, p.grids.traversable, got);
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t n = 0; n < got.size(); ++n) EXPECT_EQ(got[n].cells, want[n].cells) << "pass " << n;
    EXPECT_EQ(got_scanned, want_scanned);
    placed += got.size();
  }
  EXPECT_GT(placed, 40u);
}
