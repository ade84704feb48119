// The entry point of climbcover-gltf.so: io::gltfBinary (gltf_scene.cpp,
// tinygltf) as a table (gltf_plugin.hpp). Built only into the plugin.
#include "climbcover/export/gltf_plugin.hpp"

#include "climbcover/export/gltf_scene.hpp"
#include "climbcover/io/plugin.hpp"

namespace {
using climbcover::io::gltf_plugin::PluginTable;
const PluginTable table{PluginTable::kAbi, &climbcover::io::gltfBinary};
}  // namespace

CLIMBCOVER_PLUGIN_ENTRY(climbcover_gltf_plugin, table)
