// A labelled point cloud (the paper's P_cart with labels l_i), in the mesh's
// coordinates. It is what `densify` produces from a mesh and what a person
// labels by hand in CloudCompare; `prepare` unfolds it into a grid.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "climbcover/core/labels.hpp"

namespace climbcover {

struct LabelledCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<LabelId> labels;          // one per point
  std::vector<Eigen::Vector3f> normals; // empty, or one unit normal per point

  std::size_t size() const { return points.size(); }
  bool hasNormals() const { return !normals.empty() && normals.size() == points.size(); }
};

}  // namespace climbcover
