// The forwarder of gltf_plugin.hpp: no tinygltf here, only the table loaded
// on first use.
#include "climbcover/export/gltf_plugin.hpp"

#include "climbcover/io/plugin.hpp"

namespace climbcover::io::gltf_plugin {

std::string gltfBinary(const Scene& scene, const std::string& generator) {
  return io::plugin<PluginTable>(kPluginFile, kPluginEntry, "writing glTF (tinygltf)").gltf_binary(scene, generator);
}

}  // namespace climbcover::io::gltf_plugin
