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

std::vector<AreaLabel> areaLabels(const Plan& p, const std::vector<int>& area, const MapFigure& fig, double font) {
  const GridGeometry& g = p.grids.geometry;
  const std::size_t n_areas = p.areas.areas.size();
  std::vector<std::vector<std::size_t>> cells(n_areas);
  for (std::size_t k = 0; k < area.size(); ++k)
    if (area[k] >= 0 && std::size_t(area[k]) < n_areas) cells[std::size_t(area[k])].push_back(k);

  // Small areas choose first (fewest cells; ties in area order): their
  // choices are fewest.
  std::vector<std::size_t> order;
  for (std::size_t m = 0; m < n_areas; ++m)
    if (!cells[m].empty()) order.push_back(m);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return cells[x].size() < cells[y].size(); });

  const auto rowCol = [&](std::size_t k) {  // the cell's centre in grid units (i, j)
    return cv::Point2d(double(k / std::size_t(g.j_max)) + 0.5, double(k % std::size_t(g.j_max)) + 0.5);
  };
  // Enough candidates to step round a few neighbours' labels; capped so
  // that a figure of a fine grid stays quick.
  constexpr std::size_t kCandidates = 4000;
  std::vector<AreaLabel> labels;
  std::vector<LabelRequest> requests;
  for (std::size_t m : order) {
    cv::Point2d sum(0, 0);
    for (std::size_t k : cells[m]) sum += rowCol(k);
    const cv::Point2d mean = sum / double(cells[m].size());
    const cv::Point2d centre = fig.pixel(mean.x, mean.y);
    struct Candidate {
      double d2;
      std::size_t cell;
      cv::Point at;
    };
    std::vector<Candidate> c;
    c.reserve(cells[m].size());
    for (std::size_t k : cells[m]) {
      const cv::Point2d ij = rowCol(k);
      const cv::Point2d q = fig.pixel(ij.x, ij.y);
      c.push_back({(q.x - centre.x) * (q.x - centre.x) + (q.y - centre.y) * (q.y - centre.y), k,
                   cv::Point(int(std::lround(q.x)), int(std::lround(q.y)))});
    }
    const auto nearer = [](const Candidate& x, const Candidate& y) { return x.d2 < y.d2 || (x.d2 == y.d2 && x.cell < y.cell); };
    const std::size_t keep = std::min(c.size(), kCandidates);
    std::partial_sort(c.begin(), c.begin() + std::ptrdiff_t(keep), c.end(), nearer);
    c.resize(keep);

    const Area& ar = p.areas.areas[m];
    char full[64];
    std::snprintf(full, sizeof(full), "%zu (%d,%d,%d)", m, ar.id.n_ol, ar.id.n_or, ar.id.cpt);
    LabelRequest r;
    r.sizes = {cv::Size(textWidth(full, font) + 4, 14), cv::Size(textWidth(std::to_string(m), font) + 4, 14)};
    r.centres.reserve(c.size());
    for (const Candidate& x : c) r.centres.push_back(x.at);
    labels.push_back({m, full, {}});
    requests.push_back(std::move(r));
  }
  const std::vector<PlacedLabel> placed = placeLabels(requests, fig.mapRect());
  for (std::size_t q = 0; q < labels.size(); ++q) {
    labels[q].place = placed[q];
    if (placed[q].form == 1) labels[q].text = std::to_string(labels[q].area);  // the short form
  }
  // Returned in area order, as drawn.
  std::sort(labels.begin(), labels.end(), [](const AreaLabel& x, const AreaLabel& y) { return x.area < y.area; });
  return labels;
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
                    "each colour is one area; its label sits on it, or beside it on a leader line where the others leave no room"},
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

  // Labels on a white box so they read over any colour.
  cv::Mat& img = fig.canvas();
  const double font = g.i_max * fig.scale() > 500 ? 0.38 : 0.33;
  const std::vector<AreaLabel> labels = areaLabels(p, area, fig, font);
  // Leader lines first, so that no line crosses a label's text: from the
  // label's anchor (a dot on its area) to the nearest point of its box.
  for (const AreaLabel& l : labels) {
    if (!l.place.leader) continue;
    const cv::Rect& b = l.place.box;
    const cv::Point a = l.place.anchor;
    const cv::Point end(std::clamp(a.x, b.x, b.x + b.width - 1), std::clamp(a.y, b.y, b.y + b.height - 1));
    cv::line(img, a, end, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
    cv::circle(img, a, 2, cv::Scalar(20, 20, 20), cv::FILLED, cv::LINE_AA);
  }
  for (const AreaLabel& l : labels) {
    const cv::Rect& b = l.place.box;
    cv::rectangle(img, b, cv::Scalar(255, 255, 255), cv::FILLED);
    putLabel(img, l.text, cv::Point(b.x + 2, b.y + 11), font);
  }
  return fig.finish();
}

}  // namespace climbcover::render
