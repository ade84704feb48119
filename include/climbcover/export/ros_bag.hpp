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
// librosbag drags in boost, Python and two dozen other libraries, so the
// writer lives in a module (climbcover_rosbag.so, src/export/rosbag/) that
// only `export --ros` loads: no other command maps them.
#pragma once
#include <cstddef>
#include <filesystem>

#include "climbcover/export/scene.hpp"

namespace climbcover::io {

inline constexpr double kBagStartTime = 1.0;  // s since the epoch; 0 is "no time" to ROS
inline constexpr const char* kRosBagModule = "climbcover_rosbag.so";
inline constexpr const char* kRosBagEntry = "climbcover_write_ros_bag";
// The module's entry point: 0 on success, else 1 with a message in `error`.
using RosBagEntry = int (*)(const Scene* scene, const char* file, char* error, std::size_t error_size);

// Writes `file` (directly: callers write to a temporary sibling and rename).
// Throws std::runtime_error when the module cannot be loaded, InputError
// naming the file when rosbag cannot write it.
void writeRosBag(const Scene& scene, const std::filesystem::path& file);

}  // namespace climbcover::io
