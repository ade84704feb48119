#include "climbcover/export/ros_bag.hpp"

#include <dlfcn.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "climbcover/core/error.hpp"

namespace climbcover::io {
namespace fs = std::filesystem;
namespace {

// The module beside the executable (build/ or an install's bin/), else in
// the build tree it was configured in (test programs live in build/tests/).
RosBagEntry loadEntry() {
  static RosBagEntry entry = [] {
    std::vector<fs::path> candidates;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) candidates.push_back(exe.parent_path() / kRosBagModule);
    candidates.push_back(fs::path(CLIMBCOVER_MODULE_DIR) / kRosBagModule);
    std::string errors;
    for (const fs::path& c : candidates) {
      if (!fs::exists(c, ec)) continue;
      // Never closed: rosbag's and boost's static objects must outlive us.
      void* handle = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        errors += std::string(" ") + ::dlerror();
        continue;
      }
      if (void* f = ::dlsym(handle, kRosBagEntry)) return reinterpret_cast<RosBagEntry>(f);
      errors += " " + c.string() + " has no " + kRosBagEntry;
    }
    throw std::runtime_error(std::string("cannot load the ROS bag writer ") + kRosBagModule + " (looked beside " +
                             exe.string() + " and in " + CLIMBCOVER_MODULE_DIR + ")" + errors);
  }();
  return entry;
}

}  // namespace

void writeRosBag(const Scene& scene, const fs::path& file) {
  const RosBagEntry entry = loadEntry();
  char error[1024] = {0};
  if (entry(&scene, file.c_str(), error, sizeof error) != 0) throw InputError(file.string(), std::string("rosbag: ") + error);
}

}  // namespace climbcover::io
