#pragma once
// 8-connected component labelling of a byte mask, the planner's replacement
// for cv::connectedComponents (issue 15: the binary no longer links OpenCV).
#include <cstdint>

namespace climbcover {

// Labels the cells of the row-major rows x cols `mask` where mask != 0 with
// 1..n, 8-connected, numbered in row-major order of each component's first
// cell; writes 0 elsewhere. `labels` holds rows * cols. Returns n. The same
// partition as cv::connectedComponents(mask, labels, 8, CV_32S) - 1 (which
// numbers differently when parallel; callers renumber anyway).
int labelComponents8(int rows, int cols, const std::uint8_t* mask, std::int32_t* labels);

}  // namespace climbcover
