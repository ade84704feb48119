// Parsing of option values that CLI11 does not type for us; every failure is
// an InputError naming the option.
#pragma once
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>

#include "climbcover/io/atomic_dir.hpp"
#include <vector>

namespace climbcover::cli {

// "a,b,c" (spaces allowed) into exactly `n` finite numbers.
std::vector<double> parseNumbers(const std::string& text, std::size_t n, const std::string& option);
Eigen::Vector3d parseVector3(const std::string& text, const std::string& option);
std::string formatMs(double ms);

// For commands that add files to a plan folder (track, coverage): checks
// that `plan_dir` is one, and returns the folder to write (`output`, or the
// plan folder itself when empty) and whether it is the plan folder (then
// updated, the rest kept) or a folder of its own (then replaced whole: it
// may hold only `kind`'s files, checked now, before the long work).
struct PlanOutput {
  std::filesystem::path dir;
  bool in_plan = false;
};
PlanOutput planOutput(const std::filesystem::path& plan_dir, const std::string& output, const io::FolderKind& kind);

}  // namespace climbcover::cli
