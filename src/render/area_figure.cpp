#include "climbcover/render/area_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <set>

namespace climbcover::render {

namespace {

cv::Vec3b hsv(double h, double s, double v) {  // h in degrees; BGR out
  const double c = v * s, hp = h / 60, x = c * (1 - std::abs(std::fmod(hp, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  if (hp < 1) r = c, g = x;
  else if (hp < 2) r = x, g = c;
  else if (hp < 3) g = c, b = x;
  else if (hp < 4) g = x, b = c;
  else if (hp < 5) r = x, b = c;
  else r = c, b = x;
  auto u = [m](double t) { return uchar(std::lround(255 * (t + m))); };
  return {u(b), u(g), u(r)};
}

// The palette, built once: candidate n has its hue n golden angles on (so
// neighbouring ids look different) and one of 12 saturation/value tiers that
// changes every 360 candidates; a candidate that rounds to a colour already
// taken is skipped, so the colours are distinct by construction.
const std::vector<cv::Vec3b>& palette() {
  static const std::vector<cv::Vec3b> table = [] {
    std::vector<cv::Vec3b> out;
    std::set<std::uint32_t> taken;
    for (std::size_t n = 0; out.size() < 4096; ++n) {
      const int tier = int((n / 360) % 12);
      const cv::Vec3b c = hsv(std::fmod(double(n) * 137.50776405003785, 360.0), 0.9 - 0.07 * (tier % 4),
                              0.95 - 0.1 * (tier / 4));
      if (taken.insert(std::uint32_t(c[0]) | std::uint32_t(c[1]) << 8 | std::uint32_t(c[2]) << 16).second)
        out.push_back(c);
    }
    return out;
  }();
  return table;
}

}  // namespace

cv::Vec3b areaColour(std::size_t m) { return palette()[m % palette().size()]; }

std::vector<int> areaOfCells(const Plan& p) {
  const GridGeometry& g = p.grids.geometry;
  std::vector<int> area(g.cells(), -1);
  std::vector<int> distance(g.cells(), std::numeric_limits<int>::max());
  for (std::size_t k = 0; k < p.segments.size(); ++k) {
    const InspectionSegment& s = p.segments[k];
    const int m = k < p.areas.area_of.size() ? p.areas.area_of[k] : -1;
    for (int i = s.i_first; i <= s.i_last; ++i)
      for (int dir : {-1, 1})
        for (int d = dir < 0 ? 0 : 1; d <= p.delta_j; ++d) {
          const int j = s.j + dir * d;
          if (j < 0 || j >= g.j_max || !p.grids.isFree(i, j)) break;
          const std::size_t idx = g.index(i, j);
          if (d < distance[idx]) {  // ties keep the earlier segment (sampling order)
            distance[idx] = d;
            area[idx] = m;
          }
        }
  }
  return area;
}

Figure areaFigure(const GridAssets& a, const Plan& p) {
  const GridGeometry& g = a.geometry;
  const std::vector<int> area = areaOfCells(p);
  char line[200];
  std::snprintf(line, sizeof(line), "%zu areas a_m, %d obstacles O, %zu segments p_k, delta_j = %d", p.areas.areas.size(),
                p.grids.obstacles, p.segments.size(), p.delta_j);
  std::vector<LegendEntry> legend = {
      {cv::Scalar(kObstacleGrey[0], kObstacleGrey[1], kObstacleGrey[2]), "obstacle O (not traversable)"},
      {cv::Scalar(kMarginGrey[0], kMarginGrey[1], kMarginGrey[2]), "traversable, within delta_j of an obstacle"},
      {cv::Scalar(255, 255, 255), "free, swept by no segment"},
      {cv::Scalar(20, 20, 20), "m (n_ol,n_or,cpt): area index and alpha_m; -1 = grid edge (seam)", LegendMark::thin_line}};
  MapFigure fig(g, {"Obstacles and areas (paper Fig. 5, Algorithm 1)", line,
                    "each colour is one area; its label sits at the area's centre"},
                legend);
  cv::Mat cells(g.i_max, g.j_max, CV_8UC3);
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t k = g.index(i, j);
      cv::Vec3b c(255, 255, 255);
      if (!p.grids.traversable[k])
        c = kObstacleGrey;
      else if (!p.grids.free[k])
        c = kMarginGrey;
      else if (area[k] >= 0)
        c = areaColour(std::size_t(area[k]));
      cells.at<cv::Vec3b>(i, j) = c;
    }
  fig.paintCells(cells);

  // Labels at each area's centre of mass (of its segments' cells), drawn on
  // a white box so they read over any colour.
  cv::Mat& img = fig.canvas();
  const double font = g.i_max * fig.scale() > 500 ? 0.38 : 0.33;
  for (std::size_t m = 0; m < p.areas.areas.size(); ++m) {
    const Area& ar = p.areas.areas[m];
    double si = 0, sj = 0, n = 0;
    for (int k : ar.segments) {
      const InspectionSegment& s = p.segments[std::size_t(k)];
      si += 0.5 * (s.i_first + s.i_last + 1) * s.cells();
      sj += (s.j + 0.5) * s.cells();
      n += s.cells();
    }
    if (n == 0) continue;
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%zu (%d,%d,%d)", m, ar.id.n_ol, ar.id.n_or, ar.id.cpt);
    const cv::Point2d c = fig.pixel(si / n, sj / n);
    const int w = textWidth(buf, font);
    const cv::Point at(int(std::lround(c.x)) - w / 2, int(std::lround(c.y)) + 4);
    cv::rectangle(img, cv::Rect(at.x - 2, at.y - 11, w + 4, 14), cv::Scalar(255, 255, 255), cv::FILLED);
    putLabel(img, buf, at, font);
  }
  return fig.finish();
}

}  // namespace climbcover::render
