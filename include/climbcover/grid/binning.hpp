// A labelled cloud binned into grid cells: the sample source of the paper's
// rule (P_f = the points whose theta and axial coordinate fall in cell f).
//
// Binning is a two-pass counting sort by cell index: one histogram, one
// prefix sum, one stable scatter. The scatter writes each point's sample
// (radius, label, normal) straight into its cell's slot, so that reducing a
// cell later reads one contiguous block instead of chasing point indices
// across the cloud (a cache miss per point on clouds of tens of millions of
// points, in whatever order the file had). Cost: 21 bytes per point and 8
// per cell, no per-cell allocation. The scatter keeps the cloud's order
// within a cell, so the result is deterministic.
//
// A cell is the paper's closed interval theta_f +- dtheta/2, z_f +- dz/2: a
// point on a cell border (within kBorderTolerance, the float rounding of an
// aircraft-sized cloud) is a sample of both cells it touches (of four at a
// corner). Counting it on one side only would let rounding decide: a facet
// edge lying exactly on a cell border (a regular mesh whose vertices meet the
// grid's rows) then gives the cell its outermost points or not depending on
// the last bit of the coordinates, and a rigidly moved copy of the same mesh
// unfolds differently by up to the facets' sagitta.
#pragma once
#include <cstddef>

#include "climbcover/core/cloud.hpp"
#include "climbcover/core/frame.hpp"
#include "climbcover/core/grid.hpp"
#include "climbcover/grid/samples.hpp"

namespace climbcover {

// Metres, along the arc (rho times the angle) or the axis; the same scale as
// ReduceRule::tie_tol.
inline constexpr double kBorderTolerance = 1e-5;

struct BinnedCloud {
  PackedSamples samples;           // geometry.cells() cells
  std::size_t points_outside = 0;  // axial coordinate outside [z_lo, z_hi], or not finite
};

// Points whose axial coordinate lies outside [z_lo, z_hi] (or that are not
// finite) are left out and counted. A point on an inner cell border is
// binned into each cell it touches, in cloud order within every cell (the
// grid's first and last columns have no neighbour beyond). A point at z_hi exactly, where the grid
// may end, goes to the last column. Normals are the cloud's when it has
// them, zero otherwise. Throws InputError when the cloud's labels do not
// match its points, or when the grid has 2^32 cells or more.
BinnedCloud binCloud(const LabelledCloud& cloud, const CylFrame& frame, const GridGeometry& geometry, double z_lo,
                     double z_hi);

}  // namespace climbcover
