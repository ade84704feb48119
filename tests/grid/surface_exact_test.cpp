// The exact surface mode (surface_exact.hpp) on analytic meshes: the skin
// from the ray at the cell centre, footprints of attached parts from their
// surface over the whole cell.
#include "climbcover/grid/surface_exact.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "climbcover/grid/unfold.hpp"

using namespace climbcover;

namespace {

constexpr double kCylR = 2.0;
constexpr int kFacets = 48;

void addPart(LabelledMesh& m, const std::string& name, LabelId label) {
  MeshPart p;
  p.name = name;
  p.label = label;
  m.parts.push_back(p);
}

void quad(LabelledMesh& m, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
          const Eigen::Vector3d& d) {
  const auto base = std::uint32_t(m.vertices.size());
  for (const auto& v : {a, b, c, d}) m.vertices.push_back(v);
  const std::uint32_t part = std::uint32_t(m.parts.size() - 1);
  m.faces.push_back({base, base + 1, base + 2});
  m.faces.push_back({base, base + 2, base + 3});
  m.face_part.push_back(part);
  m.face_part.push_back(part);
}

// A faceted cylinder about the x axis, x in [0, 10], one panel per facet
// (10 m long, as a CAD export has them), and a box wing through it: x in
// [4, 6], y in [-0.5, 0.3], out to |z| = 8.
LabelledMesh cylinderWithBoxWing() {
  LabelledMesh m;
  addPart(m, "skin", label::kFuselage);
  for (int k = 0; k < kFacets; ++k) {
    const double a0 = 2 * M_PI * k / kFacets, a1 = 2 * M_PI * (k + 1) / kFacets;
    const Eigen::Vector3d p0(0, kCylR * std::cos(a0), kCylR * std::sin(a0)), p1(0, kCylR * std::cos(a1), kCylR * std::sin(a1));
    quad(m, p0, p0 + Eigen::Vector3d(10, 0, 0), p1 + Eigen::Vector3d(10, 0, 0), p1);
  }
  addPart(m, "wing", label::kWing);
  const Eigen::Vector3d lo(4, -0.5, -8), hi(6, 0.3, 8);
  auto v = [&](int x, int y, int z) { return Eigen::Vector3d(x ? hi.x() : lo.x(), y ? hi.y() : lo.y(), z ? hi.z() : lo.z()); };
  quad(m, v(0, 0, 0), v(1, 0, 0), v(1, 1, 0), v(0, 1, 0));
  quad(m, v(0, 0, 1), v(0, 1, 1), v(1, 1, 1), v(1, 0, 1));
  quad(m, v(0, 0, 0), v(0, 0, 1), v(1, 0, 1), v(1, 0, 0));  // underside
  quad(m, v(0, 1, 0), v(1, 1, 0), v(1, 1, 1), v(0, 1, 1));  // top
  quad(m, v(0, 0, 0), v(0, 1, 0), v(0, 1, 1), v(0, 0, 1));  // leading face
  quad(m, v(1, 0, 0), v(1, 0, 1), v(1, 1, 1), v(1, 1, 0));  // trailing face
  return m;
}

}  // namespace

TEST(SurfaceExact, SkinOnTheFacetsAndTheWingRootClosedAndFilled) {
  const LabelledMesh mesh = cylinderWithBoxWing();
  const CylFrame frame({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  UnfoldSettings s;
  const GridGeometry g = makeGeometry(s, 0.0, 10.0);
  const PackedSamples hits = castCellRays(mesh, frame, g);
  const double tol = attachTolerance(s, g, kCylR);
  const UnfoldResult u = unfoldSamples(hits, frame, g, LabelTable::paper(), s, tol);
  const GridAssets& a = u.grid;

  const double mz = 1.5 * g.dz, my = 1.5 * kCylR * g.dtheta;  // a cell and a half from the outline
  const double facet_r = kCylR * std::cos(M_PI / kFacets);
  std::size_t inside = 0, outside = 0;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const Eigen::Vector3d p = a.point(i, j);
      const LabelId l = a.label[g.index(i, j)];
      // Every cell's point is on the skin's facets: R is the skin's, the
      // wing's far parts never set it.
      double ang = std::atan2(p.z(), p.y());
      if (ang < 0) ang += 2 * M_PI;
      const double mid = (std::floor(ang / (2 * M_PI / kFacets)) + 0.5) * 2 * M_PI / kFacets;
      EXPECT_NEAR(p.y() * std::cos(mid) + p.z() * std::sin(mid), facet_r, 1e-4) << i << "," << j;
      const bool deep = p.x() > 4 + mz && p.x() < 6 - mz && p.y() > -0.5 + my && p.y() < 0.3 - my;
      const bool far = p.x() < 4 - mz || p.x() > 6 + mz || p.y() < -0.5 - my || p.y() > 0.3 + my;
      if (deep) {
        EXPECT_EQ(l, label::kWing) << "cell " << i << "," << j << " inside the wing root";
        ++inside;
      }
      if (far) {
        EXPECT_EQ(l, label::kFuselage) << "cell " << i << "," << j << " outside the wing root";
        ++outside;
      }
    }
  EXPECT_GT(inside, 10u);  // both roots, a few cells each
  EXPECT_GT(outside, g.cells() / 2);
  EXPECT_GT(u.report.enclosed_cells_filled, 0u);
}

TEST(SurfaceExact, AreaSamplesComeAfterTheRayHitsAndAreFootprintOnly) {
  const LabelledMesh mesh = cylinderWithBoxWing();
  const CylFrame frame({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  const GridGeometry g = makeGeometry(UnfoldSettings{}, 0.0, 10.0);
  const PackedSamples hits = castCellRays(mesh, frame, g);
  std::vector<SurfaceSample> cell;
  std::size_t rays = 0, area = 0;
  for (std::size_t c = 0; c < g.cells(); ++c) {
    hits.gather(c, cell);
    bool seen_area = false;
    for (const SurfaceSample& s : cell) {
      if (s.footprint_only) {
        seen_area = true;
        ++area;
      } else {
        EXPECT_FALSE(seen_area) << "cell " << c << ": a ray hit after an area sample";
        ++rays;
      }
      // Normals point away from the axis.
      const CellIndex ij = g.cell(c);
      EXPECT_GE(s.normal.cast<double>().dot(frame.radial(g.theta(ij.i))), -0.75) << "cell " << c;
    }
  }
  EXPECT_GE(rays, g.cells());      // at least the skin in every cell
  EXPECT_GE(area, 4 * g.cells());  // the refined mesh reaches every cell, several times
}
