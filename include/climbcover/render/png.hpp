// PNG bytes of a figure, in memory (the render library writes no files: the
// CLI puts the bytes into an AtomicDir). Fixed compression parameters and no
// metadata, so the same image always gives the same bytes.
#pragma once
#include <opencv2/core.hpp>
#include <string>

namespace climbcover::render {

// 8-bit BGR or grey image -> PNG. Throws std::runtime_error if OpenCV fails.
std::string encodePng(const cv::Mat& image);

}  // namespace climbcover::render
