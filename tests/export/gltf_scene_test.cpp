// The binary glTF scene, read by two independent readers: a check of the
// GLB container and its JSON chunk against the glTF 2.0 specification's
// required fields and index ranges, and assimp's glTF 2 importer. The
// scene must not depend on where the aircraft stands in the mesh's
// coordinates (the file is in the cylindrical frame, +Y up).
#include "climbcover/export/gltf_scene.hpp"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "climbcover/export/scene_builder.hpp"
#include "export_fixture.hpp"

namespace climbcover {
namespace {
using namespace climbcover::testing;
using nlohmann::json;

struct Glb {
  json gltf;
  std::size_t bin_length = 0;
};

std::uint32_t word(const std::string& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

// The container (glTF 2.0, section 4.4): a 12-byte header, a JSON chunk and
// a BIN chunk, each 4-byte aligned, the lengths adding up to the file's.
Glb parseGlb(const std::string& b) {
  Glb g;
  EXPECT_GE(b.size(), 28u);
  EXPECT_EQ(word(b, 0), 0x46546C67u);  // "glTF"
  EXPECT_EQ(word(b, 4), 2u);
  EXPECT_EQ(word(b, 8), b.size());
  const std::uint32_t json_length = word(b, 12);
  EXPECT_EQ(word(b, 16), 0x4E4F534Au);  // "JSON"
  EXPECT_EQ(json_length % 4, 0u);
  g.gltf = json::parse(b.substr(20, json_length));
  const std::size_t bin = 20 + json_length;
  EXPECT_EQ(word(b, bin + 4), 0x004E4942u);  // "BIN\0"
  g.bin_length = word(b, bin);
  EXPECT_EQ(g.bin_length % 4, 0u);
  EXPECT_EQ(bin + 8 + g.bin_length, b.size());
  return g;
}

std::size_t components(const std::string& type) {
  return type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 0;
}
std::size_t componentBytes(int t) { return t == 5120 || t == 5121 ? 1 : t == 5122 || t == 5123 ? 2 : t == 5125 || t == 5126 ? 4 : 0; }

// The required fields and index ranges of the specification's schema.
void checkRequiredFields(const Glb& g) {
  const json& j = g.gltf;
  ASSERT_EQ(j.at("asset").at("version"), "2.0");
  ASSERT_EQ(j.at("buffers").size(), 1u);
  const std::size_t buffer_length = j["buffers"][0].at("byteLength");
  EXPECT_FALSE(j["buffers"][0].contains("uri"));  // the GLB's BIN chunk
  EXPECT_LE(buffer_length, g.bin_length);
  EXPECT_GT(buffer_length + 4, g.bin_length);
  for (const json& v : j.at("bufferViews")) {
    EXPECT_EQ(v.at("buffer"), 0);
    EXPECT_LE(v.value("byteOffset", 0u) + v.at("byteLength").get<std::size_t>(), buffer_length);
  }
  for (const json& a : j.at("accessors")) {
    const std::size_t n = a.at("count"), size = components(a.at("type")) * componentBytes(a.at("componentType"));
    ASSERT_GT(size, 0u) << a.dump();
    EXPECT_GE(n, 1u);
    const json& view = j["bufferViews"].at(a.at("bufferView").get<std::size_t>());
    EXPECT_LE(a.value("byteOffset", 0u) + n * size, view.at("byteLength").get<std::size_t>());
    EXPECT_EQ((view.value("byteOffset", 0u) + a.value("byteOffset", 0u)) % componentBytes(a["componentType"]), 0u);
  }
  for (const json& m : j.at("meshes")) {
    ASSERT_FALSE(m.at("primitives").empty());
    for (const json& p : m["primitives"]) {
      ASSERT_FALSE(p.at("attributes").empty());
      const json& pos = j["accessors"].at(p["attributes"].at("POSITION").get<std::size_t>());
      EXPECT_EQ(pos.at("min").size(), 3u);  // required for POSITION
      EXPECT_EQ(pos.at("max").size(), 3u);
      if (p.contains("indices")) {
      EXPECT_LT(p["indices"].get<std::size_t>(), j["accessors"].size());
    }
      if (p.contains("material")) {
      EXPECT_LT(p["material"].get<std::size_t>(), j.at("materials").size());
    }
    }
  }
  for (const json& n : j.at("nodes")) {
    if (n.contains("mesh")) {
      EXPECT_LT(n["mesh"].get<std::size_t>(), j["meshes"].size());
    }
    for (const json& c : n.value("children", json::array())) EXPECT_LT(c.get<std::size_t>(), j["nodes"].size());
  }
  for (const json& s : j.at("scenes"))
    for (const json& n : s.at("nodes")) EXPECT_LT(n.get<std::size_t>(), j["nodes"].size());
  EXPECT_LT(j.at("scene").get<std::size_t>(), j["scenes"].size());
  for (const json& m : j.at("materials")) EXPECT_EQ(m.at("pbrMetallicRoughness").at("baseColorFactor").size(), 4u);
}

std::string exportGlb(const GridAssets& a, const io::SceneInputs& in = {}) {
  return io::gltfBinary(io::buildScene(a, exportPlan(a), in), "climbcover test");
}

TEST(GltfScene, ContainerAndJsonChunkHoldTheSpecificationsRequiredFields) {
  const GridAssets a = exportAssets();
  io::SceneInputs in;
  in.unscanned = {{0.2, a.geometry.theta(5), a.geometry.axial(5), {5, 5}}};
  const std::string glb = exportGlb(a, in);
  const Glb g = parseGlb(glb);
  checkRequiredFields(g);
  std::vector<std::string> nodes;
  for (const json& n : g.gltf["nodes"]) nodes.push_back(n.at("name"));
  for (const char* want : {"skin", "unscanned", "path-inspect", "path-connect", "start", "end", "climbcover"})
    EXPECT_NE(std::find(nodes.begin(), nodes.end(), want), nodes.end()) << want;
  EXPECT_EQ(exportGlb(a, in), glb);  // deterministic bytes
}

struct AssimpCounts {
  std::size_t triangles = 0, lines = 0, skin_triangles = 0;
  std::vector<aiVector3D> skin_vertices;
};

AssimpCounts readWithAssimp(const std::string& glb) {
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFileFromMemory(glb.data(), glb.size(), 0, "glb");
  AssimpCounts c;
  EXPECT_NE(s, nullptr) << importer.GetErrorString();
  if (!s) return c;
  for (unsigned m = 0; m < s->mNumMeshes; ++m) {
    const aiMesh* mesh = s->mMeshes[m];
    const bool skin = std::string(mesh->mName.C_Str()).rfind("skin", 0) == 0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      c.triangles += mesh->mFaces[f].mNumIndices == 3;
      c.lines += mesh->mFaces[f].mNumIndices == 2;
      c.skin_triangles += skin && mesh->mFaces[f].mNumIndices == 3;
    }
    if (skin) c.skin_vertices.insert(c.skin_vertices.end(), mesh->mVertices, mesh->mVertices + mesh->mNumVertices);
  }
  return c;
}

TEST(GltfScene, AssimpReadsTheSkinTheMarkersAndOneLinePerStep) {
  const GridAssets a = exportAssets();
  const Plan p = exportPlan(a);
  const io::Scene scene = io::buildScene(a, p);
  const AssimpCounts c = readWithAssimp(io::gltfBinary(scene, "climbcover test"));
  EXPECT_EQ(c.skin_triangles, scene.skin.triangles.size());
  EXPECT_EQ(c.triangles, scene.skin.triangles.size() + 2 * 12 * 20 * 2);  // and two 12 x 20 spheres
  EXPECT_EQ(c.lines, p.waypoints.size() - 1);
}

// +Y up, metres, in the cylindrical frame: the same aircraft standing
// elsewhere and turned (axis along x, up along z) gives the same scene.
TEST(GltfScene, SceneIsInTheCylindricalFrameWhateverTheMeshsCoordinates) {
  const GridAssets a = exportAssets();
  GridAssets b = a;
  const Eigen::Vector3d o(10, -4, 7), axis(1, 0, 0), up(0, 0, 1);
  b.frame = CylFrame(o, axis, up);
  const Eigen::Matrix3d ra = (Eigen::Matrix3d() << a.frame.ex(), a.frame.ey(), a.frame.ez()).finished();
  const Eigen::Matrix3d rb = (Eigen::Matrix3d() << b.frame.ex(), b.frame.ey(), b.frame.ez()).finished();
  for (std::size_t k = 0; k < a.geometry.cells(); ++k) {
    const Eigen::Vector3d n = rb * ra.transpose() * Eigen::Vector3d(a.normal[3 * k], a.normal[3 * k + 1], a.normal[3 * k + 2]);
    for (int c = 0; c < 3; ++c) b.normal[3 * k + std::size_t(c)] = float(n[c]);
  }
  const AssimpCounts ca = readWithAssimp(exportGlb(a)), cb = readWithAssimp(exportGlb(b));
  ASSERT_EQ(ca.skin_vertices.size(), cb.skin_vertices.size());
  ASSERT_FALSE(ca.skin_vertices.empty());
  float worst = 0;
  for (std::size_t k = 0; k < ca.skin_vertices.size(); ++k)
    worst = std::max(worst, (ca.skin_vertices[k] - cb.skin_vertices[k]).Length());
  EXPECT_LT(worst, 1e-4f);
  // Up is +Y: the top of the fuselage (theta = +90 deg) has the largest y,
  // 2.5 m above the axis, and the axis runs along z.
  float top = -1e9f, bottom = 1e9f;
  for (const aiVector3D& v : ca.skin_vertices) {
    top = std::max(top, v.y);
    bottom = std::min(bottom, v.y);
  }
  EXPECT_NEAR(top, 2.5f, 1e-3f);
  EXPECT_NEAR(bottom, -2.5f, 1e-3f);
}

}  // namespace
}  // namespace climbcover
