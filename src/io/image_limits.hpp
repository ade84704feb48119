// Image size limits shared by the PNG and TIFF readers (image_codec.cpp,
// tiff_libtiff.cpp).
#pragma once
#include <cstdint>

namespace climbcover::io {

// OpenCV's imdecode refused images over these limits (CV_IO_MAX_IMAGE_WIDTH,
// _HEIGHT and _PIXELS, imgcodecs/src/loadsave.cpp) before allocating; the
// readers that replaced it keep them, so a header that claims a huge image
// is refused as undecodable instead of asking for hundreds of gigabytes
// (a fuzz input claims 309 GB).
inline bool sizeWithinOpenCvLimits(std::uint64_t width, std::uint64_t height) {
  constexpr std::uint64_t kMaxSide = 1u << 20, kMaxPixels = 1u << 30;
  return width > 0 && height > 0 && width <= kMaxSide && height <= kMaxSide && width * height <= kMaxPixels;
}

}  // namespace climbcover::io
