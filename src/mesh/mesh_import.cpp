// assimp reads the file; parts are kept apart so each keeps its label; each
// part's polygon soup is repaired with CGAL before the parts are joined.
#include "climbcover/mesh/mesh_import.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <system_error>

#include "climbcover/core/error.hpp"
#include "climbcover/io/atomic_dir.hpp"
#include "off_check.hpp"
#include "ply_check.hpp"
#include "soup_repair.hpp"

namespace climbcover {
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

void updateBox(MeshPart& part, const Soup& soup) {
  bool first = true;
  for (const auto& p : soup.points) {
    const Eigen::Vector3d v(p[0], p[1], p[2]);
    part.bbox_min = first ? v : part.bbox_min.cwiseMin(v);
    part.bbox_max = first ? v : part.bbox_max.cwiseMax(v);
    first = false;
  }
}

}  // namespace

LabelledMesh importMesh(const std::filesystem::path& file, const Rules& rules, const ImportSettings& settings,
                        ImportStats* stats) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(name, "no such file");
  if (std::filesystem::is_directory(file, ec)) throw InputError(name, "is a folder, not a mesh file");
  if (std::filesystem::file_size(file, ec) == 0) throw InputError(name, "is empty (0 bytes)");

  {
    // assimp's PLY reader hangs or aborts on truncated files, its OFF reader
    // reads out of bounds on short face lines (ply_check.hpp, off_check.hpp).
    char head[256] = {};
    std::ifstream in(file, std::ios::binary);
    in.read(head, sizeof head);
    const std::string start(head, std::size_t(in.gcount()));
    std::string ext = file.extension().string();
    for (auto& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    if (detail::looksLikePly(start)) detail::checkPly(io::readFile(file), name);
    else if (detail::looksLikeOff(start, ext)) detail::checkOff(io::readFile(file), name);
  }

  Assimp::Importer importer;
  // Lines and points carry no surface: drop them while reading.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_LINE | aiPrimitiveType_POINT);
  // Read without post-processing, then set each mesh's primitive types from
  // its faces before validating and triangulating: some readers (PLY cut
  // inside its faces) report polygons they do not hold, and assimp's
  // triangulation then fails an assertion that aborts the process.
  const aiScene* scene = importer.ReadFile(name, 0);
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
    throw InputError(name, "cannot read mesh" + (why.empty() ? std::string() : ": " + why));
  }
  std::size_t declared = 0;
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) declared += scene->mMeshes[k]->mNumFaces;
  if (declared > settings.max_triangles)
    throw InputError(name, std::to_string(declared) + " triangles, more than --max-triangles " +
                               std::to_string(settings.max_triangles));

  Collector c{scene, name, {}, {}, {}, 0, 0};
  c.visit(scene->mRootNode, aiMatrix4x4());
  if (c.triangles == 0) throw InputError(name, "holds no triangle");

  ImportStats st;
  st.triangles_read = c.triangles;
  st.max_abs_coordinate = c.max_abs;
  LabelledMesh mesh;
  for (std::size_t p = 0; p < c.parts.size(); ++p) {
    MeshPart& part = c.parts[p];
    Soup& soup = c.soups[p];
    const RuleDecision d = rules.classify(part.name, part.material);
    part.dropped = d.drop;
    part.label = d.label;
    part.rule = d.rule;
    if (!part.dropped && settings.repair) {
      const SoupRepairStats r = repairSoup(soup);
      st.duplicate_points_merged += r.points_merged;
      st.degenerate_removed += r.triangles_removed;
    }
    part.triangles = soup.triangles.size();
    updateBox(part, soup);
    if (part.dropped) continue;
    const std::uint32_t base = std::uint32_t(mesh.vertices.size());
    for (const auto& q : soup.points) mesh.vertices.emplace_back(q[0], q[1], q[2]);
    for (const auto& t : soup.triangles) {
      mesh.faces.push_back({base + std::uint32_t(t[0]), base + std::uint32_t(t[1]), base + std::uint32_t(t[2])});
      mesh.face_part.push_back(std::uint32_t(p));
    }
  }
  mesh.parts = std::move(c.parts);
  st.triangles_kept = mesh.faces.size();
  if (stats) *stats = st;
  return mesh;
}

}  // namespace climbcover
