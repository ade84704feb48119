// importMesh with assimp in a child process (ImportSettings::isolate, the
// default): the same mesh as in this process, and a reader that crashes or
// loops becomes an InputError naming the file. The crashing and looping
// inputs are real ones the fuzzer found, read with the format checks that
// normally stop them first turned off.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "climbcover/core/error.hpp"
#include "climbcover/mesh/mesh_import.hpp"

using namespace climbcover;
namespace fs = std::filesystem;

namespace {

const std::string kSource = CLIMBCOVER_SOURCE_DIR;

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("climbcover_isolated_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// A fuzzer input (tests/fuzz/): its first byte picks the extension, as in
// tools/fuzzers/mesh_import_harness.cpp.
fs::path fuzzInput(const std::string& relative) {
  std::ifstream in(kSource + "/tests/fuzz/" + relative, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  EXPECT_FALSE(bytes.empty()) << relative;
  static const char* const kExt[] = {".obj", ".ply", ".stl", ".gltf", ".glb", ".ac", ".off"};
  const fs::path out = scratch() / (fs::path(relative).filename().string() + kExt[std::uint8_t(bytes[0]) % 7]);
  std::ofstream(out, std::ios::binary) << bytes.substr(1);
  return out;
}

std::string errorOf(const fs::path& file, const ImportSettings& s) {
  try {
    importMesh(file, Rules::builtin(), s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expectSameMesh(const fs::path& file, const Rules& rules) {
  ImportSettings in_process;
  in_process.isolate = false;
  ImportStats sa, sb;
  const LabelledMesh a = importMesh(file, rules, {}, &sa);
  const LabelledMesh b = importMesh(file, rules, in_process, &sb);
  ASSERT_EQ(a.vertices.size(), b.vertices.size()) << file;
  for (std::size_t k = 0; k < a.vertices.size(); ++k) ASSERT_EQ(a.vertices[k], b.vertices[k]) << file << " vertex " << k;
  EXPECT_EQ(a.faces, b.faces) << file;
  EXPECT_EQ(a.face_part, b.face_part) << file;
  ASSERT_EQ(a.parts.size(), b.parts.size()) << file;
  for (std::size_t k = 0; k < a.parts.size(); ++k) {
    EXPECT_EQ(a.parts[k].name, b.parts[k].name);
    EXPECT_EQ(a.parts[k].material, b.parts[k].material);
    EXPECT_EQ(a.parts[k].label, b.parts[k].label);
    EXPECT_EQ(a.parts[k].triangles, b.parts[k].triangles);
  }
  EXPECT_EQ(sa.triangles_read, sb.triangles_read);
  EXPECT_EQ(sa.max_abs_coordinate, sb.max_abs_coordinate);
}

}  // namespace

TEST(AssimpIsolated, ReadsTheSameMeshAsInProcess) {
  expectSameMesh(kSource + "/data/example/aircraft.obj", Rules::load(kSource + "/data/example/rules.yaml"));
  for (const char* seed : {"ascii.ply", "binary.ply", "ascii.stl", "binary.stl", "tetra.ac", "tetra.glb", "tetra.gltf",
                           "tetra.obj", "tetra.off"})
    expectSameMesh(fuzzInput(std::string("mesh_import/") + seed), Rules::builtin());
}

TEST(AssimpIsolated, TheChildsRefusalsKeepTheirMessage) {
  const fs::path garbage = scratch() / "garbage.obj";
  std::ofstream(garbage) << "f 1 2 3\nv 0 0 0\n";
  ImportSettings in_process;
  in_process.isolate = false;
  const std::string isolated = errorOf(garbage, {});
  EXPECT_EQ(isolated, errorOf(garbage, in_process));
  EXPECT_EQ(isolated.rfind(garbage.string() + ": ", 0), 0u) << isolated;

  ImportSettings few;
  few.max_triangles = 10;
  const std::string too_many = errorOf(kSource + "/data/example/aircraft.obj", few);
  EXPECT_NE(too_many.find("more than --max-triangles 10"), std::string::npos) << too_many;
}

TEST(AssimpIsolated, AReaderThatLoopsIsStoppedAtItsDeadline) {
  // assimp's PLY reader spins for ever on a magic line of "plY".
  const fs::path f = fuzzInput("regressions/mesh_import/assimp-ply-hang-mixed-case-magic");
  ImportSettings s;
  s.precheck = false;
  s.read_timeout_s = 1;
  const std::string e = errorOf(f, s);
  EXPECT_EQ(e, f.string() + ": assimp did not finish reading it in 1 s: the file is damaged, or uses something its "
                            "reader cannot handle; export it again (binary PLY, glTF or OBJ read best)");
  // With the check, the same file is refused at once and names its fault.
  EXPECT_EQ(errorOf(f, {}), f.string() + ": is not a PLY file (no 'ply' magic line)");
}

TEST(AssimpIsolated, AReaderThatCrashesIsRefusedNamingTheFile) {
  // assimp's OFF reader reads past its buffer on a face line shorter than
  // its corner count.
  const fs::path f = fuzzInput("regressions/mesh_import/assimp-off-segv-short-face-line");
  ImportSettings s;
  s.precheck = false;
  const std::string e = errorOf(f, s);
  // "(signal 11, SIGSEGV)"; a sanitizer build catches the signal, reports
  // and exits: "(exit status 1)".
  EXPECT_EQ(e.rfind(f.string() + ": assimp crashed reading it (", 0), 0u) << e;
  EXPECT_NE(e.find("export it again"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
}
