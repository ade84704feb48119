#include "climbcover/export/path_ply.hpp"

#include <gtest/gtest.h>

#include "export_fixture.hpp"

using namespace climbcover;
using namespace climbcover::testing;

TEST(PathPly, IsAPolylineOfTheWaypoints) {
  const GridAssets a = exportAssets();
  const Plan p = exportPlan(a);
  const std::string ply = io::pathPly(p);
  const auto lines = splitLines(ply);
  // Header, by the PLY specification.
  ASSERT_GE(lines.size(), 20u);
  EXPECT_EQ(lines[0], "ply");
  EXPECT_EQ(lines[1], "format ascii 1.0");
  std::size_t n = 2;
  while (lines[n].rfind("comment", 0) == 0) ++n;
  const std::size_t vertices = p.waypoints.size(), edges = vertices - 1;
  const std::vector<std::string> header = {
      "element vertex " + std::to_string(vertices), "property float x", "property float y", "property float z",
      "property float nx", "property float ny", "property float nz", "property uchar red", "property uchar green",
      "property uchar blue", "element edge " + std::to_string(edges), "property int vertex1",
      "property int vertex2", "property uchar red", "property uchar green", "property uchar blue", "end_header"};
  for (const std::string& h : header) ASSERT_EQ(lines[n++], h);
  ASSERT_EQ(lines.size(), n + vertices + edges);
  for (std::size_t v = 0; v < vertices; ++v) {
    const auto f = splitFields(lines[n + v], ' ');
    ASSERT_EQ(f.size(), 9u);
    const Waypoint& w = p.waypoints[v];
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(std::stod(f[std::size_t(k)]), w.position[k], 5e-7);
      EXPECT_NEAR(std::stod(f[std::size_t(3 + k)]), w.normal[k], 5e-7);
    }
    const Rgb c = w.kind == WaypointKind::inspect ? io::kInspectColour : io::kConnectColour;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(std::stoi(f[std::size_t(6 + k)]), int(c[std::size_t(k)]));
  }
  int inspect_edges = 0;
  for (std::size_t e = 0; e < edges; ++e) {
    const auto f = splitFields(lines[n + vertices + e], ' ');
    ASSERT_EQ(f.size(), 5u);
    EXPECT_EQ(std::stoul(f[0]), e);
    EXPECT_EQ(std::stoul(f[1]), e + 1);
    const Waypoint &u = p.waypoints[e], &w = p.waypoints[e + 1];
    const bool inspecting = u.kind == WaypointKind::inspect && w.kind == WaypointKind::inspect && u.segment == w.segment;
    inspect_edges += inspecting;
    EXPECT_EQ(std::stoi(f[2]), int((inspecting ? io::kInspectColour : io::kConnectColour)[0]));
  }
  EXPECT_GT(inspect_edges, 0);
  EXPECT_LT(inspect_edges, int(edges));
}
