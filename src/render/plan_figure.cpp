#include "climbcover/render/plan_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "climbcover/render/grid_maps.hpp"

namespace climbcover::render {
namespace {

// Label colours mixed with white: 1/2 on free cells, 3/4 on the margin.
cv::Mat paledCells(const GridAssets& a, const Plan& p) {
  cv::Mat cells = labelCells(a);
  const GridGeometry& g = a.geometry;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t k = g.index(i, j);
      const int keep = p.grids.free[k] || !p.grids.traversable[k] ? 2 : 1;  // parts of 4 kept
      cv::Vec3b& c = cells.at<cv::Vec3b>(i, j);
      for (int ch = 0; ch < 3; ++ch) c[ch] = uchar((keep * int(c[ch]) + (4 - keep) * 255) / 4);
    }
  return cells;
}

std::vector<std::string> planTitle(const Plan& p, const std::string& what) {
  char a[200], b[200];
  std::snprintf(a, sizeof(a), "Plan over the label map (paper Fig. 6): %s", what.c_str());
  char spacing[64];
  if (p.spacing == PlanSpacing::paper)
    std::snprintf(spacing, sizeof(spacing), "delta_j %d", p.delta_j);
  else
    std::snprintf(spacing, sizeof(spacing), "sensor spacing, %zu border passes", p.stats.border_passes);
  std::snprintf(b, sizeof(b),
                "order %s, %s: %zu segments in %zu areas; path %.1f m (connecting %.1f m, %zu waypoints); "
                "%zu of %zu free cells covered",
                std::string(name(p.order)).c_str(), spacing, p.stats.segments, p.stats.areas, p.stats.path_length_m,
                p.stats.connecting_length_m, p.stats.connecting_cells, p.stats.coverage.covered_free_cells,
                p.stats.coverage.free_cells);
  return {a, b};
}

std::vector<LegendEntry> planLegend(const GridAssets& a, const Plan& p) {
  std::vector<LegendEntry> legend = {{kInspectBgr, "inspection segment p_k", LegendMark::line},
                                     {kConnectBgr, "connecting segment d_k1,k2", LegendMark::thin_line},
                                     {kBorderBgr, "border pass", LegendMark::line},
                                     {kStartBgr, "start", LegendMark::circle},
                                     {cv::Scalar(0, 0, 0), "end", LegendMark::square}};
  if (!p.unreachable.empty())
    legend.push_back({cv::Scalar(0, 0, 0), "unreachable segment (" + std::to_string(p.unreachable.size()) + ")",
                      LegendMark::dashed});
  std::vector<std::size_t> count(256, 0);
  for (LabelId l : a.label) ++count[l];
  for (const LabelInfo& l : a.labels.all())
    if (count[l.id]) {  // paled as on the map
      cv::Scalar c = bgr(l.color);
      for (int ch = 0; ch < 3; ++ch) c[ch] = double((2 * int(c[ch]) + 2 * 255) / 4);
      legend.push_back({c, l.name + (l.traversable ? "" : " (obstacle)")});
    }
  return legend;
}

void drawPlan(MapFigure& fig, const GridAssets& a, const Plan& p) {
  fig.paintCells(paledCells(a, p));
  cv::Mat& img = fig.canvas();
  // Lattice columns are delta_j cells apart (every column when delta_j = 1),
  // so the lines stay well under a cell wide.
  const int thick = std::clamp(int(fig.scale() / 3), 1, 6);
  for (const ConnectingSegment& c : p.connections) {
    cv::Point prev = fig.centre(c.from);
    for (CellIndex q : c.cells) {
      const cv::Point next = fig.centre(q);
      cv::line(img, prev, next, kConnectBgr, 1, cv::LINE_8);
      prev = next;
    }
    cv::line(img, prev, fig.centre(c.to), kConnectBgr, 1, cv::LINE_8);
  }
  for (int k : p.unreachable) {
    const InspectionSegment& s = p.segments[std::size_t(k)];
    dashedLine(img, fig.centre({s.i_first, s.j}), fig.centre({s.i_last, s.j}), cv::Scalar(0, 0, 0), thick, 4);
  }
  for (int k : p.sequence) {
    const InspectionSegment& s = p.segments[std::size_t(k)];
    cv::line(img, fig.centre(s.begin()), fig.centre(s.end()), kInspectBgr, thick, cv::LINE_8);
  }
  for (const BorderPass& b : p.borders) {
    for (std::size_t n = 1; n < b.cells.size(); ++n)
      cv::line(img, fig.centre(b.cells[n - 1]), fig.centre(b.cells[n]), kBorderBgr, thick, cv::LINE_8);
    if (b.cells.size() == 1) cv::circle(img, fig.centre(b.cells[0]), thick, kBorderBgr, cv::FILLED, cv::LINE_8);
  }
  const int r = std::max(5, int(fig.scale()));
  if (!p.waypoints.empty()) {
    const cv::Point e = fig.centre(p.waypoints.back().cell);
    cv::rectangle(img, cv::Rect(e.x - r, e.y - r, 2 * r + 1, 2 * r + 1), cv::Scalar(0, 0, 0), 2);
  }
  const cv::Point s = fig.centre(p.start);
  cv::circle(img, s, r, kStartBgr, cv::FILLED, cv::LINE_8);
  cv::circle(img, s, r, cv::Scalar(0, 0, 0), 1, cv::LINE_8);
}

}  // namespace

Figure planFigure(const GridAssets& a, const Plan& p, const std::string& title) {
  MapFigure fig(a.geometry, planTitle(p, title), planLegend(a, p));
  drawPlan(fig, a, p);
  return fig.finish();
}

Figure trackFigure(const GridAssets& a, const Plan& p, const Track& t) {
  std::vector<std::string> title = planTitle(p, "simulated track over the plan");
  char line[160];
  const double duration = t.samples.empty() ? 0 : t.samples.back().time_s - t.samples.front().time_s;
  std::snprintf(line, sizeof(line), "track.csv: %zu steps over %.1f s", t.samples.size(), duration);
  title.push_back(line);
  std::vector<LegendEntry> legend = planLegend(a, p);
  legend.insert(legend.begin() + 2, {kTrackBgr, "simulated track (track.csv)", LegendMark::line});
  MapFigure fig(a.geometry, title, legend);
  drawPlan(fig, a, p);
  cv::Mat& img = fig.canvas();
  // As thin as the inspection lines below it (a track follows them closely).
  const int track_width = std::clamp(int(fig.scale() / 3), 1, 6);
  // A step that changes theta by more than half a turn wraps across the
  // seam on the map: leave it out rather than draw a line across the figure.
  for (std::size_t n = 1; n < t.samples.size(); ++n) {
    const TrackSample &u = t.samples[n - 1], &v = t.samples[n];
    double dt = std::remainder(v.theta - u.theta, 2 * M_PI);
    const cv::Point2d pu = fig.pixelOf(u.theta, u.axial), pv = fig.pixelOf(v.theta, v.axial);
    if (std::abs(pv.y - pu.y) > 0.5 * fig.mapRect().height || std::abs(dt) > M_PI) continue;
    cv::line(img, cv::Point(int(std::lround(pu.x)), int(std::lround(pu.y))),
             cv::Point(int(std::lround(pv.x)), int(std::lround(pv.y))), kTrackBgr, track_width, cv::LINE_8);
  }
  return fig.finish();
}

}  // namespace climbcover::render
