// `climbcover plan ASSETS_DIR -o PLAN_DIR`: the full-coverage inspection path
// (paper sections 3.3 to 3.5) from a grid assets folder, written as
// path.csv, plan.json, plan.png and path.ply. Registered in main.cpp next to
// the other commands.
#pragma once
#include "commands.hpp"

namespace climbcover::cli {

void addPlan(CLI::App& app, Output& out);

}  // namespace climbcover::cli
