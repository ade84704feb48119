#include "climbcover/segment/segment_cloud.hpp"

#include <algorithm>
#include <cmath>

#include "climbcover/core/error.hpp"
#include "climbcover/segment/skin_model.hpp"
#include "piece_class.hpp"

namespace climbcover {
namespace {

// Below this many points no section can be fitted (two slices of
// SkinModelSettings::min_filled sectors): said plainly rather than as "no
// closed cross-section".
constexpr std::size_t kMinPoints = 100;

struct CloudPiece {
  std::vector<std::size_t> points;
  Appendage info;
};

// The hysteresis' low threshold: grow * tolerance, raised to
// grow_noise_sds robust standard deviations (1.4826 MAD) of the skin
// points' distances to the model, so that a noisy scan's skin does not grow
// into its appendages' roots.
double growThreshold(const std::vector<double>& dist, double tolerance, const CloudSegmentSettings& cs) {
  std::vector<double> near;
  for (double d : dist)
    if (std::abs(d) < tolerance) near.push_back(d);
  if (near.empty()) return cs.grow * tolerance;
  auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double mid = median(near);
  for (double& d : near) d = std::abs(d - mid);
  const double sd = 1.4826 * median(near);
  return std::max(cs.grow * tolerance, mid + cs.grow_noise_sds * sd);
}

}  // namespace

SegmentReport segmentCloud(LabelledCloud& cloud, LabelTable& labels, const CylFrame& frame, const SegmentSettings& s,
                           const Clusterer& cluster, const CloudSegmentSettings& cs) {
  SegmentReport rep;
  if (s.mode == SegmentMode::kRules) return rep;
  std::vector<std::size_t> body;
  for (std::size_t k = 0; k < cloud.size(); ++k)
    if (cloud.labels[k] == label::kFuselage) body.push_back(k);
  if (body.size() < kMinPoints)
    throw InputError(std::to_string(body.size()) + " points, too few to find a fuselage in (at least " +
                     std::to_string(kMinPoints) + ")");
  std::vector<Eigen::Vector3d> pts(body.size());
  for (std::size_t n = 0; n < body.size(); ++n) pts[n] = cloud.points[body[n]].cast<double>();
  const SkinModel skin = SkinModel::fit(pts, frame, s.skin);
  segment_detail::requireFuselage(skin, "give the points a label field and use --segment rules");
  segment_detail::begin(rep, skin, s);

  std::vector<double> dist(body.size());
  for (std::size_t n = 0; n < body.size(); ++n) dist[n] = skin.distance(pts[n]);
  const double grow = growThreshold(dist, rep.tolerance, cs);
  std::vector<Eigen::Vector3f> out_pts;
  std::vector<std::size_t> out_of;  // index into body
  for (std::size_t n = 0; n < body.size(); ++n)
    if (dist[n] > grow) out_pts.push_back(cloud.points[body[n]]), out_of.push_back(n);
  // Each skin point's share of the model's area: the pieces' areas, and the
  // spacing that sets the cluster tolerance. (A one-sided scan halves the
  // points, not the model: its spacing reads sqrt(2) too large, harmless.)
  std::size_t skin_points = body.size();
  for (std::size_t m = 0; m < out_pts.size(); ++m) skin_points -= dist[out_of[m]] > rep.tolerance;
  const double model_area = 2 * M_PI * skin.maxRadius() * (skin.zMax() - skin.zMin());
  const double area_per_point = model_area / double(std::max<std::size_t>(1, skin_points));
  const double tol = cs.cluster_spacings * std::sqrt(area_per_point);
  const std::vector<std::int32_t> id = out_pts.empty() ? std::vector<std::int32_t>{} : cluster(out_pts, tol, 1);

  std::vector<CloudPiece> pieces;
  for (std::size_t m = 0; m < out_pts.size(); ++m) {
    if (std::size_t(id[m]) >= pieces.size()) pieces.resize(std::size_t(id[m]) + 1);
    pieces[std::size_t(id[m])].points.push_back(m);
  }
  std::vector<CloudPiece> kept;
  for (CloudPiece& p : pieces) {
    if (p.points.empty()) continue;
    const bool seeded =
        std::any_of(p.points.begin(), p.points.end(), [&](std::size_t m) { return dist[out_of[m]] > rep.tolerance; });
    if (!seeded) continue;  // the skin's own relief, within the tolerance
    if (p.points.size() < cs.min_points) {
      for (std::size_t m : p.points) cloud.labels[body[out_of[m]]] = label::kEmpty;
      rep.stray_points += p.points.size();
      continue;
    }
    segment_detail::ShapeSums sums(frame);
    for (std::size_t m : p.points) {
      const Eigen::Vector3d q = pts[out_of[m]];
      sums.addArea(q, area_per_point);
      sums.addExtent(q, dist[out_of[m]]);
    }
    sums.finish(p.info);
    p.info.triangles = p.points.size();
    p.info.part = "points";
    if (!segment_detail::isBump(p.info, rep, s)) kept.push_back(std::move(p));
    else ++rep.bumps;  // stays skin
  }
  std::stable_sort(kept.begin(), kept.end(), [](const CloudPiece& a, const CloudPiece& b) { return a.info.area > b.info.area; });
  for (CloudPiece& p : kept) {
    p.info.label = segment_detail::classify(p.info, skin.zMin(), skin.zMax(), rep.barrel_radius, s, labels);
    for (std::size_t m : p.points) cloud.labels[body[out_of[m]]] = p.info.label;
    rep.appendage_triangles += p.points.size();
    rep.pieces.push_back(p.info);
  }
  rep.skin_triangles = body.size() - rep.appendage_triangles - rep.stray_points;
  rep.changed = rep.appendage_triangles > 0 || rep.stray_points > 0;
  return rep;
}

}  // namespace climbcover
