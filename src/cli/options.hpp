// Parsing of option values that CLI11 does not type for us; every failure is
// an InputError naming the option.
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace climbcover::cli {

// "a,b,c" (spaces allowed) into exactly `n` finite numbers.
std::vector<double> parseNumbers(const std::string& text, std::size_t n, const std::string& option);
Eigen::Vector3d parseVector3(const std::string& text, const std::string& option);
std::string formatMs(double ms);

}  // namespace climbcover::cli
