// `prepare`: a new aircraft, once. Mesh (any format) with rules, or a
// point cloud (labelled, or a scan that segmentation labels), in; grid assets out (paper section 3.2):
//
//   import (+rules) -> densify -> axis frame -> normals -> unfold -> assets
//
// Each step is a library call of its own stage; this file only orders them,
// picks the defaults that depend on earlier results, and times them.
#pragma once
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "climbcover/core/cloud.hpp"
#include "climbcover/grid/axis_frame.hpp"
#include "climbcover/grid/unfold.hpp"
#include "climbcover/io/assets_io.hpp"
#include "climbcover/mesh/labelled_mesh.hpp"
#include "climbcover/segment/radius_guard.hpp"
#include "climbcover/segment/segment_mesh.hpp"

namespace climbcover {

enum class SurfaceMode {
  kPaper,  // R = the largest radius among the cell's points (the paper's rule)
  kExact,  // R = outermost hit of a ray through the cell centre (mesh input only)
};
SurfaceMode parseSurfaceMode(const std::string& text);  // "paper" | "exact"; InputError naming --surface
std::string surfaceModeName(SurfaceMode m);

struct PrepareSettings {
  std::string rules;              // rules file; empty: built-in rules
  FrameSettings frame;
  UnfoldSettings unfold;
  SurfaceMode surface = SurfaceMode::kPaper;
  SegmentSettings segment;        // --segment auto|geometry|rules (segment_mesh.hpp)
  double max_edge = 0;            // metres; <= 0: half the smaller of dz and rho_max * dtheta
  int normal_neighbours = 16;     // k nearest neighbours of the PCA normal
  std::size_t max_triangles = 20'000'000;
  std::size_t max_points = 200'000'000;
};

struct StepTime {
  std::string step;
  double ms = 0;
};

struct PrepareResult {
  io::AssetsFile assets;
  LabelledCloud cloud;            // dense, labelled, with normals (cloud.pcd)
  UnfoldReport report;
  std::vector<StepTime> timings;
  double max_edge = 0;            // as used (mesh input)
  SegmentReport segmentation;     // what geometry found (ran == false: not run or nothing to cut)
  RadiusGuard guard;              // R checked after unfolding (radius_guard.hpp)
  std::size_t input_triangles = 0;
  bool from_mesh = false;
  bool labelled_cloud = true;     // cloud input: false for a scan without a label field (segmented)
};

using Progress = std::function<void(const std::string&)>;

// True for .pcd, and for a .ply whose header declares no face.
bool isPointCloudFile(const std::filesystem::path& input);

// Runs the pipeline in memory. Throws InputError for bad input or options.
PrepareResult prepare(const std::filesystem::path& input, const PrepareSettings& settings,
                      const Progress& progress = {});

// The mesh part of the pipeline, shared with `densify`: import and densify,
// with the default max_edge worked out from a first frame.
struct DenseMesh {
  LabelledMesh mesh;
  LabelTable labels;
  LabelledCloud cloud;
  CylFrame frame;
  double max_edge = 0;
  std::size_t triangles_read = 0;
  SegmentReport segmentation;
};
DenseMesh importAndDensify(const std::filesystem::path& mesh, const PrepareSettings& settings,
                           const Progress& progress, std::vector<StepTime>* timings);

}  // namespace climbcover
