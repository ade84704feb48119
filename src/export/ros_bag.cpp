// The forwarder of ros_bag.hpp: no ROS here, only the plugin's table,
// loaded on first use.
#include "climbcover/export/ros_bag.hpp"

#include <string>

#include "climbcover/core/error.hpp"
#include "climbcover/io/plugin.hpp"

namespace climbcover::io {

void writeRosBag(const Scene& scene, const std::filesystem::path& file) {
  const auto& table = plugin<RosBagPluginTable>(kRosBagPluginFile, kRosBagPluginEntry, "writing ROS bags (librosbag)");
  char error[1024] = {0};
  if (table.write_bag(scene, file.c_str(), error, sizeof error) != 0)
    throw InputError(file.string(), std::string("rosbag: ") + error);
}

}  // namespace climbcover::io
