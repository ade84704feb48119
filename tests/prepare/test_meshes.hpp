// Analytic test meshes written as OBJ: a faceted cylinder whose facets are
// long along the axis (so densifying matters), and parts to put on it.
#pragma once
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace climbcover::test {

struct ObjPart {
  std::string name;
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> f;  // 0-based within the part
};

// Cylinder about the x axis from x0 to x1, `facets` around, `stations`
// axial divisions (few: long thin facets), outward winding.
ObjPart cylinder(const std::string& name, double r, double x0, double x1, int facets, int stations);
// Cone cap at x0 closing the cylinder (a "nose"), apex at x0 - length.
ObjPart cone(const std::string& name, double r, double x0, double length, int facets);
// Axis-aligned box [lo, hi].
ObjPart box(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
// A flat quad plate above the axis at height y, spanning x and z ranges.
ObjPart plate(const std::string& name, double y, double x0, double x1, double z0, double z1);

void writeObj(const std::filesystem::path& file, const std::vector<ObjPart>& parts);
std::filesystem::path tempDir(const std::string& name);

// Rules used by the tests: names map directly to labels.
std::filesystem::path writeTestRules(const std::filesystem::path& dir);

}  // namespace climbcover::test
