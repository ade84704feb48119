#include "climbcover/export/plan_folder.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "climbcover/core/error.hpp"
#include "climbcover/export/path_csv.hpp"
#include "climbcover/export/plan_json.hpp"
#include "climbcover/export/write_plan.hpp"
#include "climbcover/io/assets_io.hpp"

namespace climbcover::io {
namespace fs = std::filesystem;
namespace {

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot be read (is this a plan folder written by `climbcover plan`?)");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(file.string(), "read error");
  return s.str();
}

// A value of plan.json of the expected type, or an error naming the key.
template <class T>
T field(const nlohmann::json& j, const char* key, const fs::path& file) {
  const auto it = j.find(key);
  if (it == j.end()) throw InputError(file.string(), std::string("missing \"") + key + "\"");
  try {
    return it->get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(file.string(), std::string("\"") + key + "\" has the wrong type");
  }
}

}  // namespace

bool isPlanFolder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / kPlanJsonFile, ec);
}

PlanFolder loadPlanFolder(const fs::path& plan_dir, const fs::path& assets_override) {
  const fs::path json_file = plan_dir / kPlanJsonFile;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readText(json_file));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(json_file.string(), "not valid JSON (byte " + std::to_string(e.byte) + ")");
  }
  if (!j.is_object() || j.value("format", std::string()) != kPlanFormat)
    throw InputError(json_file.string(), std::string("not a plan file (\"format\" must be \"") + kPlanFormat + "\")");
  if (field<int>(j, "version", json_file) != kPlanVersion)
    throw InputError(json_file.string(), "unknown version (this climbcover reads version " +
                                             std::to_string(kPlanVersion) + ")");

  PlanFolder f;
  f.plan_dir = plan_dir;
  std::string recorded_sha;
  if (!assets_override.empty()) {
    f.assets_dir = assets_override;
  } else {
    const auto it = j.find("assets");
    if (it == j.end() || !it->is_object())
      throw InputError(json_file.string(), "does not say which assets the plan was made from; pass --assets DIR");
    const std::string rel = field<std::string>(*it, "path", json_file);
    f.assets_dir = fs::path(rel).is_absolute() ? fs::path(rel) : (plan_dir / rel).lexically_normal();
  }
  if (const auto it = j.find("assets"); it != j.end() && it->is_object() && it->contains("grid_sha256"))
    recorded_sha = field<std::string>(*it, "grid_sha256", json_file);

  const fs::path grid_file = f.assets_dir / "grid.json";
  std::error_code ec;
  if (!fs::exists(grid_file, ec))
    throw InputError(grid_file.string(), "not found: the plan's assets folder is missing; pass --assets DIR");
  if (!recorded_sha.empty() && sha256FileHex(grid_file) != recorded_sha)
    throw InputError(grid_file.string(), "differs from the assets the plan in " + plan_dir.string() +
                                             " was made from (labels imported since?); plan again");
  f.assets = readAssets(f.assets_dir).grid;

  const std::string order_text = field<std::string>(j, "order", json_file);
  const auto order = parsePlanOrder(order_text);
  if (!order) throw InputError(json_file.string(), "unknown \"order\" '" + order_text + "'");
  f.settings.order = *order;
  // Plans written before --spacing existed used the paper's.
  const std::string spacing_text = j.contains("spacing") ? field<std::string>(j, "spacing", json_file) : "paper";
  const auto spacing = parsePlanSpacing(spacing_text);
  if (!spacing) throw InputError(json_file.string(), "unknown \"spacing\" '" + spacing_text + "'");
  f.settings.spacing = *spacing;
  if (*spacing == PlanSpacing::paper) {
    f.settings.delta_j = field<int>(j, "delta_j", json_file);
  } else {
    f.settings.overlap = field<double>(j, "overlap", json_file);
    f.settings.clearance = field<double>(j, "clearance", json_file);
  }
  f.settings.sensor_width = field<double>(j, "sensor_width", json_file);
  const nlohmann::json start = field<nlohmann::json>(j, "start", json_file);
  if (!start.is_object()) throw InputError(json_file.string(), "\"start\" has the wrong type");
  // The recorded start is the one the planner used, given or chosen; giving
  // it back explicitly yields the same plan (the start region and the first
  // segment are the same).
  f.settings.start = CellIndex{field<int>(start, "i", json_file), field<int>(start, "j", json_file)};
  // Except for an optimized tour that chose its own start: given back, the
  // start would become a fixed one and the tour could change.
  if (*order == PlanOrder::optimized) {
    if (const auto t = j.find("tour"); t != j.end() && t->is_object() && t->value("free_start", false))
      f.settings.start.reset();
  }

  try {
    f.plan = plan(f.assets, f.settings);
  } catch (const InputError& e) {
    throw InputError(json_file.string(), std::string("its settings do not plan on these assets: ") + e.what());
  }
  const fs::path csv_file = plan_dir / kPathCsvFile;
  if (readText(csv_file) != pathCsv(f.assets.geometry, f.plan))
    throw InputError(csv_file.string(), "does not match a re-plan of " + f.assets_dir.string() +
                                            " with plan.json's settings (edited, or written by another version)");
  return f;
}

}  // namespace climbcover::io
