// `climbcover info`: prints the same summary `prepare` prints, from the files,
// after validating the whole folder (a folder that `info` accepts is one that
// `plan` can read).
#include "info_cmd.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

#include "climbcover/io/assets_io.hpp"
#include "climbcover/segment/radius_guard.hpp"

namespace climbcover::cli {
namespace {

struct InfoOptions {
  std::string dir;
  bool json = false;
  std::size_t max_cells = io::AssetLimits{}.max_cells;
};

void runInfo(const InfoOptions& o) {
  io::AssetLimits limits;
  limits.max_cells = o.max_cells;
  const io::AssetsFile a = io::readAssets(o.dir, limits);
  const RadiusGuard guard = checkRadius(a.grid);  // R against its neighbours and its skin model (radius_guard.hpp)
  if (o.json) {
    nlohmann::ordered_json j;
    j["assets"] = o.dir;
    const nlohmann::ordered_json facts = io::summaryJson(a);  // a named object: items() refers into it
    for (const auto& [key, value] : facts.items()) j[key] = value;
    j["guard"] = {{"suspect_cells", guard.suspect_cells}, {"jump_pairs", guard.jump_pairs}, {"max_jump", guard.max_jump},
                  {"jump_cells", guard.jump_cells}, {"model_cells", guard.model_cells},
                  {"max_deviation", guard.max_deviation}, {"model_columns", guard.model_columns},
                  {"columns", guard.columns}};
    if (!guard.ok())
      j["guard"].update({{"theta_deg", {guard.theta_lo_deg, guard.theta_hi_deg}}, {"axial", {guard.z_lo, guard.z_hi}}});
    std::cout << j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
  } else {
    std::cout << "assets:      " << o.dir << "\n" << io::summary(a);
    char line[160];
    std::snprintf(line, sizeof line, "ok, largest neighbour jump of R %.2f m, largest deviation from the skin model %.2f m (%zu of %zu columns modelled)",
                  guard.max_jump, guard.max_deviation, guard.model_columns, guard.columns);
    std::cout << "guard:       " << (guard.ok() ? std::string(line) : guard.warning()) << "\n";
  }
  std::cout.flush();
}

}  // namespace

void addInfo(CLI::App& app, Output&) {
  auto o = std::make_shared<InfoOptions>();
  CLI::App* sub = app.add_subcommand("info", "Summarise a grid assets folder (what prepare wrote) and check it is valid");
  sub->add_option("assets", o->dir, "Grid assets folder (grid.json, labels.png, radius.tiff, normals.tiff)")->required();
  sub->add_flag("--json", o->json, "Print the summary as JSON");
  sub->add_option("--max-cells", o->max_cells, "Refuse grids with more cells than this (checked before reading layers)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->callback([o] { runInfo(*o); });
}

}  // namespace climbcover::cli
