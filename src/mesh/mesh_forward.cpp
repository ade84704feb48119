// The forwarders of mesh_plugin.hpp: no assimp, yaml-cpp, RE2 or CGAL here,
// only the table loaded on first use. The climbcover binary links this,
// never climbcover_mesh. rulesBackend() is in rules_forward.cpp, alone in its
// object (mesh_plugin.hpp).
#include "climbcover/io/plugin.hpp"
#include "climbcover/mesh/mesh_plugin.hpp"

namespace climbcover::mesh_plugin {

const PluginTable& table() {
  return io::plugin<PluginTable>(kPluginFile, kPluginEntry, "meshes and rules files (assimp, yaml-cpp, CGAL)");
}

LabelledMesh importMesh(const std::filesystem::path& file, const Rules& rules, const ImportSettings& settings,
                        ImportStats* stats) {
  return table().import_mesh(file, rules, settings, stats);
}

LabelledCloud densify(const LabelledMesh& mesh, double max_edge, std::size_t max_points, DensifyStats* stats) {
  return table().densify(mesh, max_edge, max_points, stats);
}

std::size_t estimateDensePoints(const LabelledMesh& mesh, double max_edge) {
  return table().estimate_dense_points(mesh, max_edge);
}

PackedSamples castCellRays(const LabelledMesh& mesh, const CylFrame& frame, const GridGeometry& geometry) {
  return table().cast_cell_rays(mesh, frame, geometry);
}

}  // namespace climbcover::mesh_plugin
