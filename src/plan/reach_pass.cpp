// Reach passes (issue 13): two-cell border passes for the pockets the
// robot cannot enter but its sensor can reach (border_pass.hpp). Apart from
// the tracing and the insertion of the border passes so that each file
// stays readable.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "climbcover/plan/border_pass.hpp"
#include "climbcover/plan/sensor_footprint.hpp"
#include "climbcover/plan/traversability.hpp"

namespace climbcover {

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
  std::vector<std::uint32_t> seen;  // per cell, the last target it was a candidate of
  std::vector<double> column_rate;  // per column, the most columns per metre a line from its region cells crosses
  std::vector<std::uint8_t> full;   // per column of the disc: may a cell off the target's row hit it?
  // Per column, the least and most (cm / rm)^2 of its region cells: the rows
  // per column of a diagonal line from such a cell (see the band below).
  std::vector<double> slope_lo, slope_hi;
  std::vector<std::pair<int, int>> bands;  // per column of the disc: the rows [lo, hi] of its diagonal band
  std::uint32_t generation = 0;
  for (int j = 0; j < g.j_max; ++j)
    for (int i = 0; i < g.i_max; ++i) {
      const std::size_t k = g.index(i, j);
      if (!target[k] || scanned[k] || t.free[k]) continue;
      if (seen.empty()) {
        seen.assign(g.cells(), 0);
        column_rate.assign(std::size_t(g.j_max), 0.0);
        std::vector<double> max_rm(std::size_t(g.j_max), 0.0);
        for (std::size_t q = 0; q < g.cells(); ++q)
          if (t.region[q] == region) {
            double& m = max_rm[q % std::size_t(g.j_max)];
            m = std::max(m, fp.rowMetres(q));
          }
        for (std::size_t c = 0; c < max_rm.size(); ++c) {
          const double r = max_rm[c];
          column_rate[c] = r / (std::sqrt(r * r + g.dz * g.dz) * g.dz);
        }
        slope_lo.assign(std::size_t(g.j_max), std::numeric_limits<double>::infinity());
        slope_hi.assign(std::size_t(g.j_max), 0.0);
        for (std::size_t q = 0; q < g.cells(); ++q)
          if (t.region[q] == region) {
            const double r = fp.columnMetres(q) / fp.rowMetres(q), sl = r * r;
            const std::size_t c = q % std::size_t(g.j_max);
            slope_lo[c] = std::min(slope_lo[c], sl);
            slope_hi[c] = std::max(slope_hi[c], sl);
          }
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
      full.resize(std::size_t(2 * cols + 1));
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
        if (u * u + v * v <= h * h) near.push_back({std::sqrt(u * u + v * v), dj, di, {ii, jj}});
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
        s_lo = std::min(s_lo, slope_lo[std::size_t(j + dj)]), s_hi = std::max(s_hi, slope_hi[std::size_t(j + dj)]);
      const auto band = [&](int dj) -> std::pair<int, int> {
        const double a = std::abs(dj), top = std::ceil((a + 0.5) * s_hi + 0.5);
        // Beyond `rows` the line may wind round the ring (near a tip, where
        // the ring is shorter than the line) and its rows wrap to any
        // offset: then the whole column of the disc.
        if (top > rows) return {0, rows};
        return {std::max(0, int(std::floor((a - 0.5) * s_lo - 0.5))), int(top)};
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
        // max_rm / (sqrt(max_rm^2 + dz^2) dz) in the column. Near a tip,
        // where the disc is the whole ring, that leaves the row and a few
        // columns. Row by row, so that each row is read in one stretch (the
        // order of the candidates is set by the sort below).
        for (int dj = -cols; dj <= cols; ++dj) {
          const int jj = j + dj;
          full[std::size_t(dj + cols)] = jj >= 0 && jj < g.j_max && std::abs(dj) <= h * column_rate[std::size_t(jj)] + 1;
        }
        const int dj0 = std::max(-cols, -j), dj1 = std::min(cols, g.j_max - 1 - j);
        for (int di = -rows; di <= rows; ++di) {
          const int ii = g.wrapRow(i + di);
          const std::int32_t* in_row = &t.region[g.index(ii, j)];  // most cells near a tip are not free
          for (int dj = dj0; dj <= dj1; ++dj)
            if (in_row[dj] == region && (di == 0 || full[std::size_t(dj + cols)])) consider(ii, j + dj);
        }
      } else {
        for (int dj = -cols; dj <= cols; ++dj) consider(i, j + dj);
        for (int di = -rows; di <= rows; ++di) consider(g.wrapRow(i + di), j);
        for (int dj = -cols; dj <= cols; ++dj) {
          const auto [lo, hi] = bands[std::size_t(dj + cols)];
          for (int r = lo; r <= hi; ++r) {
            consider(g.wrapRow(i + r), j + dj);
            consider(g.wrapRow(i - r), j + dj);
          }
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
