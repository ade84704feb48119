// The exact surface mode (`prepare --surface exact`): instead of the paper's
// largest-radius point per cell, cast a ray from the axis through each cell
// centre and record every hit on the (label-filtered) mesh, with the hit
// face's label and normal. The hits are samples for reduceSurface, so the
// footprint rules are the same as in the paper's mode; the outermost skin hit
// gives R exactly at the cell centre, on the mesh.
#pragma once
#include "climbcover/core/grid.hpp"
#include "climbcover/grid/samples.hpp"
#include "climbcover/mesh/labelled_mesh.hpp"

namespace climbcover {

// One ray per cell (CGAL AABB tree over the mesh's triangles). Normals are the
// hit faces' unit normals, turned outward (away from the axis).
PackedSamples castCellRays(const LabelledMesh& mesh, const CylFrame& frame, const GridGeometry& geometry);

}  // namespace climbcover
