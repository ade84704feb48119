// `climbcover info ASSETS_DIR [--json] [--max-cells N]`: the summary of a grid
// assets folder, read back from the files (and so also a check that the
// folder is valid). Registered in main.cpp next to the other commands.
#pragma once
#include "commands.hpp"

namespace climbcover::cli {

void addInfo(CLI::App& app, Output& out);

}  // namespace climbcover::cli
