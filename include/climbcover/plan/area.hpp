// Areas a_m (paper Definition 3.8) and the ordering of the inspection
// segments by areas (Algorithm 1).
//
// Reading of Algorithm 1 (issue 4, item 4). A segment's obstacle pair
// (n_ol, n_or) is O just before its first cell and just after its last cell
// in ascending i, -1 when that cell is the grid's edge row (0 or i_max-1:
// the seam bounds a segment like the edge of a sheet). The segment joins the
// area with that pair whose last segment lies exactly delta_j columns before
// its own (the lowest cpt if several do); if none does, it opens a new area
// with the next unused cpt for the pair, so that alpha_m = [n_ol n_or cpt] is
// unique. Within an area a segment is reversed when the area's last cell (in
// travel order) is strictly closer, in grid index distance, to the segment's
// last cell than to its first (the boustrophedon); an area's first segment
// runs in ascending i. The travel order is the areas in order of creation,
// and inside each its segments in ascending j (the order they joined).
//
// Lookup cost: segments arrive in ascending j, so an area whose last column
// is more than delta_j behind the current one can never grow again. Each
// pair keeps only its still-open areas (in cpt order), so finding the area to
// join is O(1) amortised instead of a scan over all areas.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "climbcover/plan/inspection_segment.hpp"

namespace climbcover {

struct Traversability;

// alpha_m, the area's identifier.
struct AreaId {
  int n_ol = -1;  // obstacle id before the segments' first cells, -1 = grid edge
  int n_or = -1;  // obstacle id after their last cells, -1 = grid edge
  int cpt = 0;    // tells apart areas between the same pair that do not follow each other in j
  bool operator==(const AreaId& o) const { return n_ol == o.n_ol && n_or == o.n_or && cpt == o.cpt; }
};

// a_m: the segments of one area, in travel order.
struct Area {
  AreaId id;
  std::vector<int> segments;  // indices into S, ascending j
  int last_j = 0;             // last_j_area[m]: column of the last segment added
};

struct AreaDecomposition {
  std::vector<Area> areas;             // the ordered set A, in creation order
  std::vector<int> area_of;            // per segment of S: index into areas
  std::vector<std::uint8_t> reversed;  // per segment of S: 1 when Algorithm 1 reverses it
  // Every segment of S in travel order.
  std::vector<int> order() const;
};

// (n_ol, n_or) of a segment, read in ascending i whatever its direction.
std::pair<int, int> obstaclePair(const InspectionSegment& segment, const Traversability& grids);

// Algorithm 1 over S (ascending j, as sampleSegments returns it; throws
// std::invalid_argument otherwise), with grids.delta_j as delta_j.
AreaDecomposition decomposeAreas(const std::vector<InspectionSegment>& segments, const Traversability& grids);
// The same for any lattice (issue 13's --spacing sensor): a segment in
// column j joins the area whose last segment lies in column previous[j]
// (spacing.hpp's Lattice::previous) instead of j - delta_j.
AreaDecomposition decomposeAreas(const std::vector<InspectionSegment>& segments, const Traversability& grids,
                                 const std::vector<int>& previous);

}  // namespace climbcover
