// `climbcover labels export ASSETS -o FILE.png [--scale N]` and
// `climbcover labels import ASSETS FILE.png [--snap]`: edit the label grid
// as an image (issue 5). Registered in main.cpp next to the other commands.
#pragma once
#include "commands.hpp"

namespace climbcover::cli {

void addLabels(CLI::App& app, Output& out);

}  // namespace climbcover::cli
