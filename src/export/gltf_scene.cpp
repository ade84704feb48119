#include "climbcover/export/gltf_scene.hpp"

#include <tiny_gltf.h>

#include <cmath>
#include <algorithm>
#include <cstring>
#include <tuple>
#include <sstream>
#include <stdexcept>

namespace climbcover::io {
namespace {

// The scene's frame to glTF's: rows ex, ey, ez.
struct ToGltf {
  Eigen::Matrix3d r;
  Eigen::Vector3d o;
  explicit ToGltf(const CylindricalAxes& a) : o(a.origin) { r << a.ex.transpose(), a.ey.transpose(), a.ez.transpose(); }
  Eigen::Vector3f point(const Eigen::Vector3d& p) const { return (r * (p - o)).cast<float>(); }
  Eigen::Vector3f direction(const Eigen::Vector3d& d) const { return (r * d).normalized().cast<float>(); }
};

// Builds the one buffer and its views and accessors.
class Builder {
 public:
  explicit Builder(tinygltf::Model& m) : m_(m) { m_.buffers.emplace_back(); }

  int vec3(const std::vector<Eigen::Vector3f>& v, bool with_bounds) {
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(0), hi = lo;
    if (!v.empty()) lo = hi = v.front();
    for (const auto& p : v) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const int a = accessor(view(v.data(), v.size() * sizeof(Eigen::Vector3f), TINYGLTF_TARGET_ARRAY_BUFFER),
                           TINYGLTF_COMPONENT_TYPE_FLOAT, v.size(), TINYGLTF_TYPE_VEC3);
    if (with_bounds) {  // required for POSITION
      m_.accessors[std::size_t(a)].minValues = {lo.x(), lo.y(), lo.z()};
      m_.accessors[std::size_t(a)].maxValues = {hi.x(), hi.y(), hi.z()};
    }
    return a;
  }
  int indices(const std::vector<std::uint32_t>& v) {
    return accessor(view(v.data(), v.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, v.size(), TINYGLTF_TYPE_SCALAR);
  }
  int material(const std::string& name, const SceneColour& c, bool double_sided, bool glow) {
    tinygltf::Material mat;
    mat.name = name;
    std::vector<double> linear;
    for (std::uint8_t v : c) {
      const double s = v / 255.0;  // sRGB to the linear factor glTF expects
      linear.push_back(s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
    }
    mat.pbrMetallicRoughness.baseColorFactor = {linear[0], linear[1], linear[2], 1.0};
    mat.pbrMetallicRoughness.metallicFactor = 0.0;
    mat.pbrMetallicRoughness.roughnessFactor = 1.0;
    if (glow) mat.emissiveFactor = linear;  // lines have no normals: light them by themselves
    mat.doubleSided = double_sided;
    m_.materials.push_back(std::move(mat));
    return int(m_.materials.size()) - 1;
  }
  void finish() { m_.buffers[0].data = data_; }

 private:
  int view(const void* p, std::size_t bytes, int target) {
    while (data_.size() % 4) data_.push_back(0);  // every accessor 4-byte aligned
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = data_.size();
    v.byteLength = bytes;
    v.target = target;
    const auto* b = static_cast<const unsigned char*>(p);
    data_.insert(data_.end(), b, b + bytes);
    m_.bufferViews.push_back(v);
    return int(m_.bufferViews.size()) - 1;
  }
  int accessor(int view, int component, std::size_t count, int type) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = component;
    a.count = count;
    a.type = type;
    m_.accessors.push_back(a);
    return int(m_.accessors.size()) - 1;
  }
  tinygltf::Model& m_;
  std::vector<unsigned char> data_;
};

int addNode(tinygltf::Model& m, const std::string& name, int mesh) {
  tinygltf::Node n;
  n.name = name;
  n.mesh = mesh;
  m.nodes.push_back(n);
  return int(m.nodes.size()) - 1;
}

// One mesh, one primitive per part that has triangles.
int addMesh(tinygltf::Model& m, Builder& b, const SceneMesh& s, const ToGltf& t, const std::string& name, bool glow) {
  std::vector<Eigen::Vector3f> pos, nor;
  for (const auto& p : s.vertices) pos.push_back(t.point(p));
  for (const auto& n : s.normals) nor.push_back(t.direction(n));
  const int pa = b.vec3(pos, true), na = b.vec3(nor, false);
  tinygltf::Mesh mesh;
  mesh.name = name;
  for (std::size_t part = 0; part < s.parts.size(); ++part) {
    std::vector<std::uint32_t> idx;
    for (std::size_t k = 0; k < s.triangles.size(); ++k)
      if (s.triangle_part[k] == part) idx.insert(idx.end(), s.triangles[k].begin(), s.triangles[k].end());
    if (idx.empty()) continue;
    tinygltf::Primitive prim;
    prim.attributes = {{"POSITION", pa}, {"NORMAL", na}};
    prim.indices = b.indices(idx);
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = b.material(s.parts[part].name, s.parts[part].colour, true, glow);
    mesh.primitives.push_back(prim);
  }
  m.meshes.push_back(mesh);
  return int(m.meshes.size()) - 1;
}

// A unit UV sphere (radius 1); the nodes scale it.
SceneMesh unitSphere() {
  SceneMesh s;
  const int rings = 12, sectors = 20;
  for (int r = 0; r <= rings; ++r)
    for (int k = 0; k <= sectors; ++k) {
      const double phi = M_PI * r / rings, lam = 2 * M_PI * k / sectors;
      const Eigen::Vector3d p(std::sin(phi) * std::cos(lam), std::cos(phi), std::sin(phi) * std::sin(lam));
      s.vertices.push_back(p);
      s.normals.push_back(p);
    }
  const auto at = [&](int r, int k) { return std::uint32_t(r * (sectors + 1) + k); };
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < sectors; ++k) {
      s.triangles.push_back({at(r, k), at(r, k + 1), at(r + 1, k)});
      s.triangles.push_back({at(r, k + 1), at(r + 1, k + 1), at(r + 1, k)});
      s.triangle_part.insert(s.triangle_part.end(), 2, 0);
    }
  return s;
}

tinygltf::Value vectorValue(const Eigen::Vector3d& v) {
  return tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(v.x()), tinygltf::Value(v.y()), tinygltf::Value(v.z())});
}

}  // namespace

std::string gltfBinary(const Scene& scene, const std::string& generator) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = generator;
  tinygltf::Value::Object frame;
  frame["note"] = tinygltf::Value(std::string(
      "metres; x = ex, y = ey (up), z = ez (axis, nose to tail) of grid.json's frame; p_mesh = origin + [ex ey ez] p"));
  frame["origin"] = vectorValue(scene.axes.origin);
  frame["ex"] = vectorValue(scene.axes.ex);
  frame["ey"] = vectorValue(scene.axes.ey);
  frame["ez"] = vectorValue(scene.axes.ez);
  m.asset.extras = tinygltf::Value(tinygltf::Value::Object{{"climbcover", tinygltf::Value(frame)}});

  Builder b(m);
  const ToGltf t(scene.axes);
  tinygltf::Node root;
  root.name = "climbcover";
  if (!scene.skin.triangles.empty()) root.children.push_back(addNode(m, "skin", addMesh(m, b, scene.skin, t, "skin", false)));
  if (!scene.unscanned.triangles.empty())
    root.children.push_back(addNode(m, "unscanned", addMesh(m, b, scene.unscanned, t, "unscanned", true)));

  // The passes, one mesh per kind in order of first appearance.
  std::vector<std::string> kinds;
  for (const ScenePolyline& p : scene.passes)
    if (std::find(kinds.begin(), kinds.end(), p.kind) == kinds.end()) kinds.push_back(p.kind);
  for (const std::string& kind : kinds) {
    tinygltf::Mesh mesh;
    mesh.name = "path-" + kind;
    int mat = -1;
    for (const ScenePolyline& p : scene.passes) {
      if (p.kind != kind) continue;
      if (mat < 0) mat = b.material(kind, p.colour, false, true);
      std::vector<Eigen::Vector3f> pts;
      for (const auto& q : p.points) pts.push_back(t.point(q));
      tinygltf::Primitive prim;
      prim.attributes = {{"POSITION", b.vec3(pts, true)}};
      prim.mode = TINYGLTF_MODE_LINE_STRIP;
      prim.material = mat;
      mesh.primitives.push_back(prim);
    }
    m.meshes.push_back(mesh);
    root.children.push_back(addNode(m, mesh.name, int(m.meshes.size()) - 1));
  }

  if (!scene.path.empty()) {
    const SceneMesh sphere = unitSphere();
    for (const auto& [name, where, colour] :
         {std::tuple{"start", scene.start, kStartColour}, std::tuple{"end", scene.end, kEndColour}}) {
      SceneMesh s = sphere;
      s.parts = {{name, colour}};
      // The sphere is built in glTF's frame already: identity axes.
      const int mesh = addMesh(m, b, s, ToGltf(CylindricalAxes{}), name, true);
      const int node = addNode(m, name, mesh);
      const Eigen::Vector3f c = t.point(where);
      m.nodes[std::size_t(node)].translation = {c.x(), c.y(), c.z()};
      const double r = scene.marker_diameter / 2;
      m.nodes[std::size_t(node)].scale = {r, r, r};
      root.children.push_back(node);
    }
  }
  m.nodes.push_back(root);
  tinygltf::Scene sc;
  sc.name = "climbcover";
  sc.nodes = {int(m.nodes.size()) - 1};
  m.scenes.push_back(sc);
  m.defaultScene = 0;
  b.finish();

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&m, out, false, true)) throw std::runtime_error("glTF encoding failed");
  return out.str();
}

}  // namespace climbcover::io
