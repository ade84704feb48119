// The figure names (figure_set.hpp), apart from the drawing: the binary
// needs them to know a figures folder without loading the imaging plugin.
#include "climbcover/render/figure_set.hpp"

namespace climbcover::render {

const std::vector<std::string>& figureNames() {
  static const std::vector<std::string> names = {"radius", "labels", "areas",     "normals", "normals3d",
                                                 "view3d", "plan",   "plan-none", "track"};
  return names;
}

}  // namespace climbcover::render
