// poses.csv as written: parsed back, the poses keep the convention to the
// printed precision, and the file is byte-identical on repeat.
#include "climbcover/export/poses_csv.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "export_fixture.hpp"

using namespace climbcover;
using namespace climbcover::testing;

TEST(PosesCsv, OneRowPerWaypointWithUnitQuaternionsAlongTheNormal) {
  const GridAssets a = exportAssets();
  const Plan p = exportPlan(a);
  const std::string text = io::posesCsv(a, p);
  EXPECT_EQ(text, io::posesCsv(a, p));
  const auto lines = splitLines(text);
  ASSERT_EQ(lines.size(), p.waypoints.size() + 1);
  EXPECT_EQ(lines[0], "waypoint,kind,i,j,x,y,z,qx,qy,qz,qw");
  for (std::size_t n = 0; n < p.waypoints.size(); ++n) {
    const auto f = splitFields(lines[n + 1], ',');
    ASSERT_EQ(f.size(), 11u);
    const Waypoint& w = p.waypoints[n];
    EXPECT_EQ(std::stoul(f[0]), n);
    EXPECT_EQ(f[1], std::string(name(w.kind)));
    EXPECT_EQ(std::stoi(f[2]), w.cell.i);
    EXPECT_EQ(std::stoi(f[3]), w.cell.j);
    const Eigen::Vector3d pos(std::stod(f[4]), std::stod(f[5]), std::stod(f[6]));
    EXPECT_LT((pos - w.position).norm(), 1e-6);
    const Eigen::Quaterniond q(std::stod(f[10]), std::stod(f[7]), std::stod(f[8]), std::stod(f[9]));
    EXPECT_NEAR(q.norm(), 1.0, 1e-8) << n;
    EXPECT_GE(q.w(), 0.0);
    const Eigen::Matrix3d m = q.normalized().toRotationMatrix();
    EXPECT_GT(m.col(2).dot(w.normal.normalized()), 1 - 1e-8) << n;
    if (n + 1 < p.waypoints.size()) {
      const Eigen::Vector3d step = p.waypoints[n + 1].position - w.position;
      EXPECT_GT(m.col(0).dot(step), 0.5 * step.norm()) << n;
      EXPECT_NEAR(m.col(1).dot(step), 0.0, 1e-6) << n;
    }
  }
}
