// Unfolding a labelled cloud into the theta x z grid assets (paper section
// 3.2; issue 3, pipeline items 4 to 6).
//
// The pipeline, each step in its own file:
//   binning.hpp         points -> cells (counting sort)         [cloud mode]
//   surface_reduce.hpp  R, L, N per cell, attached parts reduced to footprints
//   enclosure.hpp       skin inside a footprint outline takes the part's label
//   holes.hpp           cells without a sample: interpolated or left empty
// The exact surface mode (ray hits at cell centres) builds a PackedSamples
// and calls unfoldSamples, so both modes share everything after sampling.
#pragma once
#include <array>
#include <cstddef>
#include <optional>

#include "climbcover/core/cloud.hpp"
#include "climbcover/core/frame.hpp"
#include "climbcover/core/grid.hpp"
#include "climbcover/grid/cell_reduce.hpp"
#include "climbcover/grid/samples.hpp"

namespace climbcover {

struct UnfoldSettings {
  double dtheta_deg = 3.6;  // rounded so that i_max * dtheta == 360 degrees exactly
  double dz = 0.24;         // metres
  double seam_deg = 180;    // the theta discontinuity; theta_min = seam - 360 degrees
  // [z0, z1] in the frame's axial coordinate; default: the body points' extent.
  std::optional<std::array<double, 2>> z_range;
  // Metres; <= 0 means one cell's size, max(dz, rho_max * dtheta), rho_max
  // being the body points' largest radius.
  double attach_tol = 0;
  int skin_reach = 3;    // cells searched for the skin radius under a footprint without skin
  int hole_max_gap = 4;  // longest run of sample-less cells interpolated (holes.hpp)
  int close_footprints = 0;  // cells: footprint outlines closed before filling (enclosure.hpp); scans only
  TieBreak tie_break = TieBreak::kMajority;
  std::size_t max_cells = 50'000'000;  // refused (InputError) before anything is allocated
};

// Throws InputError naming the offending option (--dtheta-deg, --dz,
// --seam-deg, --z-range, --attach-tol, --max-cells).
void validate(const UnfoldSettings& s);

// The body points (bodyLabels in axis_frame.hpp) seen in a frame.
struct BodyExtent {
  std::size_t points = 0;
  double z_lo = 0, z_hi = 0;  // axial extent
  double rho_max = 0;         // largest radius
};
BodyExtent bodyExtent(const LabelledCloud& cloud, const CylFrame& frame, const LabelTable& labels);

// The axial range the grid covers: settings.z_range, else the body's extent
// (InputError when there are no body points).
std::array<double, 2> axialRange(const UnfoldSettings& s, const BodyExtent& body);

// i_max = round(2 pi / dtheta), dtheta := 2 pi / i_max; j_max = ceil((z1 - z0)
// / dz) (at least 1), z_min = z0. Throws InputError when i_max * j_max
// exceeds s.max_cells, before any allocation.
GridGeometry makeGeometry(const UnfoldSettings& s, double z0, double z1);

// settings.attach_tol when > 0, else max(dz, rho_max * dtheta).
double attachTolerance(const UnfoldSettings& s, const GridGeometry& g, double rho_max);

struct UnfoldReport {
  std::array<std::size_t, 256> cells_per_label{};  // final grid, by label id (0 = empty)
  double attach_tol = 0;                           // metres, as used
  std::size_t points_total = 0;
  std::size_t points_outside_extent = 0;  // axial coordinate outside the grid's range
  std::size_t points_off_skin = 0;        // attached-part points farther out than attach_tol: dropped
  std::size_t points_under_skin = 0;      // attached-part points deeper than attach_tol inside the skin
  std::size_t points_no_skin = 0;         // attached-part points with no skin nearby: dropped
  std::size_t points_unlabelled = 0;      // label 0 points
  std::size_t skin_cells = 0;             // cells holding a skin point
  std::size_t footprint_cells = 0;        // cells labelled by an attached part's footprint
  std::size_t enclosed_cells_filled = 0;  // cells inside a footprint outline given the part's label
  std::size_t holes_filled = 0;           // empty cells given R, L, N from their neighbours
  std::size_t holes_left_empty = 0;       // cells left label 0, radius NaN
  std::size_t radius_filled = 0;          // enclosed cells without skin given R from neighbours
  std::size_t labelled_without_radius = 0;  // obstacle cells left without R
};

struct UnfoldResult {
  GridAssets grid;
  UnfoldReport report;
};

// Everything after sampling: reduceSurface, fillEnclosed, fillHoles, counts.
// `source` must have geometry.cells() cells. The point counts of the report
// (points_total, points_outside_extent) are the caller's to fill.
UnfoldResult unfoldSamples(const SampleSource& source, const CylFrame& frame, const GridGeometry& geometry,
                           const LabelTable& labels, const UnfoldSettings& settings, double attach_tol);

// The paper's rule on a labelled cloud. Throws InputError on invalid
// settings, a label missing from `labels`, or no body points without
// z_range.
UnfoldResult unfold(const LabelledCloud& cloud, const CylFrame& frame, const LabelTable& labels,
                    const UnfoldSettings& settings);

}  // namespace climbcover
