#include "test_meshes.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>

namespace climbcover::test {
namespace fs = std::filesystem;

ObjPart cylinder(const std::string& name, double r, double x0, double x1, int facets, int stations) {
  ObjPart p{name, {}, {}};
  for (int s = 0; s <= stations; ++s) {
    const double x = x0 + (x1 - x0) * s / stations;
    for (int k = 0; k < facets; ++k) {
      const double a = 2 * M_PI * k / facets;
      p.v.emplace_back(x, r * std::cos(a), r * std::sin(a));
    }
  }
  for (int s = 0; s < stations; ++s)
    for (int k = 0; k < facets; ++k) {
      const int a = s * facets + k, b = s * facets + (k + 1) % facets, c = a + facets, d = b + facets;
      p.f.push_back({a, c, b});
      p.f.push_back({b, c, d});
    }
  return p;
}

ObjPart cone(const std::string& name, double r, double x0, double length, int facets) {
  ObjPart p{name, {}, {}};
  p.v.emplace_back(x0 - length, 0, 0);
  for (int k = 0; k < facets; ++k) {
    const double a = 2 * M_PI * k / facets;
    p.v.emplace_back(x0, r * std::cos(a), r * std::sin(a));
  }
  for (int k = 0; k < facets; ++k) p.f.push_back({0, 1 + (k + 1) % facets, 1 + k});
  return p;
}

ObjPart box(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  ObjPart p{name, {}, {}};
  for (int k = 0; k < 8; ++k)
    p.v.emplace_back((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z());
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    p.f.push_back({f[0], f[1], f[2]});
    p.f.push_back({f[0], f[2], f[3]});
  }
  return p;
}

ObjPart plate(const std::string& name, double y, double x0, double x1, double z0, double z1) {
  ObjPart p{name, {{x0, y, z0}, {x1, y, z0}, {x1, y, z1}, {x0, y, z1}}, {{0, 2, 1}, {0, 3, 2}}};
  return p;
}

void writeObj(const fs::path& file, const std::vector<ObjPart>& parts) {
  std::ofstream out(file);
  int base = 1;
  char buf[128];
  for (const auto& p : parts) {
    out << "o " << p.name << "\n";
    for (const auto& v : p.v) {
      std::snprintf(buf, sizeof buf, "v %.9f %.9f %.9f\n", v.x(), v.y(), v.z());
      out << buf;
    }
    for (const auto& f : p.f) out << "f " << f[0] + base << " " << f[1] + base << " " << f[2] + base << "\n";
    base += int(p.v.size());
  }
}

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("climbcover_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path writeTestRules(const fs::path& dir) {
  const fs::path f = dir / "rules.yaml";
  std::ofstream(f) << "parts:\n"
                      "  - {match: '^nose', label: nose}\n"
                      "  - {match: '^skin|^bump', label: fuselage}\n"
                      "  - {match: '^wing', label: wing}\n"
                      "  - {match: '^engine', label: engine}\n"
                      "  - {match: '^pylon', label: engine}\n"
                      "default: drop\n";
  return f;
}

}  // namespace climbcover::test
