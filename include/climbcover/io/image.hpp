// A plain image in memory: what the PNG and TIFF codecs (image_codec.hpp)
// read and write, so that the assets' layers are read and written without
// OpenCV, which only the imaging plugin maps (issue 15: its core and imgproc
// cost every command 20 shared libraries at start-up). Pixels are packed row
// after row, channels interleaved in OpenCV's order (BGR, BGRA), so that
// image_cv.hpp converts to and from cv::Mat by copying bytes.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace climbcover::io {

enum class ImageDepth : std::uint8_t { u8, u16, f32 };

class Image {
 public:
  Image() = default;
  Image(int rows, int cols, int channels, ImageDepth depth) { create(rows, cols, channels, depth); }

  // Zero-filled pixels; rows or cols <= 0 gives an empty image.
  void create(int rows_, int cols_, int channels, ImageDepth depth) {
    rows = rows_ > 0 && cols_ > 0 ? rows_ : 0;
    cols = rows > 0 ? cols_ : 0;
    channels_ = channels;
    depth_ = depth;
    bytes_.assign(std::size_t(rows) * step(), 0);
  }
  void release() { *this = Image(); }

  int channels() const { return channels_; }
  ImageDepth depth() const { return depth_; }
  bool empty() const { return rows == 0; }
  std::size_t depthBytes() const { return depth_ == ImageDepth::u8 ? 1 : depth_ == ImageDepth::u16 ? 2 : 4; }
  std::size_t step() const { return std::size_t(cols) * std::size_t(channels_) * depthBytes(); }
  std::size_t bytes() const { return bytes_.size(); }

  template <class T = std::uint8_t>
  T* ptr(int row = 0) {
    return reinterpret_cast<T*>(bytes_.data() + std::size_t(row) * step());
  }
  template <class T = std::uint8_t>
  const T* ptr(int row = 0) const {
    return reinterpret_cast<const T*>(bytes_.data() + std::size_t(row) * step());
  }

  int rows = 0, cols = 0;

 private:
  int channels_ = 1;
  ImageDepth depth_ = ImageDepth::u8;
  std::vector<std::uint8_t> bytes_;
};

}  // namespace climbcover::io
