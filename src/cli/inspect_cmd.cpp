// `climbcover inspect MESH [--rules FILE]`: what the importer sees in a mesh,
// part by part, and which label each part gets. The first thing to run on a
// new aircraft, to write or check its rules file.
#include <cstdio>
#include <iostream>
#include <memory>

#include "climbcover/core/error.hpp"
#include "climbcover/mesh/mesh_plugin.hpp"
#include "climbcover/prepare/prepare.hpp"
#include "commands.hpp"

namespace climbcover::cli {
namespace {

struct InspectOptions {
  std::string mesh;
  std::string rules;
  std::string segment = "auto";
  std::size_t max_triangles = ImportSettings{}.max_triangles;
};

std::string fmt(const char* f, double a, double b, double c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

// What `prepare --segment` would cut the parts into (segment_mesh.hpp), in
// the frame prepare would choose.
void printSegmentation(const InspectOptions& o) {
  PrepareSettings ps;
  ps.rules = o.rules;
  ps.max_triangles = o.max_triangles;
  ps.segment.mode = parseSegmentMode(o.segment);
  if (ps.segment.mode == SegmentMode::kRules) return;
  std::cout << "\nsegmentation (--segment " << o.segment << "): ";
  DenseMesh d;
  try {
    d = importAndDensify(o.mesh, ps, {}, nullptr);
  } catch (const InputError& e) {
    // The parts are listed; what segmentation (or the frame) cannot do is a finding, not a failure.
    std::cout << "not run: " << e.what() << "\n";
    return;
  }
  const SegmentReport& r = d.segmentation;
  if (!r.ran) {
    std::cout << "nothing to cut (no part labelled fuselage, or no closed body)\n";
    return;
  }
  std::printf("skin model on %d slices, barrel radius %.2f m, tolerance %.3f m; %zu skin triangles, %zu appendages "
              "(%zu triangles), %zu bumps left as skin\n",
              r.fitted_slices, r.barrel_radius, r.tolerance, r.skin_triangles, r.pieces.size(), r.appendage_triangles,
              r.bumps);
  if (r.pieces.empty()) return;
  std::printf("  %-16s %9s %10s  %-20s %8s %8s  %s\n", "class", "triangles", "area (m2)", "axial range (m)",
              "azimuth", "reach", "from part");
  for (const Appendage& a : r.pieces) {
    char range[48];
    std::snprintf(range, sizeof range, "%.2f .. %.2f", a.z_lo, a.z_hi);
    std::printf("  %-16s %9zu %10.2f  %-20s %7.0f° %7.2fm  %s\n", d.labels.name(a.label).c_str(), a.triangles, a.area,
                range, a.azimuth_deg, a.reach, a.part.c_str());
  }
}

void runInspect(const InspectOptions& o) {
  const Rules rules = o.rules.empty() ? Rules::builtin() : Rules::load(o.rules);
  ImportSettings s;
  s.max_triangles = o.max_triangles;
  ImportStats st;
  const LabelledMesh mesh = mesh_plugin::importMesh(o.mesh, rules, s, &st);
  std::cout << o.mesh << ": " << mesh.parts.size() << " parts, rules from " << rules.source() << "\n";
  std::printf("%-36s %-20s %9s  %-44s %-16s %s\n", "part", "material", "triangles", "bounding box min / max (m)",
              "label", "decided by");
  std::vector<std::size_t> per_label(256, 0);
  std::size_t dropped = 0;
  for (const MeshPart& p : mesh.parts) {
    const std::string box = fmt("%.2f %.2f %.2f", p.bbox_min.x(), p.bbox_min.y(), p.bbox_min.z()) + " / " +
                            fmt("%.2f %.2f %.2f", p.bbox_max.x(), p.bbox_max.y(), p.bbox_max.z());
    const std::string label = p.dropped ? "(dropped)" : rules.labels().name(p.label);
    std::printf("%-36s %-20s %9zu  %-44s %-16s %s\n", p.name.c_str(), p.material.c_str(), p.triangles, box.c_str(),
                label.c_str(), p.rule.c_str());
    if (p.dropped)
      dropped += p.triangles;
    else
      per_label[p.label] += p.triangles;
  }
  std::cout << "\ntotals: " << st.triangles_read << " triangles read, " << st.triangles_kept << " kept, " << dropped
            << " dropped by rules, " << st.degenerate_removed << " degenerate or duplicated removed, "
            << st.duplicate_points_merged << " duplicated vertices merged\n";
  for (const LabelInfo& l : rules.labels().all())
    if (per_label[l.id] > 0)
      std::cout << "  " << l.name << ": " << per_label[l.id] << " triangles"
                << (l.traversable ? " (traversable)" : "") << "\n";
  printSegmentation(o);
}

}  // namespace

void addInspect(CLI::App& app, Output&) {
  auto o = std::make_shared<InspectOptions>();
  CLI::App* sub = app.add_subcommand("inspect", "List a mesh's parts, their size and the label the rules give them");
  sub->add_option("mesh", o->mesh, "Mesh file (any format assimp reads: OBJ, PLY, STL, glTF, FBX, AC3D, ...)")
      ->required();
  sub->add_option("--rules", o->rules, "Rules file (YAML) mapping part names to labels; default: built-in rules");
  sub->add_option("--segment", o->segment, "Also list what segmentation from geometry finds: auto, geometry or rules (none)")
      ->capture_default_str();
  sub->add_option("--max-triangles", o->max_triangles, "Refuse meshes with more triangles than this")
      ->capture_default_str();
  sub->callback([o] { runInspect(*o); });
}

}  // namespace climbcover::cli
