// A triangle mesh whose faces know which part of the aircraft they belong to.
//
// This is the plain data handed between stages. CGAL's Surface_mesh is built
// from it inside the .cpp files that repair, densify or ray-cast (see
// src/mesh/cgal_mesh.hpp), so that no public header pulls in CGAL.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "climbcover/core/labels.hpp"

namespace climbcover {

struct MeshPart {
  std::string name;      // node name, else mesh name (what the rules match)
  std::string material;  // material name, may be empty
  LabelId label = label::kEmpty;
  bool dropped = false;  // a rule dropped it: its faces are not in the mesh
  std::string rule;      // the rule that decided (for `inspect`)
  std::size_t triangles = 0;  // after repair (dropped parts: as read)
  Eigen::Vector3d bbox_min{0, 0, 0}, bbox_max{0, 0, 0};
};

struct LabelledMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> faces;
  std::vector<std::uint32_t> face_part;  // index into parts, one per face
  std::vector<MeshPart> parts;           // every part read, dropped ones too

  LabelId faceLabel(std::size_t f) const { return parts[face_part[f]].label; }
};

}  // namespace climbcover
