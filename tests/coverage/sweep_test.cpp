#include "climbcover/coverage/sweep.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "climbcover/core/error.hpp"
#include "climbcover/coverage/summary.hpp"
#include "coverage_test_util.hpp"

namespace climbcover::skin {
namespace {
using testing::Hatch;
using testing::poseAt;
using testing::revolution;

constexpr double kWidth = 0.8;
constexpr double kTol = 0.005;  // the 0.5 %

using Radius = std::function<double(double)>;

// A pass along theta at axial z, from theta0 to theta1, `steps` legs.
void arc(std::vector<SensorPose>& out, const GridAssets& a, const Radius& r, double z, double theta0, double theta1,
         int steps, bool scan = true) {
  const double dir = theta1 > theta0 ? 1 : -1;
  for (int k = 0; k <= steps; ++k) {
    out.push_back(poseAt(a, r, theta0 + (theta1 - theta0) * k / steps, z, dir, 0, scan));
  }
  out.back().scan = false;  // the sensor goes off at the segment's end
}

// A waypoint on cell (i, j) of the grid's surface.
Waypoint waypointAt(const GridAssets& a, int i, int j, WaypointKind kind, int segment) {
  Waypoint p;
  p.cell = {i, j};
  p.kind = kind;
  p.segment = segment;
  p.position = a.point(i, j);
  p.normal = a.normalAt(i, j);
  return p;
}

CoverageSummary run(const GridAssets& a, const std::vector<SensorPose>& poses, double spacing, bool always_on = false,
                    SweepResult* out = nullptr) {
  const SkinSamples skin = skinFromGrid(a, {spacing, 1});
  SweepSettings st;
  st.sensor_width = kWidth;
  st.always_on = always_on;
  SweepResult r = countPasses(skin, poses, st);
  const CoverageSummary s = summarize(skin, r.passes);
  if (out) *out = std::move(r);
  return s;
}

TEST(SweepCounter, CylinderPassAlongThetaScansWidthTimesArc) {
  const Radius r = [](double) { return 1.0; };
  const GridAssets a = revolution(120, 20, 0.15, r);
  std::vector<SensorPose> poses;
  arc(poses, a, r, 1.5, -2, 2, 80);
  const CoverageSummary s = run(a, poses, 0.01);
  const double exact = kWidth * 1.0 * 4;
  EXPECT_NEAR(s.scanned_area_m2, exact, kTol * exact);
  EXPECT_NEAR(s.area_by_passes[1], exact, kTol * exact);
  EXPECT_EQ(s.area_by_passes[2], 0);
}

TEST(SweepCounter, CylinderPassAlongTheAxisScansTheProjectedLine) {
  // The line lies along theta in the tangent plane; projected radially its
  // half-length on the skin is R atan(w / 2R).
  const double rad = 1.0;
  const Radius r = [&](double) { return rad; };
  const GridAssets a = revolution(120, 20, 0.15, r);
  std::vector<SensorPose> poses;
  for (int k = 0; k <= 36; ++k) poses.push_back(poseAt(a, r, 0.5, 0.6 + 1.8 * k / 36, 0, 1, k < 36));
  const CoverageSummary s = run(a, poses, 0.01);
  const double exact = 2 * rad * std::atan(kWidth / (2 * rad)) * 1.8;
  EXPECT_NEAR(s.scanned_area_m2, exact, kTol * exact);
}

TEST(SweepCounter, BoustrophedonHistogramMatchesTheOverlaps) {
  // Four passes 0.2 m apart, alternating in direction, joined by connecting
  // legs with the sensor off: bands [0.6, 1.4], [0.8, 1.6], [1.0, 1.8],
  // [1.2, 2.0] over an arc of 3 rad at R = 1.
  const Radius r = [](double) { return 1.0; };
  const GridAssets a = revolution(120, 20, 0.15, r);
  std::vector<SensorPose> poses;
  const double zs[] = {1.0, 1.2, 1.4, 1.6};
  for (int p = 0; p < 4; ++p) {
    const bool forward = p % 2 == 0;
    arc(poses, a, r, zs[p], forward ? -1.5 : 1.5, forward ? 1.5 : -1.5, 60);
  }
  const CoverageSummary s = run(a, poses, 0.01);
  const double arc_len = 3.0;
  EXPECT_NEAR(s.scanned_area_m2, 1.4 * arc_len, kTol * 1.4 * arc_len);
  for (int k = 1; k <= 3; ++k) EXPECT_NEAR(s.area_by_passes[std::size_t(k)], 0.4 * arc_len, kTol * 0.4 * arc_len) << k;
  EXPECT_NEAR(s.area_by_passes[4], 0.2 * arc_len, kTol * 0.2 * arc_len);
  const double mean = (0.4 * 1 + 0.4 * 2 + 0.4 * 3 + 0.2 * 4) / 1.4;
  EXPECT_NEAR(s.mean_passes_scanned, mean, kTol * mean);
}

TEST(SweepCounter, ConePassAroundScansAlongTheGeneratrix) {
  // Around a cone the line lies along the generatrix, on the skin: the band
  // is w of slant at mean radius R(z): area = dtheta R(z) w.
  const Radius r = [](double z) { return 0.5 + 0.4 * z; };
  const GridAssets a = revolution(96, 16, 0.25, r);
  std::vector<SensorPose> poses;
  arc(poses, a, r, 2.0, -1, 1, 60);
  const CoverageSummary s = run(a, poses, 0.01);
  const double exact = 2 * r(2.0) * kWidth;
  EXPECT_NEAR(s.scanned_area_m2, exact, kTol * exact);
  EXPECT_NEAR(s.area_by_passes[1], exact, kTol * exact);
}

TEST(SweepCounter, HatchUnderThePassIsNotSkin) {
  const Radius r = [](double) { return 1.0; };
  const Hatch h{-0.3, 0.3, 1.2, 1.8};
  const GridAssets a = revolution(120, 20, 0.15, r, &h);
  std::size_t rows = 0;
  for (int i = 0; i < a.geometry.i_max; ++i) rows += a.geometry.theta(i) > h.theta0 && a.geometry.theta(i) < h.theta1;
  const double hatch_area = double(rows) * a.geometry.dtheta * 0.6;  // the hatch cells span z 1.2 .. 1.8
  std::vector<SensorPose> poses;
  arc(poses, a, r, 1.5, -1.5, 1.5, 60);
  const CoverageSummary s = run(a, poses, 0.01);
  const double exact = kWidth * 3.0 - hatch_area;
  EXPECT_NEAR(s.scanned_area_m2, exact, kTol * exact);
  EXPECT_NEAR(s.skin_area_m2, 2 * M_PI * 3.0 - hatch_area, 1e-4 * s.skin_area_m2);
}

TEST(SweepCounter, ConsecutiveStepsOfOneSweepCountOnce) {
  const Radius r = [](double) { return 1.0; };
  const GridAssets a = revolution(60, 10, 0.3, r);
  std::vector<SensorPose> poses;
  arc(poses, a, r, 1.5, -1, 1, 2000);  // steps of 1 mm, far below the line's width
  SweepResult res;
  run(a, poses, 0.02, false, &res);
  std::uint16_t most = 0;
  for (auto p : res.passes) most = std::max(most, p);
  EXPECT_EQ(most, 1);
  EXPECT_EQ(res.sweeps, 1u);
}

TEST(SweepCounter, GoingBackOverTheSameStripIsASecondPass) {
  const Radius r = [](double) { return 1.0; };
  const GridAssets a = revolution(60, 10, 0.3, r);
  std::vector<SensorPose> there, back;
  arc(there, a, r, 1.5, -1, 1, 40);
  arc(back, a, r, 1.5, 1, -1, 40);
  std::vector<SensorPose> poses = there;
  poses.insert(poses.end(), back.begin(), back.end());
  // With the sensor always on the two legs are one sweep; the return is a
  // second pass everywhere but within w / 2 of the turn, where the turning
  // line joins the two (and the turn adds half a disk beyond the end).
  SweepResult res;
  const CoverageSummary on = run(a, poses, 0.02, true, &res);
  const double exact = kWidth * 2.0;
  EXPECT_GE(on.area_by_passes[2], kWidth * (2.0 - kWidth / 2) * (1 - kTol));
  EXPECT_GE(on.scanned_area_m2, exact);
  EXPECT_EQ(res.sweeps, 1u);
  const SkinSamples skin = skinFromGrid(a, {0.02, 1});
  for (std::size_t n = 0; n < skin.size(); ++n)
    if (std::abs(skin.samples[n].theta) < 0.5 && std::abs(skin.samples[n].axial - 1.5) < 0.35) {
      EXPECT_EQ(res.passes[n], 2) << n;
    }
  // Sensor on only on the segments: two sweeps, two passes.
  const CoverageSummary seg = run(a, poses, 0.02);
  EXPECT_NEAR(seg.area_by_passes[2], exact, kTol * exact);
  EXPECT_EQ(seg.area_by_passes[1], 0);
}

TEST(SweepCounter, SensorOffScansNothingAlwaysOnScansEverything) {
  const Radius r = [](double) { return 1.0; };
  const GridAssets a = revolution(120, 20, 0.15, r);
  std::vector<SensorPose> poses;
  arc(poses, a, r, 1.5, -2, 2, 80, false);
  EXPECT_EQ(run(a, poses, 0.02).scanned_area_m2, 0);
  const double exact = kWidth * 4;
  EXPECT_NEAR(run(a, poses, 0.01, true).scanned_area_m2, exact, kTol * exact);
}

TEST(SweepCounter, TurningInPlaceSweepsADisk) {
  // A large radius so that the tangent plane and the skin agree within
  // 1e-4 over the disk; only a 1 m x 2 m patch is skin, sampled finely.
  const double rad = 50;
  const Radius r = [&](double) { return rad; };
  GridAssets a = revolution(3142, 20, 0.1, r);
  for (int i = 0; i < a.geometry.i_max; ++i)
    for (int j = 0; j < a.geometry.j_max; ++j)
      if (std::abs(a.geometry.theta(i)) > 0.02) a.label[a.geometry.index(i, j)] = label::kHatch;
  SensorPose p = poseAt(a, r, 0, 1.0, 1, 0, true), q = poseAt(a, r, 0, 1.0, -1, 0, false);
  q.heading = -p.heading;
  // 90 degrees and 90 more: half a turn sweeps the whole disk of radius w / 2.
  SensorPose mid = p;
  mid.heading = p.normal.cross(p.heading);
  const CoverageSummary s = run(a, {p, mid, q}, 0.005);
  const double exact = M_PI * kWidth * kWidth / 4;
  EXPECT_NEAR(s.scanned_area_m2, exact, kTol * exact);
  EXPECT_NEAR(s.area_by_passes[1], exact, kTol * exact);
}

TEST(SweepCounter, PosesFromWaypointsScanAlongRunsAndTheirTurns) {
  const Radius r = [](double) { return 1.0; };
  const GridAssets a = revolution(40, 10, 0.2, r);
  std::vector<Waypoint> w;
  const auto add = [&](int i, int j, WaypointKind kind, int seg) { w.push_back(waypointAt(a, i, j, kind, seg)); };
  add(0, 2, WaypointKind::inspect, 0);
  add(1, 2, WaypointKind::inspect, 0);
  add(2, 2, WaypointKind::inspect, 0);
  add(2, 3, WaypointKind::connect, 1);
  add(2, 4, WaypointKind::inspect, 1);  // a one-cell segment
  add(2, 5, WaypointKind::inspect, 2);
  const std::vector<SensorPose> poses = posesFromWaypoints(a, w);
  ASSERT_EQ(poses.size(), 2 * w.size() - 2);
  // departure 0, arrival 1, departure 1, arrival 2, departure 2, ...: on
  // along segment 0's legs and turning on its waypoints (its last, 2,
  // included), off on the connection, on turning on the one-cell segment 1.
  const bool expected[] = {true, true, true, true, false, false, false, true, false, true};
  for (std::size_t n = 0; n < poses.size(); ++n) EXPECT_EQ(poses[n].scan, expected[n]) << n;
  EXPECT_EQ(poses[0].position, w[0].position);
  EXPECT_EQ(poses[1].position, w[1].position);
  EXPECT_GT(poses[4].heading.normalized().dot(a.frame.ez()), 0.99);  // turned towards (2, 3)
}

// A segment that ends beside the seam (row 0) stops half a cell short of
// it: no leg may cross. Turning in place there with the sensor on scans the
// half cell beyond the last waypoint, on the side the turn sweeps (the
// quarter disc behind the line as it turns towards the next column); the
// connection along the seam, sensor off, scans nothing.
TEST(SweepCounter, TurnsAtARunsEndScanTheHalfCellBesideTheSeam) {
  const Radius r = [](double) { return 1.0; };
  const GridAssets a = revolution(40, 20, 0.2, r);
  const GridGeometry& g = a.geometry;
  std::vector<Waypoint> w;
  const auto add = [&](int i, int j, WaypointKind kind, int seg) { w.push_back(waypointAt(a, i, j, kind, seg)); };
  const int j0 = 5, j1 = 9;
  for (int i = 10; i >= 0; --i) add(i, j0, WaypointKind::inspect, 0);  // towards the seam
  for (int j = j0 + 1; j < j1; ++j) add(0, j, WaypointKind::connect, 1);
  for (int i = 0; i <= 10; ++i) add(i, j1, WaypointKind::inspect, 1);  // away from it
  const SkinSamples skin = skinFromGrid(a, {0.01, 1});
  SweepSettings st;
  st.sensor_width = kWidth;
  const SweepResult res = countPasses(skin, posesFromWaypoints(a, w), st);
  // The half cell between row 0's centre and the seam, in three stretches
  // of z: behind the turn at the end of segment 0, between the columns, and
  // beyond the turn into segment 1.
  const double edge = g.theta_min + 0.5 * g.dtheta, z0 = g.axial(j0), z1 = g.axial(j1);
  double behind = 0, behind_hit = 0, between = 0, between_hit = 0, beyond = 0, beyond_hit = 0;
  for (std::size_t n = 0; n < skin.size(); ++n) {
    const SkinSample& p = skin.samples[n];
    if (p.theta > edge - 1e-6) continue;
    const double hit = res.passes[n] > 0 ? p.area : 0;
    if (p.axial > z0 - 0.35 && p.axial < z0 - 0.02) behind += p.area, behind_hit += hit;
    if (p.axial > z0 + 0.02 && p.axial < z1 - 0.02) between += p.area, between_hit += hit;
    if (p.axial > z1 + 0.02 && p.axial < z1 + 0.35) beyond += p.area, beyond_hit += hit;
  }
  ASSERT_GT(behind, 0);
  ASSERT_GT(between, 0);
  EXPECT_NEAR(behind_hit, behind, 1e-9 + 0.01 * behind);
  EXPECT_NEAR(beyond_hit, beyond, 1e-9 + 0.01 * beyond);
  EXPECT_LT(between_hit, 0.01 * between);
}

TEST(SweepCounter, RefusesWidthsThatCannotScan) {
  const Radius r = [](double) { return 1.0; };
  const GridAssets a = revolution(40, 10, 0.2, r);
  const SkinSamples skin = skinFromGrid(a, {0.05, 1});
  for (double bad : {0.0, -0.5, 3.5, 1e9}) {
    SweepSettings st;
    st.sensor_width = bad;
    try {
      countPasses(skin, {}, st);
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--sensor-width"), std::string::npos) << bad;
    }
  }
}


// The sweep visits only the strata of a grid skin's cells that a triangle's
// box can reach (issue 15's speed-up): it must count exactly what testing
// every sample of every cell under the triangle counts. Oracle: the same
// skin with that layout hidden (in_strata false, the sweep then tests every
// sample of each cell). A cone (sloped strata of varying size), a hatch,
// arcs across the theta seam, turns in place, sensor always on.
TEST(SweepCounter, VisitingOnlyTheStrataUnderTheFootprintCountsWhatEverySampleWould) {
  const Radius r = [](double z) { return 1.0 + 0.15 * z; };
  const Hatch h{-0.4, 0.1, 1.0, 1.6};
  const GridAssets a = revolution(90, 24, 0.125, r, &h);
  std::vector<SensorPose> poses;
  arc(poses, a, r, 0.8, 2.2, 4.1, 60);     // across the seam at theta = pi
  arc(poses, a, r, 1.3, 4.1, 2.6, 45);     // back, a turn in place between
  arc(poses, a, r, 2.0, -1.0, 1.2, 50);    // over the hatch's side
  for (int k = 0; k <= 20; ++k) poses.push_back(poseAt(a, r, 0.5, 0.3 + 2.4 * k / 20, 0, 1, true));  // along z
  SweepSettings st;
  st.sensor_width = kWidth;
  st.always_on = true;
  for (double spacing : {0.01, 0.03}) {
    const SkinSamples skin = skinFromGrid(a, {spacing, 1});
    ASSERT_TRUE(skin.in_strata);
    SkinSamples all = skin;
    all.in_strata = false;
    const SweepResult fast = countPasses(skin, poses, st), every = countPasses(all, poses, st);
    ASSERT_EQ(fast.passes.size(), every.passes.size());
    std::size_t scanned = 0, differ = 0;
    for (std::size_t n = 0; n < fast.passes.size(); ++n) {
      scanned += every.passes[n] > 0;
      differ += fast.passes[n] != every.passes[n];
    }
    EXPECT_EQ(differ, 0u) << spacing;
    EXPECT_GT(scanned, skin.size() / 10) << spacing;  // the paths scan a good part of the skin
    EXPECT_EQ(fast.sweeps, every.sweeps);
  }
}

// Without surface points (plan.json's expected coverage) the samples have
// the same parameters and areas, so the same passes, and R's maximum agrees
// with the one from the positions.
TEST(SweepCounter, SamplesWithoutSurfacePointsCountTheSamePasses) {
  const Radius r = [](double z) { return 1.0 + 0.15 * z; };
  const GridAssets a = revolution(90, 24, 0.125, r);
  SkinSamplingSettings lean_settings{0.02, 3};
  lean_settings.surface_points = false;
  const SkinSamples full = skinFromGrid(a, {0.02, 3}), lean = skinFromGrid(a, lean_settings);
  ASSERT_EQ(full.size(), lean.size());
  ASSERT_FALSE(lean.has_points);
  double rho_max = 0;
  for (std::size_t n = 0; n < full.size(); ++n) {
    ASSERT_EQ(full.samples[n].theta, lean.samples[n].theta);
    ASSERT_EQ(full.samples[n].axial, lean.samples[n].axial);
    ASSERT_EQ(full.samples[n].area, lean.samples[n].area);
    ASSERT_EQ(full.samples[n].label, lean.samples[n].label);
    rho_max = std::max(rho_max, a.frame.toCylindrical(full.samples[n].position.cast<double>()).rho);
  }
  EXPECT_NEAR(lean.rho_max, rho_max, 1e-6 * rho_max);
  EXPECT_NEAR(lean.rho_max, r(24 * 0.125), 0.01);  // the wide end of the cone
  std::vector<SensorPose> poses;
  arc(poses, a, r, 1.5, -2, 2, 80);
  SweepSettings st;
  st.sensor_width = kWidth;
  EXPECT_EQ(countPasses(full, poses, st).passes, countPasses(lean, poses, st).passes);
}

// Several threads (plan.json's expected coverage, `coverage`) count what
// one does: the path is cut into parts at motions with the sensor off, and
// each part resumes with the travel and sweep count one sweeper would have
// there. A boustrophedon of overlapping strips, some swept twice on either
// side of a cut, and turns in place, so that samples are hit in several
// parts.
TEST(SweepCounter, SeveralThreadsCountWhatOneCounts) {
  const Radius r = [](double z) { return 1.0 + 0.15 * z; };
  const Hatch h{-0.4, 0.1, 1.0, 1.6};
  const GridAssets a = revolution(90, 24, 0.125, r, &h);
  std::vector<SensorPose> poses;
  for (int k = 0; k < 12; ++k) {
    const double z = 0.3 + 0.2 * (k % 7);  // strips 0.2 m apart under a 0.8 m line, then over again
    if (k % 2) arc(poses, a, r, z, 2.0, -1.5, 30);
    else arc(poses, a, r, z, -1.5, 2.0, 30);
  }
  const SkinSamples skin = skinFromGrid(a, {0.03, 1});
  SweepSettings one;
  one.sensor_width = kWidth;
  const SweepResult serial = countPasses(skin, poses, one);
  EXPECT_EQ(serial.sweeps, 12u);
  for (const unsigned threads : {2u, 3u, 8u}) {  // 8, 12 and 32 parts of 12 sweeps: some parts hold none
    SweepSettings many = one;
    many.threads = threads;
    const SweepResult split = countPasses(skin, poses, many);
    ASSERT_EQ(serial.passes.size(), split.passes.size());
    std::size_t differ = 0, twice = 0;
    for (std::size_t n = 0; n < serial.passes.size(); ++n) {
      differ += serial.passes[n] != split.passes[n];
      twice += serial.passes[n] >= 3;
    }
    EXPECT_EQ(differ, 0u) << threads;
    EXPECT_GT(twice, skin.size() / 20);  // the strips overlap: samples counted in several parts
    EXPECT_EQ(serial.sweeps, split.sweeps) << threads;
    EXPECT_EQ(serial.scanning_travel_m, split.scanning_travel_m) << threads;  // bit for bit: the same sums in order
    EXPECT_EQ(serial.fanned_turns, split.fanned_turns) << threads;
  }
}

}  // namespace
}  // namespace climbcover::skin

namespace climbcover::skin {
namespace {

// Turning in place as one fan (turn_fan.hpp) counts what the steps count,
// sample for sample: random walks on a cone with a hatch, across the seam,
// legs between turns of every size up to a half turn, either way, for
// several line resolutions (K), turn steps and sample spacings, with the
// sensor on and off. The oracle is the step-by-step sweep.
TEST(SweepCounter, TurnsAsOneFanCountWhatTheirStepsCount) {
  const Radius r = [](double z) { return 1.0 + 0.15 * z; };
  const Hatch h{-0.4, 0.1, 1.0, 1.6};
  const GridAssets a = revolution(90, 24, 0.125, r, &h);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<SensorPose> poses;
  double theta = 2.9, z = 1.2;  // beside the seam at theta = pi
  for (int leg = 0; leg < 120; ++leg) {
    const double turn = (unit(rng) * 2 - 1) * M_PI;  // up to half a turn, either way
    const double heading = std::atan2(std::sin(turn + leg), std::cos(turn + leg));
    const double dt = std::cos(heading), dz = std::sin(heading);
    const bool scan = unit(rng) < 0.8;
    // Arrival and departure at one point, headings apart by the turn.
    poses.push_back(poseAt(a, r, theta, z, std::cos(heading - turn), std::sin(heading - turn), scan));
    poses.push_back(poseAt(a, r, theta, z, dt, dz, scan));
    const double step = 0.05 + 0.2 * unit(rng);
    theta += dt * step / r(z);
    z = std::clamp(z + dz * step, 0.4, 2.6);
  }
  std::size_t compared = 0;
  for (const int k : {1, 2, 3})
    for (const double turn_deg : {0.5, 2.0, 4.0, 10.0})  // 0.5: a fan of hundreds of triangles a half
      for (const double spacing : {0.02, 0.05}) {
        const SkinSamples skin = skinFromGrid(a, {spacing, 1});
        SweepSettings fan;
        fan.sensor_width = kWidth;
        fan.points_per_half = k;
        fan.max_turn_rad = turn_deg * M_PI / 180;
        SweepSettings steps = fan;
        steps.fan_turns = false;
        const SweepResult by_fan = countPasses(skin, poses, fan), by_steps = countPasses(skin, poses, steps);
        EXPECT_GT(by_fan.fanned_turns, 60u) << "the turns were swept as fans";
        EXPECT_EQ(by_steps.fanned_turns, 0u);
        ASSERT_EQ(by_fan.passes.size(), by_steps.passes.size());
        std::size_t differ = 0, scanned = 0;
        for (std::size_t n = 0; n < by_fan.passes.size(); ++n) {
          differ += by_fan.passes[n] != by_steps.passes[n];
          scanned += by_steps.passes[n] > 0;
        }
        EXPECT_EQ(differ, 0u) << "K " << k << ", " << turn_deg << " degree steps, spacing " << spacing;
        EXPECT_GT(scanned, skin.size() / 10);
        EXPECT_EQ(by_fan.sweeps, by_steps.sweeps);
        EXPECT_EQ(by_fan.scanning_travel_m, by_steps.scanning_travel_m);
        ++compared;
      }
  EXPECT_EQ(compared, 24u);
}

}  // namespace
}  // namespace climbcover::skin
