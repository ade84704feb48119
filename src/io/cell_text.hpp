// How the io readers name a cell and a colour in their one-line error
// messages, shared so that the label image and the label layer say it the
// same way: "(row i, column j)" and "(r, g, b)".
#pragma once
#include <string>

#include "climbcover/core/labels.hpp"

namespace climbcover::io::detail {

inline std::string rgbText(const Rgb& c) {
  return "(" + std::to_string(int(c[0])) + ", " + std::to_string(int(c[1])) + ", " + std::to_string(int(c[2])) + ")";
}

inline std::string cellText(int row, int col) {
  return "(row " + std::to_string(row) + ", column " + std::to_string(col) + ")";
}

}  // namespace climbcover::io::detail
