// Fuzz harness: a mesh file -> importMesh (harness.hpp). importMesh reads
// from a path (assimp picks the importer by extension and content), so the
// input is written to a file in a private temporary folder first.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "climbcover/core/error.hpp"
#include "climbcover/mesh/mesh_import.hpp"
#include "harness.hpp"

namespace fs = std::filesystem;

namespace climbcover::fuzz {
namespace {

const fs::path& scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("climbcover-fuzz-mesh-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

int meshImport(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kExt[] = {".obj", ".ply", ".stl", ".gltf", ".glb", ".ac", ".off"};
  const fs::path file = scratch() / (std::string("input") + kExt[data[0] % 7]);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data) + 1, std::streamsize(size - 1));
  }
  // Every part is kept (default fuselage), so every soup goes through repair.
  static const Rules rules = Rules::parse("parts: []\ndefault: fuselage\n", "fuzz rules");
  ImportSettings settings;
  settings.max_triangles = 200'000;
  // In this process: a crash in assimp must reach libFuzzer, which also
  // cannot see coverage inside a child process.
  settings.isolate = false;
  LabelledMesh m;
  ImportStats st;
  try {
    m = importMesh(file, rules, settings, &st);
  } catch (const InputError&) {
    return 0;
  }
  // Repair may remove every triangle (prepare refuses that, inspect shows
  // it), but an accepted file held at least one.
  if (st.triangles_read == 0 || st.triangles_kept > st.triangles_read)
    throw InvariantBroken("accepted mesh: implausible triangle counts");
  if (m.faces.size() != m.face_part.size() || st.triangles_kept != m.faces.size())
    throw InvariantBroken("accepted mesh: faces and their parts disagree");
  for (const auto& v : m.vertices)
    if (!v.allFinite()) throw InvariantBroken("accepted mesh has a non-finite vertex");
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    if (m.face_part[f] >= m.parts.size()) throw InvariantBroken("face of a part that does not exist");
    for (std::uint32_t k : m.faces[f])
      if (k >= m.vertices.size()) throw InvariantBroken("face index out of range");
  }
  return 0;
}

}  // namespace climbcover::fuzz
