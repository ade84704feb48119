// The bundled example aircraft (data/example): the generator still
// reproduces the committed mesh, and the committed mesh is what the issue
// asks for. The OBJ is parsed here by hand, independently of the importer, so
// that a bug in one cannot hide a bug in the other; only the last test goes
// through the real importer and rules.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "climbcover/mesh/mesh_import.hpp"
#include "climbcover/mesh/rules.hpp"

namespace {

const std::string kDir = std::string(CLIMBCOVER_SOURCE_DIR) + "/data/example/";
constexpr double kPi = 3.14159265358979323846;
constexpr double kMm = 1e-3;

struct V {
  double x, y, z;
};
V sub(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V cross(V a, V b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double rho(V p) { return std::hypot(p.y, p.z); }

struct Group {
  std::string name;
  std::size_t first = 0, end = 0;          // its own vertices: [first, end), 0-based
  std::vector<std::array<long, 3>> faces;  // 0-based global indices
};

struct Obj {
  std::vector<V> v;
  std::vector<Group> groups;
  const Group& group(const std::string& name) const {
    for (const Group& g : groups)
      if (g.name == name) return g;
    throw std::runtime_error("no group " + name);
  }
  std::vector<const Group*> startingWith(const std::string& prefix) const {
    std::vector<const Group*> out;
    for (const Group& g : groups)
      if (g.name.rfind(prefix, 0) == 0) out.push_back(&g);
    return out;
  }
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Strict: the committed file uses only "#", "g", "v" and triangular "f" lines.
Obj parse(const std::string& path) {
  std::istringstream in(slurp(path));
  Obj obj;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag.empty() || tag[0] == '#') continue;
    if (tag == "g") {
      Group g;
      s >> g.name;
      g.first = g.end = obj.v.size();
      obj.groups.push_back(g);
    } else if (tag == "v") {
      V p{};
      if (!(s >> p.x >> p.y >> p.z)) throw std::runtime_error("bad vertex line " + std::to_string(n));
      obj.v.push_back(p);
      if (!obj.groups.empty()) obj.groups.back().end = obj.v.size();
    } else if (tag == "f") {
      std::array<long, 3> f{};
      std::string extra;
      if (obj.groups.empty() || !(s >> f[0] >> f[1] >> f[2]) || (s >> extra))
        throw std::runtime_error("bad face line " + std::to_string(n));
      for (long& i : f) --i;
      obj.groups.back().faces.push_back(f);
    } else {
      throw std::runtime_error("unexpected line " + std::to_string(n) + ": " + line);
    }
  }
  return obj;
}

const Obj& committed() {
  static const Obj obj = parse(kDir + "aircraft.obj");
  return obj;
}

// Every part the issue asks for, with the label data/example/rules.yaml must
// give it ("" = dropped).
const std::vector<std::pair<std::string, std::string>>& specParts() {
  static const std::vector<std::pair<std::string, std::string>> parts = [] {
    std::vector<std::pair<std::string, std::string>> p{
        {"nose_radome", "nose"}, {"fuselage", "fuselage"}, {"tail_cone", "fuselage"}, {"wing_fairing", "fuselage"},
        {"cargo_door_fwd", "hatch"}, {"cargo_door_aft", "hatch"}, {"vertical_stabilizer", "rear_stabilizer"},
        {"light_beacon_top", ""}, {"light_beacon_bottom", ""}};
    for (const char* side : {"left", "right"}) {
      const std::string s = side;
      for (const char* row : {"lower", "upper"}) p.push_back({"window_" + s + "_" + row, "window"});
      for (int i = 1; i <= 4; ++i) p.push_back({"door_" + s + "_" + std::to_string(i), "hatch"});
      p.push_back({"wing_" + s, "wing"});
      p.push_back({"winglet_" + s, "winglet"});
      p.push_back({"engine_" + s, "engine"});
      p.push_back({"pylon_" + s, "engine"});
      p.push_back({"horizontal_stabilizer_" + s, "rear_stabilizer"});
    }
    return p;
  }();
  return parts;
}

double fuselageRadius() {
  const Group& g = committed().group("fuselage");
  double r = 0;
  for (std::size_t i = g.first; i < g.end; ++i) r = std::max(r, rho(committed().v[i]));
  return r;
}

std::vector<const Group*> skinPatches() {
  std::vector<const Group*> out;
  for (const char* p : {"window_", "door_", "cargo_door_"})
    for (const Group* g : committed().startingWith(p)) out.push_back(g);
  return out;
}

TEST(ExampleAircraft, GeneratorReproducesTheCommittedFileByteForByte) {
  const std::string out = testing::TempDir() + "example_aircraft_" + std::to_string(getpid()) + ".obj";
  const int status = std::system(("\"" EXAMPLE_GENERATOR "\" \"" + out + "\" > /dev/null").c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "generator failed";
  const std::string fresh = slurp(out), old = slurp(kDir + "aircraft.obj");
  std::remove(out.c_str());
  if (fresh != old) {
    const auto diff = std::mismatch(fresh.begin(), fresh.begin() + std::min(fresh.size(), old.size()), old.begin());
    const long line = 1 + std::count(fresh.begin(), diff.first, '\n');
    FAIL() << "data/example/aircraft.obj is stale (first difference on line " << line
           << "); rebuild the target regenerate_example_aircraft and commit the result";
  }
  EXPECT_GT(old.size(), 500'000u);  // moderate size: neither a toy nor a monster
  EXPECT_LT(old.size(), 4'000'000u);
}

TEST(ExampleAircraft, GeneratorReportsAnUnwritableOutput) {
  const int status = std::system("\"" EXAMPLE_GENERATOR "\" /nonexistent-dir/a.obj > /dev/null 2>&1");
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
}

TEST(ExampleAircraft, EverySpecPartIsExactlyOneNonEmptyGroup) {
  std::map<std::string, int> seen;
  for (const Group& g : committed().groups) ++seen[g.name];
  for (const auto& [name, label] : specParts()) {
    EXPECT_EQ(seen[name], 1) << name;
    if (seen[name] == 1) {
      EXPECT_GT(committed().group(name).faces.size(), 0u) << name;
    }
  }
  EXPECT_EQ(committed().groups.size(), specParts().size()) << "a part missing from the list (and the README)";
}

TEST(ExampleAircraft, FacesUseTheirOwnGroupsVerticesAndHaveArea) {
  for (const Group& g : committed().groups) {
    EXPECT_LT(g.first, g.end) << g.name;
    for (const auto& f : g.faces) {
      for (long i : f) ASSERT_TRUE(i >= long(g.first) && i < long(g.end)) << g.name << " face index " << i + 1;
      const V& a = committed().v[f[0]];
      const V n = cross(sub(committed().v[f[1]], a), sub(committed().v[f[2]], a));
      EXPECT_GT(std::sqrt(dot(n, n)), 1e-10) << g.name << " has a degenerate triangle";
    }
  }
}

TEST(ExampleAircraft, FuselageIs58MetresLongWith5_64MetresMaximumDiameter) {
  double lo = 1e9, hi = -1e9;
  for (const char* name : {"nose_radome", "fuselage", "tail_cone"}) {
    const Group& g = committed().group(name);
    for (std::size_t i = g.first; i < g.end; ++i) {
      lo = std::min(lo, committed().v[i].x);
      hi = std::max(hi, committed().v[i].x);
    }
  }
  EXPECT_NEAR(lo, 0.0, 1e-6) << "the nose tip is the origin of x";
  EXPECT_NEAR(hi - lo, 58.0, 0.5);
  EXPECT_NEAR(2 * fuselageRadius(), 5.64, 0.01);
}

TEST(ExampleAircraft, EnginesHangUnderTheWingsClearOfTheFuselage) {
  const double r = fuselageRadius();
  for (const char* side : {"left", "right"}) {
    const Group& wing = committed().group(std::string("wing_") + side);
    for (const char* part : {"engine_", "pylon_"}) {
      const Group& g = committed().group(part + std::string(side));
      double minRho = 1e9, zSum = 0, top = -1e9;
      for (std::size_t i = g.first; i < g.end; ++i) {
        minRho = std::min(minRho, rho(committed().v[i]));
        zSum += committed().v[i].z;
        top = std::max(top, committed().v[i].y);
      }
      EXPECT_GT(minRho, r + 1.0) << g.name << " touches the fuselage";
      // +z is the left wing (README): the axis convention, not just a mirror.
      EXPECT_GT((side == std::string("left") ? 1 : -1) * zSum, 0) << g.name << " is on the wrong side";
      if (part == std::string("engine_")) {
        const double zc = zSum / double(g.end - g.first);
        for (std::size_t i = wing.first; i < wing.end; ++i)
          if (std::fabs(committed().v[i].z - zc) < 1.0) {
            EXPECT_LT(top, committed().v[i].y) << g.name;
          }
      }
    }
  }
}

TEST(ExampleAircraft, WindowsAndDoorsAreFlushPatchesOfTheSkin) {
  const Group& skin = committed().group("fuselage");
  std::vector<V> sv(committed().v.begin() + skin.first, committed().v.begin() + skin.end);
  std::sort(sv.begin(), sv.end(), [](const V& a, const V& b) { return a.x < b.x; });
  for (const Group* g : skinPatches()) {
    for (std::size_t i = g->first; i < g->end; ++i) {
      const V& p = committed().v[i];
      // Skin vertices at the same axial station give the local skin radius.
      auto it = std::lower_bound(sv.begin(), sv.end(), p.x - kMm, [](const V& a, double x) { return a.x < x; });
      double localR = -1, nearest = 1e9;
      for (; it != sv.end() && it->x < p.x + kMm; ++it) {
        localR = std::max(localR, rho(*it));
        const V d = sub(*it, p);
        nearest = std::min(nearest, std::sqrt(dot(d, d)));
      }
      ASSERT_GT(localR, 0) << g->name << ": no skin at x = " << p.x;
      EXPECT_NEAR(rho(p), localR, kMm) << g->name << " at x = " << p.x;
      EXPECT_LT(nearest, kMm) << g->name << ": a patch corner without a matching skin corner";
    }
  }
}

// Unrolled onto (x, angle), the constant section's skin triangles and the
// patches must tile the cylinder exactly once: no point covered twice (skin
// left under a patch) and none left bare (a hole without its patch).
TEST(ExampleAircraft, PatchesFillTheirHolesInTheSkinExactly) {
  const double r = fuselageRadius();
  struct T {
    double x[3], a[3];
    const Group* g;
  };
  std::vector<const Group*> surface = skinPatches();
  surface.push_back(&committed().group("fuselage"));
  std::vector<T> tris;
  double x0 = 1e9, x1 = -1e9;
  for (const Group* g : surface) {
    for (const auto& f : g->faces) {
      T t{{}, {}, g};
      bool onCylinder = true;
      for (int k = 0; k < 3; ++k) {
        const V& p = committed().v[f[k]];
        onCylinder = onCylinder && std::fabs(rho(p) - r) < 1e-4;
        t.x[k] = p.x;
        t.a[k] = std::atan2(p.y, p.z);
      }
      if (!onCylinder) continue;
      for (int k = 0; k < 3; ++k) {
        x0 = std::min(x0, t.x[k]);
        x1 = std::max(x1, t.x[k]);
      }
      tris.push_back(t);
    }
  }
  ASSERT_GT(x1 - x0, 30.0) << "the constant section is missing";
  auto unwrap = [](double a, double ref) { return ref + std::remainder(a - ref, 2 * kPi); };
  auto covering = [&](double x, double a, std::vector<const Group*>& by) {
    by.clear();
    for (const T& t : tris) {
      if (x < std::min({t.x[0], t.x[1], t.x[2]}) || x > std::max({t.x[0], t.x[1], t.x[2]})) continue;
      const double a1 = unwrap(t.a[1], t.a[0]), a2 = unwrap(t.a[2], t.a[0]), aa = unwrap(a, t.a[0]);
      const double d = (t.x[1] - t.x[0]) * (a2 - t.a[0]) - (t.x[2] - t.x[0]) * (a1 - t.a[0]);
      const double l1 = ((x - t.x[0]) * (a2 - t.a[0]) - (t.x[2] - t.x[0]) * (aa - t.a[0])) / d;
      const double l2 = ((t.x[1] - t.x[0]) * (aa - t.a[0]) - (x - t.x[0]) * (a1 - t.a[0])) / d;
      if (l1 >= -1e-12 && l2 >= -1e-12 && l1 + l2 <= 1 + 1e-12) by.push_back(t.g);
    }
  };
  std::vector<const Group*> by;
  // A grid with irrational offsets (never exactly on an edge), ...
  for (int i = 0; i < 150; ++i) {
    const double x = x0 + (x1 - x0) * (i + 0.3819660113) / 150;
    for (int j = 0; j < 120; ++j) {
      const double a = 2 * kPi * (j + 0.6180339887) / 120 - kPi;
      covering(x, a, by);
      ASSERT_EQ(by.size(), 1u) << "x = " << x << ", angle = " << a * 180 / kPi << " deg";
    }
  }
  // ... and the middle of every patch triangle, which only that patch covers.
  for (const T& t : tris) {
    if (t.g == surface.back()) continue;
    const double a = t.a[0] + (unwrap(t.a[1], t.a[0]) - t.a[0] + unwrap(t.a[2], t.a[0]) - t.a[0]) / 3;
    covering((t.x[0] + t.x[1] + t.x[2]) / 3, a, by);
    ASSERT_EQ(by.size(), 1u) << t.g->name;
    EXPECT_EQ(by[0], t.g);
  }
}

// Directed edges between welded vertices (the file repeats vertices).
std::map<std::pair<std::array<double, 3>, std::array<double, 3>>, int> directedEdges(
    const std::vector<const Group*>& groups, double* volume) {
  std::map<std::pair<std::array<double, 3>, std::array<double, 3>>, int> edges;
  *volume = 0;
  for (const Group* g : groups) {
    for (const auto& f : g->faces) {
      std::array<std::array<double, 3>, 3> p;
      for (int k = 0; k < 3; ++k) p[k] = {committed().v[f[k]].x, committed().v[f[k]].y, committed().v[f[k]].z};
      for (int k = 0; k < 3; ++k) ++edges[{p[k], p[(k + 1) % 3]}];
      const auto& v = committed().v;
      *volume += dot(v[f[0]], cross(v[f[1]], v[f[2]])) / 6;
    }
  }
  return edges;
}

TEST(ExampleAircraft, SolidPartsAreClosedAndWoundOutward) {
  // The fuselage body closes only with its patches, and has T-junctions.
  std::vector<const Group*> body = skinPatches();
  for (const char* name : {"nose_radome", "fuselage", "tail_cone"}) body.push_back(&committed().group(name));
  for (const Group& g : committed().groups) {
    if (std::find(body.begin(), body.end(), &g) != body.end()) continue;
    double volume = 0;
    const auto edges = directedEdges({&g}, &volume);
    for (const auto& [e, n] : edges) {
      ASSERT_EQ(n, 1) << g.name << ": an edge used twice in the same direction (inconsistent winding)";
      ASSERT_TRUE(edges.count({e.second, e.first})) << g.name << " is not closed";
    }
    EXPECT_GT(volume, 0) << g.name << " is wound inward";
  }
  // The body: consistent winding where edges are shared, and its volume.
  double volume = 0;
  for (const auto& [e, n] : directedEdges(body, &volume)) ASSERT_EQ(n, 1) << "inconsistent winding in the fuselage";
  const double r = fuselageRadius();
  EXPECT_GT(volume, 0.6 * kPi * r * r * 58.0);  // a tapered 58 m tube, wound outward
  EXPECT_LT(volume, kPi * r * r * 58.0);
}

// A point is inside a body of revolution of the file when it is inside the
// smaller of the two rings around it (rings are the part's distinct x values).
bool insideRevolved(const Group& g, const V& p) {
  std::map<double, std::array<double, 4>> rings;  // x -> ymin, ymax, zmin, zmax
  for (std::size_t i = g.first; i < g.end; ++i) {
    const V& q = committed().v[i];
    auto [it, fresh] = rings.try_emplace(q.x, std::array<double, 4>{q.y, q.y, q.z, q.z});
    auto& b = it->second;
    b = {std::min(b[0], q.y), std::max(b[1], q.y), std::min(b[2], q.z), std::max(b[3], q.z)};
  }
  const auto hi = rings.lower_bound(p.x);
  if (hi == rings.end() || hi == rings.begin()) return false;
  for (const auto& it : {std::prev(hi), hi}) {
    const auto& b = it->second;
    if (std::hypot(p.y - 0.5 * (b[0] + b[1]), p.z - 0.5 * (b[2] + b[3])) >= 0.5 * (b[1] - b[0])) return false;
  }
  return true;
}

// Roots are inside the surface they join, so that the two surfaces meet along
// a closed outline as in a CAD export, with no gap for the importer to see.
TEST(ExampleAircraft, RootsOfWingsTailSurfacesAndPylonsAreInsideWhatTheyJoin) {
  auto rootOf = [](const Group& g, auto key) {  // the vertices with the smallest key
    double k0 = 1e9;
    for (std::size_t i = g.first; i < g.end; ++i) k0 = std::min(k0, key(committed().v[i]));
    std::vector<V> out;
    for (std::size_t i = g.first; i < g.end; ++i)
      if (key(committed().v[i]) < k0 + 1e-6) out.push_back(committed().v[i]);
    return out;
  };
  auto absZ = [](const V& p) { return std::fabs(p.z); };
  auto y = [](const V& p) { return p.y; };
  const double r = fuselageRadius();
  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    const Group& wing = committed().group("wing_" + s);
    for (const V& p : rootOf(wing, absZ)) EXPECT_LT(rho(p), r) << wing.name << " root pokes out";
    double span = 0;
    for (std::size_t i = wing.first; i < wing.end; ++i) span = std::max(span, absZ(committed().v[i]));
    EXPECT_GT(span, 25.0) << wing.name;
    for (const V& p : rootOf(committed().group("horizontal_stabilizer_" + s), absZ))
      EXPECT_TRUE(insideRevolved(committed().group("tail_cone"), p)) << "horizontal_stabilizer_" << s;
    for (const V& p : rootOf(committed().group("pylon_" + s), y))
      EXPECT_TRUE(insideRevolved(committed().group("engine_" + s), p)) << "pylon_" << s;
  }
  for (const V& p : rootOf(committed().group("vertical_stabilizer"), y))
    EXPECT_TRUE(insideRevolved(committed().group("tail_cone"), p)) << "vertical_stabilizer at x = " << p.x;
}

// The real importer and the committed rules give every part its label.
TEST(ExampleAircraft, RulesFileLabelsEveryPartThroughTheImporter) {
  const climbcover::Rules rules = climbcover::Rules::load(kDir + "rules.yaml");
  const climbcover::LabelledMesh mesh = climbcover::importMesh(kDir + "aircraft.obj", rules);
  for (const auto& [name, label] : specParts()) {
    const auto it = std::find_if(mesh.parts.begin(), mesh.parts.end(),
                                 [&](const climbcover::MeshPart& p) { return p.name == name; });
    ASSERT_TRUE(it != mesh.parts.end()) << name << " not imported as a part";
    EXPECT_EQ(it->dropped, label.empty()) << name << " (" << it->rule << ")";
    if (!label.empty()) {
      const climbcover::LabelInfo* info = rules.labels().find(it->label);
      ASSERT_NE(info, nullptr) << name;
      EXPECT_EQ(info->name, label) << name << " (" << it->rule << ")";
    }
  }
}

}  // namespace
