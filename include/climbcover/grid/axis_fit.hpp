// The fuselage axis fitted to the barrel's cross-sections (issue 3, pipeline
// item 3, `--axis auto`).
//
// The principal direction of all fuselage points is a poor axis on a real
// aircraft: an upswept tail cone, a belly fairing or a drooping nose carry
// enough points to tilt it (1.1 degrees on the bundled example), which makes
// the radius vary along the barrel and moves the origin off the axis. What
// the unfolding wants is the axis of the constant-section barrel, the part
// that is a cylinder. So, starting from the principal axis:
//
//  1. cut the body points into axial slices perpendicular to the current
//     axis, and fit a circle to each slice (algebraic fit, then trimmed:
//     points far from the circle, such as a fairing bulging under the belly,
//     are dropped and the circle refitted);
//  2. keep the slices whose fit is a good, closed circle (most points on it,
//     points all round it) with a radius near the largest one (a robust
//     maximum, the 90th percentile): the barrel, not the nose or the tail
//     cone, whose sections are smaller;
//  3. fit a straight line to those slices' centres (least squares, then
//     again without the centres far from the first line);
//  4. repeat with the slices cut perpendicular to the new axis until it no
//     longer moves.
//
// Every step uses distances and angles of the points only, so the result
// moves rigidly with the cloud (rigid-transform invariance of the grid).
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace climbcover {

struct CircleFit {
  bool ok = false;  // a closed, good circle (see fitCircle)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0;
  double rms = 0;            // of the inliers, metres
  std::size_t inliers = 0;   // points kept by the trimming
  int sectors = 0;           // of 16 equal angular sectors about the centre, those holding an inlier
};

// Trimmed algebraic (Kasa) circle fit. ok when at least 16 points, at least
// half of them inliers, inliers in at least 12 of the 16 sectors (an arc is
// not a cross-section) and an inlier rms of at most 2 % of the radius.
CircleFit fitCircle(const std::vector<Eigen::Vector2d>& points);

struct AxisFitSettings {
  int slices = 64;              // axial slices over the body's extent
  int iterations = 6;           // at most; stops earlier when the axis is still
  double barrel_tol = 0.015;    // relative: a barrel slice's radius is within this of the robust maximum
  std::size_t min_slice_points = 16;
};

struct AxisFit {
  bool ok = false;  // enough barrel slices; otherwise point and direction are the inputs
  Eigen::Vector3d point = Eigen::Vector3d::Zero();      // on the axis
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // unit, the sign of the input direction
  double radius = 0;   // median radius of the barrel slices used
  int slices = 0;      // barrel slices in the final line fit
};

// Fits the barrel axis to `body`, starting from the line (point, direction).
// With fit_direction false the direction is kept and only the line's offset
// is fitted (an explicit --axis without --origin). The returned point is the
// foot of `point` on the fitted line, so that its axial position is kept.
AxisFit fitBarrelAxis(const std::vector<Eigen::Vector3d>& body, const Eigen::Vector3d& point,
                      const Eigen::Vector3d& direction, bool fit_direction, const AxisFitSettings& settings = {});

}  // namespace climbcover
