// The skin from the mesh `prepare` read (issue 12): the mesh's own triangles
// sampled uniformly by area, so that what is measured is the aircraft's
// surface, not the grid's picture of it.
//
// Which triangles are traversable skin: a sample counts when the (theta, z)
// cell it lies in has a traversable label and its radius lies within
// `radius_tol` of the grid's skin there (R interpolated as in
// skin_samples.hpp). So the cabin floor, the inner side of a double-walled
// part, an engine's casing above the skin or a landing gear below it do not
// count, and the labels stay the grid's (labels.png edited by hand
// included). A triangle is cut into n^2 similar triangles, n = ceil(longest
// edge / spacing), each with one sample at a hashed random place in it.
#pragma once
#include "climbcover/coverage/skin_samples.hpp"
#include "climbcover/mesh/labelled_mesh.hpp"  // the plain struct only

namespace climbcover::coverage {

struct MeshSkinSettings {
  SkinSamplingSettings sampling;
  double radius_tol = 0.05;  // m (--radius-tol)
};

struct MeshSkinStats {
  double mesh_area_m2 = 0;      // every triangle
  double rejected_label_m2 = 0; // in a cell that is not traversable skin (or outside the grid)
  double rejected_radius_m2 = 0;  // in a skin cell but off the skin's radius
};

// The lattice of SkinSamples is the grid's (as skinFromGrid makes it), so
// that unscanned patches are found the same way.
SkinSamples skinFromMesh(const LabelledMesh& mesh, const GridAssets& assets, const MeshSkinSettings& settings,
                         MeshSkinStats* stats = nullptr);

}  // namespace climbcover::coverage
