// check_surface: how well a grid assets folder fits the mesh it came from.
//
//   check_surface ASSETS_DIR MESH [--rules RULES] [--worst N] [--require-within-1mm PCT]
//
// For every traversable cell, its 3D point (grid.json's formula, origin +
// R (cos t ex + sin t ey) + z ez) is compared with the mesh as `prepare`
// read it (the faces the rules keep): the distance to the nearest face, and
// the angle between the cell's normal N and that face's normal turned
// outward (away from the axis), and whether N itself points outward. These
// are the accuracy figures of docs/prepare.md; issue 3 asks for at least
// 99 % of the traversable cells within 1 mm of the mesh with
// `--surface exact`, and normals that agree and point outward in both modes.
//
// Output: a summary (median, 95th percentile and largest distance, the share
// within 1 mm and 1 cm, normal angles), the same per label, and the cells
// with the largest distances (row, column, theta, z, label, nearest part).
// With --require-within-1mm, the exit status is 1 when the share is lower.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <CLI/CLI.hpp>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <string>
#include <vector>

#include "climbcover/core/error.hpp"
#include "climbcover/io/assets_io.hpp"
#include "climbcover/mesh/mesh_import.hpp"
#include "climbcover/mesh/rules.hpp"

namespace {
using namespace climbcover;
using K = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

struct CellCheck {
  int i = 0, j = 0;
  LabelId label = 0;
  double distance = 0;  // metres, to the nearest kept face
  double angle = 0;     // degrees, N against that face's outward normal
  bool outward = false; // N points away from the axis
  std::size_t face = 0;
};

// Quantile q of the values, nearest rank (q in [0, 1]).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(q * double(v.size()));
  return v[std::size_t(std::max(rank, 1.0)) - 1];
}

struct Stats {
  std::size_t cells = 0, within_1mm = 0, within_1cm = 0, inward = 0, angle_over_10 = 0;
  std::vector<double> distance, angle;
  void add(const CellCheck& c) {
    ++cells;
    within_1mm += c.distance <= 1e-3;
    within_1cm += c.distance <= 1e-2;
    inward += !c.outward;
    angle_over_10 += c.angle > 10;
    distance.push_back(c.distance);
    angle.push_back(c.angle);
  }
  double share(std::size_t n) const { return cells ? 100.0 * double(n) / double(cells) : 0; }
};

void printStats(const char* name, const Stats& s) {
  std::printf("%-18s %7zu  %9.3f %9.3f %9.3f  %6.2f%% %6.2f%%   %6.2f %6.2f %6.2f  %5zu %5zu\n", name, s.cells,
              1e3 * quantile(s.distance, 0.5), 1e3 * quantile(s.distance, 0.95),
              s.distance.empty() ? 0.0 : 1e3 * *std::max_element(s.distance.begin(), s.distance.end()),
              s.share(s.within_1mm), s.share(s.within_1cm), quantile(s.angle, 0.5), quantile(s.angle, 0.95),
              s.angle.empty() ? 0.0 : *std::max_element(s.angle.begin(), s.angle.end()), s.angle_over_10, s.inward);
}

int run(int argc, char** argv) {
  CLI::App app{"Distance and normal agreement of grid assets with their mesh (docs/prepare.md)"};
  std::string assets_dir, mesh_file, rules_file;
  int worst = 10;
  double require = -1;
  app.add_option("assets", assets_dir, "Grid assets folder written by prepare")->required();
  app.add_option("mesh", mesh_file, "The mesh it was prepared from")->required();
  app.add_option("--rules", rules_file, "Rules file used by prepare (default: built-in rules)");
  app.add_option("--worst", worst, "How many of the farthest cells to list")->capture_default_str();
  app.add_option("--require-within-1mm", require, "Fail (exit 1) unless this percentage of cells is within 1 mm");
  CLI11_PARSE(app, argc, argv);

  const io::AssetsFile assets = io::readAssets(assets_dir);
  const GridAssets& grid = assets.grid;
  const GridGeometry& g = grid.geometry;
  const Rules rules = rules_file.empty() ? Rules::builtin() : Rules::load(rules_file);
  const LabelledMesh mesh = importMesh(mesh_file, rules);

  Triangles tris;
  tris.reserve(mesh.faces.size());
  std::vector<Eigen::Vector3d> face_normal(mesh.faces.size(), Eigen::Vector3d::Zero());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const Eigen::Vector3d &a = mesh.vertices[mesh.faces[f][0]], &b = mesh.vertices[mesh.faces[f][1]],
                          &c = mesh.vertices[mesh.faces[f][2]];
    tris.emplace_back(K::Point_3(a.x(), a.y(), a.z()), K::Point_3(b.x(), b.y(), b.z()), K::Point_3(c.x(), c.y(), c.z()));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() > 0) face_normal[f] = n.normalized();
  }
  Tree tree(tris.begin(), tris.end());
  tree.accelerate_distance_queries();

  std::vector<CellCheck> checks;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const LabelId l = grid.label[g.index(i, j)];
      if (!grid.labels.traversable(l)) continue;
      CellCheck c;
      c.i = i;
      c.j = j;
      c.label = l;
      const Eigen::Vector3d p = grid.point(i, j), radial = grid.frame.radial(g.theta(i));
      const auto hit = tree.closest_point_and_primitive(K::Point_3(p.x(), p.y(), p.z()));
      c.face = std::size_t(hit.second - tris.cbegin());
      c.distance = (Eigen::Vector3d(hit.first.x(), hit.first.y(), hit.first.z()) - p).norm();
      Eigen::Vector3d nf = face_normal[c.face];
      if (nf.dot(radial) < 0) nf = -nf;
      const Eigen::Vector3d n = grid.normalAt(i, j);
      c.outward = n.dot(radial) > 0;
      c.angle = std::acos(std::clamp(n.normalized().dot(nf), -1.0, 1.0)) * 180 / M_PI;
      checks.push_back(c);
    }

  Stats all;
  std::map<LabelId, Stats> per_label;
  for (const CellCheck& c : checks) {
    all.add(c);
    per_label[c.label].add(c);
  }
  std::printf("assets %s (surface %s), mesh %s: %zu traversable cells of %zu\n", assets_dir.c_str(),
              assets.source.value("options", nlohmann::json::object()).value("surface", std::string("?")).c_str(),
              mesh_file.c_str(), checks.size(), g.cells());
  std::printf("%-18s %7s  %9s %9s %9s  %7s %7s   %6s %6s %6s  %5s %5s\n", "label", "cells", "d50 mm", "d95 mm",
              "dmax mm", "<=1mm", "<=1cm", "a50", "a95", "amax", ">10deg", "inward");
  printStats("all traversable", all);
  for (const auto& [l, s] : per_label) printStats(grid.labels.name(l).c_str(), s);

  auto list = [&](const char* title, auto key) {
    std::vector<CellCheck> sorted = checks;
    std::stable_sort(sorted.begin(), sorted.end(), [&](const CellCheck& a, const CellCheck& b) { return key(a) > key(b); });
    std::printf("\n%s (row i, column j; theta deg, z m in the frame):\n", title);
    for (int k = 0; k < worst && k < int(sorted.size()); ++k) {
      const CellCheck& c = sorted[std::size_t(k)];
      const std::string part = mesh.parts[mesh.face_part[c.face]].name;
      std::printf("  (%3d,%4d) theta %7.1f z %8.3f  %-10s %8.2f mm  normal %5.1f deg%s  nearest part %s\n", c.i, c.j,
                  g.theta(c.i) * 180 / M_PI, g.axial(c.j), grid.labels.name(c.label).c_str(), 1e3 * c.distance,
                  c.angle, c.outward ? "" : " INWARD", part.c_str());
    }
  };
  list("farthest cells", [](const CellCheck& c) { return c.distance; });
  list("largest normal angles", [](const CellCheck& c) { return c.angle; });

  // Where the bad cells are: by eighth of the grid's length and by theta
  // quadrant (centred on +90, the crown, +-180, -90, the belly, and 0).
  auto where = [&](const char* title, auto bad) {
    std::size_t by_length[8] = {}, by_side[4] = {}, n = 0;
    for (const CellCheck& c : checks) {
      if (!bad(c)) continue;
      ++n;
      ++by_length[std::min(7, c.j * 8 / g.j_max)];
      const double t = std::remainder(g.theta(c.i) - M_PI / 2, 2 * M_PI);  // 0 at the crown, pi/2 at +-180
      ++by_side[(int(std::floor((t + M_PI / 4) / (M_PI / 2))) + 4) % 4];
    }
    std::printf("\n%s: %zu\n  by eighth of the length (nose to tail):", title, n);
    for (std::size_t k : by_length) std::printf(" %zu", k);
    std::printf("\n  by theta quadrant: crown (+90) %zu, +-180 side %zu, belly (-90) %zu, 0 side %zu\n", by_side[0],
                by_side[1], by_side[2], by_side[3]);
  };
  where("cells beyond 1 mm", [](const CellCheck& c) { return c.distance > 1e-3; });
  where("cells whose normal is more than 10 deg off", [](const CellCheck& c) { return c.angle > 10; });
  if (require >= 0 && all.share(all.within_1mm) < require) {
    std::printf("\nFAIL: %.2f%% within 1 mm, required %.2f%%\n", all.share(all.within_1mm), require);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "check_surface: %s\n", e.what());
    return 2;
  }
}
