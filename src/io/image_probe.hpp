// Header checks for PNG and TIFF done before OpenCV sees the bytes, so that
// (1) a file claiming huge dimensions is refused before anything is
// allocated, (2) the message says exactly what is wrong (palette, 16-bit,
// 3 channels instead of 1...) instead of "cannot decode", and (3) truncated
// or corrupt PNGs never reach libpng, which would print its own lines on
// stderr (the CLI promises one line).
#pragma once
#include <cstdint>
#include <string>

namespace climbcover::io::detail {

struct PngInfo {
  std::uint32_t width = 0, height = 0;
  int bit_depth = 0;
  int color_type = 0;  // 0 grey, 2 RGB, 3 palette, 4 grey+alpha, 6 RGBA
  bool has_trns = false;
};
// Walks every chunk (lengths and CRCs), requires IHDR first, at least one
// IDAT and a final IEND. Throws InputError(source, ...) otherwise.
PngInfo probePng(const std::string& bytes, const std::string& source);
std::string pngColorTypeName(int color_type);

struct TiffInfo {
  std::uint32_t width = 0, height = 0;
  int samples_per_pixel = 1;
  int bits_per_sample = 1;
  int sample_format = 1;  // 1 unsigned int, 2 signed int, 3 IEEE float
  int compression = 1;    // 1 none, 5 LZW, 8/32946 deflate, 34676/34677 LogLuv (lossy)
};
// Reads the first image directory of a classic (not Big) TIFF.
TiffInfo probeTiff(const std::string& bytes, const std::string& source);
std::string tiffSampleName(const TiffInfo& t);  // "32-bit float", "16-bit unsigned integer", ...

}  // namespace climbcover::io::detail
