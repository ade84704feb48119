#pragma once
// Border following of a byte mask, the planner's replacement for
// cv::findContours(mask, contours, RETR_LIST, CHAIN_APPROX_NONE) (issue 15:
// the binary no longer links OpenCV). The border passes are cut from these
// contours in this order, so the plan depends on every point and on the
// order of the list: tests compare both with OpenCV 4.6.
#include <cstdint>
#include <vector>

namespace climbcover {

struct ContourPoint {
  int x, y;  // column, row, as cv::Point
};

// Suzuki and Abe's border following (1985) on mask != 0, the image's outside
// counted as 0: every outer border (8-connected, traced counter-clockwise on
// screen) and every hole border, each as all its cells from the cell where
// a raster scan first meets it, the list last-found first, as OpenCV returns
// RETR_LIST.
std::vector<std::vector<ContourPoint>> findContoursList(int rows, int cols, const std::uint8_t* mask);

}  // namespace climbcover
