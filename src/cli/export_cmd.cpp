// `climbcover export PLAN_DIR --ros FILE.bag --gltf FILE.glb`: the plan for
// a ROS robot or rviz (a bag of nav_msgs/Path, markers and the simulated
// track) and for any 3D viewer (a binary glTF scene). Reads the plan folder
// back (re-planned and checked against path.csv), its track.csv and
// coverage result when present; each file is written beside itself and
// renamed into place. docs/export.md says what the files hold.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "climbcover/core/error.hpp"
#include "climbcover/export/coverage_json.hpp"
#include "climbcover/export/gltf_plugin.hpp"
#include "climbcover/export/plan_folder.hpp"
#include "climbcover/export/ros_bag.hpp"
#include "climbcover/export/scene_builder.hpp"
#include "climbcover/io/atomic_dir.hpp"
#include "climbcover/render/track_csv.hpp"
#include "commands.hpp"

namespace climbcover::cli {
namespace fs = std::filesystem;
namespace {

struct ExportOptions {
  std::string plan_dir, assets, ros, gltf;
};

// Before any work: an output must land in an existing folder, under a name
// that says what it is.
void checkOutput(const std::string& option, const std::string& file, const char* extension) {
  if (file.empty()) return;
  const fs::path f(file);
  const std::string named = option + " " + file;
  if (f.extension() != extension) throw InputError(named, std::string("the file name must end in ") + extension);
  const fs::path parent = f.has_parent_path() ? f.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw InputError(named, "the folder " + parent.string() + " does not exist (export creates no folders)");
  if (fs::is_directory(f, ec)) throw InputError(named, "is a folder");
}

io::SceneInputs sceneInputs(const io::PlanFolder& plan, const Output& out) {
  io::SceneInputs in;
  std::error_code ec;
  const fs::path track_file = plan.plan_dir / "track.csv";
  if (fs::exists(track_file, ec)) {
    const render::Track t = render::parseTrackCsv(io::readFile(track_file), track_file.string());
    for (const render::TrackSample& s : t.samples) in.track.push_back({s.time_s, {s.position, s.orientation}});
    out.progress("export: " + std::to_string(in.track.size()) + " track poses from " + track_file.string());
  }
  const fs::path coverage_file = plan.plan_dir / io::kCoverageJsonFile;
  if (fs::exists(coverage_file, ec)) {
    in.unscanned = io::readUnscannedPatches(io::readFile(coverage_file), coverage_file.string(), plan.assets.geometry);
    out.progress("export: " + std::to_string(in.unscanned.size()) + " unscanned patches from " + coverage_file.string());
  }
  return in;
}

void runExport(const ExportOptions& o, const Output& out) {
  if (o.ros.empty() && o.gltf.empty()) throw InputError("export", "give --ros FILE.bag, --gltf FILE.glb or both");
  if (!o.ros.empty() && !o.gltf.empty() && fs::path(o.ros) == fs::path(o.gltf))
    throw InputError("--ros " + o.ros, "is also --gltf's file");
  checkOutput("--ros", o.ros, ".bag");
  checkOutput("--gltf", o.gltf, ".glb");
  const fs::path plan_dir = o.plan_dir;
  std::error_code ec;
  if (!fs::is_directory(plan_dir, ec)) throw InputError(plan_dir.string(), "is not a folder (pass the folder `plan` wrote)");
  if (!io::isPlanFolder(plan_dir))
    throw InputError((plan_dir / "plan.json").string(), "not found: " + plan_dir.string() + " is not a plan folder");
  const io::PlanFolder plan = io::loadPlanFolder(plan_dir, o.assets);
  const io::Scene scene = io::buildScene(plan.assets, plan.plan, sceneInputs(plan, out));

  if (!o.gltf.empty()) {
    io::writeFileAtomic(o.gltf, io::gltf_plugin::gltfBinary(scene, std::string("climbcover ") + CLIMBCOVER_VERSION));
    std::cout << o.gltf << "\n";
  }
  if (!o.ros.empty()) {
    io::writeFileAtomicWith(o.ros, [&](const fs::path& tmp) {
      try {
        io::writeRosBag(scene, tmp);
      } catch (const InputError& e) {  // name the file asked for, not the hidden sibling
        std::string m = e.what();
        for (std::size_t at = m.find(tmp.string()); at != std::string::npos; at = m.find(tmp.string()))
          m.replace(at, tmp.string().size(), o.ros);
        throw InputError(m);
      }
    });
    std::cout << o.ros << "\n";
  }
}

}  // namespace

void addExport(CLI::App& app, Output& out) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* sub = app.add_subcommand(
      "export", "Write a plan as a ROS bag (nav_msgs/Path, markers, track) and/or a binary glTF scene");
  sub->add_option("plan", o->plan_dir, "Plan folder (what plan wrote; its track.csv and coverage.json are used when present)")
      ->required();
  sub->add_option("--ros", o->ros, "ROS 1 bag to write (FILE.bag; its folder must exist)");
  sub->add_option("--gltf", o->gltf, "Binary glTF 2.0 scene to write (FILE.glb; its folder must exist)");
  sub->add_option("--assets", o->assets, "Grid assets folder, when plan.json's recorded one has moved");
  sub->add_flag("-q,--quiet", out.quiet, "No progress on stderr");
  sub->callback([o, &out] { runExport(*o, out); });
}

}  // namespace climbcover::cli
