// The export Scene as a ROS 1 bag (rosbag format 2.0), with the real
// message types of Debian's ROS packages:
//   /climbcover/path      nav_msgs/Path, one PoseStamped per waypoint (poses.csv)
//   /climbcover/segments  visualization_msgs/MarkerArray: a LINE_STRIP per
//                         pass (namespace = path.csv's kind), SPHEREs "start" and "end"
//   /climbcover/skin      visualization_msgs/Marker, TRIANGLE_LIST coloured by label
//   /climbcover/unscanned visualization_msgs/Marker, TRIANGLE_LIST in red (coverage result only)
//   /climbcover/track     geometry_msgs/PoseStamped per track.csv row (track.csv only)
// all in frame "aircraft" (the mesh's coordinates). The plan's topics are
// written once, latched, at kBagStartTime; the track at kBagStartTime plus
// its simulated time, so `rosbag play` replays the mission at its own pace.
//
// librosbag maps 15 shared libraries more than climbcover (Python among
// them), so the writer is a plugin (io/plugin.hpp), climbcover-rosbag.so
// (src/export/rosbag/), that only `export --ros` loads.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "climbcover/export/scene.hpp"

namespace climbcover::io {

inline constexpr double kBagStartTime = 1.0;  // s since the epoch; 0 is "no time" to ROS
inline constexpr const char* kRosBagPluginFile = "climbcover-rosbag.so";
inline constexpr const char* kRosBagPluginEntry = "climbcover_rosbag_plugin";

// The plugin's table. write_bag returns 0, or 1 with rosbag's message in
// `error`: the plugin's symbols are hidden, so no exception type of ours
// crosses the boundary.
struct RosBagPluginTable {
  static constexpr std::uint32_t kAbi = 1;
  std::uint32_t abi;
  int (*write_bag)(const Scene& scene, const char* file, char* error, std::size_t error_size);
};

// Writes `file` (directly: callers write to a temporary sibling and rename).
// Throws io::PluginError when the plugin cannot be loaded, InputError
// naming the file when rosbag cannot write it.
void writeRosBag(const Scene& scene, const std::filesystem::path& file);

}  // namespace climbcover::io
