#include "climbcover/cloud/cloud_io.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "climbcover/core/error.hpp"

using namespace climbcover;
namespace fs = std::filesystem;

namespace {
fs::path dir() {
  const fs::path d = fs::temp_directory_path() / ("climbcover_cloud_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

LabelledCloud sample(bool normals) {
  LabelledCloud c;
  for (int k = 0; k < 50; ++k) {
    c.points.emplace_back(0.1f * k, -2.0f + 0.01f * k, 3.5f);
    c.labels.push_back(k % 3 == 0 ? label::kWing : label::kFuselage);
    if (normals) c.normals.push_back(Eigen::Vector3f(0, k % 2 ? 1.f : -1.f, 0));
  }
  return c;
}

std::string errorOf(const fs::path& f) {
  try {
    readLabelledCloud(f, LabelTable::paper());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(CloudIo, PcdAndPlyRoundTripPointsLabelsAndNormals) {
  for (bool normals : {false, true})
    for (const char* name : {"a.pcd", "a.ply"}) {
      const fs::path f = dir() / name;
      const LabelledCloud c = sample(normals);
      writeLabelledCloud(f, c);
      const LabelledCloud r = readLabelledCloud(f, LabelTable::paper());
      ASSERT_EQ(r.size(), c.size()) << name;
      EXPECT_EQ(r.labels, c.labels) << name;
      for (std::size_t k = 0; k < c.size(); ++k) EXPECT_EQ(r.points[k], c.points[k]) << name << " " << k;
      EXPECT_EQ(r.hasNormals(), normals) << name;
      if (normals) {
        for (std::size_t k = 0; k < c.size(); ++k) EXPECT_EQ(r.normals[k], c.normals[k]) << name;
      }
    }
}

TEST(CloudIo, CloudCompareStylePlyWithFloatScalarLabel) {
  const fs::path f = dir() / "cc.ply";
  std::ofstream(f) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "property float scalar_label\nend_header\n0 0 0 2\n1 0 0 6\n0 1 0 3\n";
  const LabelledCloud r = readLabelledCloud(f, LabelTable::paper());
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r.labels, (std::vector<LabelId>{label::kFuselage, label::kWing, label::kWindow}));
}

TEST(CloudIo, BadCloudsAreClearErrorsNamingTheFile) {
  const fs::path d = dir();
  std::ofstream(d / "unknown.ply") << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                                      "property float z\nproperty uchar label\nend_header\n0 0 0 2\n1 0 0 77\n";
  std::ofstream(d / "nolabel.ply") << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                      "property float z\nend_header\n0 0 0\n";
  std::ofstream(d / "nan.ply") << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                  "property float z\nproperty uchar label\nend_header\nnan 0 0 2\n";
  std::ofstream(d / "liar.pcd") << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\n"
                                   "COUNT 1 1 1 1\nWIDTH 1000\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1000\n"
                                   "DATA binary\n\x01\x02\x03";
  std::ofstream(d / "empty.pcd");
  std::ofstream(d / "cloud.xyz") << "0 0 0\n";
  const std::pair<const char*, const char*> cases[] = {{"unknown.ply", "77"},      {"nolabel.ply", "label"},
                                                       {"nan.ply", "non-finite"},  {"liar.pcd", "liar.pcd"},
                                                       {"empty.pcd", "empty"},     {"cloud.xyz", ".xyz"},
                                                       {"missing.pcd", "missing"}};
  for (const auto& [file, word] : cases) {
    const std::string e = errorOf(d / file);
    EXPECT_NE(e.find((d / file).string()), std::string::npos) << file << ": " << e;
    EXPECT_NE(e.find(word), std::string::npos) << file << ": " << e;
  }
}
