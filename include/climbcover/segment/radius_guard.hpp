// The guard on the unfolded surface R (issue 17): whatever labelled the
// parts, a wing surface or a fin read as skin shows in R as cells whose
// radius jumps away from their neighbours' (the skin is smooth: the example
// and the A330-MRTT, correctly labelled, stay at or below 0.53 m).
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
};

struct RadiusGuard {
  std::size_t suspect_cells = 0;  // the outer cell of each pair over max_jump
  std::size_t jump_pairs = 0;     // neighbour pairs over max_jump
  double max_jump = 0;            // largest neighbour difference among traversable cells, m
  double theta_lo_deg = 0, theta_hi_deg = 0;  // extent of the suspect cells
  double z_lo = 0, z_hi = 0;
  bool ok() const { return suspect_cells == 0; }
  // One line: the count, where, and the remedy (empty when ok()).
  std::string warning() const;
};

RadiusGuard checkRadius(const GridAssets& grid, const RadiusGuardSettings& settings = {});

}  // namespace climbcover
