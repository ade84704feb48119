// A small plan with every feature the outputs must show: several areas,
// connections, an unreachable pocket, a start off the first segment.
#pragma once
#include <sstream>
#include <string>
#include <vector>

#include "climbcover/plan/planner.hpp"
#include "test_grids.hpp"

namespace climbcover::testing {

inline GridAssets exportAssets() {
  GridAssets a = cylinder(48, 40, 2.5);
  a.frame = CylFrame({0.5, -1, 2}, {0, 0, 1}, {0, 1, 0});
  paintRect(a, 10, 12, 6, 5, label::kHatch);
  paintRect(a, 46, 25, 4, 6, label::kWing);  // across the seam
  // A closed ring of hatch: the pocket inside cannot be reached.
  paintRect(a, 26, 22, 1, 12, label::kHatch);
  paintRect(a, 39, 22, 1, 12, label::kHatch);
  paintRect(a, 26, 22, 14, 1, label::kHatch);
  paintRect(a, 26, 33, 14, 1, label::kHatch);
  paintRect(a, 2, 2, 3, 30, label::kWindow);
  return a;
}

inline Plan exportPlan(const GridAssets& a) {
  PlannerSettings s;
  s.delta_j = 1;
  s.start = CellIndex{20, 5};
  s.order = PlanOrder::areas;  // the paper's order: these tests predate --order optimized
  return plan(a, s);
}

inline std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline std::vector<std::string> splitFields(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  return out;
}

}  // namespace climbcover::testing
