// Builds the export Scene (scene.hpp) from a plan and its assets. The skin
// is the grid itself: one quad per cell with a surface, its corners at the
// mean radius of the cells around them (closed across the seam), so each
// cell keeps its own label's colour exactly as in labels.png, with no
// mesh file or point cloud to read again.
#pragma once
#include <vector>

#include "climbcover/core/grid.hpp"
#include "climbcover/export/coverage_json.hpp"
#include "climbcover/export/scene.hpp"
#include "climbcover/plan/planner.hpp"

namespace climbcover::io {

struct SceneInputs {
  std::vector<TimedPose> track;        // track.csv's poses, when present
  std::vector<UnscannedPatchMark> unscanned;  // the coverage result's patches, when present
};

// An unscanned patch is drawn as a disc of its area, centred on its centroid
// on the skin (the radius of its cell), in the tangent plane there: the
// coverage result gives where and how much, not the outline.
Scene buildScene(const GridAssets& assets, const Plan& plan, const SceneInputs& inputs = {});

// The quads of `cells` (two triangles each, outward), as one mesh with the
// parts `cell_part` gives, lifted `lift` metres along the normals.
SceneMesh cellMesh(const GridAssets& assets, const std::vector<CellIndex>& cells,
                   const std::vector<std::uint16_t>& cell_part, std::vector<ScenePart> parts, double lift);

}  // namespace climbcover::io
