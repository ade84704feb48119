#include "climbcover/render/view3d_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "climbcover/render/plan_figure.hpp"
#include "climbcover/render/zbuffer.hpp"

namespace climbcover::render {
namespace {

constexpr int kMargin = 16, kCaption = 26, kLegendRow = 22;

double surfaceArea(const GridAssets& a) {
  double area = 0;
  for (float r : a.radius)
    if (!std::isnan(r)) area += double(r) * a.geometry.dtheta * a.geometry.dz;
  return area;
}

cv::Vec3b toVec(const cv::Scalar& s) { return {uchar(s[0]), uchar(s[1]), uchar(s[2])}; }

}  // namespace

Scene sceneFromCloud(const LabelledCloud& cloud, const GridAssets& a) {
  Scene s;
  s.points = cloud.points;
  s.labels = cloud.labels;
  if (cloud.hasNormals()) s.normals = cloud.normals;
  s.spacing = cloud.size() ? std::sqrt(std::max(1e-12, surfaceArea(a)) / double(cloud.size())) : 0.1;
  s.source = "dense cloud, " + std::to_string(cloud.size()) + " points";
  return s;
}

Scene sceneFromGrid(const GridAssets& a) {
  Scene s;
  const GridGeometry& g = a.geometry;
  double rsum = 0;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t k = g.index(i, j);
      if (std::isnan(a.radius[k])) continue;
      s.points.push_back(a.point(i, j).cast<float>());
      s.labels.push_back(a.label[k]);
      s.normals.push_back(a.normalAt(i, j).cast<float>());
      rsum += a.radius[k];
    }
  const double r = s.points.empty() ? 1 : rsum / double(s.points.size());
  s.spacing = std::max(g.dz, r * g.dtheta);
  s.source = "grid cells, " + std::to_string(s.points.size()) + " points (no cloud.pcd)";
  return s;
}

Scene normalScene(const GridAssets& a, int step_i, int step_j, double length) {
  Scene s = sceneFromGrid(a);
  const GridGeometry& g = a.geometry;
  for (int i = 0; i < g.i_max; i += step_i)
    for (int j = 0; j < g.j_max; j += step_j) {
      if (std::isnan(a.radius[g.index(i, j)])) continue;
      const Eigen::Vector3d p = a.point(i, j);
      s.arrows.emplace_back(p, p + length * a.normalAt(i, j).normalized());
    }
  char buf[120];
  std::snprintf(buf, sizeof(buf), "normal N, %.2f m long, one per %d x %d cells", length, step_i, step_j);
  s.arrows_legend = buf;
  return s;
}

std::vector<Viewpoint> viewpoints(const CylFrame& f) {
  return {{"side, from -x (nose on the left)", f.ex(), f.ey()},
          {"top, from +y (looking down)", -f.ey(), f.ex()},
          {"three-quarter, from the nose side above", (0.55 * f.ex() - 0.45 * f.ey() + 0.70 * f.ez()).normalized(),
           f.ey()}};
}

cv::Mat renderView(const Scene& scene, const LabelTable& labels, const Viewpoint& view, cv::Size size,
                   OrthoCamera* camera_out) {
  const OrthoCamera cam = OrthoCamera::fit(scene.points, view.forward, view.up, size, 12);
  if (camera_out) *camera_out = cam;
  ZBuffer z(size, kViewBackground);
    // Squares a little wider than the spacing close the gaps between
  // neighbours; at least 3 x 3, since parts denser or sparser than the
  // average (the fin, the wing tips) must not show the lattice.
  const int half = std::clamp(int(std::lround(0.75 * scene.spacing * cam.pixelsPerMetre())), 1, 4);
  cv::Vec3b colour_of[256];
  for (int id = 0; id < 256; ++id) {
    const LabelInfo* l = labels.find(LabelId(id));
    const Rgb c = l ? l->color : Rgb{128, 128, 128};
    colour_of[id] = {c[2], c[1], c[0]};
  }
  const bool shaded = scene.normals.size() == scene.points.size();
  for (std::size_t n = 0; n < scene.points.size(); ++n) {
    cv::Vec3b c = colour_of[scene.labels[n]];
    if (shaded) {
      const double lambert = std::abs(scene.normals[n].cast<double>().dot(cam.forward()));
      const double k = 0.45 + 0.55 * std::min(1.0, lambert);
      for (int ch = 0; ch < 3; ++ch) c[ch] = uchar(std::lround(c[ch] * k));
    }
    z.splat(cam.project(scene.points[n].cast<double>()), half, c);
  }
  if (scene.path) {
    const std::vector<Waypoint>& w = *scene.path;
    const double bias = std::max(0.1, 2 * scene.spacing);
    for (std::size_t n = 1; n < w.size(); ++n) {
      const bool run = w[n].kind == w[n - 1].kind && w[n].segment == w[n - 1].segment;
      const cv::Scalar& colour = !run || w[n].kind == WaypointKind::connect ? kConnectBgr
                                 : w[n].kind == WaypointKind::border        ? kBorderBgr
                                                                            : kInspectBgr;
      z.line(cam.project(w[n - 1].position), cam.project(w[n].position), 0, toVec(colour), bias);
    }
  }
  for (std::size_t n = 1; n < scene.track.size(); ++n)
    z.line(cam.project(scene.track[n - 1]), cam.project(scene.track[n]), 0, toVec(kTrackBgr),
           std::max(0.1, 2 * scene.spacing));
  // The far end's depth decides for an arrow that leaves the surface, so a
  // small bias (one point spacing) keeps its root from being hidden.
  for (const auto& [from, to] : scene.arrows)
    z.line(cam.project(from), cam.project(to), 0, cv::Vec3b(0, 0, 0), scene.spacing);
  return z.image().clone();
}

Figure view3dFigure(const Scene& scene, const LabelTable& labels, const CylFrame& frame, const std::string& title) {
  const std::vector<Viewpoint> views = viewpoints(frame);
  std::vector<std::size_t> count(256, 0);
  for (LabelId l : scene.labels) ++count[l];
  std::vector<LegendEntry> legend;
  if (scene.path) {
    legend.push_back({kInspectBgr, "inspection segment p_k", LegendMark::line});
    legend.push_back({kConnectBgr, "connecting segment d_k1,k2", LegendMark::thin_line});
  }
  if (!scene.track.empty()) legend.push_back({kTrackBgr, "simulated track (track.csv)", LegendMark::line});
  if (!scene.arrows.empty()) legend.push_back({cv::Scalar(0, 0, 0), scene.arrows_legend, LegendMark::thin_line});
  for (const LabelInfo& l : labels.all())
    if (count[l.id]) legend.push_back({bgr(l.color), l.name});
  int column = 0;
  for (const LegendEntry& e : legend) column = std::max(column, 34 + textWidth(e.text) + 24);
  const int width = kViewWidth + 2 * kMargin;
  const int per_row = column ? std::max(1, (width - 2 * kMargin) / column) : 1;
  const int legend_rows = int((legend.size() + std::size_t(per_row) - 1) / std::size_t(per_row));
  const int title_h = 30 + 22;
  const int height = kMargin + title_h + int(views.size()) * (kCaption + kViewHeight + 8) + legend_rows * kLegendRow +
                     kMargin;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  putLabel(img, title, {kMargin, kMargin + 22}, 0.7, cv::Scalar(20, 20, 20), 2);
  putLabel(img, scene.source + "; orthographic, software z-buffer; shade = |N . view direction|",
           {kMargin, kMargin + 22 + 30}, 0.5);
  int y = kMargin + title_h + 8;
  cv::Rect first;
  for (const Viewpoint& v : views) {
    putLabel(img, v.name, {kMargin, y + 18}, 0.5);
    y += kCaption;
    OrthoCamera cam(v.forward, v.up, Eigen::Vector3d::Zero(), 1, {kViewWidth, kViewHeight});
    const cv::Mat panel = renderView(scene, labels, v, {kViewWidth, kViewHeight}, &cam);
    const cv::Rect where(kMargin, y, kViewWidth, kViewHeight);
    if (first.empty()) first = where;
    panel.copyTo(img(where));
    cv::rectangle(img, cv::Rect(where.x - 1, where.y - 1, where.width + 2, where.height + 2), cv::Scalar(160, 160, 160));
    // Scale bar, bottom left: a round length near 1/8 of the panel.
    const double metres = niceStep(kViewWidth / cam.pixelsPerMetre(), 8);
    const int len = int(std::lround(metres * cam.pixelsPerMetre()));
    const cv::Point a(where.x + 20, where.y + kViewHeight - 18), b(a.x + len, a.y);
    cv::line(img, a, b, cv::Scalar(20, 20, 20), 3);
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%g m", metres);
    putLabel(img, buf, {b.x + 8, b.y + 5});
    y += kViewHeight + 8;
  }
  for (std::size_t n = 0; n < legend.size(); ++n) {
    const int x = kMargin + int(n % std::size_t(per_row)) * column;
    const int ly = y + int(n / std::size_t(per_row)) * kLegendRow;
    drawLegendMark(img, legend[n], {x, ly});
    putLabel(img, legend[n].text, {x + 34, ly + 12});
  }
  return {img, first};
}

}  // namespace climbcover::render
