// assimp reads the file (assimp_read.cpp), in a child process unless told
// otherwise; each part's polygon soup is labelled by the rules and repaired
// with CGAL before the parts are joined.
#include "climbcover/mesh/mesh_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <system_error>

#include "climbcover/core/error.hpp"
#include "climbcover/io/atomic_dir.hpp"
#include "off_check.hpp"
#include "ply_check.hpp"
#include "assimp_read.hpp"
#include "soup_repair.hpp"

namespace climbcover {
namespace {

double readTimeout(const std::filesystem::path& file, const ImportSettings& settings) {
  if (settings.read_timeout_s > 0) return settings.read_timeout_s;
  std::error_code ec;
  const double mb = double(std::filesystem::file_size(file, ec)) / 1e6;
  return 10.0 + (ec ? 0.0 : mb);
}

void updateBox(MeshPart& part, const Soup& soup) {
  bool first = true;
  for (const auto& p : soup.points) {
    const Eigen::Vector3d v(p[0], p[1], p[2]);
    part.bbox_min = first ? v : part.bbox_min.cwiseMin(v);
    part.bbox_max = first ? v : part.bbox_max.cwiseMax(v);
    first = false;
  }
}

}  // namespace

LabelledMesh importMesh(const std::filesystem::path& file, const Rules& rules, const ImportSettings& settings,
                        ImportStats* stats) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(name, "no such file");
  if (std::filesystem::is_directory(file, ec)) throw InputError(name, "is a folder, not a mesh file");
  if (std::filesystem::file_size(file, ec) == 0) throw InputError(name, "is empty (0 bytes)");

  if (settings.precheck) {
    // assimp's PLY reader hangs or aborts on truncated files, its OFF reader
    // reads out of bounds on short face lines (ply_check.hpp, off_check.hpp):
    // the child process would catch those too, but these checks name the line.
    char head[256] = {};
    std::ifstream in(file, std::ios::binary);
    in.read(head, sizeof head);
    const std::string start(head, std::size_t(in.gcount()));
    std::string ext = file.extension().string();
    for (auto& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    if (detail::looksLikePly(start, ext)) detail::checkPly(io::readFile(file), name);
    else if (detail::looksLikeOff(start, ext)) detail::checkOff(io::readFile(file), name);
  }

  detail::RawScene c = settings.isolate
                           ? detail::readWithAssimpIsolated(name, settings.max_triangles, readTimeout(file, settings))
                           : detail::readWithAssimp(name, settings.max_triangles);
  if (c.triangles == 0) throw InputError(name, "holds no triangle");

  ImportStats st;
  st.triangles_read = c.triangles;
  st.max_abs_coordinate = c.max_abs;
  LabelledMesh mesh;
  for (std::size_t p = 0; p < c.parts.size(); ++p) {
    MeshPart& part = c.parts[p];
    Soup& soup = c.soups[p];
    const RuleDecision d = rules.classify(part.name, part.material);
    part.dropped = d.drop;
    part.label = d.label;
    part.rule = d.rule;
    if (!part.dropped && settings.repair) {
      const SoupRepairStats r = repairSoup(soup);
      st.duplicate_points_merged += r.points_merged;
      st.degenerate_removed += r.triangles_removed;
    }
    part.triangles = soup.triangles.size();
    updateBox(part, soup);
    if (part.dropped) continue;
    const std::uint32_t base = std::uint32_t(mesh.vertices.size());
    for (const auto& q : soup.points) mesh.vertices.emplace_back(q[0], q[1], q[2]);
    for (const auto& t : soup.triangles) {
      mesh.faces.push_back({base + std::uint32_t(t[0]), base + std::uint32_t(t[1]), base + std::uint32_t(t[2])});
      mesh.face_part.push_back(std::uint32_t(p));
    }
  }
  mesh.parts = std::move(c.parts);
  st.triangles_kept = mesh.faces.size();
  if (stats) *stats = st;
  return mesh;
}

}  // namespace climbcover
