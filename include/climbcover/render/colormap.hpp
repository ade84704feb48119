// The colour scale of the scalar maps (radius R, normal tilt): a
// perceptually ordered blue -> green -> yellow ramp (viridis, sampled at
// nine anchors and interpolated linearly), so that equal steps in value read
// as equal steps in colour and the map stays legible in grey print.
#pragma once
#include <opencv2/core.hpp>

namespace climbcover::render {

// t in [0, 1] (clamped; NaN gives the low end) -> BGR.
cv::Vec3b colormap(double t);

}  // namespace climbcover::render
