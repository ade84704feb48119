// Segmentation of unlabelled clouds (segment_cloud.hpp), and `prepare` on a
// scan: a cloud sampled from the bundled example with 2 mm noise, no labels,
// moved off the axes, must give the attached obstacles of the labelled mesh.
#include "climbcover/segment/segment_cloud.hpp"

#include "climbcover/segment/grid_clusters.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <random>

#include "climbcover/cloud/cloud_plugin.hpp"
#include "climbcover/core/error.hpp"
#include "climbcover/grid/axis_frame.hpp"
#include "climbcover/prepare/prepare.hpp"
#include "footprint_iou.hpp"
#include "../prepare/test_meshes.hpp"

#include "../support/sanitized.hpp"
#include "../support/source_dir.hpp"

using namespace climbcover;
namespace fs = std::filesystem;

namespace {
using testsupport::kSrc;

const Clusterer kPcl = [](const std::vector<Eigen::Vector3f>& p, double tol, std::size_t min_points) {
  return cloud::euclideanClusters(p, ClusterSettings{tol, min_points});
};

// prepare's clusterer.
const Clusterer kGrid = gridClusters;

// A gaussian from a generator that is the same on every platform (the
// standard distributions are not specified bit for bit).
struct Noise {
  std::mt19937 g{17};
  double uniform() { return (double(g()) + 0.5) / 4294967296.0; }
  double gauss(double sd) { return sd * std::sqrt(-2 * std::log(uniform())) * std::cos(2 * M_PI * uniform()); }
};

// A scan as a scanner writes it: binary PLY, x y z only.
void writeScan(const fs::path& file, const std::vector<Eigen::Vector3f>& pts) {
  std::ofstream out(file, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << pts.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const auto& p : pts) out.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(float));
}

// A barrel of radius 2 along x (0..30 m), a flat wing on the right side at
// mid length, a fin on top at the rear, and three stray points far out.
LabelledCloud syntheticScan(double spacing) {
  LabelledCloud c;
  auto add = [&](const Eigen::Vector3d& p) { c.points.push_back(p.cast<float>()); };
  const double r = 2.0;
  const int around = int(std::ceil(2 * M_PI * r / spacing));
  for (double x = 0; x <= 30; x += spacing)
    for (int k = 0; k < around; ++k) {
      const double a = 2 * M_PI * k / around;
      add({x, r * std::sin(a), r * std::cos(a)});
    }
  for (double x = 12; x <= 16; x += spacing)  // wing: z from the skin out to 12 m, y = 0
    for (double z = 1.9; z <= 12; z += spacing) add({x, 0.0, z});
  for (double x = 25; x <= 28; x += spacing)  // fin: y from the skin up to 6 m
    for (double y = 1.9; y <= 6; y += spacing) add({x, y, 0.0});
  for (const Eigen::Vector3d& s : {Eigen::Vector3d(5, 8, 0.5), Eigen::Vector3d(9, -7, 3), Eigen::Vector3d(20, 0, -9)}) add(s);
  c.labels.assign(c.size(), label::kFuselage);
  return c;
}

std::vector<LabelId> segmentLabels(LabelledCloud c) {
  LabelTable labels = LabelTable::paper();
  const CylFrame frame = chooseFrame(c, labels, FrameSettings{});
  SegmentSettings s;
  s.skin.min_filled = s.skin.bins / 3;  // as prepare does for scans
  segmentCloud(c, labels, frame, s, kGrid);
  return c.labels;
}

// Every wing and fin point off the root labelled so, no skin point away
// from the roots cut, the strays dropped.
void expectWingFinAndStrays(const LabelledCloud& c, std::size_t min_wing, std::size_t min_fin, std::size_t strays_expected) {
  const std::vector<LabelId> l = segmentLabels(c);
  std::size_t wing = 0, fin = 0, skin_wrong = 0, strays = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Eigen::Vector3f& p = c.points[k];
    const double rho = std::hypot(p.y(), p.z());
    if (rho < 2.05) {
      skin_wrong += l[k] != label::kFuselage && !(p.x() >= 11.5 && p.x() <= 16.5) && !(p.x() >= 24.5 && p.x() <= 28.5);
    } else if (rho > 2.5 && rho < 7 && p.y() > 2.5 && std::abs(p.z()) < 0.01) {
      fin += l[k] == label::kRearStabilizer;
      EXPECT_EQ(l[k], label::kRearStabilizer) << p.transpose();
    } else if (rho > 2.5 && rho < 12.01 && std::abs(p.y()) < 0.01 && p.z() > 2.5) {
      wing += l[k] == label::kWing;
      EXPECT_EQ(l[k], label::kWing) << p.transpose();
    } else if (rho > 6.5 && std::abs(p.z()) > 0.01) {
      EXPECT_EQ(l[k], label::kEmpty) << "a stray is dropped: " << p.transpose();
      ++strays;
    }
  }
  EXPECT_EQ(skin_wrong, 0u);  // no skin away from the roots is cut
  EXPECT_GT(wing, min_wing);
  EXPECT_GT(fin, min_fin);
  EXPECT_EQ(strays, strays_expected);
}
}  // namespace

// The grid's clustering against PCL's (the oracle) point for point: chains
// of noisy blobs with gaps near the tolerance, small clusters dropped by
// min_points, and an extent so large that the grid's cells are wider than
// the tolerance.
TEST(GridClusters, SamePartitionAsPclsEuclideanClustering) {
  Noise noise;
  for (int round = 0; round < 4; ++round) {
    std::vector<Eigen::Vector3f> pts;
    for (int blob = 0; blob < 40; ++blob) {
      const Eigen::Vector3d c(noise.uniform() * 6, noise.uniform() * 6, noise.uniform() * 2);
      const int count = 1 + int(noise.uniform() * 80);
      for (int k = 0; k < count; ++k)
        pts.push_back((c + Eigen::Vector3d(noise.gauss(0.04), noise.gauss(0.04), noise.gauss(0.04))).cast<float>());
    }
    for (double x = 0; x < 8; x += 0.09 + 0.03 * round) pts.emplace_back(float(x), 7.0f, 1.0f);  // a line, gaps near tol
    if (round == 3) pts.emplace_back(4.0e6f, -3.0e6f, 1.0e6f), pts.emplace_back(4.0e6f, -3.0e6f, 1.00001e6f);
    for (const double tol : {0.05, 0.1, 0.14}) {
      for (const std::size_t min_points : {std::size_t(1), std::size_t(10)}) {
        const std::vector<std::int32_t> grid = gridClusters(pts, tol, min_points);
        const std::vector<std::int32_t> pcl = kPcl(pts, tol, min_points);
        ASSERT_EQ(grid.size(), pts.size());
        std::size_t differ = 0;
        for (std::size_t k = 0; k < pts.size(); ++k) differ += grid[k] != pcl[k];
        EXPECT_EQ(differ, 0u) << "round " << round << ", tolerance " << tol << ", min_points " << min_points;
        const std::int32_t clusters = *std::max_element(pcl.begin(), pcl.end()) + 1;
        EXPECT_GT(clusters, 3) << "the case separates clusters";
        EXPECT_LT(std::size_t(clusters), pts.size() / 2) << "the case joins points";
      }
    }
  }
  EXPECT_TRUE(gridClusters({}, 0.1, 1).empty());
}

TEST(SegmentCloud, FindsWingFinAndStraysOfASyntheticScan) { expectWingFinAndStrays(syntheticScan(0.1), 1000, 300, 3); }

// A scan of one side: the barrel's far half unseen (min_filled as prepare
// sets it for scans).
TEST(SegmentCloud, OneSideOnlyIsSegmentedToo) {
  const LabelledCloud all = syntheticScan(0.1);
  LabelledCloud side;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (all.points[k].z() > -0.3f) side.points.push_back(all.points[k]);
  side.labels.assign(side.size(), label::kFuselage);
  expectWingFinAndStrays(side, 1000, 300, 2);
}

TEST(SegmentCloud, LabelsMoveWithARigidMotion) {
  LabelledCloud c = syntheticScan(0.12);
  const std::vector<LabelId> before = segmentLabels(c);
  const Eigen::Isometry3d m = Eigen::Translation3d(4, -2, 7) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  for (auto& p : c.points) p = (m * p.cast<double>()).cast<float>();
  const std::vector<LabelId> after = segmentLabels(c);
  std::size_t differ = 0;
  for (std::size_t k = 0; k < c.size(); ++k) differ += before[k] != after[k];
  EXPECT_LE(differ, c.size() / 1000) << "labels that changed with the motion (float rounding at the tolerance)";
}

TEST(SegmentCloud, RefusesTooFewPointsAndWhatIsNoFuselage) {
  LabelTable labels = LabelTable::paper();
  SegmentSettings scan;
  scan.skin.min_filled = scan.skin.bins / 3;  // as prepare does for scans
  LabelledCloud ten;
  for (int k = 0; k < 10; ++k) ten.points.emplace_back(float(k), 0.0f, 0.0f);
  ten.labels.assign(10, label::kFuselage);
  EXPECT_THROW(segmentCloud(ten, labels, CylFrame{}, scan, kGrid), InputError);
  LabelledCloud plate;  // a wing alone: no closed section
  for (double x = 0; x < 10; x += 0.1)
    for (double z = 0; z < 10; z += 0.1) plate.points.emplace_back(float(x), 0.0f, float(z));
  plate.labels.assign(plate.size(), label::kFuselage);
  EXPECT_THROW(segmentCloud(plate, labels, chooseFrame(plate, labels, FrameSettings{}), scan, kGrid),
               InputError);
  LabelledCloud ball;  // a sphere: closed sections, but no longer than wide
  for (double u = 0.05; u < M_PI; u += 0.05)
    for (double v = 0; v < 2 * M_PI; v += 0.05)
      ball.points.emplace_back(float(3 * std::cos(u)), float(3 * std::sin(u) * std::cos(v)), float(3 * std::sin(u) * std::sin(v)));
  ball.labels.assign(ball.size(), label::kFuselage);
  try {
    segmentCloud(ball, labels, chooseFrame(ball, labels, FrameSettings{}), scan, kGrid);
    ADD_FAILURE() << "a sphere segmented";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("diameters long"), std::string::npos) << e.what();
  }
}

// The "Done when": a cloud sampled from the example mesh with 2 mm
// noise and no labels, here also turned and moved off the axes, against
// the mesh with its rules. Coarse for CI (7.2 deg x 0.72 m, 0.36 m
// sampling); CLIMBCOVER_SEGMENT_FULL=1 runs the paper's grid on a 0.15 m
// sampling, the figure docs/segmentation.md gives. Not under the
// sanitizers (about 30 s there): the SegmentCloud tests and the CLI's bad
// scans run the same code on small clouds.
TEST(SegmentScan, NoisyMovedExampleScanGivesTheMeshsAttachedObstacles) {
#ifdef CLIMBCOVER_SANITIZED
  if (!std::getenv("CLIMBCOVER_SEGMENT_FULL")) GTEST_SKIP() << "sanitizers: CLIMBCOVER_SEGMENT_FULL=1 runs it";
#endif
  const fs::path mesh = kSrc / "data/example/aircraft.obj";
  PrepareSettings s;
  s.rules = (kSrc / "data/example/rules.yaml").string();
  s.segment.mode = SegmentMode::kRules;
  s.unfold.dtheta_deg = 7.2;
  s.unfold.dz = 0.72;
  const bool full = std::getenv("CLIMBCOVER_SEGMENT_FULL") != nullptr;
  if (full) s.unfold.dtheta_deg = 3.6, s.unfold.dz = 0.24;
  const PrepareResult truth = prepare(mesh, s);

  // The scan: the dense cloud the mesh was unfolded from (0.36 m edges on
  // this grid), or a finer sampling for the full size, without its labels.
  LabelledCloud sampled;
  if (full) {
    PrepareSettings ds = s;
    ds.max_edge = 0.15;
    sampled = importAndDensify(mesh, ds, {}, nullptr).cloud;
  }
  const std::vector<Eigen::Vector3f>& source = full ? sampled.points : truth.cloud.points;
  // CLIMBCOVER_SCAN_SEED and CLIMBCOVER_SCAN_TURN (radians) give other
  // noise and another turn, to see how much the figures move with them.
  const char* seed = std::getenv("CLIMBCOVER_SCAN_SEED");
  const char* turn = std::getenv("CLIMBCOVER_SCAN_TURN");
  const Eigen::Isometry3d move = Eigen::Translation3d(3, -5, 2) *
      Eigen::AngleAxisd(turn ? std::atof(turn) : 0.5, Eigen::Vector3d(1, 2, 3).normalized());
  Noise noise;
  if (seed) noise.g.seed(std::uint32_t(std::atol(seed)));
  std::vector<Eigen::Vector3f> pts;
  for (const auto& p : source) {
    const Eigen::Vector3d q = move * p.cast<double>();
    pts.push_back((q + Eigen::Vector3d(noise.gauss(0.002), noise.gauss(0.002), noise.gauss(0.002))).cast<float>());
  }
  const fs::path dir = test::tempDir("segment-scan");
  writeScan(dir / "scan.ply", pts);

  PrepareSettings ss = s;
  ss.rules.clear();
  ss.segment.mode = SegmentMode::kAuto;
  // The scan's up is the mesh's turned with it (`--up`, as the one who made
  // the scan knows it), so that both grids' theta rows cut the aircraft at
  // the same azimuths. With the default up (+y of the turned cloud) the rows
  // fall at an arbitrary phase and every outline moves by up to half a
  // cell: the mesh's own labelled cloud, turned and unfolded so, scores
  // only 0.905 (turn 0.5) and 0.866 (turn 1.1) against the mesh
  // (CLIMBCOVER_SCAN_CONTROL=1), and the scan 0.830 to 0.857 over five
  // noise seeds and turns (CLIMBCOVER_SCAN_DEFAULT_UP=1; with the up,
  // 0.883 to 0.895; docs/segmentation.md).
  if (!std::getenv("CLIMBCOVER_SCAN_DEFAULT_UP")) ss.frame.up = move.linear() * truth.assets.grid.frame.ey();
  const PrepareResult scan = prepare(dir / "scan.ply", ss);
  EXPECT_FALSE(scan.labelled_cloud);
  ASSERT_TRUE(scan.segmentation.changed);
  const double iou = test::attachedIoU(truth.assets.grid, scan.assets.grid, move);
  std::printf("example scan (2 mm noise, moved): attached-obstacle IoU vs the labelled mesh %.3f\n", iou);
  // The fair comparison: the mesh's footprints as a scan of the outside
  // can see them. The mesh's wing runs on under the belly fairing, within
  // attach_tol below its skin; without the attached points deeper than
  // 5 cm under their cell's skin the footprints are where the parts meet
  // the visible skin (with the default up the IoU was 0.857 for 1 to 5 cm, docs/segmentation.md).
  const GridAssets seen = test::visibleFootprints(truth.assets.grid, truth.cloud, s.unfold, 0.05);
  const double iou_seen = test::attachedIoU(seen, scan.assets.grid, move);
  const double hidden_share = 1 - test::attachedIoU(truth.assets.grid, seen);
  std::printf("  against the mesh's visible footprints %.3f (the hidden part: %.1f %% of the mesh's)\n", iou_seen,
              100 * hidden_share);
  // Measured 0.883 to 0.895 at the full size over four noise seeds and
  // turns (the 0.85), 0.816 to 0.881 on the CI grid, whose 0.72 m
  // cells put every outline a large share of a cell either way. Against the
  // whole mesh footprints, hidden part included: 0.81 to 0.82 and 0.62 to
  // 0.66, held so that they do not get worse.
  // CLIMBCOVER_SCAN_CONTROL=1: the mesh's own labelled dense cloud, turned
  // the same way, against the mesh: what the comparison itself loses.
  if (std::getenv("CLIMBCOVER_SCAN_CONTROL")) {
    LabelledCloud turned = truth.cloud;
    for (std::size_t k = 0; k < turned.size(); ++k) {
      turned.points[k] = (move * turned.points[k].cast<double>()).cast<float>();
      turned.normals[k] = (move.linear() * turned.normals[k].cast<double>()).cast<float>();
    }
    cloud::writeLabelledCloud(dir / "turned.pcd", turned);
    PrepareSettings cs = s;
    cs.frame.up = ss.frame.up;
    const PrepareResult control = prepare(dir / "turned.pcd", cs);
    std::printf("  control: the mesh's labelled cloud turned, against the mesh %.3f\n",
                test::attachedIoU(truth.assets.grid, control.assets.grid, move));
  }
  EXPECT_GE(iou_seen, full ? 0.85 : 0.78);
  EXPECT_GE(iou, full ? 0.78 : 0.60);
  EXPECT_GT(hidden_share, full ? 0.05 : 0.2) << "the mesh's footprints do include wing hidden under the skin";
  EXPECT_TRUE(scan.guard.ok()) << scan.guard.warning();
  // With --segment rules a scan without labels is refused, naming the file.
  ss.segment.mode = SegmentMode::kRules;
  try {
    prepare(dir / "scan.ply", ss);
    ADD_FAILURE() << "rules mode on an unlabelled scan";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scan.ply"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}
