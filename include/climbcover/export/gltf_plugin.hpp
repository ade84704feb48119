// glTF writing as the climbcover binary calls it: tinygltf (with the stb it
// links) lives in the plugin climbcover-gltf.so, mapped by the first call
// (io/plugin.hpp). Only `export --gltf` and `demo` write a glTF; every other
// command starts without it. The boundary is plain data: a Scene in, the
// .glb's bytes out.
#pragma once
#include <cstdint>
#include <string>

#include "climbcover/export/scene.hpp"

namespace climbcover::io::gltf_plugin {

inline constexpr const char* kPluginFile = "climbcover-gltf.so";
inline constexpr const char* kPluginEntry = "climbcover_gltf_plugin";

struct PluginTable {
  static constexpr std::uint32_t kAbi = 1;
  std::uint32_t abi;
  std::string (*gltf_binary)(const Scene&, const std::string& generator);
};

// The same contract as io::gltfBinary (gltf_scene.hpp), through the plugin.
// Throws io::PluginError when the plugin is missing.
std::string gltfBinary(const Scene& scene, const std::string& generator);

}  // namespace climbcover::io::gltf_plugin
