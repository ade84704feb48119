// importMesh and prepare's mesh checks as a user meets them through
// `climbcover inspect` and `prepare` (issue 7, meshes): broken files of every
// format give exit 2 and one line naming the file; none crashes or hangs.
#include <random>

#include "bad_input.hpp"

namespace fs = std::filesystem;
using namespace climbcover::clitest;

namespace {

// The valid small meshes of the fuzz seed corpus, one per format (the first
// byte of each seed picks the harness's extension; the rest is the file).
std::vector<std::pair<std::string, std::string>> validMeshes() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& e : fs::directory_iterator(fs::path(CLIMBCOVER_SOURCE_DIR) / "tests/fuzz/mesh_import")) {
    const std::string bytes = slurp(e.path());
    out.emplace_back(e.path().filename().string(), bytes.substr(1));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(MeshImportBadInput, ValidSeedsOfEveryFormatAreRead) {
  // The oracle for the tests below: the uncut files are good meshes.
  // Every part kept (PLY, STL and OFF carry no part names to match).
  Scratch s;
  const fs::path rules = s.file("all.yaml", "parts: []\ndefault: fuselage\n");
  const auto meshes = validMeshes();
  ASSERT_GE(meshes.size(), 9u);
  for (const auto& [name, bytes] : meshes) {
    const CliResult r = runCli({"inspect", s.file(name, bytes).string(), "--rules", rules.string()}, s / "capture");
    EXPECT_EQ(r.status, 0) << name << "\n" << r.err;
    EXPECT_NE(r.out.find("fuselage: "), std::string::npos) << name << "\n" << r.out;
    EXPECT_EQ(r.out.find(" 0 kept"), std::string::npos) << name << "\n" << r.out;
  }
}

TEST(MeshImportBadInput, ZeroByteFilesOfEveryFormat) {
  Scratch s;
  for (const char* ext : {".obj", ".ply", ".stl", ".gltf", ".glb", ".ac", ".off", ".fbx"}) {
    const fs::path f = s.file(std::string("zero") + ext, "");
    expectRefused(s, {"inspect", f.string()}, {f.string(), "empty (0 bytes)"});
  }
}

TEST(MeshImportBadInput, FilesWithoutGeometry) {
  Scratch s;
  const std::pair<const char*, const char*> cases[] = {
      {"comments.obj", "# nothing but a comment\n"},
      {"header.ply", "ply\nformat ascii 1.0\nend_header\n"},
      {"solid.stl", "solid empty\nendsolid empty\n"},
      {"scene.gltf", R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": []}], "scene": 0})"},
      {"world.ac", "AC3Db\nOBJECT world\nkids 0\n"},
  };
  for (const auto& [name, text] : cases) {
    const fs::path f = s.file(name, text);
    expectRefused(s, {"inspect", f.string()}, {f.string()});
  }
}

TEST(MeshImportBadInput, GarbageWithAMeshExtension) {
  Scratch s;
  std::mt19937 rng(7);
  for (const char* ext : {".obj", ".ply", ".stl", ".gltf", ".glb", ".ac", ".off"}) {
    std::string noise(512, '\0');
    for (auto& c : noise) c = char(rng());
    for (const auto& [tag, bytes] : {std::pair<std::string, std::string>{"noise", noise},
                                     {"text", "this is not a mesh, just words\n"}}) {
      const fs::path f = s.file(tag + ext, bytes);
      expectRefused(s, {"inspect", f.string()}, {f.string()});
    }
  }
}

TEST(MeshImportBadInput, TruncatedFilesOfEveryFormatNeverCrashOrHang) {
  // Cut each valid file at many points. Some cuts still leave a valid mesh
  // (an OBJ cut at a line end), so the rule is: read, or refused properly.
  Scratch s;
  for (const auto& [name, bytes] : validMeshes()) {
    const std::size_t n = bytes.size();
    for (std::size_t cut : {std::size_t(1), n / 8, n / 3, n / 2, 3 * n / 4, n - 1}) {
      const fs::path f = s.file("cut-" + std::to_string(cut) + "-" + name, bytes.substr(0, cut));
      SCOPED_TRACE(f.string());
      expectReadOrRefused(s, {"inspect", f.string()}, f.string());
    }
  }
}

TEST(MeshImportBadInput, TruncatedPlyIsAlwaysRefusedAsTruncated) {
  // assimp alone hangs on a PLY cut in its header and aborts on one cut in
  // its faces; ply_check refuses both before assimp runs.
  Scratch s;
  for (const char* seed : {"ascii.ply", "binary.ply"}) {
    const std::string bytes = slurp(fs::path(CLIMBCOVER_SOURCE_DIR) / "tests/fuzz/mesh_import" / seed).substr(1);
    const std::size_t body = bytes.find("end_header\n") + 11;
    for (std::size_t cut : {std::size_t(4), std::size_t(20), body / 2, body - 1, body + 3, (body + bytes.size()) / 2,
                            bytes.size() - 2}) {  // ASCII: the last index and its newline
      const fs::path f = s.file("cut-" + std::to_string(cut) + "-" + seed, bytes.substr(0, cut));
      SCOPED_TRACE(f.string());
      expectRefused(s, {"inspect", f.string()}, {f.string(), "truncated PLY"});
    }
  }
}

TEST(MeshImportBadInput, MalformedOffIsRefusedNamingTheLine) {
  // assimp alone segfaults on a face line that lists fewer corners than it
  // claims (fuzz_mesh_import); off_check refuses these before assimp runs.
  Scratch s;
  const std::string head = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
  const std::pair<std::string, std::string> cases[] = {
      {head + "10 0 1 2\n", "OFF line 6: a face with 10 corners"},
      {head + "4 0 1 2\n", "OFF line 6: the face claims 4 corners and lists fewer"},
      {head + "3 0 1 7\n", "OFF line 6: corner '7' is not a vertex index below 3"},
      {head, "truncated OFF: 1 faces declared, 0 present"},
      {"OFF\n3 1 0\n0 0 0\n1 0\n", "OFF line 4: a vertex needs 3 coordinates"},
      {"OFF\n", "ends after its header"},
      {"4OFF\n3 1 0\n", "unsupported OFF variant"},
  };
  int k = 0;
  for (const auto& [text, what] : cases) {
    const fs::path f = s.file("bad" + std::to_string(k++) + ".off", text);
    expectRefused(s, {"inspect", f.string()}, {f.string(), what});
  }
  const fs::path crash = fs::path(CLIMBCOVER_SOURCE_DIR) / "tests/fuzz/regressions/mesh_import/assimp-off-segv-short-face-line";
  const fs::path f = s.file("crash.off", slurp(crash).substr(1));
  expectRefused(s, {"inspect", f.string()}, {f.string(), "OFF line"});
  // A comment and a colour after the corners are fine.
  const fs::path good = s.file("good.off", "OFF # a triangle\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n");
  EXPECT_EQ(runCli({"inspect", good.string()}, s / "capture").status, 0);
}

TEST(MeshImportBadInput, NonFiniteCoordinates) {
  Scratch s;
  const std::string tri = "v 1 0 0\nv 0 1 0\nf 1 2 3\n";
  for (const char* bad : {"nan", "inf", "-inf"}) {
    const fs::path obj = s.file(std::string("v-") + bad + ".obj", std::string("o fuselage\nv ") + bad + " 0 0\n" + tri);
    expectRefused(s, {"inspect", obj.string()}, {obj.string(), "non-finite"});
    const fs::path ply = s.file(std::string("v-") + bad + ".ply",
                                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                "0 0 " + std::string(bad) + "\n1 0 0\n0 1 0\n3 0 1 2\n");
    expectRefused(s, {"inspect", ply.string()}, {ply.string(), "non-finite"});
  }
  // Binary STL with a NaN float in its only facet.
  std::string stl(80, '\0');
  const std::uint32_t one = 1;
  stl.append(reinterpret_cast<const char*>(&one), 4);
  const float v[12] = {0, 0, 1, NAN, 0, 0, 1, 0, 0, 0, 1, 0};
  stl.append(reinterpret_cast<const char*>(v), sizeof v);
  stl.append(2, '\0');
  const fs::path f = s.file("nan.stl", stl);
  expectRefused(s, {"inspect", f.string()}, {f.string(), "non-finite"});
}

TEST(MeshImportBadInput, DegenerateAndDuplicatedTrianglesAreRepairedOrRefused) {
  Scratch s;
  // One good triangle, one repeated, one with a repeated vertex, one with
  // zero area: repair keeps exactly the good one and says what it removed.
  const fs::path some = s.file("some.obj", "o fuselage\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\n"
                                           "f 1 2 3\nf 1 2 3\nf 1 1 2\nf 1 2 4\n");
  const CliResult r = runCli({"inspect", some.string()}, s / "capture");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("4 triangles read, 1 kept"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 degenerate or duplicated removed"), std::string::npos) << r.out;
  // Nothing left after repair: prepare says so (not "dropped by the rules").
  const fs::path none = s.file("none.obj", "o fuselage\nv 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n");
  expectRefused(s, {"prepare", none.string(), "-q", "-o", (s / "assets").string()},
                {none.string(), "degenerate or duplicated"});
  EXPECT_FALSE(fs::exists(s / "assets"));
}

TEST(MeshImportBadInput, CoordinatesAround1e12AreRefusedByPrepare) {
  Scratch s;
  const fs::path f = s.file("far.obj", cylinderObj("fuselage", 1e12));
  const CliResult in = runCli({"inspect", f.string()}, s / "capture");
  EXPECT_EQ(in.status, 0) << in.err;  // inspecting is harmless and shows the box
  expectRefused(s, {"prepare", f.string(), "-q", "-o", (s / "assets").string()},
                {f.string(), "coordinates reach", "too large"});
  EXPECT_FALSE(fs::exists(s / "assets"));
  // The same cylinder near the origin is prepared: the limit is the only reason.
  const fs::path near = s.file("near.obj", cylinderObj("fuselage"));
  EXPECT_EQ(runCli({"prepare", near.string(), "-q", "-o", (s / "assets").string()}, s / "capture").status, 0);
}

TEST(MeshImportBadInput, NoPartMatchingTheRulesAndNoFuselage) {
  Scratch s;
  const fs::path mesh = s.file("wing.obj", cylinderObj("left_wing_box"));
  const fs::path only_gear = s.file("rules-gear.yaml", "parts:\n  - {match: gear, label: fuselage}\ndefault: drop\n");
  expectRefused(s, {"prepare", mesh.string(), "--rules", only_gear.string(), "-q", "-o", (s / "a").string()},
                {mesh.string(), "no part is kept by the rules"});
  // The built-in rules keep the part, as a wing: a grid needs a fuselage.
  expectRefused(s, {"prepare", mesh.string(), "-q", "-o", (s / "a").string()}, {mesh.string(), "fuselage"});
  EXPECT_FALSE(fs::exists(s / "a"));
}

TEST(MeshImportBadInput, MoreTrianglesThanMaxTriangles) {
  Scratch s;
  const fs::path f = s.file("cyl.obj", cylinderObj("fuselage"));  // 192 triangles
  expectRefused(s, {"inspect", f.string(), "--max-triangles", "100"}, {f.string(), "192 triangles", "--max-triangles 100"});
  expectRefused(s, {"prepare", f.string(), "--max-triangles", "100", "-q", "-o", (s / "a").string()},
                {f.string(), "--max-triangles"});
  EXPECT_EQ(runCli({"inspect", f.string(), "--max-triangles", "192"}, s / "capture").status, 0);
  // The default is sane: stated in --help, and far above real airliners.
  const CliResult h = runCli({"prepare", "--help"}, s / "capture");
  EXPECT_NE(h.out.find("20000000"), std::string::npos) << h.out;
}
