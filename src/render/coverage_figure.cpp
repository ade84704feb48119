#include "climbcover/render/coverage_figure.hpp"

#include "climbcover/render/png.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "climbcover/render/grid_maps.hpp"
#include "climbcover/render/view3d_figure.hpp"

namespace climbcover::render {
namespace {

// Passes 1, 2, 3 and 4 or more: light to dark, none of them red.
const cv::Scalar kPassBgr[4] = {cv::Scalar(170, 230, 170), cv::Scalar(90, 190, 90), cv::Scalar(170, 130, 40),
                                cv::Scalar(110, 40, 60)};

std::vector<std::string> title(const skin::CoverageReport& r, const char* first) {
  const skin::CoverageSummary& s = r.sensor_on.summary;
  char a[200], b[260];
  std::snprintf(a, sizeof a, "%s: %.2f%% of %.1f m2 of traversable skin scanned", first,
                s.skin_area_m2 > 0 ? 100 * s.scanned_area_m2 / s.skin_area_m2 : 100.0, s.skin_area_m2);
  std::snprintf(b, sizeof b,
                "sensor %.2f m on runs and their turns, poses from %s, skin from the %s; mean passes %.2f; "
                "%zu unscanned patches, %.2f m2",
                r.sensor_width_m, r.poses_source == "track" ? "track.csv" : "the plan", r.skin_source.c_str(),
                s.mean_passes_scanned, r.sensor_on.patches.size(), s.area_by_passes[0]);
  return {a, b};
}

}  // namespace

Figure coverageFigure(const GridAssets& a, const skin::SkinSamples& skin, const std::vector<std::uint16_t>& passes,
                      const skin::CoverageReport& report) {
  std::vector<LegendEntry> legend = {{kPassBgr[0], "scanned once"},
                                     {kPassBgr[1], "twice"},
                                     {kPassBgr[2], "3 times"},
                                     {kPassBgr[3], "4 times or more"},
                                     {kUnscannedBgr, "unscanned skin"}};
  std::vector<std::size_t> count(256, 0);
  for (LabelId l : a.label) ++count[l];
  for (const LabelInfo& l : a.labels.all())
    if (count[l.id] && !l.traversable && l.id != label::kEmpty) legend.push_back({bgr(l.color), l.name});
  MapFigure fig(a.geometry, title(report, "Skin coverage"), legend);
  // Labels paled; skin pixels then get the passes of the samples under them.
  cv::Mat cells = labelCells(a);
  for (int i = 0; i < cells.rows; ++i)
    for (int j = 0; j < cells.cols; ++j) {
      cv::Vec3b& c = cells.at<cv::Vec3b>(i, j);
      for (int ch = 0; ch < 3; ++ch) c[ch] = uchar((int(c[ch]) + 255) / 2);
    }
  fig.paintCells(cells);
  const cv::Rect m = fig.mapRect();
  cv::Mat area(m.size(), CV_64FC(2), cv::Scalar(0, 0));  // total, unscanned
  cv::Mat weighted(m.size(), CV_64F, cv::Scalar(0));
  for (std::size_t n = 0; n < skin.size(); ++n) {
    const skin::SkinSample& s = skin.samples[n];
    const cv::Point2d p = fig.pixelOf(s.theta, s.axial);
    const int x = std::clamp(int(std::floor(p.x)) - m.x, 0, m.width - 1);
    const int y = std::clamp(int(std::floor(p.y)) - m.y, 0, m.height - 1);
    cv::Vec2d& v = area.at<cv::Vec2d>(y, x);
    v[0] += s.area;
    if (passes[n] == 0) v[1] += s.area;
    weighted.at<double>(y, x) += double(s.area) * std::min<int>(passes[n], 4);
  }
  cv::Mat roi = fig.canvas()(m);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      const cv::Vec2d v = area.at<cv::Vec2d>(y, x);
      if (!(v[0] > 0)) continue;
      cv::Scalar c;
      if (v[1] >= 0.5 * v[0]) {
        c = kUnscannedBgr;
      } else {
        const double mean = weighted.at<double>(y, x) / v[0];
        c = kPassBgr[std::clamp(int(std::lround(mean)), 1, 4) - 1];
      }
      roi.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(c[0]), uchar(c[1]), uchar(c[2]));
    }
  return fig.finish();
}

Figure coverage3dFigure(const GridAssets& a, const skin::SkinSamples& skin,
                        const std::vector<std::uint16_t>& passes, const skin::CoverageReport& report) {
  // The grid's points for the aircraft, and the unscanned samples (thinned
  // to about one per 2 cm) as a red label of their own.
  LabelTable labels = a.labels;
  LabelInfo unscanned;
  unscanned.id = labels.nextFreeId("coverage3d");
  unscanned.name = "unscanned_skin";
  unscanned.color = {230, 0, 0};
  for (const LabelInfo& l : labels.all())
    if (l.color == Rgb{230, 0, 0}) unscanned.color = {231, 0, 0};
  labels.add(unscanned, "coverage3d");
  Scene scene = sceneFromGrid(a);
  const std::size_t stride = std::max<std::size_t>(1, std::size_t(std::lround(0.02 / std::max(skin.spacing, 1e-6))));
  std::size_t k = 0;
  for (std::size_t n = 0; n < skin.size(); ++n) {
    if (passes[n] != 0) continue;
    if (k++ % (stride * stride) != 0) continue;
    scene.points.push_back(skin.samples[n].position + 0.01f * skin.samples[n].normal);  // just above the skin
    scene.labels.push_back(unscanned.id);
    if (!scene.normals.empty()) scene.normals.push_back(skin.samples[n].normal);
  }
  scene.source = "grid cells, unscanned skin samples in red";
  const auto t = title(report, "Unscanned skin in red");
  return view3dFigure(scene, labels, a.frame, t[0]);
}

std::vector<RenderedFile> coverageFigureFiles(const GridAssets& assets, const skin::SkinSamples& skin,
                                              const std::vector<std::uint16_t>& passes,
                                              const skin::CoverageReport& report) {
  std::vector<RenderedFile> out;
  for (const char* name : {"coverage", "coverage3d"}) {
    const Figure fig = std::string(name) == "coverage" ? coverageFigure(assets, skin, passes, report)
                                                       : coverage3dFigure(assets, skin, passes, report);
    out.push_back({name, encodePng(fig.image), fig.image.cols, fig.image.rows});
  }
  return out;
}

}  // namespace climbcover::render
