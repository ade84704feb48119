// Segmentation on analytic one-piece aircraft: a faceted barrel with a nose,
// a wing box through it and a fin, all one part whose name no rule knows
// (the FlightGear "388" case), through the whole of prepare.
#include "climbcover/segment/segment_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "climbcover/core/error.hpp"
#include "climbcover/prepare/prepare.hpp"
#include "../prepare/test_meshes.hpp"

using namespace climbcover;
using namespace climbcover::test;
namespace fs = std::filesystem;

namespace {
ObjPart join(const std::string& name, const std::vector<ObjPart>& parts) {
  ObjPart out{name, {}, {}};
  for (const ObjPart& p : parts) {
    const int base = int(out.v.size());
    out.v.insert(out.v.end(), p.v.begin(), p.v.end());
    for (auto f : p.f) out.f.push_back({f[0] + base, f[1] + base, f[2] + base});
  }
  return out;
}

// Barrel r = 2 along x from 0 to 20, nose cone, a wing box (span +-10 m in z,
// 0.3 m thick, chord x 8..11) and a fin plate box on top at the rear.
std::vector<ObjPart> onePiece(const std::string& name) {
  return {join(name, {cone("n", 2.0, 0.0, 3.0, 48), cylinder("c", 2.0, 0.0, 20.0, 48, 40),
                      box("w", {8, -0.45, -10}, {11, -0.15, 10}), box("f", {16, 1.5, -0.1}, {19, 6, 0.1})})};
}

fs::path writeOnePiece(const std::string& dir, const std::string& part) {
  const fs::path d = tempDir(dir);
  writeObj(d / "plane.obj", onePiece(part));
  return d / "plane.obj";
}

PrepareSettings coarse(SegmentMode mode) {
  PrepareSettings s;
  s.segment.mode = mode;
  s.unfold.dtheta_deg = 7.2;
  s.unfold.dz = 0.4;
  return s;
}

std::size_t count(const GridAssets& g, LabelId l) { return std::size_t(std::count(g.label.begin(), g.label.end(), l)); }
}  // namespace

TEST(SegmentMode, ParsesItsNames) {
  for (SegmentMode m : {SegmentMode::kAuto, SegmentMode::kGeometry, SegmentMode::kRules})
    EXPECT_EQ(parseSegmentMode(segmentModeName(m)), m);
  EXPECT_THROW(parseSegmentMode("names"), InputError);
}

TEST(SegmentMesh, AutoCutsAnUnnamedBodyIntoSkinWingAndFin) {
  const fs::path obj = writeOnePiece("seg-auto", "7X7");
  const PrepareResult r = prepare(obj, coarse(SegmentMode::kAuto));
  ASSERT_TRUE(r.segmentation.changed);
  const GridAssets& g = r.assets.grid;
  EXPECT_GT(count(g, label::kWing), 4u);
  EXPECT_GT(count(g, label::kRearStabilizer), 2u);
  EXPECT_TRUE(r.guard.ok()) << r.guard.warning();
  EXPECT_LE(r.guard.max_jump, 0.5);
  // The wing roots lie at the sides (theta 0 and 180), the fin at the top.
  for (std::size_t c = 0; c < g.geometry.cells(); ++c) {
    const CellIndex ij = g.geometry.cell(c);
    const double th = g.geometry.theta(ij.i);
    if (g.label[c] == label::kWing) {
      EXPECT_LT(std::abs(std::sin(th)), 0.5) << th;
    }
    if (g.label[c] == label::kRearStabilizer) {
      EXPECT_GT(std::sin(th), 0.8) << th;
    }
  }
  // Skin R is the barrel's radius everywhere it is traversable (no wing in R).
  for (std::size_t c = 0; c < g.geometry.cells(); ++c)
    if (g.labels.traversable(g.label[c]) && g.geometry.axial(g.geometry.cell(c).j) > g.geometry.z_min + 3.5) {
      EXPECT_NEAR(g.radius[c], 2.0, 0.05);
    }
}

TEST(SegmentMesh, RulesModeDropsTheUnnamedBodyAndKeepsANamedOneWhole) {
  EXPECT_THROW(prepare(writeOnePiece("seg-rules", "7X7"), coarse(SegmentMode::kRules)), InputError);
  const PrepareResult r = prepare(writeOnePiece("seg-rules2", "body"), coarse(SegmentMode::kRules));
  EXPECT_FALSE(r.segmentation.changed);
  EXPECT_FALSE(r.guard.ok());  // the wing is in R: the guard says so
  EXPECT_GT(r.guard.max_jump, 5.0);
}

TEST(SegmentMesh, GeometryAndAutoAgreeOnANamedBody) {
  const fs::path obj = writeOnePiece("seg-geo", "body");
  const PrepareResult a = prepare(obj, coarse(SegmentMode::kAuto));
  const PrepareResult g = prepare(obj, coarse(SegmentMode::kGeometry));
  EXPECT_EQ(a.assets.grid.label, g.assets.grid.label);
  EXPECT_TRUE(a.guard.ok());
}

TEST(SegmentMesh, AWingBoxRunningOnInsideTheBodyStaysWithTheWing) {
  // The wing as three boxes joined end to end (shared corners): the middle
  // one lies wholly inside the barrel, 0.4 m and more under the skin, like
  // an AC3D wing whose root runs on through the fuselage. Its triangles are
  // nowhere outside the skin, but they are the wing's, not skin: as skin
  // they would enter the body's frame fit and lose the hidden root.
  const fs::path d = tempDir("seg-wingbox");
  writeObj(d / "plane.obj",
           {join("7X7", {cone("n", 2.0, 0.0, 3.0, 48), cylinder("c", 2.0, 0.0, 20.0, 48, 40),
                         box("wl", {8, -0.45, -10}, {11, -0.15, -1.5}), box("wm", {8, -0.45, -1.5}, {11, -0.15, 1.5}),
                         box("wr", {8, -0.45, 1.5}, {11, -0.15, 10}), box("f", {16, 1.5, -0.1}, {19, 6, 0.1})})});
  const PrepareResult r = prepare(d / "plane.obj", coarse(SegmentMode::kAuto));
  ASSERT_TRUE(r.segmentation.changed);
  std::size_t inside = 0;
  for (std::size_t k = 0; k < r.cloud.size(); ++k) {
    const Eigen::Vector3f& p = r.cloud.points[k];
    if (p.x() < 8.01f || p.x() > 10.99f || p.y() < -0.46f || p.y() > -0.14f || std::abs(p.z()) > 1.4f) continue;
    ++inside;
    EXPECT_EQ(r.cloud.labels[k], label::kWing) << p.transpose();
  }
  EXPECT_GT(inside, 50u);
}

TEST(SegmentMesh, RefusesWhatIsNoFuselage) {
  // A wing alone and a squat body, unnamed: nothing to unfold.
  const fs::path d = tempDir("seg-bad");
  writeObj(d / "wing.obj", {box("7X7", {0, -0.1, -10}, {3, 0.1, 10})});
  writeObj(d / "ball.obj", {join("7X7", {cone("n", 2.0, 0.0, 2.0, 32), cylinder("c", 2.0, 0.0, 1.0, 32, 2),
                                          cone("t", 2.0, 1.0, -2.0, 32)})});
  for (const char* f : {"wing.obj", "ball.obj"}) {
    try {
      prepare(d / f, coarse(SegmentMode::kAuto));
      ADD_FAILURE() << f << " was accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(f), std::string::npos) << what;
      EXPECT_NE(what.find("fuselage"), std::string::npos) << what;
    }
  }
}

// What stays skin among the pieces reaching out less than a quarter of the
// barrel radius (piece_class.hpp, internal to src/segment): the figures of
// pieces measured on the FlightGear models (docs/segmentation.md).
#include "../../src/segment/piece_class.hpp"

TEST(PieceClass, ARodStandingOutIsAnObstacleAndABroadSwellingIsSkin) {
  SegmentSettings s;
  auto rep = [](double radius) {
    SegmentReport r;
    r.barrel_radius = radius;
    r.tolerance = std::max(0.1, 0.05 * radius);
    return r;
  };
  auto piece = [](double reach, double flatness, double width) {
    Appendage a;
    a.reach = reach, a.flatness = flatness, a.width = width;
    return a;
  };
  // The A330-MRTT's stowed boom: compact, 0.20 m wide, 0.45 m out of a 2.8 m barrel.
  EXPECT_FALSE(segment_detail::isBump(piece(0.45, 0.48, 0.20), rep(2.8), s));
  // The A350's wing-body fairing sides: as compact, but 0.85 m wide for 0.67 m out of a 3.0 m barrel.
  EXPECT_TRUE(segment_detail::isBump(piece(0.67, 0.45, 0.85), rep(3.0), s));
  // A sheet (a belly fairing, a blister) is skin however narrow; a solid hardly out of the tolerance too.
  EXPECT_TRUE(segment_detail::isBump(piece(0.67, 0.20, 0.30), rep(3.0), s));
  EXPECT_TRUE(segment_detail::isBump(piece(0.25, 0.90, 0.10), rep(3.0), s));
  // At or beyond a quarter of the radius nothing is a bump, broad or not.
  EXPECT_FALSE(segment_detail::isBump(piece(0.75, 0.45, 2.00), rep(3.0), s));
  EXPECT_FALSE(segment_detail::isBump(piece(0.75, 0.10, 2.00), rep(3.0), s));
}
