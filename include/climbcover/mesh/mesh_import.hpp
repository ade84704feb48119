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
  // assimp runs in a child process, so that a file that crashes one of its
  // readers is refused (exit 2) instead of killing the command, and one that
  // makes it loop is refused after read_timeout_s. The fuzzer turns this off
  // to see inside assimp.
  bool isolate = true;
  // 0: 10 s plus 1 s per MB of file, many times what assimp needs on any
  // format here (a 1 MB OBJ reads in 0.1 s).
  double read_timeout_s = 0;
  // The format checks that refuse, with the line at fault, files known to
  // crash or hang assimp (PLY, OFF). Off only in the test that shows the
  // child process catches what they would.
  bool precheck = true;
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
