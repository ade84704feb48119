#include "climbcover/render/track_csv.hpp"

#include <gtest/gtest.h>

#include "support/error_of.hpp"

using namespace climbcover;
using namespace climbcover::render;
using climbcover::test::errorOf;

TEST(TrackCsv, ReadsTheColumnsTheFiguresUse) {
  const std::string text = std::string(kTrackHeader) +
                           "\n0,1.5,-2.25,0.1,1,2,3,0,0,0,1,0\n"
                           "0.05,1.52,-2.2,0.1,1.1,2.1,3.1,0,0,0,1,1\r\n";
  const Track t = parseTrackCsv(text, "p/track.csv");
  ASSERT_EQ(t.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(t.samples[1].time_s, 0.05);
  EXPECT_DOUBLE_EQ(t.samples[1].theta, 1.52);
  EXPECT_DOUBLE_EQ(t.samples[1].axial, -2.2);
  EXPECT_EQ(t.samples[0].position, Eigen::Vector3d(1, 2, 3));
}

TEST(TrackCsv, RefusalsNameTheFileAndLine) {
  const std::string h = std::string(kTrackHeader) + "\n";
  const std::string wrong_header = errorOf([] { parseTrackCsv("time,theta\n1,2\n", "p/track.csv"); });
  EXPECT_NE(wrong_header.find("p/track.csv: line 1"), std::string::npos) << wrong_header;
  const std::string short_row = errorOf([&] { parseTrackCsv(h + "0,1,2\n", "p/track.csv"); });
  EXPECT_NE(short_row.find("p/track.csv: line 2: 3 fields"), std::string::npos) << short_row;
  const std::string nan = errorOf([&] { parseTrackCsv(h + "0,1,2,3,4,5,6,7,8,9,10,11\n0,nan,2,3,4,5,6,7,8,9,10,11\n", "t.csv"); });
  EXPECT_NE(nan.find("t.csv: line 3, field 2"), std::string::npos) << nan;
  const std::string trailing = errorOf([&] { parseTrackCsv(h + "0,1,2,3,4,5,6,7,8,9,10,\n", "t.csv"); });
  EXPECT_NE(trailing.find("t.csv: line 2, field 12"), std::string::npos) << trailing;
  EXPECT_NE(errorOf([] { parseTrackCsv("", "e.csv"); }).find("e.csv: is empty"), std::string::npos);
}
