#include "climbcover/mesh/mesh_import.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "climbcover/core/error.hpp"

using namespace climbcover;
namespace fs = std::filesystem;

namespace {
fs::path tempFile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("climbcover_mesh_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// Two groups; the fuselage quad is a soup with duplicated vertices, one
// degenerate and one duplicated triangle.
const char* kObj = R"(o fuselage_barrel
v 0 0 0
v 10 0 0
v 10 1 0
v 0 1 0
v 10 0 0
v 10 1 0
f 1 2 3
f 1 5 6
f 1 3 4
f 1 2 2
g wing_left
v 0 0 1
v 1 0 1
v 1 1 1
f 7 8 9
g nose_gear
v 0 0 2
v 1 0 2
v 1 1 2
f 10 11 12
)";
}  // namespace

TEST(MeshImport, PartsLabelsAndRepair) {
  const fs::path f = tempFile("a.obj", kObj);
  ImportStats st;
  const LabelledMesh m = importMesh(f, Rules::builtin(), {}, &st);
  ASSERT_EQ(m.parts.size(), 3u);
  EXPECT_EQ(m.parts[0].name, "fuselage_barrel");
  EXPECT_EQ(m.parts[0].label, label::kFuselage);
  EXPECT_EQ(m.parts[0].triangles, 2u);  // the duplicated and the degenerate triangle are gone
  EXPECT_EQ(m.parts[1].label, label::kWing);
  EXPECT_TRUE(m.parts[2].dropped);
  EXPECT_EQ(m.faces.size(), 3u);  // dropped part's faces are not in the mesh
  EXPECT_EQ(m.face_part.size(), m.faces.size());
  EXPECT_EQ(st.triangles_kept, 3u);
  EXPECT_GE(st.degenerate_removed, 1u);
  for (const auto& tri : m.faces)
    for (auto v : tri) EXPECT_LT(v, m.vertices.size());
  // Duplicated vertices of the fuselage were merged: 4 distinct corners.
  EXPECT_EQ(m.vertices.size(), 4u + 3u);
  EXPECT_NEAR(m.parts[0].bbox_max.x(), 10.0, 1e-12);
}

TEST(MeshImport, NodeTransformsAreApplied) {
  // glTF with a node translation of (5, 0, 0) around one triangle.
  const std::string gltf = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
"nodes":[{"name":"fuselage_part","mesh":0,"translation":[5,0,0]}],
"meshes":[{"name":"m","primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
"buffers":[{"byteLength":42,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIA"}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})";
  const fs::path f = tempFile("t.gltf", gltf);
  const LabelledMesh m = importMesh(f, Rules::builtin());
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_EQ(m.parts[0].name, "fuselage_part");
  double min_x = 1e9;
  for (const auto& v : m.vertices) min_x = std::min(min_x, v.x());
  EXPECT_NEAR(min_x, 5.0, 1e-6);
}

TEST(MeshImport, BadFilesAreInputErrorsNamingTheFile) {
  const fs::path cases[] = {
      tempFile("empty.obj", ""),
      tempFile("garbage.stl", "this is not an stl file at all"),
      tempFile("garbage.ply", "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n"),
      tempFile("nan.obj", "o fuselage\nv nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
      tempFile("lines.obj", "o fuselage\nv 0 0 0\nv 1 0 0\nl 1 2\n"),
      fs::temp_directory_path() / "climbcover_definitely_missing.obj",
  };
  for (const auto& f : cases) {
    try {
      importMesh(f, Rules::builtin());
      ADD_FAILURE() << f << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
    }
  }
}

TEST(MeshImport, TooManyTrianglesIsRefused) {
  const fs::path f = tempFile("b.obj", kObj);
  ImportSettings s;
  s.max_triangles = 2;
  EXPECT_THROW(importMesh(f, Rules::builtin(), s), InputError);
}
