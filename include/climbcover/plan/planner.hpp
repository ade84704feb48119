// The planner: grid assets in, full-coverage path out (paper sections 3.3
// to 3.5, issue 4). Stages, each timed:
//   grids       B, its dilation, O and the free-space regions (traversability.hpp)
//   sampling    the inspection segments S (inspection_segment.hpp)
//   ordering    the optimised tour over the areas (optimized_order.hpp, the default),
//               Algorithm 1 (area.hpp, --order areas), or the sampling order (--order none)
//   connecting  the weighted A* between consecutive segments (connecting_segment.hpp)
//   projection  the 3D waypoints (waypoint.hpp) and the statistics
//
// Reachability: the robot can only travel within one free-space region (the
// A* neither leaves the free cells nor crosses the seam). The path covers
// the region of the start cell; every segment of another region is listed in
// Plan::unreachable, never silently dropped. With no --start, the start is
// the first cell of the first segment, in travel order, of the largest
// region. With --start, the path begins at that cell (a `connect` waypoint)
// and is joined by A* to the first segment of its region.
#pragma once
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "climbcover/core/grid.hpp"
#include "climbcover/plan/area.hpp"
#include "climbcover/plan/border_pass.hpp"
#include "climbcover/plan/connecting_segment.hpp"
#include "climbcover/plan/inspection_segment.hpp"
#include "climbcover/plan/spacing.hpp"
#include "climbcover/plan/optimized_order.hpp"
#include "climbcover/plan/route_polish.hpp"
#include "climbcover/plan/seam_turn.hpp"
#include "climbcover/plan/traversability.hpp"
#include "climbcover/plan/waypoint.hpp"

namespace climbcover {

enum class PlanOrder : std::uint8_t {
  areas,  // Algorithm 1: by areas, boustrophedon inside each (the paper's method)
  none,   // the paper's "without sorting by areas": sampling order, all in ascending i
  optimized,  // areas as clusters of a GTSP: order, entry corner and direction chosen (optimized_order.hpp)
};
std::string_view name(PlanOrder order);
std::optional<PlanOrder> parsePlanOrder(std::string_view text);

// Issue 13: how far apart the inspection segments are, and what keeps the
// robot off obstacles (spacing.hpp, clearance.hpp, border_pass.hpp).
enum class PlanSpacing : std::uint8_t {
  sensor,  // footprints meet with --overlap to spare on the skin; --clearance metres; border passes
  paper,   // the paper's delta_j columns, which is also the obstacle margin; no border passes
};
std::string_view name(PlanSpacing spacing);
std::optional<PlanSpacing> parsePlanSpacing(std::string_view text);

struct PlannerSettings {
  double sensor_width = 0.8;           // l_sensor in metres (--sensor-width)
  std::optional<int> delta_j;          // --delta-j: overrides floor(l_sensor / (2 dz)) (--spacing paper only)
  PlanSpacing spacing = PlanSpacing::sensor;  // --spacing
  double overlap = 0.05;               // --overlap, metres: neighbouring footprints overlap by this much
  double clearance = 0.3;              // --clearance, metres on the skin from the robot's centre to obstacles
  PlanOrder order = PlanOrder::optimized;  // --order (the default since it plans within 10 ms, issue 14)
  OrderSettings optimizer;                 // for --order optimized
  RoutePolishSettings polish;              // for --order optimized with border passes
  // --spacing sensor: turn run ends about where no turn sweeps the strip
  // beside the seam (seam_turn.hpp). Off only to measure what they add.
  bool seam_turns = true;
  std::optional<CellIndex> start;      // --start i,j
  bool strict = false;                 // --strict: unreachable segments are an error
  // Threads for the connections (independent A* searches, each thread with
  // its own search state: 16 bytes per cell). 0: two on grids of a million
  // cells or more, where they pay for that memory, one below. The result
  // does not depend on it (each search is deterministic).
  unsigned threads = 0;
};

// delta_j for `geometry`, checked: throws InputError naming --sensor-width
// or --delta-j when it is below 1 or the sensor is wider than the grid.
// With --spacing sensor, the sensor's half-width in columns (may be 0), and
// --overlap and --clearance are checked instead.
int resolveDeltaJ(const PlannerSettings& settings, const GridGeometry& geometry);

// Coverage as the issue defines it: a cell is covered when an `inspect` (or
// `border`) waypoint in the same row i lies within delta_j columns of it.
struct CoverageCounts {
  std::size_t free_cells = 0, covered_free_cells = 0;
  std::size_t traversable_cells = 0, covered_traversable_cells = 0;
};

struct PlanStatistics {
  std::size_t areas = 0;             // |A| of Algorithm 1
  std::size_t segments = 0;          // |S|, reachable or not
  std::size_t inspection_cells = 0;  // `inspect` waypoints
  std::size_t connecting_cells = 0;  // `connect` waypoints (the paper's interpolated waypoints)
  // 3D lengths summed over consecutive waypoints: a step is inspection length
  // when both ends lie in the same inspection segment, connecting otherwise.
  double inspection_length_m = 0, connecting_length_m = 0, path_length_m = 0;
  CoverageCounts coverage;
  // --spacing sensor: the border passes, and what the planner's sensor model
  // (sensor_footprint.hpp) expects the plan to scan.
  std::size_t border_passes = 0, border_cells = 0;
  double border_length_m = 0;  // also part of path_length_m, not of inspection_length_m
  std::size_t model_traversable_cells = 0, model_scanned_cells = 0;
  double model_mean_multiplicity = 0;  // scans per scanned traversable cell
  std::size_t unreachable_segments = 0, unreachable_cells = 0;  // cells of those segments
};

struct PlanTimings {  // milliseconds, steady_clock
  double grids = 0, sampling = 0, ordering = 0, connecting = 0, projection = 0, total = 0;
  double borders = 0;  // tracing and inserting the border passes (part of sampling + ordering in total)
  double polish = 0;   // the route polish (part of ordering)
  double seam_turns = 0;  // the half turns beside the seam (part of connecting)
};

struct Plan {
  PlanOrder order = PlanOrder::optimized;
  int delta_j = 0;
  double sensor_width = 0;  // as given (delta_j may override it)
  PlanSpacing spacing = PlanSpacing::sensor;
  double overlap = 0, clearance = 0;  // as given (used with --spacing sensor)
  Lattice lattice;                    // the lattice columns of the sampling
  Traversability grids;
  std::vector<InspectionSegment> segments;  // S in sampling order, `reversed` as travelled
  AreaDecomposition areas;                  // Algorithm 1, computed for both orders
  std::vector<int> sequence;                // the reachable segments in travel order
  std::vector<BorderPass> borders;          // in travel order (--spacing sensor)
  // Every run in travel order: the segments of `sequence` with the border
  // passes inserted. connections[n] leads into route[n]: [0] from the start
  // cell (empty when the start is the first segment's first cell), then
  // d_{k1,k2}; a connection's from_segment / to_segment are the segment
  // index, or segments.size() + b for border pass b.
  std::vector<RunRef> route;
  std::vector<ConnectingSegment> connections;
  std::vector<int> unreachable;  // segments outside the start's region, in sampling order
  CellIndex start;
  int start_region = 0;
  std::vector<Waypoint> waypoints;  // the path P, in travel order
  PlanStatistics stats;
  TourStatistics tour;  // --order optimized only: the tour's cost and its lower bound
  RoutePolishReport polish;  // --order optimized with border passes: the route polish
  SeamTurnReport seam_turns;  // --spacing sensor: the half turns beside the seam
  PlanTimings timings;
};

// Throws InputError for bad settings (naming the option), assets that break
// the format, a grid with no free cell, and, with `strict`, unreachable segments.
Plan plan(const GridAssets& assets, const PlannerSettings& settings);

CoverageCounts coverage(const Traversability& grids, const std::vector<Waypoint>& waypoints);

}  // namespace climbcover
