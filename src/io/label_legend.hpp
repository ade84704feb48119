// The legend PNG of a label table (label_image.hpp, encodeLegendPng), drawn
// with OpenCV: in the imaging plugin and the tests only.
#pragma once
#include <string>

#include "climbcover/core/labels.hpp"

namespace climbcover::io {
std::string drawLegendPng(const LabelTable& labels);
}  // namespace climbcover::io
