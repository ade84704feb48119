// The mesh stage as the climbcover binary calls it: assimp (with draco,
// minizip, stb), yaml-cpp with RE2, and CGAL with GMP live in the plugin
// climbcover-mesh.so, mapped by the first call of one of these functions
// (io/plugin.hpp), like the cloud plugin (cloud/cloud_plugin.hpp). Only the
// commands that read a mesh or a rules file load it: prepare, inspect,
// densify, coverage of a mesh, demo. --version, info, plan, labels, track,
// export start without them: assimp alone has 42,000 relocations to apply
// at start-up (docs/performance.md, "Command line").
//
// The boundary is plain data: LabelledMesh, Rules (its RE2s are reached
// only through shared_ptrs and the backend), paths.
//
// Rules is a class used everywhere, so its two heavy members go through
// rulesBackend(), defined twice, in objects that define nothing else: in
// climbcover_mesh (rules_direct.cpp, the functions themselves) and in
// climbcover_mesh_lazy (rules_forward.cpp, through the plugin). A target
// links one of the two; one that got both would get whichever the linker
// met first, and both behave the same.
#pragma once
#include <cstdint>
#include <filesystem>

#include "climbcover/core/grid.hpp"
#include "climbcover/grid/samples.hpp"
#include "climbcover/mesh/densify.hpp"
#include "climbcover/mesh/mesh_import.hpp"
#include "climbcover/mesh/rules.hpp"

namespace climbcover::mesh_plugin {

inline constexpr const char* kPluginFile = "climbcover-mesh.so";
inline constexpr const char* kPluginEntry = "climbcover_mesh_plugin";

struct RulesBackend {
  Rules (*parse)(const std::string& text, const std::string& source);
  RuleDecision (*classify)(const Rules& rules, const std::string& part, const std::string& material);
};
const RulesBackend& rulesBackend();

struct PluginTable {
  static constexpr std::uint32_t kAbi = 1;
  std::uint32_t abi;
  RulesBackend rules;
  LabelledMesh (*import_mesh)(const std::filesystem::path&, const Rules&, const ImportSettings&, ImportStats*);
  LabelledCloud (*densify)(const LabelledMesh&, double max_edge, std::size_t max_points, DensifyStats*);
  std::size_t (*estimate_dense_points)(const LabelledMesh&, double max_edge);
  PackedSamples (*cast_cell_rays)(const LabelledMesh&, const CylFrame&, const GridGeometry&);
};

// The plugin's table, loaded on the first call (mesh_forward.cpp).
const PluginTable& table();

// The same contracts as climbcover::importMesh, densify, estimateDensePoints
// (mesh_import.hpp, densify.hpp) and castCellRays (grid/surface_exact.hpp),
// through the plugin. They throw io::PluginError when the plugin is missing.
LabelledMesh importMesh(const std::filesystem::path& file, const Rules& rules, const ImportSettings& settings = {},
                        ImportStats* stats = nullptr);
LabelledCloud densify(const LabelledMesh& mesh, double max_edge, std::size_t max_points = 200'000'000,
                      DensifyStats* stats = nullptr);
std::size_t estimateDensePoints(const LabelledMesh& mesh, double max_edge);
PackedSamples castCellRays(const LabelledMesh& mesh, const CylFrame& frame, const GridGeometry& geometry);

}  // namespace climbcover::mesh_plugin
