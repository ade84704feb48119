// Issue 15: PCL and VTK are mapped only by the commands that touch a point
// cloud (cloud/cloud_plugin.hpp), and no command maps OpenCV's imgcodecs
// (with GDAL and 130 more libraries; io/image_codec.hpp). Checked on the
// real binary: CLIMBCOVER_MAPS_OUT makes it copy /proc/self/maps on exit.
// Issue 15 again: assimp, yaml-cpp/RE2 and CGAL's GMP only for the commands
// that read a mesh or a rules file (mesh/mesh_plugin.hpp), tinygltf only for
// those that write a glTF (export/gltf_plugin.hpp); OpenCV (core, imgproc
// and their TBB, BLAS, LAPACK, X11...) only for those that draw
// (io/imaging_plugin.hpp).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../support/cli_shell.hpp"

namespace fs = std::filesystem;
using climbcover::test::ShellResult;
using climbcover::test::slurp;

namespace {

const std::string kData = std::string(CLIMBCOVER_SOURCE_DIR) + "/data/example/";

class LazyLoad : public ::testing::Test {
 protected:
  static fs::path dir() { return fs::temp_directory_path() / ("climbcover_lazy_" + std::to_string(::getpid())); }
  static std::string assets() { return (dir() / "assets").string(); }

  // Runs `args` and returns what the process had mapped when it ended.
  static std::string mapsOf(const std::string& args, const std::string& env = "") {
    const fs::path maps = dir() / "maps";
    fs::remove(maps);
    const ShellResult r = climbcover::test::run("--version >/dev/null; " + env + " CLIMBCOVER_MAPS_OUT=" +
                                                maps.string() + " " + CLIMBCOVER_EXE + " " + args);
    EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
    return slurp(maps);
  }

  // The prepared example at a coarse grid (the cloud command of the suite).
  static void SetUpTestSuite() {
    fs::remove_all(dir());
    fs::create_directories(dir());
    prepare_maps_ = new std::string(mapsOf("prepare " + kData + "aircraft.obj --rules " + kData +
                                           "rules.yaml --dtheta-deg 7.2 --dz 0.48 -q -o " + assets()));
  }
  static void TearDownTestSuite() {
    delete prepare_maps_;
    std::error_code ec;
    fs::remove_all(dir(), ec);
  }
  static std::string* prepare_maps_;

  // The commands that read neither a mesh, nor a rules file, nor a cloud:
  // what a user runs most, planning again from prepared assets. `tag`
  // keeps each test's outputs apart.
  static std::vector<std::string> assetCommands(const std::string& tag) {
    const std::string plan = (dir() / ("plan" + tag)).string();
    return {
        "--version",
        "info " + assets(),
        "plan -q --delta-j 1 " + assets() + " -o " + plan,
        "labels export " + assets() + " -o " + (dir() / ("labels" + tag + ".png")).string(),
        "track -q " + plan,
    };
  }
};
std::string* LazyLoad::prepare_maps_ = nullptr;

bool maps(const std::string& m, const char* lib) { return m.find(lib) != std::string::npos; }

TEST_F(LazyLoad, CloudCommandsMapPclThroughThePlugin) {
  // The oracle that the check below can fail: prepare writes cloud.pcd
  // with PCL, so it maps the plugin, PCL and VTK.
  ASSERT_FALSE(prepare_maps_->empty());
  EXPECT_TRUE(maps(*prepare_maps_, "climbcover-cloud.so"));
  EXPECT_TRUE(maps(*prepare_maps_, "libpcl_io"));
  EXPECT_TRUE(maps(*prepare_maps_, "libvtk"));
  EXPECT_TRUE(maps(*prepare_maps_, "climbcover-mesh.so"));
  EXPECT_TRUE(maps(*prepare_maps_, "libassimp"));
  EXPECT_TRUE(maps(*prepare_maps_, "libyaml-cpp"));
  EXPECT_TRUE(maps(*prepare_maps_, "libre2"));
  EXPECT_TRUE(maps(*prepare_maps_, "climbcover-tiff.so"));  // it writes normals.tiff and radius.tiff
  EXPECT_TRUE(maps(*prepare_maps_, "libtiff"));
  const std::string densify = mapsOf("densify " + kData + "aircraft.obj --rules " + kData + "rules.yaml -o " +
                                     (dir() / "cloud.pcd").string());
  EXPECT_TRUE(maps(densify, "libpcl_io"));
}

TEST_F(LazyLoad, OtherCommandsMapNeitherPclNorVtkNorImgcodecs) {
  const std::string plan = (dir() / "plan").string();
  std::vector<std::string> commands = assetCommands("");
  commands.push_back("labels import " + assets() + " " + (dir() / "labels.png").string());
  commands.push_back("inspect " + kData + "aircraft.obj --rules " + kData + "rules.yaml");
  commands.push_back("export " + plan + " --gltf " + (dir() / "plan.glb").string());
  for (const std::string& c : commands) {
    const std::string m = mapsOf(c);
    ASSERT_FALSE(m.empty()) << c;
    EXPECT_TRUE(maps(m, "libc.so")) << c;  // the dump is a real maps file
    for (const char* lib : {"libpcl", "libvtk", "climbcover-cloud.so", "libopencv_imgcodecs", "libgdal",
                            "climbcover-rosbag.so", "librosbag", "libpython3"})
      EXPECT_FALSE(maps(m, lib)) << c << " maps " << lib;
  }
}

const char* const kMeshLibs[] = {"climbcover-mesh.so", "libassimp", "libdraco", "libminizip",
                                 "libyaml-cpp",        "libre2",    "libgmp"};
const char* const kGltfLibs[] = {"climbcover-gltf.so", "libtinygltf", "libstb"};
// libtiff and what it maps: the assets' TIFFs are read without it (io/tiff_codec.hpp).
const char* const kTiffLibs[] = {"climbcover-tiff.so", "libtiff", "libwebp", "libzstd", "libLerc", "libjbig", "libjpeg"};

TEST_F(LazyLoad, CommandsThatReadNoMeshMapNeitherAssimpNorYamlNorGmpNorTinygltfNorLibtiff) {
  for (const std::string& c : assetCommands("-start")) {
    const std::string m = mapsOf(c);
    ASSERT_TRUE(maps(m, "libc.so")) << c;
    for (const char* lib : kMeshLibs) EXPECT_FALSE(maps(m, lib)) << c << " maps " << lib;
    for (const char* lib : kGltfLibs) EXPECT_FALSE(maps(m, lib)) << c << " maps " << lib;
    for (const char* lib : kTiffLibs) EXPECT_FALSE(maps(m, lib)) << c << " maps " << lib;
  }
}

TEST_F(LazyLoad, MeshAndGltfCommandsMapTheirPlugins) {
  // The oracles that the check above can fail: inspect reads a mesh and a
  // rules file, export --gltf writes a glTF.
  const std::string inspect = mapsOf("inspect " + kData + "aircraft.obj --rules " + kData + "rules.yaml");
  for (const char* lib : {"climbcover-mesh.so", "libassimp", "libyaml-cpp", "libre2"})
    EXPECT_TRUE(maps(inspect, lib)) << "inspect does not map " << lib;
  for (const char* lib : kGltfLibs) EXPECT_FALSE(maps(inspect, lib)) << "inspect maps " << lib;
  const std::string plan = (dir() / "plan-gltf").string();
  ASSERT_EQ(climbcover::test::run("plan -q --delta-j 1 " + assets() + " -o " + plan).status, 0);
  const std::string gltf = mapsOf("export " + plan + " --gltf " + (dir() / "p.glb").string());
  EXPECT_TRUE(maps(gltf, "climbcover-gltf.so"));
  EXPECT_TRUE(maps(gltf, "libtinygltf"));
  for (const char* lib : kMeshLibs) EXPECT_FALSE(maps(gltf, lib)) << "export --gltf maps " << lib;
}

// Issue 16: librosbag (and the Python it links) only for `export --ros`.
TEST_F(LazyLoad, ExportRosMapsRosbagThroughThePlugin) {
  const std::string plan = (dir() / "plan-ros").string();
  ASSERT_EQ(climbcover::test::run("plan -q --delta-j 1 " + assets() + " -o " + plan).status, 0);
  const std::string m = mapsOf("export " + plan + " --ros " + (dir() / "plan.bag").string());
  EXPECT_TRUE(maps(m, "climbcover-rosbag.so"));
  EXPECT_TRUE(maps(m, "librosbag_storage"));
  EXPECT_FALSE(maps(m, "libpcl"));
}

TEST_F(LazyLoad, MissingPluginIsOneLineExitOne) {
  const fs::path empty = dir() / "no-plugins";
  fs::create_directories(empty);
  // Reading the cloud prepare wrote: the first thing this command does
  // after reading the rules, which needs the mesh plugin (alone here).
  const fs::path only_mesh = dir() / "only-mesh-plugin";
  fs::create_directories(only_mesh);
  fs::create_symlink(fs::path(CLIMBCOVER_EXE).parent_path() / "climbcover-mesh.so", only_mesh / "climbcover-mesh.so");
  const ShellResult r = climbcover::test::run("--version >/dev/null; CLIMBCOVER_PLUGIN_DIR=" + only_mesh.string() + " " +
                                              CLIMBCOVER_EXE + " prepare -q " + assets() + "/cloud.pcd --rules " +
                                              kData + "rules.yaml -o " + (dir() / "c2").string());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(climbcover::test::lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("climbcover-cloud.so"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "c2"));
  // Commands that need no plugin do not care.
  EXPECT_EQ(climbcover::test::run("--version >/dev/null; CLIMBCOVER_PLUGIN_DIR=" + empty.string() + " " +
                                  CLIMBCOVER_EXE + " info " + assets())
                .status,
            0);
}

TEST_F(LazyLoad, MissingMeshOrGltfPluginIsOneLineExitOne) {
  const fs::path empty = dir() / "no-plugins";
  fs::create_directories(empty);
  const std::string env = "--version >/dev/null; CLIMBCOVER_PLUGIN_DIR=" + empty.string() + " " + CLIMBCOVER_EXE;
  const ShellResult r = climbcover::test::run(env + " inspect " + kData + "aircraft.obj");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(climbcover::test::lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("climbcover-mesh.so"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  // plan draws plan.png: the imaging plugin alone beside it.
  const fs::path only_imaging = dir() / "only-imaging-plugin";
  fs::create_directories(only_imaging);
  fs::create_symlink(fs::path(CLIMBCOVER_EXE).parent_path() / "climbcover-imaging.so",
                     only_imaging / "climbcover-imaging.so");
  const std::string plan = (dir() / "plan-np").string();
  ASSERT_EQ(climbcover::test::run("--version >/dev/null; CLIMBCOVER_PLUGIN_DIR=" + only_imaging.string() + " " +
                                  CLIMBCOVER_EXE + " plan -q --delta-j 1 " + assets() + " -o " + plan)
                .status,
            0);
  const ShellResult g = climbcover::test::run(env + " export " + plan + " --gltf " + (dir() / "np.glb").string());
  EXPECT_EQ(g.status, 1) << g.err;
  EXPECT_EQ(climbcover::test::lines(g.err), 1u) << g.err;
  EXPECT_NE(g.err.find("climbcover-gltf.so"), std::string::npos) << g.err;
  EXPECT_FALSE(fs::exists(dir() / "np.glb"));
}

// OpenCV and what Debian's build of it maps: none of it without drawing.
const char* const kOpenCvLibs[] = {"climbcover-imaging.so", "libopencv", "libtbb", "libblas", "liblapack",
                                   "libgfortran", "libX11", "libGLX"};

TEST_F(LazyLoad, CommandsThatDrawNothingMapNoOpenCv) {
  const std::string plan = (dir() / "plan-nocv").string();
  ASSERT_EQ(climbcover::test::run("plan -q --delta-j 1 " + assets() + " -o " + plan).status, 0);
  for (const std::string& c : {std::string("--version"), "info " + assets(), "track -q " + plan,
                               "export " + plan + " --gltf " + (dir() / "nocv.glb").string()}) {
    const std::string m = mapsOf(c);
    ASSERT_TRUE(maps(m, "libc.so")) << c;
    for (const char* lib : kOpenCvLibs) EXPECT_FALSE(maps(m, lib)) << c << " maps " << lib;
  }
}

TEST_F(LazyLoad, DrawingCommandsMapOpenCvThroughThePlugin) {
  // The oracles that the check above can fail: plan draws plan.png, labels
  // export the legend.
  const std::string plan = mapsOf("plan -q --delta-j 1 " + assets() + " -o " + (dir() / "plan-cv").string());
  const std::string labels = mapsOf("labels export " + assets() + " -o " + (dir() / "cv.png").string());
  for (const std::string* m : {&plan, &labels}) {
    EXPECT_TRUE(maps(*m, "climbcover-imaging.so"));
    EXPECT_TRUE(maps(*m, "libopencv_imgproc"));
    EXPECT_FALSE(maps(*m, "libopencv_imgcodecs"));
  }
}

TEST_F(LazyLoad, MissingImagingPluginIsOneLineExitOne) {
  const fs::path empty = dir() / "no-plugins";
  fs::create_directories(empty);
  const std::string env = "--version >/dev/null; CLIMBCOVER_PLUGIN_DIR=" + empty.string() + " " + CLIMBCOVER_EXE;
  const fs::path out = dir() / "plan-noimaging";
  for (const std::string& c : {"plan -q --delta-j 1 " + assets() + " -o " + out.string(),
                               "labels export " + assets() + " -o " + (dir() / "noimaging.png").string()}) {
    const ShellResult r = climbcover::test::run(env + " " + c);
    EXPECT_EQ(r.status, 1) << c << "\n" << r.err;
    EXPECT_EQ(climbcover::test::lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("climbcover-imaging.so"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir() / "noimaging.png"));
}

}  // namespace
