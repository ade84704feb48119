// Densification (paper section 3.2: "interpolate points between the
// vertices"): refine every triangle until no edge is longer than `max_edge`,
// so that every grid cell receives points; the refinement's vertices, each
// with its part's label, become the point cloud. See densify.cpp for why a
// per-triangle lattice and not CGAL's edge splitting.
#pragma once
#include "climbcover/core/cloud.hpp"
#include "climbcover/mesh/labelled_mesh.hpp"

namespace climbcover {

struct DensifyStats {
  std::size_t input_vertices = 0;
  std::size_t output_points = 0;
};

// Every point keeps its part's label. Throws InputError when max_edge is not positive or the
// result would exceed `max_points` (checked from an estimate before refining).
LabelledCloud densify(const LabelledMesh& mesh, double max_edge, std::size_t max_points = 200'000'000,
                      DensifyStats* stats = nullptr);

// Estimated point count for a given max_edge (from the total area and edge
// lengths), for limits and progress messages.
std::size_t estimateDensePoints(const LabelledMesh& mesh, double max_edge);

}  // namespace climbcover
