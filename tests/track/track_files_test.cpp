// track.csv and track.json: the header the renderer reads, one row per kept
// step, and the figures of track.json matching the result.
#include "climbcover/track/track_files.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "export_fixture.hpp"
#include "track_test_util.hpp"

using namespace climbcover;
using namespace climbcover::testing;

TEST(TrackFiles, CsvHasTheRenderersHeaderAndOneRowPerSample) {
  const GridAssets a = cylinder(48, 40, 2.5);
  const Plan p = handPlan(a, {{5, 5}, {6, 5}, {7, 5}, {7, 6}}, 0.8);
  track::TrackSettings s;
  s.every = 3;
  const track::TrackResult r = track::simulate(a, p, s);
  const auto lines = splitLines(track::trackCsv(r));
  ASSERT_EQ(lines.size(), r.samples.size() + 1);
  EXPECT_EQ(lines[0], "time_s,theta,axial,psi,x,y,z,qx,qy,qz,qw,waypoint");
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const auto f = splitFields(lines[k], ',');
    ASSERT_EQ(f.size(), 12u) << lines[k];
    const track::TrackSample& t = r.samples[k - 1];
    EXPECT_NEAR(std::stod(f[0]), t.time, 1e-6);
    EXPECT_NEAR(std::stod(f[1]), t.state.theta, 1e-6);
    EXPECT_NEAR(std::stod(f[2]), t.state.z, 1e-6);
    const double qn = std::hypot(std::hypot(std::stod(f[7]), std::stod(f[8])), std::hypot(std::stod(f[9]), std::stod(f[10])));
    EXPECT_NEAR(qn, 1.0, 1e-8);
    EXPECT_EQ(std::stoi(f[11]), t.waypoint);
  }
  EXPECT_EQ(splitFields(lines.back(), ',')[11], "3");
}

TEST(TrackFiles, JsonCarriesTheFigures) {
  const GridAssets a = exportAssets();
  const Plan p = exportPlan(a);
  const track::TrackSettings s;
  const track::TrackResult r = track::simulate(a, p, s);
  const auto j = nlohmann::json::parse(track::trackJson(r, s));
  EXPECT_EQ(j["format"], "climbcover-track");
  EXPECT_EQ(j["completed"], true);
  EXPECT_EQ(j["steps"], r.steps);
  EXPECT_DOUBLE_EQ(j["time_s"].get<double>(), r.time_s);
  EXPECT_DOUBLE_EQ(j["deviation_m"]["max"].get<double>(), r.max_deviation_m);
  EXPECT_EQ(j["coverage"]["free_cells"], r.free_cells);
  EXPECT_DOUBLE_EQ(j["coverage"]["swept_share"].get<double>(), double(r.swept_free_cells) / double(r.free_cells));
  EXPECT_EQ(j["seam_crossings"], 0);
  EXPECT_EQ(j["settings"]["formula"], "arc");
  ASSERT_EQ(j["largest_deviations"].size(), r.worst.size());
  EXPECT_EQ(j["largest_deviations"][0]["waypoint"], r.worst[0].waypoint);
}
