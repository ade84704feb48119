// The exact surface mode (`prepare --surface exact`): instead of the paper's
// largest-radius point per cell, cast a ray from the axis through each cell
// centre and record every hit on the (label-filtered) mesh, with the hit
// face's label and normal. The hits are samples for reduceSurface; the
// outermost skin hit gives R exactly at the cell centre, on the mesh.
//
// Footprints of attached parts need more than the centre: a wing's surfaces
// near its root run almost along the rays, which meet them within attach_tol
// of the skin only here and there, leaving a dashed outline that
// fillEnclosed cannot close. So each cell also gets area samples, the mesh
// refined (densify) so that every cell receives points, flagged
// footprint_only: the same footprint rule as the paper's mode, on the
// part's whole surface, while R, L and N of the skin stay the ray's.
#pragma once
#include "climbcover/core/grid.hpp"
#include "climbcover/grid/samples.hpp"
#include "climbcover/mesh/labelled_mesh.hpp"

namespace climbcover {

// One ray per cell (CGAL AABB tree over the mesh's triangles), its hits
// sorted by radius, then the cell's area samples. Normals are the faces'
// unit normals, turned outward (away from the axis).
PackedSamples castCellRays(const LabelledMesh& mesh, const CylFrame& frame, const GridGeometry& geometry);

}  // namespace climbcover
