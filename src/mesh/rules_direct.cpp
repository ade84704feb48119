// rulesBackend() for the targets that link climbcover_mesh (the plugin, the
// mesh tests and tools): rules_yaml.cpp's functions themselves. Alone in its
// object, see mesh_plugin.hpp.
#include "climbcover/mesh/mesh_plugin.hpp"
#include "rule.hpp"

namespace climbcover::mesh_plugin {

const RulesBackend& rulesBackend() {
  static const RulesBackend backend{&RulesYaml::parse, &RulesYaml::classify};
  return backend;
}

}  // namespace climbcover::mesh_plugin
