#include "climbcover/render/png.hpp"

#include "climbcover/io/image_codec.hpp"
#include "climbcover/io/image_cv.hpp"
#include <stdexcept>
#include <vector>

namespace climbcover::render {

std::string encodePng(const cv::Mat& image) {
  // Level 6 and the default strategy: zlib is deterministic for fixed
  // parameters, and no time or text chunk is written.
  try {
    return io::encodePng(io::toImage(image), 6);
  } catch (const io::ImageCodecError& e) {
    throw std::runtime_error(std::string("PNG encoding failed: ") + e.what());
  }
}

}  // namespace climbcover::render
