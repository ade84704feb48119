// Reach passes (issue 13): two-cell border passes for the pockets the
// robot cannot enter but its sensor can reach (border_pass.hpp). Apart from
// the tracing and the insertion of the border passes so that each file
// stays readable.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "climbcover/plan/border_pass.hpp"
#include "climbcover/plan/sensor_footprint.hpp"
#include "climbcover/plan/traversability.hpp"
#include "large_buffer.hpp"

namespace climbcover {
namespace {

// Whether a robot cell kc, di rows and dj columns (both non-zero) from a
// target, might put its line over the target: a necessary condition of
// the candidate test in addReachPasses, cheap enough to ask of every cell
// of the disc. Off its row and its column only a diagonal line can (a line
// along the meridian covers its own row, one across the axis its own
// column), so a neighbour of the region must lie diagonally; and where the
// ring is not short the test skips a diagonal whose travel direction puts
// the target more than limit = slack |step| from the line: |x +- y| >
// limit for all four, x = off_i rm^2 and y = dj cm^2 (rm, cm the robot
// cell's metric, |off_i| = |di| as |di| <= i_max / 2), that is
// ||x| - |y|| > limit. Bounded here with |step| <= rm + cm, without the
// square root, and widened by 1e-9 against rounding.
bool mayReachDiagonally(const Traversability& t, int region, const SensorFootprint& fp, CellIndex c, int di, int dj) {
  const GridGeometry& g = t.geometry;
  const std::size_t kc = g.index(c);
  const double frm = fp.rowMetres(kc), fcm = fp.columnMetres(kc);
  if (!(g.i_max * frm <= fp.width() + 2 * frm)) {  // the ring is not short
    const double s = frm + fcm, limit = (0.5 * s + 1e-9) * s;
    const double x = std::abs(di) * frm * frm, y = std::abs(dj) * fcm * fcm;
    if (y > (x + limit) * (1 + 1e-9) || x > (y + limit) * (1 + 1e-9)) return false;
  }
  for (int si : {-1, 1})
    for (int sj : {-1, 1})
      if (g.inside(c.i + si, c.j + sj) && t.region[g.index(c.i + si, c.j + sj)] == region) return true;
  return false;
}

// The same for a robot cell c in the target's column, di != 0 rows from
// it: a line along the meridian covers c's row only; across the axis (a
// neighbour of the region beside c in its row) the line is the band of m
// = floor(h / rm + 1e-9) rows each side, the whole column where 2 m + 1 >=
// i_max (SensorFootprint::covers, as it computes it; the target is |di|
// rows round the ring); a diagonal line passes the skip by the travel
// direction only where |di| rm^2 <= limit, bounded as above. Near a tip,
// where the ring is a few millimetres round, most cells of the target's
// column have no neighbour across the axis and fail here.
bool mayReachInColumn(const Traversability& t, int region, const SensorFootprint& fp, CellIndex c, int di) {
  const GridGeometry& g = t.geometry;
  const auto in = [&](int si, int sj) { return g.inside(c.i + si, c.j + sj) && t.region[g.index(c.i + si, c.j + sj)] == region; };
  const double frm = fp.rowMetres(g.index(c));
  if (in(0, -1) || in(0, 1)) {
    const int m = int(std::floor(fp.width() / 2 / frm + 1e-9));
    if (2 * std::int64_t(m) + 1 >= g.i_max || std::abs(di) <= m) return true;
  }
  if (!(in(-1, -1) || in(-1, 1) || in(1, -1) || in(1, 1))) return false;
  if (g.i_max * frm <= fp.width() + 2 * frm) return true;  // the ring is short: no skip
  const double fcm = fp.columnMetres(g.index(c)), s = frm + fcm, limit = (0.5 * s + 1e-9) * s;
  return std::abs(di) * frm * frm <= limit * (1 + 1e-9);
}

// Per column, what the reach search needs of the region's cells, built
// when a target's disc first reaches the column. Near the nose and tail
// tips the disc of a target is its whole ring, hundreds of rows of which
// some are the region's, and most of those cannot put a line over a target
// in another column: the search visits the region rows of a column only,
// and off the target's column only those whose reach allows it.
class ReachColumns {
 public:
  struct Column {
    bool built = false, reach_built = false;
    // The most columns per metre a line from the column's region cells
    // crosses (from their largest row width), and the least and most
    // (cm / rm)^2 of them: the rows per column of a diagonal line.
    double rate = 0, slope_lo = std::numeric_limits<double>::infinity(), slope_hi = 0;
    // For a disc that is the whole ring: the region rows of reach >= 1
    // with their reach, and those of reach 0 (see reachOf).
    std::vector<std::pair<int, int>> far;
    std::vector<int> own;
    // The row offsets |di| from which mayReachDiagonally lets a region
    // cell of the column reach a target |dj| columns away lie within
    // |dj| diag_lo - diag_l .. |dj| diag_hi + diag_l (diagonalRows): the
    // least and most (cm / rm)^2, and the most limit / rm^2, over the
    // region cells the skip bounds. diag_full: some cell is not bounded
    // (the ring is short, or the metric is not finite).
    double diag_lo = std::numeric_limits<double>::infinity(), diag_hi = 0, diag_l = 0;
    bool diag_full = false;
  };

  ReachColumns(const Traversability& t, int region, const SensorFootprint& fp)
      : t_(t),
        fp_(fp),
        region_(region),
        words_((std::size_t(t.geometry.i_max) + 63) / 64),
        columns_(std::size_t(t.geometry.j_max)),
        rows_(std::size_t(t.geometry.j_max) * words_, 0) {}

  const Column& at(int j) {
    Column& c = columns_[std::size_t(j)];
    if (!c.built) build(j, c);
    return c;
  }
  const Column& withReach(int j) {
    Column& c = columns_[std::size_t(j)];
    if (!c.built) build(j, c);
    if (!c.reach_built) buildReach(j, c);
    return c;
  }

  // The row offsets [lo, hi] (lo >= 1) that may hold a region cell of
  // column j that mayReachDiagonally lets through for a target a >= 1
  // columns away: it passes only where x = |di| rm^2 and y = a cm^2 satisfy
  // y <= (x + limit)(1 + 1e-9) and x <= (y + limit)(1 + 1e-9), that is
  // a d / (1 + 1e-9) - l <= |di| <= (a d + l)(1 + 1e-9), d = (cm / rm)^2
  // and l = limit / rm^2; widened by 1e-6 and a row each side against
  // rounding. Every row where a cell is not bounded.
  std::pair<int, int> diagonalRows(int j, int a, int rows) {
    const Column& c = at(j);
    if (c.diag_full) return {1, rows};
    if (!(c.diag_hi > 0)) return {1, 0};  // no region cell
    const double lo = std::floor(a * c.diag_lo * (1 - 1e-6) - c.diag_l * (1 + 1e-6)) - 1;
    const double hi = std::ceil((a * c.diag_hi + c.diag_l) * (1 + 1e-6)) + 1;
    return {int(std::max(1.0, lo)), int(std::min(double(rows), hi))};
  }

  // Calls visit(i) for the region rows of column j in [lo, hi], which may
  // run past either end of the ring by less than one ring (it wraps).
  template <class Visit>
  void forRows(int j, int lo, int hi, Visit&& visit) {
    at(j);
    const std::uint64_t* bits = &rows_[std::size_t(j) * words_];
    const auto piece = [&](int a, int b) {
      for (int w = a >> 6; w <= b >> 6; ++w) {
        std::uint64_t m = bits[w];
        if (w == a >> 6) m &= ~std::uint64_t(0) << (a & 63);
        if (w == b >> 6 && (b & 63) != 63) m &= (std::uint64_t(1) << ((b & 63) + 1)) - 1;
        for (; m; m &= m - 1) visit(w * 64 + __builtin_ctzll(m));
      }
    };
    wrapped(lo, hi, piece);
  }
  // The same over the column's far list (withReach first), calling
  // visit(i, reach).
  template <class Visit>
  void forFar(int j, int lo, int hi, Visit&& visit) {
    forSorted(at(j).far, [](const std::pair<int, int>& f) { return f.first; }, lo, hi,
              [&](const std::pair<int, int>& f) { visit(f.first, f.second); });
  }

 private:
  // visit(e) for the entries e of `list` (ascending by row(e)) whose row
  // lies in [lo, hi], wrapped round the ring.
  template <class List, class Row, class Visit>
  void forSorted(const List& list, Row&& row, int lo, int hi, Visit&& visit) const {
    const auto piece = [&](int a, int b) {
      auto r = std::lower_bound(list.begin(), list.end(), a, [&](const auto& e, int x) { return row(e) < x; });
      for (; r != list.end() && row(*r) <= b; ++r) visit(*r);
    };
    wrapped(lo, hi, piece);
  }
  // piece(a, b) for the pieces in [0, i_max) of the rows [lo, hi], which
  // may run past either end of the ring by less than one ring, in
  // ascending order of the pieces' rows.
  template <class Piece>
  void wrapped(int lo, int hi, Piece&& piece) const {
    const int i_max = t_.geometry.i_max;
    if (hi - lo + 1 >= i_max) {
      piece(0, i_max - 1);
    } else if (lo < 0) {
      piece(0, hi);
      piece(lo + i_max, i_max - 1);
    } else if (hi >= i_max) {
      piece(0, hi - i_max);
      piece(lo, i_max - 1);
    } else {
      piece(lo, hi);
    }
  }

  // The region's rows as bits, and the metric bounds of the column.
  void build(int j, Column& c) {
    const GridGeometry& g = t_.geometry;
    c.built = true;
    std::uint64_t* bits = &rows_[std::size_t(j) * words_];
    double max_rm = 0;
    for (int i = 0; i < g.i_max; ++i) {
      const std::size_t q = g.index(i, j);
      if (t_.region[q] != region_) continue;
      bits[i >> 6] |= std::uint64_t(1) << (i & 63);
      max_rm = std::max(max_rm, fp_.rowMetres(q));
      const double r = fp_.columnMetres(q) / fp_.rowMetres(q), sl = r * r;
      c.slope_lo = std::min(c.slope_lo, sl);
      c.slope_hi = std::max(c.slope_hi, sl);
      // As mayReachDiagonally tests it.
      const double frm = fp_.rowMetres(q), fcm = fp_.columnMetres(q);
      if (!(g.i_max * frm <= fp_.width() + 2 * frm)) {
        const double s = frm + fcm, l = (0.5 * s + 1e-9) * s / (frm * frm), d = fcm * fcm / (frm * frm);
        if (std::isfinite(l) && std::isfinite(d)) {
          c.diag_lo = std::min(c.diag_lo, d);
          c.diag_hi = std::max(c.diag_hi, d);
          c.diag_l = std::max(c.diag_l, l);
          continue;
        }
      }
      c.diag_full = true;
    }
    c.rate = max_rm / (std::sqrt(max_rm * max_rm + g.dz * g.dz) * g.dz);
  }

  // The farthest column offset from which the line of region cell (i, j)
  // may pass over a target off its row, whatever the row offset (at most
  // i_max / 2): -1 where it may not at all (no neighbour of the region
  // across the axis or diagonally), 0 where only in its own column (no
  // diagonal neighbour), else the bound of mayReachDiagonally.
  void buildReach(int j, Column& c) {
    const GridGeometry& g = t_.geometry;
    c.reach_built = true;
    const int half_ring = g.i_max / 2 + 1;
    forRows(j, 0, g.i_max - 1, [&](int i) {
      const std::size_t q = g.index(i, j);
      const auto in = [&](int si, int sj) { return g.inside(i + si, j + sj) && t_.region[g.index(i + si, j + sj)] == region_; };
      const bool diagonal = in(-1, -1) || in(-1, 1) || in(1, -1) || in(1, 1);
      if (!diagonal) {
        if (in(0, -1) || in(0, 1)) c.own.push_back(i);
        return;
      }
      int reach = std::numeric_limits<int>::max();
      const double frm = fp_.rowMetres(q), fcm = fp_.columnMetres(q);
      if (!(g.i_max * frm <= fp_.width() + 2 * frm)) {
        const double s = frm + fcm;
        const double r = (half_ring * frm * frm + (0.5 * s + 1e-9) * s) / (fcm * fcm) * (1 + 1e-9);
        reach = int(std::min(std::floor(r), 1e9));
      }
      if (reach >= 1)
        c.far.push_back({i, reach});
      else
        c.own.push_back(i);
    });
  }

  const Traversability& t_;
  const SensorFootprint& fp_;
  int region_;
  std::size_t words_;  // per column: bit i of its rows_ words set where row i is the region's
  std::vector<Column> columns_;
  std::vector<std::uint64_t> rows_;
};

}  // namespace

void addReachPasses(const Traversability& t, int region, SensorFootprint& fp, std::vector<std::uint16_t>& scanned,
                    const std::vector<std::uint8_t>& target, std::vector<BorderPass>& passes) {
  const GridGeometry& g = t.geometry;
  const double h = fp.width() / 2;
  struct Candidate {
    double d;
    int dj, di;  // the offset from the target, as the disc enumerates it
    CellIndex f;
  };
  std::vector<Candidate> near;
  // Per cell, the last target it was a candidate of: zero pages mapped on
  // first touch, as only the cells near the targets are ever touched.
  detail::LazyZeroArray<std::uint32_t> seen;
  std::optional<ReachColumns> columns;
  std::vector<std::pair<int, int>> bands;  // per column of the disc: the rows [lo, hi] of its diagonal band
  std::uint32_t generation = 0;
  for (int j = 0; j < g.j_max; ++j)
    for (int i = 0; i < g.i_max; ++i) {
      const std::size_t k = g.index(i, j);
      if (!target[k] || scanned[k] || t.free[k]) continue;
      if (!columns) {
        seen = detail::LazyZeroArray<std::uint32_t>(g.cells());
        columns.emplace(t, region, fp);
      }
      const double rm = fp.rowMetres(k), cm = fp.columnMetres(k);
      const int rows = std::min(g.i_max / 2, int(std::ceil(h / rm))), cols = int(std::ceil(h / cm));
      // The robot cells whose line can pass over the target lie on the
      // lines through it, not anywhere in the disc of radius l_sensor / 2:
      // a line along the meridian stays in its row, a line across the axis
      // in its column, and a diagonal line runs at a slope set by the robot
      // cell's own metric (the diagonal bands below). So the candidates are
      // the row and the column through k within the disc and the two
      // diagonal bands, each tested exactly as before: O(l / delta) cells
      // per target on a smooth skin instead of the disc's O((l / delta)^2);
      // the same passes as the disc (BorderPass.ReachSearchMatchesTheDisc,
      // also on grids whose R is jittered from cell to cell; path.csv of the
      // example at 1, 4 and 16 times the cells unchanged). Where the disc is
      // the smaller (near the nose and tail tips, where a row is a few
      // millimetres and a line crosses the whole ring, or where the metric
      // jumps) the disc is searched.
      near.clear();
      ++generation;
      const auto consider = [&](int ii, int jj) {
        const int dj = jj - j;
        if (jj < 0 || jj >= g.j_max || std::abs(dj) > cols) return;
        const std::size_t kc = g.index(ii, jj);
        if (t.region[kc] != region || seen[kc] == generation) return;
        seen[kc] = generation;
        // The smallest row offset in [-rows, rows] that wraps to ii, as the
        // disc enumerates it (the order breaks ties in distance).
        const int d0 = ii - i;
        int di = d0 - g.i_max;
        if (di < -rows) di = d0;
        if (di < -rows) di = d0 + g.i_max;
        if (di < -rows || di > rows) return;
        const double u = di * rm, v = dj * cm;
        if (u * u + v * v > h * h) return;
        if (di != 0 && dj != 0 && !mayReachDiagonally(t, region, fp, {ii, jj}, di, dj)) return;
        if (di != 0 && dj == 0 && !mayReachInColumn(t, region, fp, {ii, jj}, di)) return;
        near.push_back({std::sqrt(u * u + v * v), dj, di, {ii, jj}});
      };
      // The diagonal bands. A diagonal line (di, dj = +-1) from a robot cell
      // f with metric (rm_f, cm_f) runs at rows / columns = (cm_f / rm_f)^2
      // in the grid (SensorFootprint::line: the line is perpendicular to the
      // travel in metres), each sample rounded to a cell. So a target dj
      // columns from f lies within [(|dj| - 1/2) s_lo - 1/2, (|dj| + 1/2)
      // s_hi + 1/2] rows of it, on either side, s over the region cells of
      // the disc's columns (unwrapped: where that reaches beyond the disc's
      // rows, all of them): every robot cell whose diagonal line can pass
      // over the target is in the band, however the metric changes from
      // cell to cell (BorderPass.ReachSearchMatchesTheDisc, rough seeds).
      double s_lo = std::numeric_limits<double>::infinity(), s_hi = 0;
      for (int dj = std::max(-cols, -j); dj <= std::min(cols, g.j_max - 1 - j); ++dj)
        s_lo = std::min(s_lo, columns->at(j + dj).slope_lo), s_hi = std::max(s_hi, columns->at(j + dj).slope_hi);
      const auto band = [&](int dj) -> std::pair<int, int> {
        const double a = std::abs(dj), top = std::ceil((a + 0.5) * s_hi + 0.5);
        // Beyond `rows` the line may wind round the ring (near a tip, where
        // the ring is shorter than the line) and its rows wrap to any
        // offset: then the whole column of the disc.
        if (top > rows) return {0, rows};
        return {std::max(0, int(std::floor((a - 0.5) * s_lo - 0.5))), int(top)};
      };
      // The diagonal rows of column j + dj (ReachColumns::diagonalRows),
      // cut to the disc: u^2 + v^2 <= h^2 needs |di| <= sqrt(h^2 - v^2) / rm
      // (a row more against rounding).
      const auto diagonalRange = [&](int dj) -> std::pair<int, int> {
        const double v = dj * cm, room = h * h - v * v;
        const int disc_rows = room < 0 ? 0 : int(std::min(double(rows), std::floor(std::sqrt(room) / rm * (1 + 1e-9)) + 1));
        auto r = columns->diagonalRows(j + dj, std::abs(dj), rows);
        r.second = std::min(r.second, disc_rows);
        return r;
      };
      double band_cells = 0;
      bands.assign(std::size_t(2 * cols + 1), {0, -1});  // empty where no region cell is near
      if (s_hi > 0)
        for (int dj = -cols; dj <= cols; ++dj) {
          const auto [lo, hi] = bands[std::size_t(dj + cols)] = band(dj);
          if (hi >= lo) band_cells += 2.0 * (hi - lo + 1);
        }
      const double disc = double(2 * rows + 1) * double(2 * cols + 1);
      const double lines = 2 * rows + 2 * cols + band_cells;

      if (disc <= lines) {
        // A robot cell off the target's row passes its line over it only
        // across the axis or diagonally, and such a line's columns stay
        // within half |b| + 1 of the robot's, b = rm / (|t| cm) columns per
        // metre of line (SensorFootprint::covers): at most
        // max_rm / (sqrt(max_rm^2 + dz^2) dz) in the column. Where the disc
        // is the whole ring (near a tip) the cells that may reach another
        // column are few (ReachColumns::Column::far): the search visits
        // those, the row, and the target's column (the order of the
        // candidates is set by the sort below).
        const int dj0 = std::max(-cols, -j), dj1 = std::min(cols, g.j_max - 1 - j);
        const bool whole = 2 * rows + 1 >= g.i_max;
        for (int dj = dj0; dj <= dj1; ++dj) {
          const int jj = j + dj, a = std::abs(dj);
          if (a > h * columns->at(jj).rate + 1) {
            if (t.region[g.index(i, jj)] == region) consider(i, jj);
          } else if (!whole && dj == 0) {
            columns->forRows(jj, i - rows, i + rows, [&](int ii) { consider(ii, jj); });
          } else if (!whole) {
            // Off the target's row only the diagonal rows can pass consider.
            if (t.region[g.index(i, jj)] == region) consider(i, jj);
            const auto [lo, hi] = diagonalRange(dj);
            if (lo <= hi) {
              columns->forRows(jj, i + lo, i + hi, [&](int ii) { consider(ii, jj); });
              columns->forRows(jj, i - hi, i - lo, [&](int ii) { consider(ii, jj); });
            }
          } else {
            const ReachColumns::Column& col = columns->withReach(jj);
            // Off the target's column only the far cells on the diagonal
            // rows can pass consider (every row is one where the column
            // holds a cell the skip does not bound).
            const auto [lo, hi] = dj != 0 ? diagonalRange(dj) : std::pair<int, int>{0, rows};
            const auto far = [&](int ii, int reach) {
              if (reach >= a) consider(ii, jj);
            };
            if (dj == 0 || col.diag_full) {
              for (const auto& [ii, reach] : col.far) far(ii, reach);
            } else if (lo <= hi) {
              columns->forFar(jj, i + lo, i + hi, far);
              columns->forFar(jj, i - hi, i - lo, far);
            }
            if (dj == 0)
              for (int ii : col.own) consider(ii, jj);
            else if (t.region[g.index(i, jj)] == region)
              consider(i, jj);  // the cell in the target's row, whatever its reach
          }
        }
      } else {
        // Only the region's rows of each column are visited (consider
        // rejects the others): near the tips most cells of the bands are not
        // the region's, and the order of the visits changes no candidate.
        for (int dj = -cols; dj <= cols; ++dj) consider(i, j + dj);
        columns->forRows(j, i - rows, i + rows, [&](int ii) { consider(ii, j); });
        for (int dj = std::max(-cols, -j); dj <= std::min(cols, g.j_max - 1 - j); ++dj) {
          const auto [blo, bhi] = bands[std::size_t(dj + cols)];
          if (dj == 0 || bhi < blo) continue;
          const auto [dlo, dhi] = diagonalRange(dj);
          const int lo = std::max(blo, dlo), hi = std::min(bhi, dhi);
          if (hi < lo) continue;
          columns->forRows(j + dj, i + lo, i + hi, [&](int ii) { consider(ii, j + dj); });
          columns->forRows(j + dj, i - hi, i - lo, [&](int ii) { consider(ii, j + dj); });
        }
      }
      std::sort(near.begin(), near.end(), [](const Candidate& a, const Candidate& b) {
        return a.d != b.d ? a.d < b.d : a.dj != b.dj ? a.dj < b.dj : a.di < b.di;
      });
      bool placed = false;
      for (const Candidate& c : near) {
        // The target's offset from the robot, in the robot's metric (the
        // one SensorFootprint::line uses), to skip the directions whose line
        // cannot pass over it: a cell under the line lies within half a
        // cell of it along the travel direction. Skipping them changes no
        // choice, and saves the line tracing of 8 directions per candidate
        // (most of the plan's time on fine grids).
        const std::size_t kf = g.index(c.f);
        const double frm = fp.rowMetres(kf), fcm = fp.columnMetres(kf);
        int off_i = i - c.f.i;
        if (off_i > g.i_max / 2) off_i -= g.i_max;
        if (off_i < -g.i_max / 2) off_i += g.i_max;
        const double ou = off_i * frm, ov = (j - c.f.j) * fcm, slack = 0.5 * (frm + fcm) + 1e-9;
        // Where the whole ring is shorter than the line (a nose tip) the
        // line's rows wrap and the offset is ambiguous: no skipping there.
        const bool ring_short = g.i_max * frm <= fp.width() + 2 * frm;
        const double diagonal_m = std::sqrt(frm * frm + fcm * fcm);  // the length of a diagonal step
        for (int si = -1; si <= 1 && !placed; ++si)
          for (int sj = -1; sj <= 1 && !placed; ++sj) {
            const CellIndex n{c.f.i + si, c.f.j + sj};
            if ((!si && !sj) || !g.inside(n.i, n.j) || t.region[g.index(n)] != region) continue;
            const double tu = si * frm, tv = sj * fcm;
            if (!ring_short && std::abs(ou * tu + ov * tv) > slack * (si && sj ? diagonal_m : si ? frm : fcm)) continue;
            if (!fp.covers(c.f, si, sj, k)) continue;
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

}  // namespace climbcover
