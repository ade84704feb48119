// The imaging plugin's loader (imaging_plugin.hpp).
#include "climbcover/io/imaging_plugin.hpp"

#include "climbcover/io/plugin.hpp"

namespace climbcover::io::imaging {

const PluginTable& plugin() {
  return io::plugin<PluginTable>(kPluginFile, kPluginEntry, "drawing figures and plan.png (OpenCV)");
}

Preload::Preload()
    : thread_([] {
        try {
          plugin();
        } catch (...) {
          // plugin() throws again, with the same message, where it is needed.
        }
      }) {}

Preload::~Preload() { thread_.join(); }

}  // namespace climbcover::io::imaging
