#include "climbcover/prepare/prepare.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "climbcover/cloud/cloud_plugin.hpp"
#include "climbcover/cloud/normals.hpp"
#include "climbcover/core/error.hpp"
#include "climbcover/mesh/mesh_plugin.hpp"
#include "climbcover/mesh/rules.hpp"
#include "climbcover/segment/grid_clusters.hpp"
#include "climbcover/segment/segment_cloud.hpp"

namespace climbcover {
namespace fs = std::filesystem;
namespace {

// Metres: the gaps a segmented scan's footprint outlines may have, where a
// thin trailing edge runs within the skin tolerance (closed before filling).
constexpr double kScanOutlineGap = 1.5;

class Timer {
 public:
  Timer(std::vector<StepTime>* out, std::string step) : out_(out), step_(std::move(step)) {}
  ~Timer() {
    if (out_)
      out_->push_back({step_, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_).count()});
  }

 private:
  std::vector<StepTime>* out_;
  std::string step_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

void say(const Progress& p, const std::string& s) {
  if (p) p(s);
}

// Errors about the data itself (no fuselage, ...) come from stages that do
// not know the file; name it here. Option errors already name the option.
template <class F>
auto namingInput(const fs::path& input, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind("--", 0) == 0) throw;
    throw InputError(input.string(), what);
  }
}

std::string lowerExt(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

Rules loadRules(const PrepareSettings& s) { return s.rules.empty() ? Rules::builtin() : Rules::load(s.rules); }

// Default max_edge: half the smaller of dz and the arc rho_max * dtheta.
double defaultMaxEdge(const PrepareSettings& s, double rho_max) {
  const double rows = std::max(1.0, std::round(360.0 / s.unfold.dtheta_deg));
  const double dtheta = 2 * M_PI / rows;
  return 0.5 * std::min(s.unfold.dz, rho_max > 0 ? rho_max * dtheta : s.unfold.dz);
}

void checkScale(double m, const fs::path& input) {
  // Points become floats: beyond ~1e6 m their spacing exceeds a millimetre.
  // Checked on the coordinates as read, before repair: far out, float
  // rounding can collapse every triangle, and "degenerate" would hide why.
  if (m > 1e6)
    throw InputError(input.string(), "coordinates reach " + std::to_string(m) +
                                         ": too large for a model in metres (scale or recentre it)");
}

nlohmann::json frameOptions(const PrepareSettings& s) {
  nlohmann::json j;
  j["axis"] = s.frame.axis.name();
  if (s.frame.up) j["up"] = {s.frame.up->x(), s.frame.up->y(), s.frame.up->z()};
  if (s.frame.origin) j["origin"] = {s.frame.origin->x(), s.frame.origin->y(), s.frame.origin->z()};
  return j;
}

// One progress line for the skin model, one per piece.
void sayPieces(const Progress& progress, const LabelTable& labels, const SegmentReport& r, const std::string& unit) {
  if (r.ran)
    say(progress, "segment: skin model on " + std::to_string(r.fitted_slices) + " slices, barrel radius " +
                      std::to_string(r.barrel_radius) + " m; " + std::to_string(r.pieces.size()) + " appendages, " +
                      std::to_string(r.appendage_triangles) + " " + unit +
                      (r.stray_points ? "; " + std::to_string(r.stray_points) + " stray points dropped" : ""));
  for (const Appendage& a : r.pieces)
    say(progress, "segment:   " + labels.name(a.label) + ": " + std::to_string(a.triangles) + " " + unit + ", " +
                      std::to_string(a.area) + " m2, axial " + std::to_string(a.z_lo) + " .. " + std::to_string(a.z_hi) +
                      " m, azimuth " + std::to_string(a.azimuth_deg) + " deg, reach " + std::to_string(a.reach) +
                      " m, flatness " + std::to_string(a.flatness));
}

// Cuts the skin parts of d.mesh into skin and appendages (segment_mesh.hpp);
// true when a triangle changed label.
bool segment(DenseMesh& d, const PrepareSettings& s, double h, const fs::path& input, const Progress& progress,
             std::vector<StepTime>* timings) {
  Timer t(timings, "segment");
  const bool geometry = s.segment.mode == SegmentMode::kGeometry;
  std::vector<bool> segmentable(d.mesh.parts.size(), false);
  for (std::size_t p = 0; p < d.mesh.parts.size(); ++p) {
    const MeshPart& part = d.mesh.parts[p];
    segmentable[p] = !part.dropped && (geometry || part.label == label::kFuselage);
  }
  // The skin model is fitted to the points that may be skin: every kept
  // part's in geometry mode, the fuselage's otherwise; sampled at least two
  // to a model slice whatever the grid, so that a coarse grid segments as
  // the paper's does. At 0.36 m (a 0.72 m grid) a slice's sectors were
  // thin and the model followed the A330-MRTT's boom along the narrow tail
  // cone (no boom piece: IoU 0.754 against 0.974). Past --max-points, the
  // grid's own samples. Its time is the segment step's.
  const double fine = 0.5 * s.segment.skin.slice;
  LabelledCloud finer;
  if (h > fine * 1.001) {
    try {
      finer = mesh_plugin::densify(d.mesh, fine, s.max_points);
    } catch (const InputError&) {
      finer = {};
    }
  }
  const LabelledCloud& from = finer.size() > 0 ? finer : d.cloud;
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(from.size());
  for (std::size_t k = 0; k < from.size(); ++k)
    if (geometry || from.labels[k] == label::kFuselage) pts.push_back(from.points[k].cast<double>());
  d.segmentation = namingInput(input, [&] { return segmentMesh(d.mesh, d.labels, d.frame, pts, segmentable, s.segment); });
  sayPieces(progress, d.labels, d.segmentation, "triangles");
  return d.segmentation.changed;
}

// A scan without labels (segment_cloud.hpp): appendage points take their
// class's label, then the frame is fitted again to the skin alone.
void segmentScan(PrepareResult& r, LabelTable& labels, CylFrame& frame, const PrepareSettings& s, const fs::path& input,
                 const Progress& progress) {
  if (s.segment.mode == SegmentMode::kRules)
    throw InputError(input.string(), "has no label field: --segment rules needs labelled points (auto or geometry "
                                     "finds the skin and the appendages)");
  Timer t(&r.timings, "segment");
  // Euclidean clustering on a grid: PCL's partition without its kd-tree's
  // cost (grid_clusters.hpp).
  const Clusterer cluster = gridClusters;
  say(progress, "segment: no label field; finding the skin and the appendages (Euclidean clustering)");
  // A scan may see one side only: a slice is fitted from a third of its
  // sectors (a mesh is closed: half).
  SegmentSettings ss = s.segment;
  ss.skin.min_filled = std::min(ss.skin.min_filled, ss.skin.bins / 3);
  r.segmentation = namingInput(input, [&] { return segmentCloud(r.cloud, labels, frame, ss, cluster); });
  sayPieces(progress, labels, r.segmentation, "points");
  frame = namingInput(input, [&] { return chooseFrame(r.cloud, labels, s.frame); });
}

}  // namespace

SurfaceMode parseSurfaceMode(const std::string& text) {
  if (text == "paper") return SurfaceMode::kPaper;
  if (text == "exact") return SurfaceMode::kExact;
  throw InputError("--surface", "'" + text + "' is not paper or exact");
}

std::string surfaceModeName(SurfaceMode m) { return m == SurfaceMode::kExact ? "exact" : "paper"; }

bool isPointCloudFile(const fs::path& input) {
  const std::string ext = lowerExt(input);
  if (ext == ".pcd") return true;
  if (ext != ".ply") return false;
  std::ifstream in(input, std::ios::binary);
  std::string line;
  for (int n = 0; n < 2000 && std::getline(in, line); ++n) {
    if (line.rfind("end_header", 0) == 0) break;
    std::istringstream ls(line);
    std::string a, b;
    long count = 0;
    if (ls >> a >> b >> count && a == "element" && b == "face" && count > 0) return false;
  }
  return true;
}

DenseMesh importAndDensify(const fs::path& input, const PrepareSettings& s, const Progress& progress,
                           std::vector<StepTime>* timings) {
  DenseMesh d;
  const bool segmenting = s.segment.mode != SegmentMode::kRules;
  // Segmentation keeps the parts the built-in rules do not name (a body
  // called "388") to cut them. A rules file's own default is the user's
  // decision (`default: fuselage` asks for the same), so it stands.
  const Rules rules = segmenting && s.rules.empty() ? loadRules(s).keepingUnnamed(label::kFuselage) : loadRules(s);
  d.labels = rules.labels();
  {
    Timer t(timings, "import");
    say(progress, "import: reading " + input.string() + " (rules: " + rules.source() + ")");
    ImportSettings is;
    is.max_triangles = s.max_triangles;
    ImportStats st;
    d.mesh = mesh_plugin::importMesh(input, rules, is, &st);
    d.triangles_read = st.triangles_read;
    checkScale(st.max_abs_coordinate, input);
    if (d.mesh.faces.empty()) {
      // Kept parts whose every triangle repair removed are not the rules' fault.
      const bool kept = std::any_of(d.mesh.parts.begin(), d.mesh.parts.end(), [](const MeshPart& p) { return !p.dropped; });
      throw InputError(input.string(), kept ? "every triangle of the kept parts is degenerate or duplicated (" +
                                                  std::to_string(st.degenerate_removed) + " removed by repair)"
                                            : "no part is kept by the rules (every part was dropped)");
    }
    say(progress, "import: " + std::to_string(st.triangles_kept) + " triangles kept of " +
                      std::to_string(st.triangles_read) + " in " + std::to_string(d.mesh.parts.size()) + " parts");
  }
  // The default edge length needs rho_max, which needs the frame, which is
  // best found on a dense cloud: densify at dz/2 first, and again finer in
  // the rare case where the arc rho_max * dtheta is the smaller bound.
  double h = s.max_edge > 0 ? s.max_edge : 0.5 * s.unfold.dz;
  for (int pass = 0; pass < 2; ++pass) {
    {
      Timer t(timings, pass == 0 ? "densify" : "densify (finer)");
      say(progress, "densify: splitting edges longer than " + std::to_string(h) + " m");
      d.cloud = mesh_plugin::densify(d.mesh, h, s.max_points);
    }
    {
      Timer t(timings, "frame");
      d.frame = namingInput(input, [&] { return chooseFrame(d.cloud, d.labels, s.frame); });
    }
    if (pass == 0 && segmenting && segment(d, s, h, input, progress, timings)) {
      // Appendages are no longer fuselage: the body, its frame and rho_max change.
      {
        Timer t(timings, "densify (segmented)");
        d.cloud = mesh_plugin::densify(d.mesh, h, s.max_points);
      }
      Timer t(timings, "frame");
      d.frame = namingInput(input, [&] { return chooseFrame(d.cloud, d.labels, s.frame); });
    }
    d.max_edge = h;
    if (s.max_edge > 0) break;
    const BodyExtent body = bodyExtent(d.cloud, d.frame, d.labels);
    const double wanted = defaultMaxEdge(s, body.rho_max);
    if (wanted >= h * 0.999) break;
    h = wanted;
  }
  say(progress, "densify: " + std::to_string(d.cloud.size()) + " points");
  return d;
}

PrepareResult prepare(const fs::path& input, const PrepareSettings& s, const Progress& progress) {
  validate(s.unfold);
  PrepareResult r;
  LabelTable labels;
  CylFrame frame;
  DenseMesh dense;
  r.from_mesh = !isPointCloudFile(input);
  if (r.from_mesh) {
    dense = importAndDensify(input, s, progress, &r.timings);
    labels = dense.labels;
    frame = dense.frame;
    r.cloud = std::move(dense.cloud);
    r.max_edge = dense.max_edge;
    r.segmentation = dense.segmentation;
    r.input_triangles = dense.triangles_read;
  } else {
    if (s.surface == SurfaceMode::kExact)
      throw InputError("--surface", "exact needs a mesh; " + input.string() + " is a point cloud");
    labels = loadRules(s).labels();
    CloudRead read;
    {
      Timer t(&r.timings, "read cloud");
      say(progress, "read: " + input.string());
      read = cloud::readCloud(input, labels, s.max_points);
    }
    r.cloud = std::move(read.cloud);
    r.labelled_cloud = read.labelled;
    frame = namingInput(input, [&] { return chooseFrame(r.cloud, labels, s.frame); });
    if (!read.labelled) segmentScan(r, labels, frame, s, input, progress);
  }
  if (r.cloud.hasNormals()) {
    orientOutward(r.cloud, frame);  // face normals of the mesh, or the cloud file's own
  } else {
    Timer t(&r.timings, "normals");
    say(progress, "normals: PCA over " + std::to_string(s.normal_neighbours) + " neighbours (PCL)");
    NormalSettings ns;
    ns.k_neighbours = s.normal_neighbours;
    cloud::estimateNormals(r.cloud, frame, ns);
  }
  UnfoldResult u;
  {
    Timer t(&r.timings, "unfold");
    if (s.surface == SurfaceMode::kPaper) {
      say(progress, "unfold: largest radius per cell (paper rule)");
      UnfoldSettings us = s.unfold;
      // A segmented scan's root outlines have gaps (enclosure.hpp): closed
      // over about a metre (kScanOutlineGap), at least one cell each side.
      if (r.segmentation.changed && !r.from_mesh)
        us.close_footprints = std::max(1, int(std::lround(0.5 * kScanOutlineGap / s.unfold.dz)));
      u = namingInput(input, [&] { return unfold(r.cloud, frame, labels, us); });
    } else {
      say(progress, "unfold: one ray per cell centre (exact surface)");
      const BodyExtent body = bodyExtent(r.cloud, frame, labels);
      const auto range = namingInput(input, [&] { return axialRange(s.unfold, body); });
      const GridGeometry g = makeGeometry(s.unfold, range[0], range[1]);
      const double tol = attachTolerance(s.unfold, g, body.rho_max);
      const PackedSamples hits = mesh_plugin::castCellRays(dense.mesh, frame, g);
      u = unfoldSamples(hits, frame, g, labels, s.unfold, tol);
      u.report.points_total = r.cloud.size();
    }
  }
  r.report = u.report;
  r.assets.grid = std::move(u.grid);
  r.guard = checkRadius(r.assets.grid);

  nlohmann::json src;
  src["input"] = input.string();
  src["sha256"] = io::sha256FileHex(input);
  src["kind"] = r.from_mesh ? "mesh" : r.labelled_cloud ? "cloud" : "unlabelled cloud";
  src["rules"] = s.rules.empty() ? std::string("built-in") : s.rules;
  if (!s.rules.empty()) src["rules_sha256"] = io::sha256FileHex(s.rules);
  nlohmann::json opt;
  opt["surface"] = surfaceModeName(s.surface);
  opt["dtheta_deg"] = s.unfold.dtheta_deg;
  opt["dz"] = s.unfold.dz;
  opt["seam_deg"] = s.unfold.seam_deg;
  if (s.unfold.z_range) opt["z_range"] = {(*s.unfold.z_range)[0], (*s.unfold.z_range)[1]};
  opt["attach_tol"] = u.report.attach_tol;
  opt["tie_break"] = tieBreakName(s.unfold.tie_break);
  opt["segment"] = segmentModeName(s.segment.mode);
  opt["frame"] = frameOptions(s);
  if (r.from_mesh) opt["max_edge"] = r.max_edge;
  opt["normal_neighbours"] = s.normal_neighbours;
  src["options"] = opt;
  src["points"] = r.cloud.size();
  if (r.segmentation.changed) src["segmentation"] = {{"appendages", r.segmentation.pieces.size()},
                                                     {r.from_mesh ? "triangles" : "points", r.segmentation.appendage_triangles},
                                                     {"tolerance", r.segmentation.tolerance}};
  src["guard"] = {{"suspect_cells", r.guard.suspect_cells}, {"max_jump", r.guard.max_jump},
                  {"model_cells", r.guard.model_cells}, {"max_deviation", r.guard.max_deviation}};
  src["holes"] = {{"filled", u.report.holes_filled}, {"empty", u.report.holes_left_empty}};
  r.assets.source = src;
  return r;
}

}  // namespace climbcover
