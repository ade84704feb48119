// What `climbcover export` hands to a robot or a 3D viewer, as plain data:
// the path's poses (poses.csv's convention), the passes as polylines by
// kind, the start and end, the labelled skin as a triangle mesh, the
// simulated track and, when a coverage result lies in the plan folder, the
// unscanned patches. Both writers (the ROS bag module, which must not link
// climbcover's libraries, and the glTF writer) read only this struct, so it
// holds Eigen values and standard containers and nothing else.
//
// Coordinates are the mesh's (metres), as in path.csv and poses.csv: the
// ROS frame `aircraft`. The glTF writer moves them into the assets'
// cylindrical frame (gltf_scene.hpp).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace climbcover::io {

using SceneColour = std::array<std::uint8_t, 3>;

struct ScenePose {
  Eigen::Vector3d position{0, 0, 0};
  Eigen::Quaterniond orientation{1, 0, 0, 0};  // body to mesh, w >= 0
};

// A run of consecutive path steps of one kind (and, but for `connect`, one
// segment): points are waypoint positions, lifted along the normal by
// Scene::lift so that a viewer draws them above the skin.
struct ScenePolyline {
  std::string kind;  // path.csv's kind: inspect, connect, border, ...
  int segment = -1;
  SceneColour colour{0, 0, 0};
  std::vector<Eigen::Vector3d> points;
};

// A triangle mesh whose triangles belong to named, coloured parts (the
// skin's labels; one part "unscanned" for the coverage gaps). Normals are
// per vertex, unit, outward.
struct ScenePart {
  std::string name;
  SceneColour colour{0, 0, 0};
};
struct SceneMesh {
  std::vector<Eigen::Vector3d> vertices, normals;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<std::uint16_t> triangle_part;             // index into parts, per triangle
  std::vector<ScenePart> parts;
};

struct TimedPose {
  double time_s = 0;  // simulated time (track.csv)
  ScenePose pose;
};

struct CylindricalAxes {  // grid.json's frame: origin, ex, ey (up), ez (axis, nose to tail)
  Eigen::Vector3d origin{0, 0, 0}, ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
};

struct Scene {
  std::string frame_id = "aircraft";
  CylindricalAxes axes;
  std::vector<ScenePose> path;  // one per waypoint, equal to poses.csv
  std::vector<ScenePolyline> passes;
  Eigen::Vector3d start{0, 0, 0}, end{0, 0, 0};
  double marker_diameter = 0;  // start and end spheres: the sensor's width
  double line_width = 0;       // line strips in rviz (m)
  SceneMesh skin;
  SceneMesh unscanned;  // empty without a coverage result
  std::vector<TimedPose> track;  // empty without track.csv
};

// Colours of the exported passes and markers (the plan's colours for
// inspection and connection, path_ply.hpp), so the three outputs agree.
SceneColour passColour(const std::string& kind);
inline constexpr SceneColour kStartColour{20, 170, 60};
inline constexpr SceneColour kEndColour{40, 90, 220};
inline constexpr SceneColour kUnscannedColour{255, 0, 0};
// Lines and the unscanned patches sit this far above the skin (m).
inline constexpr double kSceneLift = 0.02;

}  // namespace climbcover::io
