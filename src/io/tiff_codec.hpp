// Float TIFF, the assets' normals.tiff and radius.tiff (layers_io.cpp).
// libtiff and the eight compression libraries it maps (webp, zstd, lzma,
// Lerc, jbig, jpeg, deflate) live in the plugin climbcover-tiff.so: writing
// a TIFF (prepare) and reading any TIFF but the plain ones climbcover and
// OpenCV write load it. Reading those plain ones, what plan, info and every
// other command of the assets do, is decodeBaseline's: a reader of
// uncompressed, little-endian, one-directory float strips, which says no
// (false) to anything else so that libtiff reads it as before, with the
// same result and the same errors.
#pragma once
#include "climbcover/io/image.hpp"

#include <cstdint>
#include <string>
#include <utility>

namespace climbcover::io::tiff {

// The TIFF's image when it is in the subset above (32-bit float, 1 or 3
// samples, contiguous, no compression, strips, only the tags of
// encodeLibtiff), exactly as decodeLibtiff returns it; false otherwise.
bool decodeBaseline(const std::string& bytes, Image& image);

// The contracts of io::encodeFloatTiff and decodeFloatTiff
// (image_codec.hpp), with libtiff (tiff_libtiff.cpp; in the plugin, and in
// the tests that link climbcover_tiff).
std::string encodeLibtiff(const Image& image);
Image decodeLibtiff(const std::string& bytes);

// A 3-sample TIFF holds RGB; the Image is BGR, as OpenCV's: both decoders
// swap the first and third samples of every pixel in place.
inline void swapRedBlue(Image& image) {
  for (int y = 0; y < image.rows; ++y) {
    float* p = image.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x) std::swap(p[3 * x], p[3 * x + 2]);
  }
}

inline constexpr const char* kPluginFile = "climbcover-tiff.so";
inline constexpr const char* kPluginEntry = "climbcover_tiff_plugin";

struct PluginTable {
  static constexpr std::uint32_t kAbi = 2;  // 2: io::Image, not cv::Mat
  std::uint32_t abi;
  std::string (*encode)(const Image&);
  Image (*decode)(const std::string&);
};

}  // namespace climbcover::io::tiff
