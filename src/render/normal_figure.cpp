#include "climbcover/render/normal_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "climbcover/render/colormap.hpp"
#include "climbcover/render/grid_maps.hpp"

namespace climbcover::render {

double normalTiltDeg(const GridAssets& a, int i, int j) {
  if (std::isnan(a.radius[a.geometry.index(i, j)])) return NAN;
  const Eigen::Vector3d n = a.normalAt(i, j);
  const double c = std::clamp(n.normalized().dot(a.frame.radial(a.geometry.theta(i))), -1.0, 1.0);
  return std::acos(c) * 180 / M_PI;
}

int arrowStep(double scale) { return std::max(1, int(std::ceil(22.0 / scale))); }

Figure normalFigure(const GridAssets& a) {
  const GridGeometry& g = a.geometry;
  double hi = 0;
  std::size_t steep = 0, surface = 0;
  std::vector<double> tilt(g.cells(), NAN);
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const double t = normalTiltDeg(a, i, j);
      tilt[g.index(i, j)] = t;
      if (std::isnan(t)) continue;
      ++surface;
      steep += t > 30;
      hi = std::max(hi, t);
    }
  hi = std::max(10.0, std::ceil(hi / 10) * 10);  // whole tens of degrees, at least 0..10
  char line[200];
  std::snprintf(line, sizeof(line), "tilt of N from the radial direction: %zu of %zu surface cells above 30 deg", steep,
                surface);
  MapFigure fig(g,
                {"Normal field N (paper Fig. 9)", line,
                 "arrows: N's tangential part (N.ez along the axis, N.e_theta around), a cell long when N lies in the "
                 "skin; dot: within 2 deg of radial"},
                {{cv::Scalar(kNoSurface[0], kNoSurface[1], kNoSurface[2]), "no surface"},
                 {cv::Scalar(0, 0, 0), "tangential part of N", LegendMark::arrow}},
                ColourBar{0, hi, "tilt (deg)"});
  cv::Mat cells(g.i_max, g.j_max, CV_8UC3);
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const double t = tilt[g.index(i, j)];
      cells.at<cv::Vec3b>(i, j) = std::isnan(t) ? kNoSurface : colormap(t / hi);
    }
  fig.paintCells(cells);

  cv::Mat& img = fig.canvas();
  const int step = arrowStep(fig.scale());
  const double length = step * fig.scale() * 0.9;  // pixels for a tangential part of 1
  for (int i = step / 2; i < g.i_max; i += step)
    for (int j = step / 2; j < g.j_max; j += step) {
      const double t = tilt[g.index(i, j)];
      if (std::isnan(t)) continue;
      const Eigen::Vector3d n = a.normalAt(i, j).normalized();
      const double th = g.theta(i);
      const Eigen::Vector3d e_theta = -std::sin(th) * a.frame.ex() + std::cos(th) * a.frame.ey();
      // Columns grow with z and rows with theta, so both components map to +x / +y.
      const cv::Point2d c = fig.pixel(i + 0.5, j + 0.5);
      const cv::Point from(int(std::lround(c.x)), int(std::lround(c.y)));
      if (t < 2) {
        cv::circle(img, from, 1, cv::Scalar(0, 0, 0), cv::FILLED, cv::LINE_8);
        continue;
      }
      const cv::Point to(int(std::lround(c.x + length * n.dot(a.frame.ez()))),
                         int(std::lround(c.y + length * n.dot(e_theta))));
      cv::arrowedLine(img, from, to, cv::Scalar(0, 0, 0), 1, cv::LINE_AA, 0, 0.3);
    }
  return fig.finish();
}

}  // namespace climbcover::render
