// The traversable skin as area-weighted sample points (issue 12): what an
// inspection team signs off on is square metres of skin, not grid cells, so
// coverage is measured on samples drawn uniformly by area at a stated
// spacing, independent of the grid's cell size.
//
// Sampling: every traversable cell's surface patch is cut, in its (theta, z)
// parameters, into strata no longer than `spacing` metres on the skin either
// way, and each stratum holds one sample at a random (hashed, so
// deterministic) place inside it, carrying the stratum's area. This is
// jittered (stratified) sampling: the area of any region is estimated
// without bias, with a standard error of about 0.3 spacing^1.5 sqrt(length of
// the region's border) (docs/coverage.md), far below the grid's resolution.
//
// How to call it (cheap, CGAL-free, no files; the planner may call it). The
// namespace is climbcover::skin, since climbcover::coverage() is the
// planner's grid count (planner.hpp):
//
//   #include "climbcover/coverage/skin_samples.hpp"
//   #include "climbcover/coverage/sweep.hpp"
//   #include "climbcover/coverage/summary.hpp"
//   (link climbcover_coverage; it depends on climbcover_core only)
//   const skin::SkinSamples skin = skin::skinFromGrid(assets, {});
//   const auto poses = skin::posesFromWaypoints(assets, plan.waypoints);
//   const skin::SweepResult r = skin::countPasses(skin, poses, {sensor_width});
//   const skin::CoverageSummary s = skin::summarize(skin, r.passes);
//   // s.skin_area_m2, s.scanned_area_m2, s.scanned_share, s.area_by_passes[1..4]
//
// The skin from the mesh `prepare` read (skin_mesh.hpp) gives the same
// structure, so everything downstream works on either.
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "climbcover/core/grid.hpp"

namespace climbcover::skin {

struct SkinSamplingSettings {
  double spacing = 0.02;  // m: the largest side of a stratum on the skin (--spacing)
  std::uint64_t seed = 1;  // jitter; the same seed gives the same samples
  // Each sample's position and normal (the patches, the mesh comparison,
  // coverage.png). Counting passes and summing areas needs only theta,
  // axial and area: without them sampling costs a third (plan.json's
  // expected coverage, written by every `plan`; docs/performance.md).
  bool surface_points = true;
  // false: on the calling thread (plan.json's expected coverage runs beside
  // the other encoders, and OpenMP's team would only compete with them).
  bool parallel = true;
};

struct SkinSample {
  Eigen::Vector3f position{0, 0, 0};  // on the skin, mesh coordinates
  Eigen::Vector3f normal{0, 0, 0};    // outward unit normal
  float theta = 0;                    // rad, the assets' frame, within [theta_min, theta_min + 2 pi] (float)
  float axial = 0;                    // m, the assets' frame
  float area = 0;                     // m^2 this sample stands for
  LabelId label = label::kEmpty;      // the label of its (theta, z) cell
};

// Samples grouped by the grid cell their (theta, z) lies in, so that a
// footprint finds the samples under it through the cells it overlaps.
// Samples of one cell are stored together, cells in grid order; the samples
// of cell c are [cell_begin[c], cell_begin[c + 1]). When the samples come
// from the grid, each cell's samples are the strata of an n_theta x n_axial
// lattice (row-major, theta first), which the patch finder uses as its
// neighbourhood; mesh samples have lattice[c] = {0, 0}.
struct SkinSamples {
  GridGeometry geometry;
  CylFrame frame;
  LabelTable labels = LabelTable::paper();
  double spacing = 0;
  bool has_points = true;  // samples carry position and normal (SkinSamplingSettings::surface_points)
  // Sample a * n_axial + b of cell c lies in stratum (a, b) of lattice[c]
  // (skinFromGrid; the sweep then visits only the strata under a footprint).
  bool in_strata = false;
  double rho_max = 0;      // the largest R of the grid's surface at a sample (skinFromGrid only)
  std::vector<SkinSample> samples;
  std::vector<std::uint32_t> cell_begin;  // geometry.cells() + 1 entries
  struct Lattice {
    std::uint16_t n_theta = 0, n_axial = 0;
  };
  std::vector<Lattice> lattice;  // per cell

  std::size_t size() const { return samples.size(); }
  double area() const;  // the traversable skin area, m^2
  std::size_t cellOf(std::size_t sample) const;  // binary search in cell_begin
};

// The skin from the grid assets alone: the surface of each traversable cell
// is origin + R(theta, z) (cos theta ex + sin theta ey) + z ez with R
// interpolated bilinearly between cell centres (a neighbour without surface,
// or beyond the axial ends, counts as the cell's own R), so that sloped cells
// (nose and tail cones) get the area of their slope:
//   dA = sqrt(R^2 (1 + R_z^2) + R_theta^2) dtheta dz.
// Normals are N interpolated the same way. Only traversable labels with a
// radius are sampled. Throws InputError naming --spacing when it is not
// positive or would give more than 2^31 samples.
SkinSamples skinFromGrid(const GridAssets& assets, const SkinSamplingSettings& settings);

// The strata of cell `cell` at `spacing` ({0, 0} when the cell is not
// traversable skin): what skinFromGrid samples, and the patch lattice.
SkinSamples::Lattice cellLattice(const GridAssets& assets, std::size_t cell, double spacing);

// R at (theta, z) on the grid's bilinear surface as skinFromGrid uses it,
// and its partial derivatives (per radian, per metre); NaN outside any cell
// with a radius.
struct SurfacePoint {
  double rho = 0, drho_dtheta = 0, drho_dz = 0;
};
SurfacePoint gridSurface(const GridAssets& assets, double theta, double axial);

}  // namespace climbcover::skin
