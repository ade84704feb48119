// The 3D view of the aircraft with the path (the paper's Figure 7): the
// dense labelled cloud (cloud.pcd) or, without one, the grid cells' 3D
// points, coloured by label and shaded by |N . view| so the curvature reads,
// with the path's waypoints joined in 3D (inspection red, connecting blue),
// seen from three viewpoints of the grid's frame (side, top, three-quarter
// front), each with a scale bar. Software z-buffer (zbuffer.hpp): headless.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "climbcover/core/cloud.hpp"
#include "climbcover/plan/planner.hpp"
#include "climbcover/render/camera.hpp"
#include "climbcover/render/map_figure.hpp"

namespace climbcover::render {

inline const cv::Vec3b kViewBackground{255, 255, 255};

struct Scene {
  std::vector<Eigen::Vector3f> points;
  std::vector<LabelId> labels;           // one per point
  std::vector<Eigen::Vector3f> normals;  // one per point, or empty (flat shading)
  double spacing = 0.1;                  // typical distance between neighbouring points, metres
  std::string source;                    // what the points are, for the title
  const std::vector<Waypoint>* path = nullptr;  // drawn over the points when set
  // Black 3D segments (the normal field's arrows, Fig. 9 in 3D), depth-tested.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> arrows;
  std::string arrows_legend;  // legend text for them
  // The simulated track's 3D positions (track.csv x, y, z), in magenta.
  std::vector<Eigen::Vector3d> track;
};

// The grid's points with an arrow of `length` metres along N on every cell
// whose row and column are multiples of the steps (the 3D normal field).
Scene normalScene(const GridAssets& assets, int step_i, int step_j, double length);

// The cloud's points; spacing estimated from the grid's surface area.
Scene sceneFromCloud(const LabelledCloud& cloud, const GridAssets& assets);
// One point per cell with a radius (the fallback without cloud.pcd).
Scene sceneFromGrid(const GridAssets& assets);

struct Viewpoint {
  std::string name;
  Eigen::Vector3d forward, up;
};
// Side (from -ex, nose on the left), top (from +ey) and three-quarter front
// (from the nose side, above), in the grid's frame.
std::vector<Viewpoint> viewpoints(const CylFrame& frame);

// One viewpoint into a `size` image; `camera` receives the fitted camera.
cv::Mat renderView(const Scene& scene, const LabelTable& labels, const Viewpoint& view, cv::Size size,
                   OrthoCamera* camera = nullptr);

// The three views stacked, with title, captions, scale bars and legend.
Figure view3dFigure(const Scene& scene, const LabelTable& labels, const CylFrame& frame, const std::string& title);

// Panel size of one viewpoint in view3dFigure.
inline constexpr int kViewWidth = 1400, kViewHeight = 460;

}  // namespace climbcover::render
