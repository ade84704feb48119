#include "climbcover/segment/segment_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "climbcover/core/error.hpp"
#include "piece_class.hpp"
#include "climbcover/core/union_find.hpp"

namespace climbcover {
namespace {

// The rule Rules::keepingUnnamed gives the parts it keeps instead of dropping.
const char* const kKeptUnnamed = "default (kept to segment)";

// Vertices at the same position (to 0.1 mm) are one vertex for
// connectivity, also across parts and across the seams of a model's UV map.
std::vector<std::uint32_t> weldIds(const std::vector<Eigen::Vector3d>& v) {
  std::unordered_map<std::uint64_t, std::uint32_t> seen;
  seen.reserve(v.size() * 2);
  std::vector<std::uint32_t> id(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    const auto q = [](double x) { return std::uint64_t(std::int64_t(std::llround(x * 1e4)) & 0x1fffff); };
    const std::uint64_t key = q(v[k].x()) | q(v[k].y()) << 21 | q(v[k].z()) << 42;
    id[k] = seen.emplace(key, std::uint32_t(k)).first->second;
  }
  return id;
}

struct Piece {
  std::vector<std::uint32_t> faces;
  Appendage info;
};

std::vector<Piece> connectedPieces(const LabelledMesh& mesh, const std::vector<std::uint8_t>& appendage,
                                   const std::vector<std::uint32_t>& weld) {
  const std::size_t nf = mesh.faces.size();
  UnionFind uf(nf);
  std::vector<std::uint32_t> owner(mesh.vertices.size(), UINT32_MAX);
  for (std::size_t f = 0; f < nf; ++f) {
    if (!appendage[f]) continue;
    for (std::uint32_t v : mesh.faces[f]) {
      std::uint32_t& o = owner[weld[v]];
      if (o == UINT32_MAX) o = std::uint32_t(f);
      else uf.unite(o, std::uint32_t(f));
    }
  }
  std::unordered_map<std::uint32_t, std::size_t> index;
  std::vector<Piece> pieces;
  for (std::size_t f = 0; f < nf; ++f) {
    if (!appendage[f]) continue;
    const auto [it, fresh] = index.emplace(uf.find(std::uint32_t(f)), pieces.size());
    if (fresh) pieces.emplace_back();
    pieces[it->second].faces.push_back(std::uint32_t(f));
  }
  return pieces;
}

void describe(Piece& piece, const LabelledMesh& mesh, const CylFrame& frame, const std::vector<double>& dist) {
  Appendage& a = piece.info;
  a.triangles = piece.faces.size();
  a.part = mesh.parts[mesh.face_part[piece.faces.front()]].name;
  segment_detail::ShapeSums sums(frame);
  for (std::uint32_t f : piece.faces) {
    const auto& t = mesh.faces[f];
    const Eigen::Vector3d &p0 = mesh.vertices[t[0]], &p1 = mesh.vertices[t[1]], &p2 = mesh.vertices[t[2]];
    sums.addArea((p0 + p1 + p2) / 3, 0.5 * (p1 - p0).cross(p2 - p0).norm());
    for (std::uint32_t v : t) sums.addExtent(mesh.vertices[v], dist[v]);
  }
  sums.finish(a);
}

// Hysteresis: each piece takes in the triangles of the parts being cut
// that are joined to it and whose farthest vertex is beyond `low`, or
// whose nearest is deeper than `deep` inside the skin (the piece running on
// inside the body: a wing box, a tailplane's carry-through; the skin's
// own triangles lie on the model, within the tolerance), breadth first from all pieces at once
// (a triangle goes to the piece that reaches it first; pieces in their
// sorted order, so the result is deterministic). Never into another piece
// or a bump (appendage triangles), so pieces stay apart and a belly fairing
// beside a wing root stays skin; the class was decided on the seeds alone.
void growRoots(std::vector<Piece>& pieces, const LabelledMesh& mesh, const std::vector<bool>& cut,
               const std::vector<std::uint8_t>& appendage, const std::vector<double>& dist,
               const std::vector<std::uint32_t>& weld, double low, double deep) {
  const std::size_t nf = mesh.faces.size();
  std::vector<std::vector<std::uint32_t>> faces_of(mesh.vertices.size());  // candidates per welded vertex
  for (std::size_t f = 0; f < nf; ++f) {
    if (!cut[mesh.face_part[f]] || appendage[f]) continue;
    const auto& t = mesh.faces[f];
    const auto [lo, hi] = std::minmax({dist[t[0]], dist[t[1]], dist[t[2]]});
    if (hi <= low && lo >= -deep) continue;  // on the skin
    for (std::uint32_t v : t) faces_of[weld[v]].push_back(std::uint32_t(f));
  }
  std::vector<std::uint8_t> taken(nf, 0);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> queue;  // (face, piece)
  for (std::size_t k = 0; k < pieces.size(); ++k)
    for (std::uint32_t f : pieces[k].faces) queue.emplace_back(f, std::uint32_t(k));
  for (std::size_t h = 0; h < queue.size(); ++h) {
    const auto [f, k] = queue[h];
    for (std::uint32_t v : mesh.faces[f])
      for (std::uint32_t g : faces_of[weld[v]]) {
        if (taken[g]) continue;
        taken[g] = 1;
        pieces[k].faces.push_back(g);
        queue.emplace_back(g, k);
      }
  }
}

}  // namespace

SegmentMode parseSegmentMode(const std::string& text) {
  if (text == "auto") return SegmentMode::kAuto;
  if (text == "geometry") return SegmentMode::kGeometry;
  if (text == "rules") return SegmentMode::kRules;
  throw InputError("--segment", "'" + text + "' is not auto, geometry or rules");
}

std::string segmentModeName(SegmentMode m) {
  switch (m) {
    case SegmentMode::kAuto: return "auto";
    case SegmentMode::kGeometry: return "geometry";
    case SegmentMode::kRules: return "rules";
  }
  return "auto";
}

SegmentReport segmentMesh(LabelledMesh& mesh, LabelTable& labels, const CylFrame& frame,
                          const std::vector<Eigen::Vector3d>& skin_points, const std::vector<bool>& segmentable,
                          const SegmentSettings& s) {
  SegmentReport rep;
  if (s.mode == SegmentMode::kRules || segmentable.size() != mesh.parts.size() ||
      std::none_of(segmentable.begin(), segmentable.end(), [](bool b) { return b; }))
    return rep;
  const SkinModel skin = SkinModel::fit(skin_points, frame, s.skin);
  // Auto mode on parts the rules named needs no cutting to be usable: a
  // body that is no fuselage is then the rules' business, not an error.
  bool must = s.mode == SegmentMode::kGeometry;
  for (std::size_t p = 0; p < mesh.parts.size(); ++p) must = must || (segmentable[p] && mesh.parts[p].rule == kKeptUnnamed);
  if (!must && !segment_detail::slender(skin)) return rep;
  segment_detail::requireFuselage(skin, "label the parts with --rules and --segment rules");
  segment_detail::begin(rep, skin, s);

  const std::size_t nf = mesh.faces.size();
  std::vector<double> dist(mesh.vertices.size(), -std::numeric_limits<double>::infinity());
  std::vector<std::uint8_t> used(mesh.vertices.size(), 0);
  for (std::size_t f = 0; f < nf; ++f)
    if (segmentable[mesh.face_part[f]])
      for (std::uint32_t v : mesh.faces[f]) used[v] = 1;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (used[v]) dist[v] = skin.distance(mesh.vertices[v]);
  std::vector<std::uint8_t> appendage(nf, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    if (!segmentable[mesh.face_part[f]]) continue;
    const auto& t = mesh.faces[f];
    appendage[f] = std::max({dist[t[0]], dist[t[1]], dist[t[2]]}) > rep.tolerance;
  }
  const std::vector<std::uint32_t> weld = weldIds(mesh.vertices);
  // Auto mode: a named part is cut only when it carries a significant piece.
  std::vector<bool> cut = segmentable;
  if (s.mode == SegmentMode::kAuto) {
    std::vector<bool> significant(mesh.parts.size(), false);
    for (Piece& p : connectedPieces(mesh, appendage, weld)) {
      describe(p, mesh, frame, dist);
      if (p.info.reach >= s.significant_reach * rep.barrel_radius)
        for (std::uint32_t f : p.faces) significant[mesh.face_part[f]] = true;
    }
    for (std::size_t p = 0; p < mesh.parts.size(); ++p)
      cut[p] = segmentable[p] && (mesh.parts[p].rule == kKeptUnnamed || significant[p]);
    for (std::size_t f = 0; f < nf; ++f)
      if (!cut[mesh.face_part[f]]) appendage[f] = 0;
  }

  std::vector<Piece> pieces;
  for (Piece& p : connectedPieces(mesh, appendage, weld)) {
    describe(p, mesh, frame, dist);
    if (!segment_detail::isBump(p.info, rep, s)) pieces.push_back(std::move(p));
    else ++rep.bumps;
  }
  std::stable_sort(pieces.begin(), pieces.end(),
                   [](const Piece& a, const Piece& b) { return a.info.area > b.info.area; });
  if (s.root_grow < 1 && !pieces.empty())
    growRoots(pieces, mesh, cut, appendage, dist, weld, s.root_grow * rep.tolerance, s.root_deep * rep.tolerance);

  const std::size_t original_parts = mesh.parts.size();
  auto newPart = [&](const MeshPart& from, const std::string& name, LabelId l, const std::string& rule) {
    MeshPart part;
    part.name = name;
    part.material = from.material;
    part.label = l;
    part.rule = rule;
    mesh.parts.push_back(part);
    return std::uint32_t(mesh.parts.size() - 1);
  };
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    Piece& p = pieces[k];
    p.info.label = segment_detail::classify(p.info, skin.zMin(), skin.zMax(), rep.barrel_radius, s, labels);
    const std::string cls = labels.name(p.info.label);
    const MeshPart from = mesh.parts[mesh.face_part[p.faces.front()]];
    const std::uint32_t id =
        newPart(from, from.name + "/" + cls + " " + std::to_string(k + 1), p.info.label, "geometry: " + cls);
    for (std::uint32_t f : p.faces) mesh.face_part[f] = id;
    rep.appendage_triangles += p.faces.size();
    rep.pieces.push_back(p.info);
  }
  // Skin triangles of an attached part (geometry mode: a wing part's root
  // cap) are skin now: one fuselage part per such part.
  std::vector<std::uint32_t> skin_part(original_parts, UINT32_MAX);
  for (std::size_t f = 0; f < nf; ++f) {
    const std::uint32_t p = mesh.face_part[f];
    if (p >= original_parts || !cut[p]) continue;
    ++rep.skin_triangles;
    const LabelInfo* info = labels.find(mesh.parts[p].label);
    if (!info || !info->attached) continue;
    if (skin_part[p] == UINT32_MAX)
      skin_part[p] = newPart(mesh.parts[p], mesh.parts[p].name + "/skin", label::kFuselage, "geometry: skin");
    mesh.face_part[f] = skin_part[p];
  }
  // Triangle counts and boxes of the parts cut and made, as `inspect` shows them.
  auto touched = [&](std::size_t p) { return p >= original_parts || cut[p]; };
  for (std::size_t p = 0; p < mesh.parts.size(); ++p)
    if (touched(p)) mesh.parts[p].triangles = 0;
  std::vector<bool> boxed(mesh.parts.size(), false);
  for (std::size_t f = 0; f < nf; ++f) {
    if (!touched(mesh.face_part[f])) continue;
    MeshPart& part = mesh.parts[mesh.face_part[f]];
    ++part.triangles;
    for (std::uint32_t v : mesh.faces[f]) {
      const Eigen::Vector3d& q = mesh.vertices[v];
      const bool first = !boxed[mesh.face_part[f]];
      part.bbox_min = first ? q : part.bbox_min.cwiseMin(q);
      part.bbox_max = first ? q : part.bbox_max.cwiseMax(q);
      boxed[mesh.face_part[f]] = true;
    }
  }
  rep.changed = rep.appendage_triangles > 0 ||
                std::any_of(skin_part.begin(), skin_part.end(), [](std::uint32_t p) { return p != UINT32_MAX; });
  return rep;
}

}  // namespace climbcover
