// Densification (paper section 3.2: "interpolate points between the
// vertices"): split mesh edges until none is longer than `max_edge`, so that
// every grid cell receives points; the refined mesh's vertices, each with its
// part's label, become the point cloud.
#pragma once
#include "climbcover/core/cloud.hpp"
#include "climbcover/mesh/labelled_mesh.hpp"

namespace climbcover {

struct DensifyStats {
  std::size_t input_vertices = 0;
  std::size_t output_points = 0;
  std::size_t non_manifold_fixed = 0;  // vertices duplicated to make parts manifold
};

// Each part is refined as its own CGAL Surface_mesh, so every point keeps
// its part's label. Throws InputError when max_edge is not positive or the
// result would exceed `max_points` (checked from an estimate before refining).
LabelledCloud densify(const LabelledMesh& mesh, double max_edge, std::size_t max_points = 200'000'000,
                      DensifyStats* stats = nullptr);

// Estimated point count for a given max_edge (from the total area and edge
// lengths), for limits and progress messages.
std::size_t estimateDensePoints(const LabelledMesh& mesh, double max_edge);

}  // namespace climbcover
