// io::Image <-> cv::Mat, for the code that draws with OpenCV (the imaging
// plugin: render/, plan.png, the label legend) and for the tests that
// compare the codecs with OpenCV's. Not for the binary's own code: including
// it links OpenCV (image.hpp says why that matters).
#pragma once
#include <opencv2/core.hpp>

#include <cstring>

#include "climbcover/io/image.hpp"

namespace climbcover::io {

inline int cvDepth(ImageDepth d) { return d == ImageDepth::u8 ? CV_8U : d == ImageDepth::u16 ? CV_16U : CV_32F; }

// The copy of `m` (8U, 16U or 32F, any channels); empty for an empty Mat.
inline Image toImage(const cv::Mat& m) {
  const int d = m.depth();
  Image out(m.rows, m.cols, m.channels(), d == CV_8U ? ImageDepth::u8 : d == CV_16U ? ImageDepth::u16 : ImageDepth::f32);
  for (int y = 0; y < out.rows; ++y) std::memcpy(out.ptr(y), m.ptr(y), out.step());
  return out;
}

inline cv::Mat toMat(const Image& image) {
  cv::Mat m(image.rows, image.cols, CV_MAKETYPE(cvDepth(image.depth()), image.channels()));
  for (int y = 0; y < image.rows; ++y) std::memcpy(m.ptr(y), image.ptr(y), image.step());
  return m;
}

}  // namespace climbcover::io
