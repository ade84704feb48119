#include "climbcover/export/coverage_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "climbcover/core/error.hpp"

namespace climbcover::io {
namespace {

double number(const nlohmann::json& patch, const char* key, const std::string& source, const std::string& where) {
  const auto it = patch.find(key);
  if (it == patch.end() || !it->is_number() || !std::isfinite(it->get<double>()))
    throw InputError(source, where + " has no number \"" + key + "\"");
  return it->get<double>();
}

}  // namespace

std::vector<UnscannedPatchMark> readUnscannedPatches(const std::string& text, const std::string& source,
                                                     const GridGeometry& geometry) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, "not valid JSON (byte " + std::to_string(e.byte) + ")");
  }
  if (!j.is_object() || j.value("format", std::string()) != "climbcover-coverage")
    throw InputError(source, "not a coverage result (\"format\" must be \"climbcover-coverage\")");
  const nlohmann::json* patches = nullptr;
  if (const auto on = j.find("sensor_on"); on != j.end() && on->is_object())
    if (const auto it = on->find("patches"); it != on->end()) patches = &*it;
  if (!patches || !patches->is_array()) throw InputError(source, "has no \"sensor_on\".\"patches\" array");
  std::vector<UnscannedPatchMark> out;
  for (std::size_t p = 0; p < patches->size(); ++p) {
    const nlohmann::json& patch = (*patches)[p];
    const std::string where = "patch " + std::to_string(p);
    if (!patch.is_object()) throw InputError(source, where + " is not an object");
    UnscannedPatchMark m;
    m.area_m2 = number(patch, "area_m2", source, where);
    if (m.area_m2 < 0) throw InputError(source, where + ": \"area_m2\" is negative");
    m.theta = number(patch, "theta", source, where);
    m.axial = number(patch, "axial", source, where);
    const auto c = patch.find("cell");
    if (c == patch.end() || !c->is_array() || c->size() != 2 || !(*c)[0].is_number_integer() ||
        !(*c)[1].is_number_integer())
      throw InputError(source, where + ": \"cell\" must be [i, j]");
    m.cell = {(*c)[0].get<int>(), (*c)[1].get<int>()};
    if (!geometry.inside(m.cell.i, m.cell.j))
      throw InputError(source, where + ": cell [" + std::to_string(m.cell.i) + ", " + std::to_string(m.cell.j) +
                                   "] is outside the " + std::to_string(geometry.i_max) + " x " +
                                   std::to_string(geometry.j_max) + " grid");
    out.push_back(m);
  }
  return out;
}

}  // namespace climbcover::io
