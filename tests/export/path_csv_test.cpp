#include "climbcover/export/path_csv.hpp"

#include <gtest/gtest.h>

#include "export_fixture.hpp"

using namespace climbcover;
using namespace climbcover::testing;

TEST(PathCsv, ParsesBackToThePlan) {
  const GridAssets a = exportAssets();
  const Plan p = exportPlan(a);
  const std::string csv = io::pathCsv(a.geometry, p);
  const auto lines = splitLines(csv);
  ASSERT_EQ(lines.size(), p.waypoints.size() + 1);
  EXPECT_EQ(lines[0], "kind,segment,i,j,theta,axial,x,y,z,nx,ny,nz");
  EXPECT_EQ(csv.back(), '\n');
  EXPECT_EQ(csv.find('\r'), std::string::npos);
  for (std::size_t n = 0; n < p.waypoints.size(); ++n) {
    const Waypoint& w = p.waypoints[n];
    const auto f = splitFields(lines[n + 1], ',');
    ASSERT_EQ(f.size(), 12u) << lines[n + 1];
    EXPECT_EQ(parseWaypointKind(f[0]), w.kind);
    EXPECT_EQ(std::stoi(f[1]), w.segment);
    EXPECT_EQ(std::stoi(f[2]), w.cell.i);
    EXPECT_EQ(std::stoi(f[3]), w.cell.j);
    EXPECT_NEAR(std::stod(f[4]), a.geometry.theta(w.cell.i), 5e-7);
    EXPECT_NEAR(std::stod(f[5]), a.geometry.axial(w.cell.j), 5e-7);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(std::stod(f[std::size_t(6 + k)]), w.position[k], 5e-7);
      EXPECT_NEAR(std::stod(f[std::size_t(9 + k)]), w.normal[k], 5e-7);
      // Fixed formatting: six decimals, always.
      EXPECT_EQ(f[std::size_t(6 + k)].size() - f[std::size_t(6 + k)].find('.'), 7u);
    }
  }
  // Both kinds appear, and `connect` rows name the segment they lead to.
  EXPECT_NE(csv.find("\nconnect,"), std::string::npos);
  EXPECT_NE(csv.find("\ninspect,"), std::string::npos);
}
