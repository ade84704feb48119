// The guard on the unfolded surface R (issue 17): whatever labelled the
// parts, a wing surface or a fin read as skin shows in R as cells whose
// radius jumps away from their neighbours' (the skin is smooth: the example
// and the A330-MRTT, correctly labelled, stay at or below 0.53 m), or away
// from a skin model of R itself: per axial column, the closed section's
// radius fitted robustly (IRLS, Tukey weights, from the median) as
// r(theta) = a0 + a1 cos + b1 sin + a2 cos 2 + b2 sin 2 (an off-centre,
// elliptic section). The model is R's own, so prepare, info and plan all
// check it from the assets alone. A surface sloping away gradually (every
// neighbour step under max_jump) is caught by the model.
// `prepare` warns (and with --strict refuses), `info` reports it, `plan`
// says its coverage is of a suspect surface.
#pragma once
#include <cstddef>
#include <string>

#include "climbcover/core/grid.hpp"

namespace climbcover {

struct RadiusGuardSettings {
  // Two 4-neighbouring traversable cells whose radii differ by more (metres).
  double max_jump = 1.0;
  // A traversable cell whose R departs from its column's fit by more (metres).
  // 2 m: the correctly prepared grids reach 1.55 m (the A350's belly fairing,
  // a bulge the two harmonics do not follow; A330-MRTT 1.27, A380 1.41).
  double max_deviation = 2.0;
  // A column is modelled only with at least this many traversable cells,
  // spread over at least min_sectors of the 8 octants round the section.
  int min_cells = 12;
  int min_sectors = 6;
};

struct RadiusGuard {
  std::size_t suspect_cells = 0;  // cells flagged by either test (what ok() checks)
  std::size_t jump_pairs = 0;     // neighbour pairs over max_jump
  double max_jump = 0;            // largest neighbour difference among traversable cells, m
  std::size_t jump_cells = 0;     // the outer cell of each pair over max_jump
  std::size_t model_cells = 0;    // cells off their column's skin model by more than max_deviation
  std::size_t model_columns = 0;  // columns with a fit (enough cells, spread round)
  std::size_t columns = 0;        // columns with any traversable cell
  double max_deviation = 0;       // largest |R - fit| among modelled cells, m
  // Extent of the suspect cells: the shortest arc holding them (theta_hi_deg
  // may pass 180 when it spans the seam), and the axial range.
  double theta_lo_deg = 0, theta_hi_deg = 0;
  double z_lo = 0, z_hi = 0;
  bool ok() const { return suspect_cells == 0; }
  // One line: the count, where, and the remedy (empty when ok()).
  std::string warning() const;
};

RadiusGuard checkRadius(const GridAssets& grid, const RadiusGuardSettings& settings = {});

}  // namespace climbcover
