#include "climbcover/render/grid_maps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "climbcover/render/colormap.hpp"

namespace climbcover::render {
namespace {

std::string gridLine(const GridGeometry& g) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "%d x %d cells (theta x axial), %.2f deg x %.3f m", g.i_max, g.j_max,
                g.dtheta * 180 / M_PI, g.dz);
  return buf;
}

}  // namespace

cv::Mat labelCells(const GridAssets& a) {
  const GridGeometry& g = a.geometry;
  cv::Vec3b colour_of[256];
  for (int id = 0; id < 256; ++id) {
    const LabelInfo* l = a.labels.find(LabelId(id));
    const Rgb c = l ? l->color : Rgb{255, 255, 255};
    colour_of[id] = cv::Vec3b(c[2], c[1], c[0]);
  }
  cv::Mat cells(g.i_max, g.j_max, CV_8UC3);
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) cells.at<cv::Vec3b>(i, j) = colour_of[a.label[g.index(i, j)]];
  return cells;
}

Figure radiusFigure(const GridAssets& a) {
  const GridGeometry& g = a.geometry;
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  std::size_t missing = 0;
  for (float r : a.radius) {
    if (std::isnan(r)) {
      ++missing;
      continue;
    }
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  if (!(lo <= hi)) lo = hi = 0;  // no surface at all
  char line[200];
  std::snprintf(line, sizeof(line), "R from %.3f m to %.3f m; %zu cells (%.1f%%) without surface", double(lo),
                double(hi), missing, g.cells() ? 100.0 * double(missing) / double(g.cells()) : 0.0);
  MapFigure fig(g, {"Radius map R (paper Fig. 3a)", gridLine(g), line},
                {{cv::Scalar(kNoSurface[0], kNoSurface[1], kNoSurface[2]), "no surface (R = NaN)"}},
                ColourBar{double(lo), double(hi), "R (m)"});
  cv::Mat cells(g.i_max, g.j_max, CV_8UC3);
  const double span = double(hi) - double(lo);
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const float r = a.radius[g.index(i, j)];
      cells.at<cv::Vec3b>(i, j) = std::isnan(r) ? kNoSurface : colormap(span > 0 ? (r - lo) / span : 0.5);
    }
  fig.paintCells(cells);
  return fig.finish();
}

Figure labelFigure(const GridAssets& a) {
  const GridGeometry& g = a.geometry;
  std::vector<std::size_t> count(256, 0);
  for (LabelId l : a.label) ++count[l];
  std::vector<LegendEntry> legend;
  for (const LabelInfo& l : a.labels.all()) {
    if (!count[l.id]) continue;
    char buf[160];
    std::snprintf(buf, sizeof(buf), "%s %.1f%%%s", l.name.c_str(), 100.0 * double(count[l.id]) / double(g.cells()),
                  l.traversable ? "" : " (obstacle)");
    legend.push_back({bgr(l.color), buf});
  }
  MapFigure fig(g, {"Label map L (paper Fig. 3b)", gridLine(g), "labels present, with their share of the cells:"},
                legend);
  fig.paintCells(labelCells(a));
  return fig.finish();
}

}  // namespace climbcover::render
