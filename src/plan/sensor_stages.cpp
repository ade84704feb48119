#include "sensor_stages.hpp"

#include <cmath>

#include "climbcover/plan/clearance.hpp"
#include "large_buffer.hpp"

namespace climbcover::detail {
namespace {

std::vector<CellIndex> cellsOf(const InspectionSegment& s) {
  std::vector<CellIndex> c(std::size_t(s.cells()));
  for (int n = 0; n < s.cells(); ++n) c[std::size_t(n)] = s.at(n);
  return c;
}

}  // namespace

void sensorGrids(const GridAssets& a, Plan& p) {
  const GridGeometry& g = a.geometry;
  std::vector<std::uint8_t> b = traversabilityGrid(a);
  std::vector<std::uint8_t> free = clearanceFree(g, b, a.radius, p.clearance);
  p.grids = traversabilityFromFree(g, std::move(b), std::move(free), p.delta_j);
  // Steps measured where segments run: the margin holds the radius jumps
  // of wing roots and fairings, which border passes scan.
  p.lattice = sensorLattice(a, p.grids.free, p.sensor_width - p.overlap);
  p.grids.clearance_m = p.clearance;
}

void sensorSampling(const GridAssets& a, Plan& p, SensorFootprint& fp) {
  const GridGeometry& g = a.geometry;
  const Traversability& t = p.grids;
  p.segments = latticeSegments(t, p.lattice.columns);
  std::vector<std::uint16_t> scanned;
  assignLarge(scanned, g.cells(), std::uint16_t(0));
  for (const InspectionSegment& s : p.segments)
    if (t.regionAt(s.begin()) == p.start_region) fp.addRun(cellsOf(s), scanned);
  p.borders = traceBorderPasses(t, p.start_region, fp, scanned, t.traversable);
  for (int j = 0; j < g.j_max; ++j)
    for (int i = 0; i < g.i_max; ++i) {
      const std::size_t k = g.index(i, j);
      if (!t.free[k] || scanned[k] || t.region[k] != p.start_region) continue;
      const InspectionSegment s = segmentThrough(t, {i, j});
      fp.addRun(cellsOf(s), scanned);
      p.segments.push_back(s);
    }
  addReachPasses(t, p.start_region, fp, scanned, t.traversable, p.borders);
  sortSegments(p.segments);
}

void sensorStatistics(const GridAssets& a, Plan& p, SensorFootprint& fp) {
  const GridGeometry& g = a.geometry;
  std::vector<std::uint16_t> scanned;
  assignLarge(scanned, g.cells(), std::uint16_t(0));
  for (const RunRef& r : p.route)
    fp.addRun(r.border ? p.borders[std::size_t(r.index)].cells : cellsOf(p.segments[std::size_t(r.index)]), scanned);
  std::size_t cells = 0, hit = 0, scans = 0;
  for (std::size_t k = 0; k < scanned.size(); ++k) {
    if (!p.grids.traversable[k]) continue;
    ++cells;
    if (scanned[k]) ++hit, scans += scanned[k];
  }
  p.stats.model_traversable_cells = cells;
  p.stats.model_scanned_cells = hit;
  p.stats.model_mean_multiplicity = hit ? double(scans) / double(hit) : 0;
}

}  // namespace climbcover::detail
