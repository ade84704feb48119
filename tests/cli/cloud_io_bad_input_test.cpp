// readLabelledCloud as a user meets it through `climbcover prepare CLOUD`
// (issue 7, labelled clouds): exit 2, one line naming the file and what is
// wrong, and no assets folder written.
#include "bad_input.hpp"

namespace fs = std::filesystem;
using namespace climbcover::clitest;

namespace {
const std::string kPlyHead =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "property uchar label\nend_header\n";
const std::string kPcdHead =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n";
}  // namespace

TEST(CloudIoBadInput, UnknownLabels) {
  Scratch s;
  const fs::path ply = s.file("unknown.ply", kPlyHead + "0 0 0 2\n1 0 0 2\n0 1 0 77\n");
  expectRefused(s, {"prepare", ply.string(), "-q", "-o", (s / "a").string()}, {ply.string(), "77"});
  const fs::path pcd = s.file("unknown.pcd", kPcdHead + "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\n"
                                                        "DATA ascii\n0 0 0 2\n1 0 0 200\n");
  expectRefused(s, {"prepare", pcd.string(), "-q", "-o", (s / "a").string()}, {pcd.string(), "200"});
  EXPECT_FALSE(fs::exists(s / "a"));
}

TEST(CloudIoBadInput, NanPoints) {
  Scratch s;
  for (const char* bad : {"nan", "inf"}) {
    const fs::path ply = s.file(std::string(bad) + ".ply", kPlyHead + "0 0 0 2\n" + bad + " 0 0 2\n0 1 0 2\n");
    expectRefused(s, {"prepare", ply.string(), "-q", "-o", (s / "a").string()}, {ply.string(), "non-finite"});
    const fs::path pcd = s.file(std::string(bad) + ".pcd", kPcdHead + "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
                                                                      "POINTS 2\nDATA ascii\n0 0 0 2\n0 " + bad + " 0 2\n");
    expectRefused(s, {"prepare", pcd.string(), "-q", "-o", (s / "a").string()}, {pcd.string(), "non-finite"});
  }
  EXPECT_FALSE(fs::exists(s / "a"));
}

TEST(CloudIoBadInput, PcdWhoseHeaderLiesAboutItsSize) {
  Scratch s;
  // Binary data: 1000 points declared, 3 bytes present.
  const fs::path short_binary = s.file("short.pcd", kPcdHead + "WIDTH 1000\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
                                                              "POINTS 1000\nDATA binary\n\x01\x02\x03");
  // ASCII data: 5 points declared, 2 present.
  const fs::path short_ascii = s.file("few.pcd", kPcdHead + "WIDTH 5\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 5\n"
                                                           "DATA ascii\n0 0 0 2\n1 0 0 2\n");
  // WIDTH x HEIGHT disagrees with POINTS.
  const fs::path inconsistent = s.file("wh.pcd", kPcdHead + "WIDTH 3\nHEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\n"
                                                           "DATA ascii\n0 0 0 2\n1 0 0 2\n");
  // A size of 10^12 points, as a corrupted header might say.
  const fs::path huge = s.file("huge.pcd", kPcdHead + "WIDTH 1000000000000\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
                                                     "POINTS 1000000000000\nDATA binary\n" + std::string(64, '\0'));
  for (const fs::path& f : {short_binary, short_ascii, inconsistent, huge}) {
    SCOPED_TRACE(f.string());
    expectRefused(s, {"prepare", f.string(), "-q", "-o", (s / "a").string()}, {f.string()});
  }
  EXPECT_FALSE(fs::exists(s / "a"));
}
