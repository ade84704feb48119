// assimp reads the file; parts are kept apart (by node or mesh name and
// material) so that each keeps its own label later.
#include "assimp_read.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "climbcover/core/error.hpp"

namespace climbcover::detail {
namespace {

struct PartKey {
  std::string name, material;
  bool operator<(const PartKey& o) const { return std::tie(name, material) < std::tie(o.name, o.material); }
};

struct Collector {
  const aiScene* scene;
  const std::string& file;
  std::map<PartKey, std::size_t> index;  // part key -> parts[] position, in order of first appearance
  std::vector<MeshPart> parts;
  std::vector<Soup> soups;
  std::size_t triangles = 0;
  double max_abs = 0;

  std::size_t partFor(const std::string& name, const std::string& material) {
    auto [it, fresh] = index.try_emplace(PartKey{name, material}, parts.size());
    if (fresh) {
      MeshPart p;
      p.name = name;
      p.material = material;
      parts.push_back(p);
      soups.emplace_back();
    }
    return it->second;
  }

  void visit(const aiNode* node, const aiMatrix4x4& parent) {
    const aiMatrix4x4 m = parent * node->mTransformation;
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
      std::string name = node->mName.length > 0 ? node->mName.C_Str() : "";
      if (name.empty() || name == "<OBJRoot>") name = mesh->mName.C_Str();
      if (name.empty()) name = "mesh" + std::to_string(node->mMeshes[k]);
      std::string material;
      if (mesh->mMaterialIndex < scene->mNumMaterials) {
        aiString s;
        if (scene->mMaterials[mesh->mMaterialIndex]->Get(AI_MATKEY_NAME, s) == AI_SUCCESS) material = s.C_Str();
        if (material == AI_DEFAULT_MATERIAL_NAME) material.clear();
      }
      Soup& soup = soups[partFor(name, material)];
      const std::size_t base = soup.points.size();
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        const aiVector3D p = m * mesh->mVertices[v];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
          throw InputError(file, "part '" + name + "' has a vertex with a non-finite coordinate");
        max_abs = std::max({max_abs, std::abs(double(p.x)), std::abs(double(p.y)), std::abs(double(p.z))});
        soup.points.push_back({double(p.x), double(p.y), double(p.z)});
      }
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines carry no surface
        std::array<std::size_t, 3> tri{};
        for (int c = 0; c < 3; ++c) {
          if (face.mIndices[c] >= mesh->mNumVertices) throw InputError(file, "part '" + name + "' has a face index out of range");
          tri[c] = base + face.mIndices[c];
        }
        soup.triangles.push_back(tri);
        ++triangles;
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], m);
  }
};

}  // namespace

RawScene readWithAssimp(const std::string& file, std::size_t max_triangles) {
  Assimp::Importer importer;
  // Lines and points carry no surface: drop them while reading.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_LINE | aiPrimitiveType_POINT);
  // Read without post-processing, then set each mesh's primitive types from
  // its faces before validating and triangulating: some readers (PLY cut
  // inside its faces) report polygons they do not hold, and assimp's
  // triangulation then fails an assertion that aborts the process.
  const aiScene* scene = importer.ReadFile(file, 0);
  if (scene && scene->mMeshes) {
    for (unsigned k = 0; k < scene->mNumMeshes; ++k) {
      aiMesh* mesh = scene->mMeshes[k];
      if (!mesh || !mesh->mFaces) continue;  // left to validation
      unsigned types = 0;
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const unsigned n = mesh->mFaces[f].mNumIndices;
        types |= n == 1 ? aiPrimitiveType_POINT : n == 2 ? aiPrimitiveType_LINE
                : n == 3 ? aiPrimitiveType_TRIANGLE : aiPrimitiveType_POLYGON;
      }
      mesh->mPrimitiveTypes = types;
    }
  }
  if (scene) scene = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure);
  if (scene) scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    std::string why = importer.GetErrorString();
    throw InputError(file, "cannot read mesh" + (why.empty() ? std::string() : ": " + why));
  }
  std::size_t declared = 0;
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) declared += scene->mMeshes[k]->mNumFaces;
  if (declared > max_triangles)
    throw InputError(file, std::to_string(declared) + " triangles, more than --max-triangles " +
                               std::to_string(max_triangles));

  Collector c{scene, file, {}, {}, {}, 0, 0};
  c.visit(scene->mRootNode, aiMatrix4x4());
  if (c.triangles == 0) throw InputError(file, "holds no triangle");

  return RawScene{std::move(c.parts), std::move(c.soups), c.triangles, c.max_abs};
}

}  // namespace climbcover::detail
