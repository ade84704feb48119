#include "climbcover/export/coverage_json.hpp"

#include <nlohmann/json.hpp>
#include <set>

#include "climbcover/core/error.hpp"

namespace climbcover::io {

std::vector<CellIndex> readUnscannedCells(const std::string& text, const std::string& source,
                                          const GridGeometry& geometry) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, "not valid JSON (byte " + std::to_string(e.byte) + ")");
  }
  const auto patches = j.find("unscanned_patches");
  if (!j.is_object() || patches == j.end() || !patches->is_array())
    throw InputError(source, "has no \"unscanned_patches\" array");
  std::vector<CellIndex> cells;
  std::set<std::pair<int, int>> seen;
  for (std::size_t p = 0; p < patches->size(); ++p) {
    const nlohmann::json& patch = (*patches)[p];
    const std::string where = "unscanned_patches[" + std::to_string(p) + "]";
    const auto list = patch.is_object() ? patch.find("cells") : patch.end();
    if (!patch.is_object() || list == patch.end() || !list->is_array())
      throw InputError(source, where + " has no \"cells\" array");
    for (const nlohmann::json& c : *list) {
      if (!c.is_array() || c.size() != 2 || !c[0].is_number_integer() || !c[1].is_number_integer())
        throw InputError(source, where + ": a cell must be [i, j]");
      const CellIndex cell{c[0].get<int>(), c[1].get<int>()};
      if (!geometry.inside(cell.i, cell.j))
        throw InputError(source, where + ": cell [" + std::to_string(cell.i) + ", " + std::to_string(cell.j) +
                                     "] is outside the " + std::to_string(geometry.i_max) + " x " +
                                     std::to_string(geometry.j_max) + " grid");
      if (seen.insert({cell.i, cell.j}).second) cells.push_back(cell);
    }
  }
  return cells;
}

}  // namespace climbcover::io
