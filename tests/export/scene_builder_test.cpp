// The export Scene: the skin mesh closes around the seam with outward
// triangles and one part per label, the passes reproduce the path step for
// step, and the poses are poses.csv's.
#include "climbcover/export/scene_builder.hpp"

#include <gtest/gtest.h>

#include <map>

#include "climbcover/track/pose.hpp"
#include "export_fixture.hpp"

namespace climbcover {
namespace {
using namespace climbcover::testing;

TEST(SceneBuilder, SkinIsOneOutwardQuadPerCellClosedAcrossTheSeam) {
  const GridAssets a = exportAssets();
  const io::Scene s = io::buildScene(a, exportPlan(a));
  const GridGeometry& g = a.geometry;
  // Every cell has a surface: 2 triangles per cell, corners i_max x (j_max + 1).
  EXPECT_EQ(s.skin.triangles.size(), 2 * g.cells());
  EXPECT_EQ(s.skin.vertices.size(), std::size_t(g.i_max) * std::size_t(g.j_max + 1));
  // Closed around theta: every edge inside the axial range is shared by two
  // triangles, once in each direction; the two rims (j = 0, j_max) once.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : s.skin.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[std::size_t(k)], t[std::size_t((k + 1) % 3)]}];
  std::size_t boundary = 0;
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1);
    if (!directed.count({e.second, e.first})) ++boundary;
  }
  EXPECT_EQ(boundary, 2 * std::size_t(g.i_max));
  // Outward: the face normal points away from the axis; on this cylinder
  // of radius 2.5 every vertex lies at the radius.
  for (const auto& t : s.skin.triangles) {
    const Eigen::Vector3d p0 = s.skin.vertices[t[0]], p1 = s.skin.vertices[t[1]], p2 = s.skin.vertices[t[2]];
    const Eigen::Vector3d c = (p0 + p1 + p2) / 3 - a.frame.origin();
    const Eigen::Vector3d radial = c - c.dot(a.frame.ez()) * a.frame.ez();
    EXPECT_GT((p1 - p0).cross(p2 - p0).dot(radial), 0);
  }
  for (const auto& v : s.skin.vertices) {
    const Eigen::Vector3d d = v - a.frame.origin();
    EXPECT_NEAR((d - d.dot(a.frame.ez()) * a.frame.ez()).norm(), 2.5, 1e-6);
  }
}

TEST(SceneBuilder, SkinPartsAreTheLabelsPresentInTheirColours) {
  const GridAssets a = exportAssets();
  const io::Scene s = io::buildScene(a, exportPlan(a));
  std::map<std::string, std::size_t> triangles;
  for (std::uint16_t p : s.skin.triangle_part) ++triangles[s.skin.parts.at(p).name];
  std::map<std::string, std::size_t> cells;
  for (LabelId l : a.label) ++cells[a.labels.name(l)];
  ASSERT_EQ(triangles.size(), cells.size());
  for (const auto& [name, n] : cells) EXPECT_EQ(triangles[name], 2 * n) << name;
  for (const io::ScenePart& p : s.skin.parts) {
    const LabelInfo* info = a.labels.find(p.name);
    ASSERT_NE(info, nullptr);
    EXPECT_EQ(p.colour, (io::SceneColour{info->color[0], info->color[1], info->color[2]}));
  }
}

TEST(SceneBuilder, PassesRetraceThePathStepByStep) {
  const GridAssets a = exportAssets();
  const Plan p = exportPlan(a);
  const io::Scene s = io::buildScene(a, p);
  ASSERT_GT(p.waypoints.size(), 2u);
  // Consecutive polylines share their joint; together they are the path
  // lifted along the normals.
  std::vector<Eigen::Vector3d> joined;
  std::size_t inspect_runs = 0;
  for (const io::ScenePolyline& line : s.passes) {
    ASSERT_GE(line.points.size(), 2u);
    if (!joined.empty()) {
      EXPECT_TRUE(joined.back().isApprox(line.points.front()));
    }
    joined.insert(joined.end(), line.points.begin() + (joined.empty() ? 0 : 1), line.points.end());
    EXPECT_EQ(line.colour, io::passColour(line.kind));
    inspect_runs += line.kind == "inspect";
  }
  ASSERT_EQ(joined.size(), p.waypoints.size());
  for (std::size_t n = 0; n < joined.size(); ++n) {
    const Waypoint& w = p.waypoints[n];
    EXPECT_NEAR((joined[n] - w.position - io::kSceneLift * track::waypointNormal(a, w)).norm(), 0, 1e-12) << n;
  }
  // One inspection line per segment of two cells or more: each is swept in one go.
  std::map<int, int> cells_of_segment;
  for (const Waypoint& w : p.waypoints)
    if (w.kind == WaypointKind::inspect) ++cells_of_segment[w.segment];
  std::size_t long_segments = 0;
  for (const auto& [k, n] : cells_of_segment) long_segments += n >= 2;
  EXPECT_EQ(inspect_runs, long_segments);
  EXPECT_NE(io::passColour("inspect"), io::passColour("connect"));
  EXPECT_NE(io::passColour("border"), io::passColour("inspect"));
  EXPECT_NE(io::passColour("border"), io::passColour("connect"));
}

TEST(SceneBuilder, PosesAreTheWaypointPosesAndTheMarkersTheEnds) {
  const GridAssets a = exportAssets();
  const Plan p = exportPlan(a);
  const io::Scene s = io::buildScene(a, p);
  const std::vector<track::Pose> poses = track::waypointPoses(a, p.waypoints);
  ASSERT_EQ(s.path.size(), poses.size());
  for (std::size_t n = 0; n < poses.size(); ++n) {
    EXPECT_EQ(s.path[n].position, poses[n].position);
    EXPECT_EQ(s.path[n].orientation.coeffs(), poses[n].orientation.coeffs());
  }
  EXPECT_EQ(s.start, p.waypoints.front().position);
  EXPECT_EQ(s.end, p.waypoints.back().position);
  EXPECT_DOUBLE_EQ(s.marker_diameter, p.sensor_width);
  EXPECT_TRUE(s.unscanned.triangles.empty());
  EXPECT_TRUE(s.track.empty());
}

TEST(SceneBuilder, UnscannedPatchesBecomeRedDiscsOfTheirAreaOnTheSkin) {
  const GridAssets a = exportAssets();
  io::SceneInputs in;
  const GridGeometry& g = a.geometry;
  in.unscanned = {{0.3, g.theta(3), g.axial(4), {3, 4}}, {0.05, g.theta(47), g.axial(0), {47, 0}}};
  const io::Scene s = io::buildScene(a, exportPlan(a), in);
  ASSERT_EQ(s.unscanned.parts.size(), 1u);
  EXPECT_EQ(s.unscanned.parts[0].colour, io::kUnscannedColour);
  ASSERT_EQ(s.unscanned.triangles.size(), 2u * 24u);
  // Each disc: its area (the 24-gon's, within 1.2 %), centred on the skin
  // at the centroid, lifted, facing out.
  for (std::size_t d = 0; d < 2; ++d) {
    double area = 0;
    Eigen::Vector3d normal(0, 0, 0);
    for (std::size_t k = 24 * d; k < 24 * (d + 1); ++k) {
      const auto& t = s.unscanned.triangles[k];
      const Eigen::Vector3d c = (s.unscanned.vertices[t[1]] - s.unscanned.vertices[t[0]])
                                    .cross(s.unscanned.vertices[t[2]] - s.unscanned.vertices[t[0]]);
      area += c.norm() / 2;
      normal += c;
    }
    const io::UnscannedPatchMark& p = in.unscanned[d];
    EXPECT_NEAR(area, p.area_m2, 0.012 * p.area_m2);
    const Eigen::Vector3d centre = s.unscanned.vertices[25 * d];
    const Eigen::Vector3d on_skin = a.frame.toCartesian(2.5 + io::kSceneLift, p.theta, p.axial);
    EXPECT_NEAR((centre - on_skin).norm(), 0, 1e-9);
    EXPECT_GT(normal.normalized().dot(a.frame.radial(p.theta)), 0.999);
  }
}

}  // namespace
}  // namespace climbcover
