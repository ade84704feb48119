// climbcover command-line entry point. Exit status: 0 success, 2 bad input or
// usage (one line on stderr naming the file or option), 1 internal error.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <new>

#include "climbcover/core/error.hpp"
#include "climbcover/io/plugin.hpp"
#include "commands.hpp"
#include "first_touch.hpp"

namespace climbcover::cli {
void Output::progress(const std::string& line) const {
  if (!quiet) std::cerr << line << "\n";
}
}  // namespace climbcover::cli

namespace {
// Exceptions as one line: multi-line library messages are folded so that the
// contract "one line on stderr" holds whatever a dependency says.
std::string oneLine(std::string s) {
  for (auto& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}
// CLIMBCOVER_MAPS_OUT=FILE: on the way out, copy /proc/self/maps into FILE,
// so that a test can check which shared libraries a command mapped (no
// command but the cloud ones may map PCL or VTK; tests/cli/lazy_load_test).
struct MapsDump {
  ~MapsDump() {
    const char* file = std::getenv("CLIMBCOVER_MAPS_OUT");
    if (!file || !*file) return;
    std::ifstream in("/proc/self/maps");
    std::ofstream(file) << in.rdbuf();
  }
};
}  // namespace

int main(int argc, char** argv) {
  using namespace climbcover;
  cli::preferLargePages();
  const MapsDump maps_dump;
  CLI::App app{
      "climbcover: full-coverage inspection paths for climbing robots on aircraft fuselages.\n"
      "Pipeline: inspect (mesh parts and labels) -> prepare (grid assets) -> plan (path).\n"
      "Start with: climbcover demo -o demo",
      "climbcover"};
  app.set_version_flag("--version", std::string("climbcover ") + CLIMBCOVER_VERSION);
  app.require_subcommand(1);
  cli::Output out;
  cli::addInspect(app, out);
  cli::addPrepare(app, out);
  cli::addInfo(app, out);
  cli::addPlan(app, out);
  cli::addDemo(app, out);
  cli::addLabels(app, out);
  cli::addTrack(app, out);
  cli::addRender(app, out);
  cli::addCoverage(app, out);
  cli::addExport(app, out);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "climbcover: " << oneLine(e.what()) << " (see --help)\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << "climbcover: " << oneLine(e.what()) << "\n";
    return 2;
  } catch (const io::PluginError& e) {
    std::cerr << "climbcover: " << oneLine(e.what()) << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "climbcover: out of memory (the input is too large for this machine)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "climbcover: internal error: " << oneLine(e.what()) << "\n";
    return 1;
  } catch (...) {
    std::cerr << "climbcover: internal error\n";
    return 1;
  }
  return 0;
}
