// The thin command-line layer: each subcommand lives in its own file and
// registers itself on the CLI11 app. A command parses its options, calls the
// library, and prints. Errors are thrown (InputError -> exit 2) and turned
// into one line on stderr by main.cpp.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace climbcover::cli {

// Progress and summaries go to stderr unless --quiet.
struct Output {
  bool quiet = false;
  void progress(const std::string& line) const;
};

void addInspect(CLI::App& app, Output& out);
void addPrepare(CLI::App& app, Output& out);  // also adds `densify`
void addInfo(CLI::App& app, Output& out);
void addPlan(CLI::App& app, Output& out);
void addDemo(CLI::App& app, Output& out);
void addLabels(CLI::App& app, Output& out);  // labels export / import
void addTrack(CLI::App& app, Output& out);   // track_cmd.cpp: the path-following simulation
void addRender(CLI::App& app, Output& out);  // render_cmd.cpp: the paper's figures as PNGs
void addCoverage(CLI::App& app, Output& out);  // coverage_cmd.cpp: skin coverage in m2 (issue 12)
void addExport(CLI::App& app, Output& out);  // export_cmd.cpp: ROS bag and glTF scene
// Commands added by later stages register here too (one line each in main.cpp).

}  // namespace climbcover::cli
