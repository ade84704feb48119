// Segmentation on real meshes (tools/fetch-models; each test skips when its
// model is absent). At a coarse grid (7.2 deg x 0.72 m) to keep CI cheap;
// CLIMBCOVER_SEGMENT_FULL=1 runs the paper's 3.6 deg x 0.24 m, as
// docs/segmentation.md reports.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "climbcover/prepare/prepare.hpp"
#include "footprint_diff.hpp"
#include "footprint_iou.hpp"

#include "../support/sanitized.hpp"
#include "../support/source_dir.hpp"

using namespace climbcover;
namespace fs = std::filesystem;

namespace {
using testsupport::kSrc;

PrepareSettings settings(SegmentMode mode, const fs::path& rules = {}) {
  PrepareSettings s;
  s.segment.mode = mode;
  s.rules = rules.string();
  if (!std::getenv("CLIMBCOVER_SEGMENT_FULL")) {
    s.unfold.dtheta_deg = 7.2;
    s.unfold.dz = 0.72;
  }
  return s;
}

void expectSameGrid(const GridAssets& a, const GridAssets& b) {
  ASSERT_EQ(a.geometry.cells(), b.geometry.cells());
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(0, std::memcmp(a.radius.data(), b.radius.data(), a.radius.size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(a.normal.data(), b.normal.data(), a.normal.size() * sizeof(float)));
}

struct Named {
  fs::path mesh, rules;
};
const Named kExample{kSrc / "data/example/aircraft.obj", kSrc / "data/example/rules.yaml"};
const Named kA330{kSrc / "models/a330-mrtt/Models/A330-MRTT.ac", kSrc / "data/a330-mrtt/rules.yaml"};

void namedPartsCase(const Named& n, double min_iou) {
  if (!fs::exists(n.mesh)) GTEST_SKIP() << n.mesh << " is absent: run tools/fetch-models";
  const PrepareResult rules = prepare(n.mesh, settings(SegmentMode::kRules, n.rules));
  const PrepareResult autos = prepare(n.mesh, settings(SegmentMode::kAuto, n.rules));
  expectSameGrid(rules.assets.grid, autos.assets.grid);  // auto changes nothing where parts are separate
  const PrepareResult geo = prepare(n.mesh, settings(SegmentMode::kGeometry, n.rules));
  EXPECT_TRUE(geo.segmentation.changed);
  const double iou = test::attachedIoU(rules.assets.grid, geo.assets.grid);
  EXPECT_GE(iou, min_iou);
  std::printf("%s: attached-obstacle IoU geometry vs rules %.3f\n", n.mesh.filename().c_str(), iou);
  // CLIMBCOVER_SEGMENT_DIFF=1: where the two disagree, cell by cell and
  // sample by sample (footprint_diff.hpp), and the pieces found.
  if (std::getenv("CLIMBCOVER_SEGMENT_DIFF")) {
    test::printAttachedDiff(rules.assets.grid, geo.assets.grid);
    std::printf("rules' footprint samples where geometry has no attached footprint:\n");
    test::printLostSamples(rules.assets.grid, rules.cloud, geo.assets.grid, geo.cloud, rules.report.attach_tol);
    std::printf("geometry's footprint samples where the rules have no attached footprint:\n");
    test::printLostSamples(geo.assets.grid, geo.cloud, rules.assets.grid, rules.cloud, geo.report.attach_tol);
    for (const auto& p : geo.segmentation.pieces)
      std::printf("piece %s from %s: %zu seed triangles, %.2f m^2, z %.2f..%.2f, azimuth %.0f, reach %.2f, flatness %.2f, width %.2f\n",
                  geo.assets.grid.labels.name(p.label).c_str(), p.part.c_str(), p.triangles, p.area, p.z_lo, p.z_hi,
                  p.azimuth_deg, p.reach, p.flatness, p.width);
  }
}
}  // namespace

TEST(SegmentNamedParts, ExampleAutoIsRulesAndGeometryFindsItsObstacles) { namedPartsCase(kExample, 0.85); }
// The 0.85: 0.972 at the paper's grid, 0.974 on this coarse one
// (0.748 and 0.710 before the pieces took in their triangles running on
// inside the body, the wing box and the tailplane's carry-through,
// SegmentSettings::root_deep, and before the skin model was fitted to
// samples at most 0.12 m apart on every grid: on this one, at 0.36 m, it
// followed the boom along the narrow tail cone and found no boom piece;
// 0.61 before the pieces grew into their roots' near-skin triangles,
// root_grow). What is left is a few boom cells at the front of its root.
TEST(SegmentNamedParts, A330MrttAutoIsRulesAndGeometryFindsItsObstacles) { namedPartsCase(kA330, 0.95); }

// Other FlightGear models with named parts (not fetched by tools/fetch-models;
// docs/segmentation.md lists them): CLIMBCOVER_SEGMENT_NAMED="a.ac,b.ac=rules.yaml"
// prints, for each, the attached-obstacle IoU of --segment geometry against
// --segment rules (built-in rules, or the file after '='), the rules' guard
// and auto's, and (CLIMBCOVER_SEGMENT_DIFF=1) the pieces found.
TEST(SegmentNamedParts, OtherModelsGivenByTheEnvironment) {
  const char* list = std::getenv("CLIMBCOVER_SEGMENT_NAMED");
  if (!list || !*list) GTEST_SKIP() << "CLIMBCOVER_SEGMENT_NAMED names no model";
  std::string all = list;
  for (std::size_t at = 0; at <= all.size();) {
    const std::size_t end = std::min(all.find(',', at), all.size());
    // "mesh.ac" (built-in rules) or "mesh.ac=rules.yaml".
    const std::string item = all.substr(at, end - at);
    at = end + 1;
    const std::size_t eq = item.find('=');
    const fs::path mesh = item.substr(0, eq);
    const fs::path rules_file = eq == std::string::npos ? fs::path() : fs::path(item.substr(eq + 1));
    if (mesh.empty()) continue;
    try {
      const PrepareResult autos = prepare(mesh, settings(SegmentMode::kAuto, rules_file));
      if (std::getenv("CLIMBCOVER_SEGMENT_DIFF"))
        for (const auto& p : autos.segmentation.pieces)
          std::printf("  auto piece %s from %s: %zu triangles, %.2f m^2, z %.2f..%.2f, azimuth %.0f, reach %.2f, flatness %.2f, width %.2f\n",
                      autos.assets.grid.labels.name(p.label).c_str(), p.part.c_str(), p.triangles, p.area, p.z_lo, p.z_hi,
                      p.azimuth_deg, p.reach, p.flatness, p.width);
      std::printf("%s: auto: largest jump %.2f m (%zu pairs > 1 m), %zu appendages\n", mesh.filename().c_str(),
                  autos.guard.max_jump, autos.guard.jump_pairs, autos.segmentation.pieces.size());
      const PrepareResult rules = prepare(mesh, settings(SegmentMode::kRules, rules_file));
      const PrepareResult geo = prepare(mesh, settings(SegmentMode::kGeometry, rules_file));
      std::size_t ra = 0, ga = 0;
      for (LabelId l : rules.assets.grid.label) ra += rules.assets.grid.labels.find(l) && rules.assets.grid.labels.find(l)->attached;
      for (LabelId l : geo.assets.grid.label) ga += geo.assets.grid.labels.find(l) && geo.assets.grid.labels.find(l)->attached;
      std::printf("%s: IoU geometry vs rules %.3f (attached cells %zu rules, %zu geometry); auto vs rules %.3f, "
                  "auto changed %d; largest jump rules %.2f m (%zu pairs > 1 m), auto %.2f (%zu), geometry %.2f (%zu)\n",
                  mesh.filename().c_str(), test::attachedIoU(rules.assets.grid, geo.assets.grid), ra, ga,
                  test::attachedIoU(rules.assets.grid, autos.assets.grid), int(autos.segmentation.changed),
                  rules.guard.max_jump, rules.guard.jump_pairs, autos.guard.max_jump, autos.guard.jump_pairs,
                  geo.guard.max_jump, geo.guard.jump_pairs);
      if (std::getenv("CLIMBCOVER_SEGMENT_DIFF")) {
        test::printAttachedDiff(rules.assets.grid, geo.assets.grid);
        for (const auto& p : geo.segmentation.pieces)
          std::printf("  piece %s: %zu triangles, %.2f m^2, z %.2f..%.2f, azimuth %.0f, reach %.2f, flatness %.2f, width %.2f\n",
                      geo.assets.grid.labels.name(p.label).c_str(), p.triangles, p.area, p.z_lo, p.z_hi,
                      p.azimuth_deg, p.reach, p.flatness, p.width);
      }
    } catch (const std::exception& e) {
      std::printf("%s: %s\n", mesh.filename().c_str(), e.what());
    }
  }
}

class OnePiece : public ::testing::TestWithParam<const char*> {};

TEST_P(OnePiece, SkinIsSmoothAndRootsAreObstacles) {
  const fs::path mesh = kSrc / "models" / GetParam();
  if (!fs::exists(mesh)) GTEST_SKIP() << mesh << " is absent: run tools/fetch-models";
  // CI runs the two smallest (about 1 s each in release; the E190 alone
  // under the sanitizers); CLIMBCOVER_SEGMENT_FULL=1 runs all six.
  const std::string name = GetParam();
  if (!std::getenv("CLIMBCOVER_SEGMENT_FULL")) {
#ifdef CLIMBCOVER_SANITIZED
    if (name != "e190/E90.ac") GTEST_SKIP() << "sanitizers: the E190 only (CLIMBCOVER_SEGMENT_FULL=1 for all)";
#endif
    if (name != "e190/E90.ac" && name != "a320/A320.ac") GTEST_SKIP() << "CLIMBCOVER_SEGMENT_FULL=1 runs this one";
  }
  const PrepareResult r = prepare(mesh, settings(SegmentMode::kAuto));
  ASSERT_TRUE(r.segmentation.changed);
  const GridAssets& g = r.assets.grid;
  EXPECT_TRUE(r.guard.ok()) << r.guard.warning();
  EXPECT_LE(r.guard.max_jump, 1.0);
  EXPECT_EQ(r.guard.model_cells, 0u);
  std::printf("%s: largest neighbour jump %.2f m, %zu pairs over 1 m, largest deviation from the skin model %.2f m, "
              "%zu appendages\n", name.c_str(), r.guard.max_jump, r.guard.jump_pairs, r.guard.max_deviation,
              r.segmentation.pieces.size());
  // Wing roots on both sides (below the horizontal or at it), the fin on top.
  std::size_t wing_left = 0, wing_right = 0, fin = 0;
  for (std::size_t c = 0; c < g.geometry.cells(); ++c) {
    const double th = g.geometry.theta(g.geometry.cell(c).i);
    if (g.label[c] == label::kWing) (std::cos(th) > 0 ? wing_right : wing_left)++;
    if (g.label[c] == label::kRearStabilizer && std::sin(th) > 0.9) ++fin;
  }
  EXPECT_GT(wing_left, 10u);
  EXPECT_GT(wing_right, 10u);
  EXPECT_GT(fin, 5u);
  // The skin is one walkable region: footprints do not ring off a part of it
  // (the A350's fairing sides, as obstacles, cut 594 belly cells off the
  // default plan). Walkable: a traversable cell whose neighbours within
  // kClear cells (theta periodic; beyond the axial ends counts as free) are
  // traversable too, the robot's clearance from obstacles (0.3 m, about
  // 1.5 cells of the paper's grid; none on the coarse one, whose 0.72 m
  // cells are wider than it). Islands: walkable cells outside the largest
  // 4-connected walkable region. Measured: at most 1 cell on the six at the
  // paper's grid; 1696 (7.5 %) on the A350 when its fairing sides were
  // obstacles.
  const int kClear = g.geometry.dz <= 0.3 ? 1 : 0;
  const GridGeometry& gg = g.geometry;
  std::vector<int> comp(gg.cells(), -1);
  std::vector<std::size_t> sizes, stack;
  auto free = [&](std::size_t c) { return g.labels.traversable(g.label[c]) && std::isfinite(g.radius[c]); };
  auto walk = [&](std::size_t c) {
    const CellIndex ij = gg.cell(c);
    for (int di = -kClear; di <= kClear; ++di)
      for (int dj = -kClear; dj <= kClear; ++dj) {
        const int j = ij.j + dj;
        if (j >= 0 && j < gg.j_max && !free(gg.index(gg.wrapRow(ij.i + di), j))) return false;
      }
    return true;
  };
  for (std::size_t c0 = 0; c0 < gg.cells(); ++c0) {
    if (comp[c0] >= 0 || !walk(c0)) continue;
    const int id = int(sizes.size());
    sizes.push_back(0);
    stack = {c0};
    comp[c0] = id;
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      ++sizes.back();
      const CellIndex ij = gg.cell(c);
      const int ni[4] = {gg.wrapRow(ij.i + 1), gg.wrapRow(ij.i - 1), ij.i, ij.i};
      const int nj[4] = {ij.j, ij.j, ij.j + 1, ij.j - 1};
      for (int k = 0; k < 4; ++k) {
        if (nj[k] < 0 || nj[k] >= gg.j_max) continue;
        const std::size_t n = gg.index(ni[k], nj[k]);
        if (comp[n] < 0 && walk(n)) comp[n] = id, stack.push_back(n);
      }
    }
  }
  std::size_t total = 0, largest = 0;
  for (std::size_t n : sizes) total += n, largest = std::max(largest, n);
  std::printf("  %zu walkable cells, %zu outside the largest walkable region (%zu regions)\n", total, total - largest,
              sizes.size());
  EXPECT_LE(double(total - largest), 0.01 * double(total));
}

INSTANTIATE_TEST_SUITE_P(FlightGear, OnePiece,
                         ::testing::Values("a320/A320.ac", "a332/A332.ac", "b777/77W.ac", "b787/788.ac",
                                           "a350/359.ac", "e190/E90.ac"),
                         [](const auto& info) {
                           std::string n = fs::path(info.param).stem().string();
                           for (char& ch : n) if (!std::isalnum((unsigned char)ch)) ch = '_';
                           return "M" + n;
                         });
