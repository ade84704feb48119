#include "climbcover/export/scene_builder.hpp"

#include <cmath>
#include <map>
#include <utility>

#include "climbcover/export/path_ply.hpp"
#include "climbcover/track/pose.hpp"

namespace climbcover::io {
namespace {

SceneColour colour(const Rgb& c) { return {c[0], c[1], c[2]}; }

// A step of the path belongs to a pass of its waypoints' kind when both
// ends lie on the same segment of that kind; any other step is transit.
std::pair<WaypointKind, int> stepKind(const Waypoint& a, const Waypoint& b) {
  if (a.kind == b.kind && a.kind != WaypointKind::connect && a.segment == b.segment) return {a.kind, a.segment};
  return {WaypointKind::connect, -1};
}

std::vector<ScenePolyline> passes(const GridAssets& assets, const std::vector<Waypoint>& w) {
  std::vector<ScenePolyline> out;
  const auto lifted = [&](const Waypoint& p) -> Eigen::Vector3d { return p.position + kSceneLift * track::waypointNormal(assets, p); };
  std::pair<WaypointKind, int> current{WaypointKind::connect, -2};
  for (std::size_t n = 0; n + 1 < w.size(); ++n) {
    const auto k = stepKind(w[n], w[n + 1]);
    if (out.empty() || k != current) {
      current = k;
      ScenePolyline line;
      line.kind = std::string(name(k.first));
      line.segment = k.second;
      line.colour = passColour(line.kind);
      line.points.push_back(lifted(w[n]));
      out.push_back(std::move(line));
    }
    out.back().points.push_back(lifted(w[n + 1]));
  }
  return out;
}

// One disc (a fan of kDiscSides triangles) of each patch's area.
constexpr int kDiscSides = 24;
SceneMesh patchDiscs(const GridAssets& assets, const std::vector<UnscannedPatchMark>& patches) {
  SceneMesh mesh;
  mesh.parts = {{"unscanned", kUnscannedColour}};
  for (const UnscannedPatchMark& p : patches) {
    const GridGeometry& g = assets.geometry;
    const float r = assets.radius[g.index(p.cell.i, p.cell.j)];
    Eigen::Vector3d n = assets.normalAt(p.cell.i, p.cell.j);
    if (!(n.allFinite() && n.norm() > 1e-9)) n = assets.frame.radial(p.theta);
    n.normalize();
    const double rho = std::isfinite(r) ? double(r) : 0.0;
    const Eigen::Vector3d centre = assets.frame.toCartesian(rho, p.theta, p.axial) + kSceneLift * n;
    // Tangent axes: the axis direction made orthogonal to n, and n x it.
    Eigen::Vector3d u = assets.frame.ez() - assets.frame.ez().dot(n) * n;
    if (u.norm() < 1e-9) u = assets.frame.ex();
    u.normalize();
    const Eigen::Vector3d v = n.cross(u);
    const double radius = std::sqrt(p.area_m2 / M_PI);
    const auto first = std::uint32_t(mesh.vertices.size());
    mesh.vertices.push_back(centre);
    mesh.normals.push_back(n);
    for (int k = 0; k < kDiscSides; ++k) {
      const double a = 2 * M_PI * k / kDiscSides;
      mesh.vertices.push_back(centre + radius * (std::cos(a) * u + std::sin(a) * v));
      mesh.normals.push_back(n);
    }
    for (int k = 0; k < kDiscSides; ++k) {  // counter-clockwise about n: u, then v = n x u
      mesh.triangles.push_back({first, first + 1 + std::uint32_t(k), first + 1 + std::uint32_t((k + 1) % kDiscSides)});
      mesh.triangle_part.push_back(0);
    }
  }
  return mesh;
}

}  // namespace

SceneColour passColour(const std::string& kind) {
  if (kind == "inspect") return colour(kInspectColour);
  if (kind == "connect") return colour(kConnectColour);
  if (kind == "border") return {240, 150, 0};  // orange: a scanning pass, but not a sweep
  return {120, 40, 160};                       // a kind this build does not know yet
}

SceneMesh cellMesh(const GridAssets& assets, const std::vector<CellIndex>& cells,
                   const std::vector<std::uint16_t>& cell_part, std::vector<ScenePart> parts, double lift) {
  const GridGeometry& g = assets.geometry;
  SceneMesh mesh;
  mesh.parts = std::move(parts);
  std::map<std::pair<int, int>, std::uint32_t> corner_index;  // (row, column) of the corner
  // Corner (i, j) is where cells (i-1, j-1), (i-1, j), (i, j-1) and (i, j)
  // meet: its radius and normal are their mean over those with a surface.
  const auto corner = [&](int i, int j) -> std::uint32_t {
    i = g.wrapRow(i);
    const auto [it, fresh] = corner_index.try_emplace({i, j}, std::uint32_t(mesh.vertices.size()));
    if (!fresh) return it->second;
    double rho = 0;
    int n = 0;
    Eigen::Vector3d normal(0, 0, 0);
    for (int di = -1; di <= 0; ++di)
      for (int dj = -1; dj <= 0; ++dj) {
        const int ci = g.wrapRow(i + di), cj = j + dj;
        if (cj < 0 || cj >= g.j_max) continue;
        const float r = assets.radius[g.index(ci, cj)];
        if (!std::isfinite(r)) continue;
        rho += r;
        ++n;
        const Eigen::Vector3d cn = assets.normalAt(ci, cj);
        if (cn.allFinite()) normal += cn;
      }
    const double theta = g.theta_min + i * g.dtheta, axial = g.z_min + j * g.dz;
    if (!(normal.norm() > 1e-9)) normal = assets.frame.radial(theta);
    normal.normalize();
    mesh.vertices.push_back(assets.frame.toCartesian(rho / std::max(n, 1), theta, axial) + lift * normal);
    mesh.normals.push_back(normal);
    return it->second;
  };
  for (std::size_t n = 0; n < cells.size(); ++n) {
    const auto [i, j] = cells[n];
    const std::uint32_t c00 = corner(i, j), c10 = corner(i + 1, j), c01 = corner(i, j + 1), c11 = corner(i + 1, j + 1);
    // +theta x +axis is outward (ex, ey, ez right-handed).
    mesh.triangles.push_back({c00, c10, c01});
    mesh.triangles.push_back({c10, c11, c01});
    mesh.triangle_part.push_back(cell_part[n]);
    mesh.triangle_part.push_back(cell_part[n]);
  }
  return mesh;
}

Scene buildScene(const GridAssets& assets, const Plan& plan, const SceneInputs& inputs) {
  Scene s;
  s.axes = {assets.frame.origin(), assets.frame.ex(), assets.frame.ey(), assets.frame.ez()};
  for (const track::Pose& p : track::waypointPoses(assets, plan.waypoints)) s.path.push_back({p.position, p.orientation});
  s.passes = passes(assets, plan.waypoints);
  if (!plan.waypoints.empty()) {
    s.start = plan.waypoints.front().position;
    s.end = plan.waypoints.back().position;
  }
  s.marker_diameter = plan.sensor_width > 0 ? plan.sensor_width : 2 * plan.delta_j * assets.geometry.dz;
  s.line_width = 0.05;

  // The skin: every cell with a surface, one part per label present.
  const GridGeometry& g = assets.geometry;
  std::map<LabelId, std::uint16_t> part_of_label;
  std::vector<CellIndex> cells;
  std::vector<LabelId> cell_label;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j)
      if (std::isfinite(assets.radius[g.index(i, j)])) {
        cells.push_back({i, j});
        cell_label.push_back(assets.label[g.index(i, j)]);
        part_of_label.emplace(cell_label.back(), 0);
      }
  std::vector<ScenePart> parts;
  for (auto& [id, index] : part_of_label) {
    index = std::uint16_t(parts.size());
    const LabelInfo* info = assets.labels.find(id);
    parts.push_back({info ? info->name : assets.labels.name(id), info ? colour(info->color) : SceneColour{128, 128, 128}});
  }
  std::vector<std::uint16_t> cell_part;
  for (LabelId l : cell_label) cell_part.push_back(part_of_label[l]);
  s.skin = cellMesh(assets, cells, cell_part, std::move(parts), 0);

  if (!inputs.unscanned.empty()) s.unscanned = patchDiscs(assets, inputs.unscanned);
  s.track = inputs.track;
  return s;
}

}  // namespace climbcover::io
