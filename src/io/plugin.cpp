#include "climbcover/io/plugin.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

namespace climbcover::io {
namespace {

std::mutex mutex;
std::map<std::string, const void*>& loaded() {
  static std::map<std::string, const void*> m;
  return m;
}

std::string exeDir() {
  std::vector<char> buf(4096);
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) return {};
  std::string p(buf.data(), std::size_t(n));
  const auto slash = p.rfind('/');
  return slash == std::string::npos ? std::string() : p.substr(0, slash);
}

std::vector<std::string> searchDirs() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("CLIMBCOVER_PLUGIN_DIR"); env && *env) return {env};
  if (std::string d = exeDir(); !d.empty()) dirs.push_back(std::move(d));
#ifdef CLIMBCOVER_PLUGIN_BUILD_DIR
  dirs.emplace_back(CLIMBCOVER_PLUGIN_BUILD_DIR);
#endif
  return dirs;
}

}  // namespace

std::string pluginSearchPath() {
  std::string s;
  for (const std::string& d : searchDirs()) s += (s.empty() ? "" : ":") + d;
  return s;
}

bool pluginLoaded(const std::string& file) {
  std::lock_guard<std::mutex> lock(mutex);
  return loaded().count(file) > 0;
}

const void* loadPluginTable(const std::string& file, const char* entry, std::uint32_t abi, const char* needed_for) {
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = loaded().find(file); it != loaded().end()) return it->second;
  const std::string what = std::string(" (needed for ") + needed_for + ")";
  std::string path, first_error;
  void* handle = nullptr;
  for (const std::string& dir : searchDirs()) {
    path = dir + "/" + file;
    if (::access(path.c_str(), F_OK) != 0) continue;
    // RTLD_NOW: a plugin with a missing dependency fails here, with the
    // library's name, not at the first call into it. RTLD_LOCAL: its copies
    // of the static libraries stay its own.
    handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle) break;
    const char* err = ::dlerror();
    if (first_error.empty()) first_error = err ? err : path;
  }
  if (!handle) {
    if (!first_error.empty()) throw PluginError("cannot load the plugin " + file + what + ": " + first_error);
    throw PluginError("the plugin " + file + what + " is missing: it belongs next to the climbcover executable (looked in " +
                      pluginSearchPath() + "); reinstall climbcover or rebuild it");
  }
  using Entry = const void* (*)();
  const auto fn = reinterpret_cast<Entry>(::dlsym(handle, entry));
  if (!fn) throw PluginError(path + " is not a climbcover plugin" + what + ": it has no " + entry);
  const void* table = fn();
  std::uint32_t got = 0;
  if (table) std::memcpy(&got, table, sizeof got);
  if (!table || got != abi)
    throw PluginError(path + " was built for another version of climbcover" + what + " (interface " +
                      std::to_string(got) + ", this build needs " + std::to_string(abi) + "); reinstall climbcover");
  loaded()[file] = table;
  return table;
}

}  // namespace climbcover::io
