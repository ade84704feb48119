#include "climbcover/plan/border_pass.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "climbcover/plan/sensor_footprint.hpp"
#include "climbcover/plan/traversability.hpp"
#include "contours.hpp"

namespace climbcover {
namespace {

// Useless stretches shorter than this are driven through rather than cut:
// a cut costs two connections, which are seldom shorter.
constexpr int kMaxGap = 2;

bool onObstacleBorder(const Traversability& t, CellIndex c) {
  const GridGeometry& g = t.geometry;
  for (int di = -1; di <= 1; ++di)
    for (int dj = -1; dj <= 1; ++dj) {
      const int i = c.i + di, j = c.j + dj;
      if ((di || dj) && g.inside(i, j) && !t.isFree(i, j)) return true;
    }
  return false;
}

// Per cell of a cyclic contour: does its line scan a target cell nothing
// has scanned yet?
std::vector<std::uint8_t> usefulCells(const std::vector<CellIndex>& c, const SensorFootprint& fp,
                                      const std::vector<std::uint16_t>& scanned,
                                      const std::vector<std::uint8_t>& target) {
  const std::size_t n = c.size();
  std::vector<std::uint8_t> useful(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const CellIndex a = c[(k + n - 1) % n], b = c[(k + 1) % n];
    int di = b.i - a.i, dj = b.j - a.j;
    if (n == 1 || (di == 0 && dj == 0)) di = c[k].i - a.i, dj = c[k].j - a.j;  // a spur's tip
    bool hit = false;
    fp.line(c[k], di, dj, [&](std::size_t q) { hit = hit || (target[q] && scanned[q] == 0); });
    useful[k] = hit;
  }
  return useful;
}

// Useful stretches of the cyclic contour c where `keep` holds (border
// cells), gaps under kMaxGap bridged.
void cutPasses(const std::vector<CellIndex>& c, const std::vector<std::uint8_t>& border,
               const std::vector<std::uint8_t>& useful, std::vector<BorderPass>& out) {
  const std::size_t n = c.size();
  // A cell is kept when it is a useful border cell; start the walk right
  // after a cell that is not kept, so no stretch wraps around the start.
  std::vector<std::uint8_t> keep(n);
  for (std::size_t k = 0; k < n; ++k) keep[k] = border[k] && useful[k];
  std::size_t start = n;
  for (std::size_t k = 0; k < n; ++k)
    if (!keep[k]) {
      start = k;
      break;
    }
  if (start == n) {  // useful all round: one loop
    BorderPass p;
    p.cells = c;
    p.closed = n > 2;
    out.push_back(std::move(p));
    return;
  }
  BorderPass cur;
  std::size_t gap = 0;
  for (std::size_t s = 1; s <= n; ++s) {
    const std::size_t k = (start + s) % n;
    if (keep[k]) {
      if (!cur.cells.empty() && gap > 0) {
        if (gap < std::size_t(kMaxGap)) {  // bridge it
          for (std::size_t b = gap; b > 0; --b) cur.cells.push_back(c[(k + n - b) % n]);
        } else {
          out.push_back(std::move(cur));
          cur = BorderPass();
        }
      }
      gap = 0;
      cur.cells.push_back(c[k]);
    } else if (!cur.cells.empty()) {
      // A gap bridged must stay on the border: a non-border cell ends the pass.
      if (!border[k]) {
        out.push_back(std::move(cur));
        cur = BorderPass();
        gap = 0;
      } else {
        ++gap;
      }
    }
  }
  if (!cur.cells.empty()) out.push_back(std::move(cur));
}

double skinDistance(const GridAssets& a, CellIndex p, CellIndex q) {
  const GridGeometry& g = a.geometry;
  const double rp = a.radius[g.index(p)], rq = a.radius[g.index(q)];
  const double u = 0.5 * (rp + rq) * g.dtheta * (p.i - q.i), v = g.dz * (p.j - q.j);
  return std::sqrt(u * u + v * v);
}

}  // namespace

std::vector<BorderPass> traceBorderPasses(const Traversability& t, int region, SensorFootprint& fp,
                                          std::vector<std::uint16_t>& scanned, const std::vector<std::uint8_t>& target) {
  const GridGeometry& g = t.geometry;
  std::vector<std::uint8_t> mask(g.cells());
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) mask[g.index(i, j)] = t.region[g.index(i, j)] == region ? 1 : 0;
  const std::vector<std::vector<ContourPoint>> contours = findContoursList(g.i_max, g.j_max, mask.data());
  std::vector<BorderPass> out;
  std::vector<CellIndex> c;
  for (const auto& contour : contours) {
    c.clear();
    for (const ContourPoint& p : contour) c.push_back({p.y, p.x});
    std::vector<std::uint8_t> border(c.size());
    for (std::size_t k = 0; k < c.size(); ++k) border[k] = onObstacleBorder(t, c[k]);
    const std::vector<std::uint8_t> useful = usefulCells(c, fp, scanned, target);
    const std::size_t first = out.size();
    cutPasses(c, border, useful, out);
    for (std::size_t n = first; n < out.size(); ++n) fp.addRun(out[n].cells, scanned);
  }
  return out;
}

namespace {

// Junctions of the travel order longer than this (transitions between
// areas) are few and are tried for every pass; shorter ones are indexed by
// the column of their start, and a pass tries only those whose start lies
// within the columns where an insertion could still beat the best found.
constexpr double kShortJunctionM = 3.0;

// The travel order as a linked list of runs, with its junctions (run ->
// next run, or run -> nothing at the end): cheapest insertion of a pass
// looks only at the junctions near it, so inserting P passes into R runs
// costs about P x (junctions within a few metres + long junctions) instead
// of P x R (issue 13, "no growth beyond linear").
class Junctions {
 public:
  Junctions(const GridAssets& a, const std::vector<InspectionSegment>& segments, std::vector<BorderPass>& passes,
            const std::vector<RunRef>& route)
      : a_(a), segments_(segments), passes_(passes), by_column_(std::size_t(a.geometry.j_max)) {
    runs_ = route;
    next_.assign(route.size(), -1);
    for (std::size_t n = 0; n + 1 < route.size(); ++n) next_[n] = int(n + 1);
    for (std::size_t n = 0; n < route.size(); ++n) add(int(n), n + 1 < route.size() ? int(n + 1) : -1);
  }

  // Inserts pass b where it adds the least travel: both directions, and for
  // a loop the entries every len/16 cells (leaving from the cell before).
  void insert(int b) {
    BorderPass& p = passes_[std::size_t(b)];
    int pj0 = p.cells.front().j, pj1 = pj0;
    for (const CellIndex& c : p.cells) pj0 = std::min(pj0, c.j), pj1 = std::max(pj1, c.j);
    best_ = Choice{};
    for (int q : long_) consider(q, p);
    const double dz = a_.geometry.dz;
    const int j_max = a_.geometry.j_max;
    for (int d = 0;; ++d) {
      // Any junction starting d columns off the pass's columns adds at
      // least dz d - kShortJunctionM (its start to the pass, less its length).
      if (dz * d - kShortJunctionM > best_.cost) break;
      const int lo = pj0 - d, hi = pj1 + d;
      if (lo < 0 && hi >= j_max) break;
      if (d == 0) {
        for (int j = pj0; j <= pj1; ++j) considerColumn(j, p);
      } else {
        if (lo >= 0) considerColumn(lo, p);
        if (hi < j_max) considerColumn(hi, p);
      }
    }
    if (best_.junction < 0) throw std::logic_error("border passes: no junction to insert into");
    if (p.closed) std::rotate(p.cells.begin(), p.cells.begin() + std::ptrdiff_t(best_.rotate), p.cells.end());
    if (best_.reverse) std::reverse(p.cells.begin(), p.cells.end());
    Junction& q = junctions_[std::size_t(best_.junction)];
    q.alive = false;
    const int node = int(runs_.size());
    runs_.push_back({true, b});
    next_.push_back(q.to);
    next_[std::size_t(q.from)] = node;
    const int from = q.from, to = q.to;  // add() may move junctions_
    add(from, node);
    add(node, to);
  }

  // The travel order, from the first run.
  std::vector<RunRef> route() const {
    std::vector<RunRef> out;
    out.reserve(runs_.size());
    for (int n = runs_.empty() ? -1 : 0; n >= 0; n = next_[std::size_t(n)]) out.push_back(runs_[std::size_t(n)]);
    return out;
  }

 private:
  struct Junction {
    int from = -1, to = -1;  // nodes; to = -1: the end of the order
    CellIndex x, y;
    double length = 0;
    bool alive = true;
  };
  struct Choice {
    double cost = std::numeric_limits<double>::infinity();
    int junction = -1;
    std::size_t rotate = 0;
    bool reverse = false;
  };

  CellIndex first(int node) const { return runBegin(segments_, passes_, runs_[std::size_t(node)]); }
  CellIndex last(int node) const { return runEnd(segments_, passes_, runs_[std::size_t(node)]); }

  void add(int from, int to) {
    Junction q;
    q.from = from;
    q.to = to;
    q.x = last(from);
    q.y = to >= 0 ? first(to) : q.x;
    q.length = to >= 0 ? skinDistance(a_, q.x, q.y) : 0;
    const int id = int(junctions_.size());
    junctions_.push_back(q);
    if (q.length > kShortJunctionM)
      long_.push_back(id);
    else
      by_column_[std::size_t(q.x.j)].push_back(id);
  }

  void considerColumn(int j, const BorderPass& p) {
    for (int q : by_column_[std::size_t(j)]) consider(q, p);
  }

  // The cheapest way into junction q; kept when it beats the best so far,
  // ties going to the older junction (the earlier in the first order).
  void consider(int id, const BorderPass& p) {
    const Junction& q = junctions_[std::size_t(id)];
    if (!q.alive) return;
    const bool has_next = q.to >= 0;
    Choice c;
    c.junction = id;
    const std::size_t len = p.cells.size();
    if (p.closed) {
      // Enter at a cell near x, go round, leave from the cell before it.
      const std::size_t stride = std::max<std::size_t>(1, len / 16);
      for (std::size_t r = 0; r < len; r += stride) {
        const double cost = skinDistance(a_, q.x, p.cells[r]) +
                            (has_next ? skinDistance(a_, p.cells[(r + len - 1) % len], q.y) : 0) - q.length;
        if (cost < c.cost) c.cost = cost, c.rotate = r;
      }
    } else {
      for (bool reverse : {false, true}) {
        const CellIndex in = reverse ? p.end() : p.begin(), out = reverse ? p.begin() : p.end();
        const double cost = skinDistance(a_, q.x, in) + (has_next ? skinDistance(a_, out, q.y) : 0) - q.length;
        if (cost < c.cost) c.cost = cost, c.reverse = reverse;
      }
    }
    if (c.cost < best_.cost || (c.cost == best_.cost && id < best_.junction)) best_ = c;
  }

  const GridAssets& a_;
  const std::vector<InspectionSegment>& segments_;
  std::vector<BorderPass>& passes_;
  std::vector<RunRef> runs_;  // per node
  std::vector<int> next_;     // per node, -1 at the end
  std::vector<Junction> junctions_;
  std::vector<std::vector<int>> by_column_;  // short junctions by the column of their start
  std::vector<int> long_;
  Choice best_;
};

}  // namespace

void insertBorderPasses(const GridAssets& a, const std::vector<InspectionSegment>& segments,
                        const std::vector<int>& area_of, std::vector<BorderPass>& passes, std::vector<RunRef>& route) {
  std::size_t b0 = 0;
  if (route.empty() && !passes.empty()) route.push_back({true, int(b0++)});  // nothing to join: the first leads
  if (!route.empty()) {
    Junctions order(a, segments, passes, route);
    for (std::size_t b = b0; b < passes.size(); ++b) order.insert(int(b));
    route = order.route();
  }
  settleBorderPasses(segments, area_of, passes, route);
}

void settleBorderPasses(const std::vector<InspectionSegment>& segments, const std::vector<int>& area_of,
                        std::vector<BorderPass>& passes, std::vector<RunRef>& route) {
  // Areas and junctions, in travel order. A pass trimmed to nothing here is
  // dropped below, so the cell before the next one is the end of the last
  // run that still has cells (never the back of an empty pass: ASan found
  // that read past the end of a pass emptied by its own junctions).
  int area = -1;
  std::optional<CellIndex> previous_end;
  for (std::size_t n = 0; n < route.size(); ++n) {
    if (!route[n].border) {
      area = area_of[std::size_t(route[n].index)];
      previous_end = runEnd(segments, passes, route[n]);
      continue;
    }
    BorderPass& p = passes[std::size_t(route[n].index)];
    p.area = area;
    if (previous_end && !p.cells.empty() && p.cells.front() == *previous_end) p.cells.erase(p.cells.begin());
    if (n + 1 < route.size() && !p.cells.empty() && !route[n + 1].border && p.cells.back() == runBegin(segments, passes, route[n + 1]))
      p.cells.pop_back();
    if (p.cells.size() < 3) p.closed = false;
    if (!p.cells.empty()) previous_end = p.cells.back();
  }
  // Drop the passes left empty, renumbering the rest in travel order.
  std::vector<BorderPass> kept;
  std::vector<RunRef> out;
  for (const RunRef& r : route) {
    if (!r.border) {
      out.push_back(r);
      continue;
    }
    BorderPass& p = passes[std::size_t(r.index)];
    if (p.cells.empty()) continue;
    // An empty pass dropped may leave two equal cells side by side; a
    // pass that now begins where the run before it ends loses that cell.
    if (!out.empty() && p.cells.front() == runEnd(segments, kept, out.back())) {
      p.cells.erase(p.cells.begin());
      if (p.cells.empty()) continue;
    }
    out.push_back({true, int(kept.size())});
    kept.push_back(std::move(p));
  }
  passes = std::move(kept);
  route = std::move(out);
}

}  // namespace climbcover
