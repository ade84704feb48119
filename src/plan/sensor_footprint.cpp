#include "climbcover/plan/sensor_footprint.hpp"

#include <cmath>

#include "large_buffer.hpp"

namespace climbcover {
namespace {

// Direction of travel at cell n of a run: towards the next cell, or from the
// previous one at the run's end.
void direction(const std::vector<CellIndex>& c, std::size_t n, int& di, int& dj) {
  if (c.size() < 2) {
    di = dj = 0;
    return;
  }
  const CellIndex a = n + 1 < c.size() ? c[n] : c[n - 1], b = n + 1 < c.size() ? c[n + 1] : c[n];
  di = b.i - a.i;
  dj = b.j - a.j;
}

}  // namespace

SensorFootprint::SensorFootprint(const GridAssets& a, double width) : g_(a.geometry), width_(width) {
  const GridGeometry& g = a.geometry;
  detail::assignLarge(row_m_, g.cells(), 0.0);
  detail::assignLarge(col_m_, g.cells(), 0.0);
  detail::assignLarge(stamp_, g.cells(), std::uint32_t(0));
  detail::assignLarge(arc_, g.cells(), 0.0);
  const auto rho = [&](int i, int j) { return double(a.radius[g.index(i, j)]); };
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t k = g.index(i, j);
      const double r = rho(i, j);
      // Cells without a surface get the median barrel-like metric of a
      // unit radius; no run scans from them, they are only ever targets.
      row_m_[k] = std::isfinite(r) && r > 0 ? r * g.dtheta : g.dtheta;
      const double before = j > 0 ? rho(i, j - 1) : NAN, after = j + 1 < g.j_max ? rho(i, j + 1) : NAN;
      double slope = 0;
      if (std::isfinite(before) && std::isfinite(after))
        slope = (after - before) / 2;
      else if (std::isfinite(r) && std::isfinite(after))
        slope = after - r;
      else if (std::isfinite(r) && std::isfinite(before))
        slope = r - before;
      col_m_[k] = std::sqrt(g.dz * g.dz + slope * slope);
      if (j > 0) {
        const double step = std::isfinite(before) && std::isfinite(r) ? r - before : 0;
        arc_[k] = arc_[k - 1] + std::sqrt(g.dz * g.dz + step * step);
      }
    }
}

void SensorFootprint::addRun(const std::vector<CellIndex>& cells, std::vector<std::uint16_t>& count) {
  ++generation_;
  for (std::size_t n = 0; n < cells.size(); ++n) {
    int di, dj;
    direction(cells, n, di, dj);
    line(cells[n], di, dj, [&](std::size_t k) {
      if (stamp_[k] == generation_) return;
      stamp_[k] = generation_;
      if (count[k] < 0xffff) ++count[k];
    });
  }
}

}  // namespace climbcover
