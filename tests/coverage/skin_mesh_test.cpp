#include "climbcover/coverage/skin_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "coverage_test_util.hpp"

namespace climbcover::coverage {
namespace {

// A prism of `sides` faces round the z axis, radius r, z in [0, len].
void addTube(LabelledMesh& m, double r, double len, int sides, int rings) {
  const std::uint32_t base = std::uint32_t(m.vertices.size());
  for (int k = 0; k <= rings; ++k)
    for (int s = 0; s < sides; ++s) {
      const double t = 2 * M_PI * s / sides;
      m.vertices.push_back({r * std::cos(t), r * std::sin(t), len * k / rings});
    }
  for (int k = 0; k < rings; ++k)
    for (int s = 0; s < sides; ++s) {
      const std::uint32_t a = base + std::uint32_t(k * sides + s), b = base + std::uint32_t(k * sides + (s + 1) % sides);
      m.faces.push_back({a, b, b + std::uint32_t(sides)});
      m.faces.push_back({a, b + std::uint32_t(sides), a + std::uint32_t(sides)});
      m.face_part.push_back(0);
      m.face_part.push_back(0);
    }
  if (m.parts.empty()) m.parts.push_back({});
}

TEST(SkinFromMesh, SamplesTheSkinAndNotWhatLiesInsideIt) {
  const double r = 1.0;
  const int sides = 200;
  LabelledMesh m;
  addTube(m, r, 3.0, sides, 30);
  addTube(m, 0.6, 3.0, 40, 3);  // a cabin wall inside: not skin
  const GridAssets a = testing::revolution(120, 20, 0.15, [&](double) { return r; });
  MeshSkinStats st;
  const SkinSamples skin = skinFromMesh(m, a, {{0.03, 1}, 0.05}, &st);
  const double prism = sides * 2 * r * std::sin(M_PI / sides) * 3.0;
  EXPECT_NEAR(skin.area(), prism, 1e-3 * prism);
  EXPECT_NEAR(st.rejected_radius_m2, 40 * 2 * 0.6 * std::sin(M_PI / 40) * 3.0, 1e-3);
  EXPECT_NEAR(st.mesh_area_m2, skin.area() + st.rejected_radius_m2 + st.rejected_label_m2, 1e-6 * st.mesh_area_m2);
  // Grouped by cell, each sample in its cell.
  const GridGeometry& g = a.geometry;
  for (std::size_t n = 0; n < skin.size(); n += 97) {
    const SkinSample& s = skin.samples[n];
    EXPECT_EQ(g.index(g.rowOf(s.theta), g.colOf(s.axial)), skin.cellOf(n));
    EXPECT_GT(s.normal.cast<double>().dot(a.frame.radial(s.theta)), 0.99);
  }
}

TEST(SkinFromMesh, HatchCellsAreNotSkinAndTheSweepAgreesWithTheGrid) {
  LabelledMesh m;
  addTube(m, 1.0, 3.0, 200, 30);
  const testing::Hatch h{-0.3, 0.3, 1.2, 1.8};
  const auto radius = [](double) { return 1.0; };
  const GridAssets a = testing::revolution(120, 20, 0.15, radius, &h);
  const SkinSamples mesh_skin = skinFromMesh(m, a, {{0.015, 1}, 0.05});
  const SkinSamples grid_skin = skinFromGrid(a, {0.015, 1});
  // The prism of 200 faces has 0.004 % less area than the cylinder.
  EXPECT_NEAR(mesh_skin.area(), grid_skin.area(), 2e-3 * grid_skin.area());
  std::vector<SensorPose> poses;
  for (int k = 0; k <= 60; ++k) poses.push_back(testing::poseAt(a, radius, -1.5 + 3.0 * k / 60, 1.5, 1, 0, k < 60));
  SweepSettings st;
  st.sensor_width = 0.8;
  const auto scanned = [&](const SkinSamples& s) {
    const SweepResult r = countPasses(s, poses, st);
    double area = 0;
    for (std::size_t n = 0; n < s.size(); ++n) area += r.passes[n] ? s.samples[n].area : 0;
    return area;
  };
  EXPECT_NEAR(scanned(mesh_skin), scanned(grid_skin), 5e-3 * scanned(grid_skin));
}

}  // namespace
}  // namespace climbcover::coverage
