// The entry point of climbcover-mesh.so: the table of the mesh stage's
// assimp, yaml-cpp/RE2 and CGAL functions (mesh_plugin.hpp). Built only into
// the plugin.
#include "climbcover/mesh/mesh_plugin.hpp"

#include "climbcover/grid/surface_exact.hpp"
#include "climbcover/io/plugin.hpp"
#include "rule.hpp"

namespace {
using climbcover::mesh_plugin::PluginTable;
const PluginTable table{
    PluginTable::kAbi,
    {&climbcover::RulesYaml::parse, &climbcover::RulesYaml::classify},
    &climbcover::importMesh,
    &climbcover::densify,
    &climbcover::estimateDensePoints,
    &climbcover::castCellRays,
};
}  // namespace

CLIMBCOVER_PLUGIN_ENTRY(climbcover_mesh_plugin, table)
