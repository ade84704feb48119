// The label legend (label_image.hpp, encodeLegendPng): drawn with OpenCV's
// text, so compiled into the imaging plugin (imaging_plugin.hpp) and the
// tests, not the binary, which reaches it through the plugin.
#include "label_legend.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <stdexcept>

#include "climbcover/io/image_codec.hpp"
#include "climbcover/io/image_cv.hpp"

namespace climbcover::io {

std::string drawLegendPng(const LabelTable& labels) {
  const int row_h = 28, width = 420, margin = 8;
  const int n = int(labels.all().size());
  cv::Mat m(margin * 2 + row_h * (n + 1), width, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  cv::putText(m, "label (id)          robot may drive on it", {margin, margin + 18}, font, 0.5, {0, 0, 0}, 1,
              cv::LINE_AA);
  for (int k = 0; k < n; ++k) {
    const LabelInfo& l = labels.all()[std::size_t(k)];
    const int y = margin + row_h * (k + 1);
    const cv::Rect swatch(margin, y + 3, 40, row_h - 6);
    cv::rectangle(m, swatch, cv::Scalar(l.color[2], l.color[1], l.color[0]), cv::FILLED);
    cv::rectangle(m, swatch, cv::Scalar(0, 0, 0), 1);  // black swatch (empty) stays visible on white
    cv::putText(m, l.name + " (" + std::to_string(int(l.id)) + ")", {margin + 50, y + 19}, font, 0.5, {0, 0, 0}, 1,
                cv::LINE_AA);
    cv::putText(m, l.traversable ? "traversable" : "not traversable", {margin + 230, y + 19}, font, 0.5,
                l.traversable ? cv::Scalar(0, 120, 0) : cv::Scalar(0, 0, 160), 1, cv::LINE_AA);
  }
  try {
    return encodePng(toImage(m), 6);
  } catch (const ImageCodecError& e) {
    throw std::runtime_error(std::string("cannot encode legend: ") + e.what());
  }
}
}  // namespace climbcover::io
