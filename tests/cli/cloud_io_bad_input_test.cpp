// readLabelledCloud as a user meets it through `climbcover prepare CLOUD`
// (issue 7, labelled clouds): exit 2, one line naming the file and what is
// wrong, and no assets folder written.
#include <array>
#include <cmath>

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

// Scans without a label field (issue 17): segmented, or refused with one
// line naming the file; never a crash.
TEST(CloudIoBadInput, UnlabelledScans) {
  Scratch s;
  const std::string head = "ply\nformat ascii 1.0\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  auto ply = [&](const std::string& name, const std::vector<std::array<double, 3>>& pts) {
    std::string body;
    for (const auto& p : pts) body += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
    std::string h = head;
    h.insert(h.find("property"), "element vertex " + std::to_string(pts.size()) + "\n");
    return s.file(name, h + body);
  };
  std::vector<std::array<double, 3>> ten;
  for (int k = 0; k < 10; ++k) ten.push_back({double(k), 0.1 * k, 0});
  const fs::path few = ply("ten.ply", ten);
  expectRefused(s, {"prepare", few.string(), "-q", "-o", (s / "a").string()}, {few.string(), "too few"});
  std::vector<std::array<double, 3>> nan_scan = ten;
  nan_scan[3][1] = std::nan("");
  const fs::path nan = ply("nan.ply", nan_scan);
  expectRefused(s, {"prepare", nan.string(), "-q", "-o", (s / "a").string()}, {nan.string(), "non-finite"});
  // A barrel seen from one side only (a half shell), misaligned with the
  // axes: unfolded (half the grid has no surface).
  std::vector<std::array<double, 3>> half;
  for (double x = 0; x <= 20; x += 0.2)
    for (double a = 0; a <= M_PI; a += 0.1)
      half.push_back({0.8 * x + 0.6 * 2 * std::cos(a), 0.6 * x - 0.8 * 2 * std::cos(a), 2 * std::sin(a) + 5});
  const fs::path side = ply("side.ply", half);
  const CliResult r = runCli({"prepare", side.string(), "-q", "-o", (s / "b").string()}, s / "capture");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(s / "b" / "grid.json"));
  // Rules alone cannot label a scan: refused, naming the file.
  expectRefused(s, {"prepare", side.string(), "-q", "--segment", "rules", "-o", (s / "a").string()},
                {side.string(), "label field"});
  EXPECT_FALSE(fs::exists(s / "a"));
}
