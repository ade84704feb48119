#include "climbcover/render/png.hpp"

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <vector>

namespace climbcover::render {

std::string encodePng(const cv::Mat& image) {
  std::vector<uchar> bytes;
  // Level 6 and the default strategy: zlib is deterministic for fixed
  // parameters, and OpenCV writes no time or text chunk.
  if (!cv::imencode(".png", image, bytes, {cv::IMWRITE_PNG_COMPRESSION, 6, cv::IMWRITE_PNG_STRATEGY,
                                           cv::IMWRITE_PNG_STRATEGY_DEFAULT}))
    throw std::runtime_error("PNG encoding failed");
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace climbcover::render
