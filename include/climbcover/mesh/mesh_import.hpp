// Mesh import through assimp (every format it reads: OBJ, PLY, STL, glTF/GLB,
// FBX, AC3D, ...), with node transforms applied, part names kept, labels from
// rules, and CGAL polygon-soup repair (duplicated vertices, degenerate and
// duplicated triangles) so that real exports load instead of failing.
#pragma once
#include <filesystem>

#include "climbcover/mesh/labelled_mesh.hpp"
#include "climbcover/mesh/rules.hpp"

namespace climbcover {

struct ImportSettings {
  std::size_t max_triangles = 20'000'000;  // checked before anything large is allocated
  bool repair = true;
};

struct ImportStats {
  std::size_t triangles_read = 0;       // as in the file, every part
  std::size_t triangles_kept = 0;       // after dropping and repair
  std::size_t duplicate_points_merged = 0;
  std::size_t degenerate_removed = 0;   // degenerate and duplicated triangles
  double max_abs_coordinate = 0;        // largest |x|, |y| or |z| read, before repair
};

// Throws InputError naming `file` when it cannot be read, holds no triangle,
// has non-finite coordinates or more triangles than allowed.
LabelledMesh importMesh(const std::filesystem::path& file, const Rules& rules, const ImportSettings& settings = {},
                        ImportStats* stats = nullptr);

}  // namespace climbcover
