// The planner's model of what the sensor scans (issue 13), used to place
// the border passes and the extra segments and to report the expected
// coverage in plan.json. `coverage` (the skin-coverage library) measures the
// same on the mesh; this model only has to be good enough to decide where a
// pass is needed.
//
// The sensor is a line `width` long on the skin, across the direction of
// travel, centred on the robot. Around a cell the skin is taken as flat with
// the cell's own metric: rho dtheta metres per row, and per column the
// meridian step sqrt(dz^2 + (d rho / d j)^2), which is longer than dz where
// the skin is inclined to the axis (nose, tail cone, fairings). A line along
// the axis (a segment's) follows its row's meridian exactly: it covers the
// columns whose skin distance along the row, sum of sqrt(dz^2 + (rho(j+1) -
// rho(j))^2), is within width / 2. A cell is
// scanned by a run (an inspection segment or a border pass) when its centre
// lies under the line at one of the run's waypoints; the line there is
// across the run's direction at that waypoint. Rows wrap across the seam
// (the sensor sees the skin on the other side), columns stop at the grid's
// ends.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include "climbcover/core/grid.hpp"

namespace climbcover {

class SensorFootprint {
 public:
  // `assets` must outlive the footprint (its radius is read, not copied).
  SensorFootprint(const GridAssets& assets, double width);

  double width() const { return width_; }
  // Metres per row (across) and per column (along the meridian) at cell k.
  // Cells without a surface get the median barrel-like metric of a unit
  // radius; no run scans from them, they are only ever targets.
  double rowMetres(std::size_t k) const {
    const double r = radius_[k];
    return std::isfinite(r) && r > 0 ? r * g_.dtheta : g_.dtheta;
  }
  double columnMetres(std::size_t k) const { return col_m_[k]; }
  // Skin distance along cell k's row (its meridian) from column 0 to k.
  double meridian(std::size_t k) const { return arc_[k]; }

  // Calls visit(cell index) for each cell under the line at `at`, the robot
  // travelling towards `toward` (an 8-neighbour, or `at` itself for a run of
  // one cell: the line is then along the axis). A cell may be visited twice.
  // A cell is under the line when the line crosses it and its centre lies
  // within width / 2 of the robot along the line; axis-aligned travel takes
  // that band of cells directly, without sampling.
  template <class Visit>
  void line(CellIndex at, int di, int dj, Visit&& visit) const;

  // Whether line(at, di, dj, ...) visits cell k, without tracing the line:
  // O(1) for travel along an axis, and for a diagonal only the samples whose
  // column (or, where the line crosses rows faster than columns, whose
  // row) can be k's, each tested as line() tests it. The reach passes ask
  // this for every candidate and direction; near the nose and tail tips a
  // row is a millimetre wide and a traced line is a thousand samples.
  bool covers(CellIndex at, int di, int dj, std::size_t k) const;

  // Scans of one run (its cells in travel order) added to `count` (one per
  // cell per run, whatever the number of waypoints over it).
  void addRun(const std::vector<CellIndex>& cells, std::vector<std::uint16_t>& count);

 private:
  // Per-cell arrays of ten million cells cost more to page in and fill than
  // to compute: they are allocated untouched (and advised for huge pages),
  // and each is written once, by the constructor or (stamp_) lazily from
  // zero pages.
  struct Free {
    void operator()(void* p) const { std::free(p); }
  };
  GridGeometry g_;
  double width_;
  const float* radius_;
  std::unique_ptr<double[]> col_m_;
  std::unique_ptr<double[]> arc_;  // per row, the skin distance along the meridian from column 0
  std::unique_ptr<std::uint32_t, Free> stamp_;
  std::uint32_t generation_ = 0;
};

template <class Visit>
void SensorFootprint::line(CellIndex at, int di, int dj, Visit&& visit) const {
  const std::size_t k = g_.index(at);
  const double half = width_ / 2;
  if (dj == 0) {  // travel along i (every inspection segment): the line follows the meridian
    const double* s = &arc_[k - std::size_t(at.j)];
    const double here = s[at.j];
    visit(k);
    for (int j = at.j - 1; j >= 0 && here - s[j] <= half + 1e-9; --j) visit(k - std::size_t(at.j - j));
    for (int j = at.j + 1; j < g_.j_max && s[j] - here <= half + 1e-9; ++j) visit(k + std::size_t(j - at.j));
    return;
  }
  const double rm = rowMetres(k), cm = col_m_[k];
  if (di == 0) {  // travel along j: the line is the row band, across the seam
    const int m = int(std::floor(half / rm + 1e-9));
    for (int i = at.i - m; i <= at.i + m; ++i) visit(g_.index(g_.wrapRow(i), at.j));
    return;
  }
  // Travel direction in metres, then the line across it, sampled at half
  // the smaller cell side so that no cell it crosses is skipped.
  const double tu = di * rm, tv = dj * cm;
  const double n = std::sqrt(tu * tu + tv * tv);
  const double nu = -tv / n, nv = tu / n;  // unit normal (metres across, metres along)
  const double step = 0.5 * std::min(rm, cm);
  const int samples = int(std::ceil(half / step));
  for (int s = -samples; s <= samples; ++s) {
    const double t = std::clamp(s * step, -half, half);
    const int i = at.i + int(std::lround(t * nu / rm));
    const int j = at.j + int(std::lround(t * nv / cm));
    if (j < 0 || j >= g_.j_max) continue;
    // The cell's centre must lie within width / 2 along the line too.
    const double along = (i - at.i) * rm * nu + (j - at.j) * cm * nv;
    if (std::abs(along) > half + 1e-9) continue;
    visit(g_.index(g_.wrapRow(i), j));
  }
}

}  // namespace climbcover
