// Heavy dependencies live in plugins: MODULE libraries installed next to the
// climbcover binary and mapped on first use, so that a command which does not
// need them does not pay for loading them. PCL with its 29 VTK libraries took
// most of the 0.4 s start-up of every command (docs/performance.md, "CLI
// start-up"); the cloud stage is the first plugin (cloud/cloud_plugin.hpp).
//
// A plugin exports one C function, `entry`, returning a pointer to a table of
// plain function pointers whose first member is `std::uint32_t abi`. The
// table's types are climbcover's plain data (LabelledCloud, paths, vectors):
// no type of the heavy library crosses the boundary, so the callers compile
// without its headers. Exceptions (InputError) propagate through the table's
// functions as through any call: plugin and binary share libstdc++.
//
// How to add one (see docs/architecture.md, "Plugins"): a table struct with
// `static constexpr std::uint32_t kAbi`, a MODULE built with
// `climbcover_plugin()` (src/CMakeLists.txt) that defines the entry with
// CLIMBCOVER_PLUGIN_ENTRY, and forwarding functions that call
// `io::plugin<Table>(file, entry, what)`.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace climbcover::io {

// A plugin that cannot be found or loaded, or that does not match this
// build (another version's file). Not the user's input: main prints the
// message and exits 1.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The folders searched for `file`: $CLIMBCOVER_PLUGIN_DIR alone when set;
// else the folder of the running executable (/proc/self/exe), then the
// build folder it was compiled in (so that test executables in
// build/tests/... find the plugins of their own build).
std::string pluginSearchPath();

// Loads `file` (once per process and file; later calls return the same
// table) and returns what its `entry` returns, after checking that the
// table's first member equals `abi`. `needed_for` completes the message
// ("reading point clouds") when that fails. Throws PluginError.
const void* loadPluginTable(const std::string& file, const char* entry, std::uint32_t abi, const char* needed_for);

// True once `file` has been loaded by this process (for tests and timings).
bool pluginLoaded(const std::string& file);

template <class Table>
const Table& plugin(const char* file, const char* entry, const char* needed_for) {
  static const Table* table = static_cast<const Table*>(loadPluginTable(file, entry, Table::kAbi, needed_for));
  return *table;
}

}  // namespace climbcover::io

// Defines the plugin's entry point `name` returning `&table` (exported; every
// other symbol of the module is hidden, see climbcover_plugin()).
#define CLIMBCOVER_PLUGIN_ENTRY(name, table) \
  extern "C" __attribute__((visibility("default"))) const void* name() { return &(table); }
