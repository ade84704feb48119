// The fuselage skin as a surface of revolution that is allowed to be
// off-centre and out of round: what `prepare --segment` measures every
// surface against to tell the skin from its appendages (issue 17).
//
// The model is cut into axial slices along the frame's axis. In each slice:
//
//  1. the outermost point in each of `bins` equal angular sectors (the
//     paper's largest-radius rule, one sample per direction, so a wing that
//     puts thousands of points into a slice still weighs only the few
//     sectors it crosses);
//  2. a circle fitted to those samples by RANSAC (deterministic sampling,
//     then a least-squares refit on the inliers): the wings, the fin, the
//     engines are outliers, however far out they reach;
//  3. the residual profile of the samples about that circle, smoothed by a
//     running median over `median_window` sectors: it follows an oval or
//     double-deck section (A380) and a hump (747), but not an appendage
//     narrower than half the window.
//
// The slices are fitted twice: the second time each slice's sectors are
// centred on the first pass's circle (nearest good slice), so that the
// upswept tail cone, whose centre leaves the barrel's axis, is cut about its
// own centre. Slices that cannot be fitted (too few sectors filled) take the
// nearest fitted slice's model. Every step depends on distances in the
// frame only, so the model moves with a rigid motion of the cloud.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "climbcover/core/frame.hpp"

namespace climbcover {

struct SkinModelSettings {
  double slice = 0.24;       // metres along the axis
  int bins = 72;             // angular sectors per slice (5 degrees)
  int median_window = 15;    // sectors of the residual's running median (75 degrees)
  int min_filled = 36;       // sectors with a sample for a slice to be fitted
  int ransac_iterations = 256;
  double inlier_tol = 0.03;  // relative to the radius: a RANSAC inlier
};

struct SkinSlice {
  bool fitted = false;              // false: copied from the nearest fitted slice
  Eigen::Vector2d centre{0, 0};     // in the frame's (ex, ey) plane
  double radius = 0;                // the RANSAC circle
  std::vector<float> profile;       // skin radius about `centre`, per sector
};

class SkinModel {
 public:
  // Fits the model to `points` (mesh coordinates) in `frame`. The axial
  // extent is that of the points. fitted() is false when no slice could be
  // fitted (the points are not a closed body about the axis).
  static SkinModel fit(const std::vector<Eigen::Vector3d>& points, const CylFrame& frame,
                       const SkinModelSettings& settings = {});

  bool fitted() const { return fitted_slices_ > 0; }
  int fittedSlices() const { return fitted_slices_; }
  const std::vector<SkinSlice>& slices() const { return slices_; }
  double zMin() const { return z0_; }
  double zMax() const { return z0_ + double(slices_.size()) * settings_.slice; }
  // The barrel radius: the 80th percentile of the fitted circles.
  double maxRadius() const { return max_radius_; }

  // Signed distance of p outside the skin (metres; negative inside), the
  // model interpolated linearly along the axis, held constant beyond its ends.
  double distance(const Eigen::Vector3d& p) const;
  // The skin radius about the frame's axis in direction theta at axial z
  // (for the guard: the radius R should have).
  double radiusAt(double theta, double z) const;

 private:
  double sliceDistance(const SkinSlice& s, const Eigen::Vector2d& xy) const;
  SkinModelSettings settings_;
  CylFrame frame_;
  double z0_ = 0;
  double max_radius_ = 0;
  int fitted_slices_ = 0;
  std::vector<SkinSlice> slices_;
};

}  // namespace climbcover
