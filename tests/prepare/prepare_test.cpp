// prepare on analytic meshes: the paper's rule and the exact mode against the
// geometry they came from (issue 3's tests).
#include "climbcover/prepare/prepare.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "climbcover/cloud/cloud_io.hpp"
#include "climbcover/core/error.hpp"
#include "test_meshes.hpp"

using namespace climbcover;
using namespace climbcover::test;
namespace fs = std::filesystem;

namespace {
constexpr double kR = 2.0;
constexpr int kFacets = 48;
const double kSagitta = kR * (1 - std::cos(M_PI / kFacets));

std::vector<ObjPart> barrel() {
  return {cone("nose", kR, 0.0, 2.0, kFacets), cylinder("skin", kR, 0.0, 10.0, kFacets, 2)};
}

PrepareSettings settingsFor(const fs::path& rules) {
  PrepareSettings s;
  s.rules = rules.string();
  return s;
}

// Distance of p from the faceted cylinder about the x axis, and the facet's normal.
double facetDistance(const Eigen::Vector3d& p, Eigen::Vector3d* normal = nullptr) {
  double a = std::atan2(p.z(), p.y());
  if (a < 0) a += 2 * M_PI;
  const double step = 2 * M_PI / kFacets;
  const double mid = (std::floor(a / step) + 0.5) * step;
  const Eigen::Vector3d n(0, std::cos(mid), std::sin(mid));
  if (normal) *normal = n;
  return std::abs(p.dot(n) - kR * std::cos(M_PI / kFacets));
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}
}  // namespace

TEST(Prepare, PaperRuleStaysWithinTheSagitta) {
  const fs::path dir = tempDir("prep_paper");
  writeObj(dir / "c.obj", barrel());
  const PrepareResult r = prepare(dir / "c.obj", settingsFor(writeTestRules(dir)));
  const GridAssets& a = r.assets.grid;
  ASSERT_EQ(a.geometry.i_max, 100);
  EXPECT_NEAR(a.geometry.j_max * a.geometry.dz, 10.0, a.geometry.dz);
  std::size_t barrel_cells = 0;
  for (int i = 0; i < a.geometry.i_max; ++i)
    for (int j = 1; j + 1 < a.geometry.j_max; ++j) {  // the end columns also hold the nose's base ring
      const std::size_t c = a.geometry.index(i, j);
      ASSERT_EQ(a.label[c], label::kFuselage) << i << "," << j;
      EXPECT_LE(a.radius[c], kR + 1e-4);
      EXPECT_GE(a.radius[c], kR - kSagitta - 1e-4);
      // The normal is the one of the point that set R, which may lie anywhere
      // in the cell (half a cell, 1.8 deg, from its centre) on a facet whose
      // normal is up to half a facet (3.75 deg) from the radial: 5.55 deg at
      // most, and it never tilts along the axis.
      const Eigen::Vector3d n = a.normalAt(i, j);
      EXPECT_LT(angleDeg(n, a.point(i, j) - Eigen::Vector3d(a.point(i, j).x(), 0, 0)), 5.6);
      EXPECT_LT(std::abs(n.x()), std::sin(0.5 * M_PI / 180));
      ++barrel_cells;
    }
  EXPECT_EQ(barrel_cells, a.geometry.cells() - 2 * std::size_t(a.geometry.i_max));
  EXPECT_EQ(r.report.holes_filled, 0u);  // densifying reached every cell
  EXPECT_EQ(r.report.holes_left_empty, 0u);
}

TEST(Prepare, ExactModeLiesOnTheFacets) {
  const fs::path dir = tempDir("prep_exact");
  writeObj(dir / "c.obj", barrel());
  PrepareSettings s = settingsFor(writeTestRules(dir));
  s.surface = SurfaceMode::kExact;
  const PrepareResult r = prepare(dir / "c.obj", s);
  const GridAssets& a = r.assets.grid;
  std::size_t checked = 0;
  for (int i = 0; i < a.geometry.i_max; ++i)
    for (int j = 0; j < a.geometry.j_max; ++j) {
      if (!a.labels.traversable(a.label[a.geometry.index(i, j)])) continue;
      Eigen::Vector3d n;
      const Eigen::Vector3d p = a.point(i, j);
      EXPECT_LT(facetDistance(p, &n), 1e-4) << "cell " << i << "," << j;  // on the mesh within 0.1 mm
      EXPECT_LT(angleDeg(a.normalAt(i, j), n), 2.0) << "cell " << i << "," << j;
      ++checked;
    }
  EXPECT_EQ(checked, a.geometry.cells());
}

TEST(Prepare, BumpOnTopAppearsAtPlusHalfPi) {
  const fs::path dir = tempDir("prep_bump");
  auto parts = barrel();
  parts.push_back(plate("bump", kR + 0.1, 4.0, 5.0, -0.3, 0.3));
  writeObj(dir / "c.obj", parts);
  const PrepareResult r = prepare(dir / "c.obj", settingsFor(writeTestRules(dir)));
  const GridAssets& a = r.assets.grid;
  std::size_t raised = 0;
  for (int i = 0; i < a.geometry.i_max; ++i)
    for (int j = 0; j < a.geometry.j_max; ++j) {
      if (a.radius[a.geometry.index(i, j)] < kR + 0.05) continue;
      ++raised;
      EXPECT_NEAR(a.geometry.theta(i), M_PI / 2, 0.2) << "raised cell " << i << "," << j << " R=" << a.radius[a.geometry.index(i, j)] << " label " << int(a.label[a.geometry.index(i, j)]);
      EXPECT_GE(a.point(i, j).x(), 4.0 - a.geometry.dz);
      EXPECT_LE(a.point(i, j).x(), 5.0 + a.geometry.dz);
    }
  EXPECT_GE(raised, 8u);
}

TEST(Prepare, RigidTransformGivesTheSameGrid) {
  const fs::path dir = tempDir("prep_rigid");
  const fs::path rules = writeTestRules(dir);
  auto parts = barrel();
  parts.push_back(plate("bump", kR + 0.1, 4.0, 5.0, -0.3, 0.3));
  writeObj(dir / "a.obj", parts);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Matrix3d rot = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  const Eigen::Vector3d t(3.7, -12.5, 40.2);
  for (auto& p : parts)
    for (auto& v : p.v) v = rot * v + t;
  writeObj(dir / "b.obj", parts);

  for (SurfaceMode mode : {SurfaceMode::kPaper, SurfaceMode::kExact}) {
    PrepareSettings sa = settingsFor(rules);
    sa.surface = mode;
    PrepareSettings sb = sa;
    sb.frame.up = rot * Eigen::Vector3d::UnitY();  // "up" moves with the aircraft
    const PrepareResult ra = prepare(dir / "a.obj", sa), rb = prepare(dir / "b.obj", sb);
    const GridAssets &a = ra.assets.grid, &b = rb.assets.grid;
    ASSERT_EQ(a.geometry.i_max, b.geometry.i_max);
    ASSERT_EQ(a.geometry.j_max, b.geometry.j_max);
    std::size_t label_diff = 0;
    std::vector<double> dr;
    for (std::size_t c = 0; c < a.geometry.cells(); ++c) {
      if (a.label[c] != b.label[c]) ++label_diff;
      dr.push_back(std::abs(a.radius[c] - b.radius[c]));
    }
    std::sort(dr.begin(), dr.end());
    EXPECT_EQ(label_diff, 0u) << surfaceModeName(mode);
    if (mode == SurfaceMode::kExact) {
      EXPECT_LT(dr.back(), 1e-4);  // a ray at the cell centre does not care about float noise
    } else {
      // The largest radius in a cell can switch to a point on the other side
      // of a cell border under float noise, which moves R by at most the
      // facets' sagitta; almost every cell is unchanged.
      EXPECT_LT(dr.back(), kSagitta);
      EXPECT_LT(dr[dr.size() * 99 / 100], 1e-4);
    }
  }
}

TEST(Prepare, BoxWingLeavesOnlyItsFootprintFilledInside) {
  const fs::path dir = tempDir("prep_wing");
  auto parts = barrel();
  const double y0 = -0.5, y1 = 0.3, x0 = 4.0, x1 = 6.0;
  parts.push_back(box("wing", {x0, y0, -8}, {x1, y1, 8}));
  writeObj(dir / "c.obj", parts);
  const PrepareResult r = prepare(dir / "c.obj", settingsFor(writeTestRules(dir)));
  const GridAssets& a = r.assets.grid;
  const double margin_z = 1.5 * a.geometry.dz, margin_y = 1.5 * kR * a.geometry.dtheta;
  std::size_t inside = 0;
  for (int i = 0; i < a.geometry.i_max; ++i)
    for (int j = 0; j < a.geometry.j_max; ++j) {
      const Eigen::Vector3d p = a.point(i, j);
      const LabelId l = a.label[a.geometry.index(i, j)];
      const bool deep_inside = p.x() > x0 + margin_z && p.x() < x1 - margin_z && p.y() > y0 + margin_y && p.y() < y1 - margin_y;
      const bool far_outside = p.x() < x0 - margin_z || p.x() > x1 + margin_z || p.y() < y0 - margin_y || p.y() > y1 + margin_y;
      if (deep_inside) {
        EXPECT_EQ(l, label::kWing) << "cell " << i << "," << j << " inside the wing root";
        ++inside;
      }
      if (far_outside) {
        EXPECT_EQ(l, label::kFuselage) << "cell " << i << "," << j << " outside the wing root";
      }
      EXPECT_LT(std::abs(a.frame.toCylindrical(p).rho - kR), 0.01);  // the wing's far part never shows
    }
  EXPECT_GT(inside, 10u);
}

TEST(Prepare, LabelledCloudInPcdAndPlyGivesTheMeshGrid) {
  const fs::path dir = tempDir("prep_cloud");
  auto parts = barrel();
  parts.push_back(box("wing", {4, -0.5, -8}, {6, 0.3, 8}));
  writeObj(dir / "c.obj", parts);
  const PrepareSettings s = settingsFor(writeTestRules(dir));
  const PrepareResult from_mesh = prepare(dir / "c.obj", s);
  const DenseMesh dense = importAndDensify(dir / "c.obj", s, {}, nullptr);
  for (const char* name : {"c.pcd", "c.ply"}) {
    writeLabelledCloud(dir / name, dense.cloud);
    ASSERT_TRUE(isPointCloudFile(dir / name));
    const PrepareResult from_cloud = prepare(dir / name, s);
    EXPECT_EQ(from_cloud.assets.grid.geometry, from_mesh.assets.grid.geometry) << name;
    EXPECT_EQ(from_cloud.assets.grid.label, from_mesh.assets.grid.label) << name;
    EXPECT_EQ(from_cloud.assets.grid.radius.size(), from_mesh.assets.grid.radius.size());
    for (std::size_t c = 0; c < from_mesh.assets.grid.radius.size(); ++c)
      ASSERT_NEAR(from_cloud.assets.grid.radius[c], from_mesh.assets.grid.radius[c], 1e-6) << name << " cell " << c;
  }
}

TEST(Prepare, SameInputGivesByteIdenticalAssets) {
  const fs::path dir = tempDir("prep_det");
  writeObj(dir / "c.obj", barrel());
  const PrepareSettings s = settingsFor(writeTestRules(dir));
  const PrepareResult a = prepare(dir / "c.obj", s), b = prepare(dir / "c.obj", s);
  EXPECT_EQ(io::gridJsonText(a.assets), io::gridJsonText(b.assets));
  EXPECT_EQ(io::encodeLabelsPng(a.assets.grid), io::encodeLabelsPng(b.assets.grid));
  EXPECT_EQ(io::encodeRadiusTiff(a.assets.grid), io::encodeRadiusTiff(b.assets.grid));
  EXPECT_EQ(io::encodeNormalsTiff(a.assets.grid), io::encodeNormalsTiff(b.assets.grid));
}

TEST(Prepare, FailedWriteLeavesTheOldAssetsIntact) {
  const fs::path dir = tempDir("prep_atomic");
  writeObj(dir / "c.obj", barrel());
  const PrepareResult r = prepare(dir / "c.obj", settingsFor(writeTestRules(dir)));
  const fs::path out = dir / "assets";
  io::writeAssets(out, r.assets);
  const std::string before = io::gridJsonText(io::readAssets(out));
  io::AssetsFile changed = r.assets;
  changed.grid.label[0] = label::kHatch;
  EXPECT_THROW(io::writeAssets(out, changed, [](const fs::path&) { throw InputError("cloud.pcd", "disk full"); }),
               InputError);
  EXPECT_EQ(io::gridJsonText(io::readAssets(out)), before);
  EXPECT_EQ(io::readAssets(out).grid.label[0], r.assets.grid.label[0]);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".assets."), std::string::npos) << "left behind: " << e.path();
}

TEST(Prepare, NoFuselageIsAClearError) {
  const fs::path dir = tempDir("prep_nofus");
  writeObj(dir / "c.obj", {box("wing", {0, 0, 0}, {1, 1, 1})});
  try {
    prepare(dir / "c.obj", settingsFor(writeTestRules(dir)));
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c.obj"), std::string::npos) << e.what();
  }
}
