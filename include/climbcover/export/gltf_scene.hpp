// The export Scene as a binary glTF 2.0 file (.glb), for Blender, f3d,
// three.js viewers and anything else that reads the standard.
//
// Frame: glTF wants metres and +Y up. The vertices are written in the
// assets' cylindrical frame (grid.json's "frame"), x = ex, y = ey (the
// aircraft's up), z = ez (the axis, nose to tail), origin at frame.origin:
//   p_gltf = [ex ey ez]^T (p_mesh - origin).
// asset.extras.climbcover records origin, ex, ey and ez, so the mesh's
// coordinates (path.csv, poses.csv, the bag) are p_mesh = origin + [ex ey ez] p_gltf.
//
// Contents, one node each under a root node "climbcover": "skin" (one
// primitive per label, in its colour), "unscanned" (when a coverage result
// gives patches, in red), "path-<kind>" (one LINE_STRIP primitive per pass,
// in the kind's colour), "start" and "end" (spheres of the sensor's width).
// Written with tinygltf; the same Scene gives the same bytes.
#pragma once
#include <string>

#include "climbcover/export/scene.hpp"

namespace climbcover::io {

std::string gltfBinary(const Scene& scene, const std::string& generator);

}  // namespace climbcover::io
