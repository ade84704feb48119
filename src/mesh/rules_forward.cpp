// rulesBackend() for the climbcover binary: Rules::parse and classify in the
// mesh plugin. Alone in its object, see mesh_plugin.hpp.
#include "climbcover/mesh/mesh_plugin.hpp"

namespace climbcover::mesh_plugin {

const RulesBackend& rulesBackend() { return table().rules; }

}  // namespace climbcover::mesh_plugin
