// Border passes (issue 13): runs along the borders of the free space that
// scan the skin the sweep of inspection segments cannot reach.
//
// Like the headland passes of field coverage planners, a border pass
// follows the boundary of the free mask, i.e. the obstacle's border at the
// clearance distance, with the sensor line across its direction of travel:
// it scans the band between the free space and the obstacle (the clearance
// is below half the sensor's width), the skin between a segment's end and
// its obstacle, and strips narrower than one spacing.
//
// Tracing: the boundary of each free-space region is traced cell by cell
// (8-connected, OpenCV's border following on the free mask of that region;
// the grid's edge rows are an edge of the image, so no step crosses the
// seam). A boundary cell is on an obstacle border when one of its
// 8-neighbours inside the grid is not free; the rest (the seam rows and the
// grid's axial ends) are no border. Each border is cut down to what it adds:
// a cell is useful when its line scans a traversable cell nothing has
// scanned yet (SensorFootprint), the pass keeps its useful cells and the
// gaps of fewer than kMaxGap useless cells between them, and a border that
// is useful all round stays a closed loop. Borders are taken in tracing
// order, each against what the sweep and the passes before it scan.
//
// Ordering: a border pass is a run with an entry and an exit, like an
// inspection segment, and goes where it adds the least travel: cheapest
// insertion into the travel order (both directions, and for a loop the cell
// nearest the run before it), by the metric distance on the unfolded skin
// between the ends. It then belongs to the area of the run before it.
#pragma once
#include <cstdint>
#include <vector>

#include "climbcover/core/grid.hpp"
#include "climbcover/plan/inspection_segment.hpp"

namespace climbcover {

struct Traversability;
class SensorFootprint;

struct BorderPass {
  std::vector<CellIndex> cells;  // in travel order, consecutive cells 8-neighbours
  bool closed = false;           // a loop: the last cell neighbours the first
  int area = -1;                 // the area a_m it is travelled in (-1 before any area)
  CellIndex begin() const { return cells.front(); }
  CellIndex end() const { return cells.back(); }
};

// One entry of the travel order: an inspection segment p_k or a border pass.
struct RunRef {
  bool border = false;
  int index = 0;  // into Plan::segments or Plan::borders
  bool operator==(const RunRef& o) const { return border == o.border && index == o.index; }
};

// The first and last cell of run r, in its travel order.
inline CellIndex runBegin(const std::vector<InspectionSegment>& segments, const std::vector<BorderPass>& passes,
                          RunRef r) {
  return r.border ? passes[std::size_t(r.index)].begin() : segments[std::size_t(r.index)].begin();
}
inline CellIndex runEnd(const std::vector<InspectionSegment>& segments, const std::vector<BorderPass>& passes,
                        RunRef r) {
  return r.border ? passes[std::size_t(r.index)].end() : segments[std::size_t(r.index)].end();
}

// The border passes of free-space region `region`. `scanned` counts the scans
// per cell so far (the sweep), and is updated with the passes' scans;
// `target` marks the skin to scan (traversable cells).
std::vector<BorderPass> traceBorderPasses(const Traversability& grids, int region, SensorFootprint& footprint,
                                          std::vector<std::uint16_t>& scanned, const std::vector<std::uint8_t>& target);

// Reach passes: for each target cell still unscanned that the robot may not
// enter (within the clearance, or in a strip narrower than it), in sampling
// order, the nearest free cell of `region` from which a two-cell pass (that
// cell and an 8-neighbour, both free) puts the sensor line over it; the
// pass is appended to `passes` and its scans to `scanned`. Cells no line
// from the region reaches stay unscanned. The candidates are searched along
// the row and the column through the target and in the bands that the
// robot cells' diagonal lines can reach it from (a line passes over the
// target only from there), not over the whole disc, and each
// line is tested with SensorFootprint::covers: the choice of a search over
// the disc (BorderPass.ReachSearchMatchesTheDisc), in O(l_sensor / delta)
// per target rather than O((l_sensor / delta)^2). Where the disc is
// searched (near the tips) it visits the region's rows of each column from
// a sorted list, and candidates that no direction of the test could accept
// are dropped before the sort (src/plan/reach_pass.cpp). Off the target's
// row and column, both searches visit only the rows of each column where
// that drop can let a cell through (ReachColumns::diagonalRows), so a
// target costs about the length of its lines, not the cells of its disc.
void addReachPasses(const Traversability& grids, int region, SensorFootprint& footprint,
                    std::vector<std::uint16_t>& scanned, const std::vector<std::uint8_t>& target,
                    std::vector<BorderPass>& passes);

// Inserts every pass into `route` (segments only, in travel order, none
// before route[0]) where it adds the least travel, and sets its area from
// `area_of` (per segment). Passes that begin where the run before them ends
// (or end where the next begins) lose that cell, so that consecutive
// waypoints stay distinct; a pass left empty is dropped. The order is a
// linked list and its junctions are indexed by column, so each pass tries
// only the junctions that could take it more cheaply than the best found
// (and the few longer than 3 m): the same choice as trying every position,
// in time linear in the runs rather than passes x runs.
void insertBorderPasses(const GridAssets& assets, const std::vector<InspectionSegment>& segments,
                        const std::vector<int>& area_of, std::vector<BorderPass>& passes, std::vector<RunRef>& route);

// What insertBorderPasses ends with, and what a change to the route (the
// route polish) is followed by: each pass belongs to the area of the last
// inspection segment before it; a pass's end cell equal to the run beside
// it is dropped (a waypoint is never repeated); passes left empty are
// dropped and the rest renumbered in travel order.
void settleBorderPasses(const std::vector<InspectionSegment>& segments, const std::vector<int>& area_of,
                        std::vector<BorderPass>& passes, std::vector<RunRef>& route);

}  // namespace climbcover
