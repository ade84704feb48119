// PNG and float-TIFF encoding and decoding in memory, with libpng and libtiff
// directly. OpenCV's imgcodecs does the same through the same libraries, but
// Debian builds it with GDAL, and linking it maps 139 shared libraries:
// about 140 ms of CPU before main() in every command (docs/performance.md,
// "CLI start-up"). The functions below write the bytes OpenCV 4.6 writes for
// the parameters climbcover used (tests/io/image_codec_test.cpp compares
// them with cv::imencode), so files stay byte-identical across the change,
// and decode what cv::imdecode(IMREAD_UNCHANGED) decodes, to the same pixels
// (as an io::Image: image.hpp; image_cv.hpp converts).
#pragma once
#include "climbcover/io/image.hpp"

#include <stdexcept>
#include <string>

namespace climbcover::io {

// A codec failure; what() is libpng's or libtiff's reason (one line).
class ImageCodecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Row filters: `adaptive` is libpng's default (each row tries all five and
// keeps the best: what OpenCV used); `up` filters every row against the one
// above, which on figures of flat colours and lines compresses about as well
// at a fraction of the time (plan.png, docs/performance.md "Writes").
enum class PngFilters { adaptive, up };

// 8-bit 1-channel (grey), 3-channel (BGR) or 4-channel (BGRA) image as PNG,
// zlib level `level`, default strategy. With `adaptive` filters these are
// the bytes of cv::imencode(".png", m, bytes, {IMWRITE_PNG_COMPRESSION, level}).
std::string encodePng(const Image& image, int level = 6, PngFilters filters = PngFilters::adaptive);

// Any PNG as cv::imdecode(IMREAD_UNCHANGED) returns it: grey -> 8UC1 (1, 2
// and 4-bit grey expanded), grey+alpha and RGBA -> BGRA, RGB -> BGR (BGRA
// with a tRNS chunk), palette -> BGR (BGRA with tRNS); 16-bit samples stay
// 16-bit. Throws ImageCodecError.
Image decodePng(const std::string& bytes);

// CV_32FC1 or CV_32FC3 as an uncompressed float TIFF, the bytes
// cv::imencode(".tiff", m, bytes, {IMWRITE_TIFF_COMPRESSION, 5}) gives in
// OpenCV 4.6 (which writes float TIFFs uncompressed whatever value it is
// given). Three channels are stored as RGB = channels 2, 1, 0, as OpenCV
// stores a BGR Mat.
std::string encodeFloatTiff(const Image& image);

// A 32-bit float TIFF of 1 or 3 samples per pixel (strips or tiles, any
// compression libtiff decodes) as CV_32FC1 / CV_32FC3, channels swapped back
// as cv::imdecode does. Throws ImageCodecError.
Image decodeFloatTiff(const std::string& bytes);

}  // namespace climbcover::io
