// The frame shared by every figure drawn over the unfolded grid (the paper's
// Figures 3, 5, 6 and 9): a title, the map (rows i = theta, from theta_min at
// the top; columns j = axial z, nose on the left, as in labels.png and
// plan.png), a theta axis in degrees on the left, an axial axis in metres
// below, an optional colour bar on the right and a legend below.
//
// Usage: build it with everything that decides its size (title, legend,
// colour bar), paint the cells and overlays through the mapping, then
// finish(), which draws the axes, title and legend around the map.
#pragma once
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "climbcover/core/grid.hpp"

namespace climbcover::render {

// A rendered figure and where its map lies in it (tests read pixel
// statistics inside `map`).
struct Figure {
  cv::Mat image;  // 8-bit BGR
  cv::Rect map;
};

enum class LegendMark { swatch, line, thin_line, dashed, circle, square, arrow };

struct LegendEntry {
  cv::Scalar colour;  // BGR
  std::string text;
  LegendMark mark = LegendMark::swatch;
};

struct ColourBar {
  double low = 0, high = 1;  // values at the bottom and top of the bar
  std::string label;         // e.g. "R (m)"
};

cv::Scalar bgr(const Rgb& c);

class MapFigure {
 public:
  // `title`: first line large, the others small.
  MapFigure(const GridGeometry& geometry, std::vector<std::string> title, std::vector<LegendEntry> legend,
            std::optional<ColourBar> bar = std::nullopt);

  cv::Mat& canvas() { return canvas_; }
  const cv::Rect& mapRect() const { return map_; }
  double scale() const { return scale_; }  // pixels per cell
  const GridGeometry& geometry() const { return geometry_; }

  // Pixel of a continuous grid position: cell (i, j) spans rows [i, i+1) and
  // columns [j, j+1), so its centre is (i + 0.5, j + 0.5).
  cv::Point2d pixel(double i, double j) const;
  cv::Point centre(CellIndex c) const;
  // Pixel of (theta in rad, axial in m), theta wrapped into the grid's range.
  cv::Point2d pixelOf(double theta, double axial) const;

  // Paints a one-pixel-per-cell image (i_max x j_max, 8-bit BGR) over the
  // map, enlarged (or shrunk) by nearest neighbour.
  void paintCells(const cv::Mat& cells);
  // Draws title, axes, ticks, colour bar and legend; returns the figure.
  Figure finish();

 private:
  GridGeometry geometry_;
  std::vector<std::string> title_;
  std::vector<LegendEntry> legend_;
  std::optional<ColourBar> bar_;
  double scale_ = 1;
  cv::Rect map_;
  int legend_y_ = 0, legend_column_ = 0, legend_per_row_ = 1;
  cv::Mat canvas_;
};

// Text helpers shared by the figures (Hershey simplex).
void putLabel(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45,
              const cv::Scalar& colour = cv::Scalar(20, 20, 20), int thickness = 1);
int textWidth(const std::string& s, double scale = 0.45, int thickness = 1);
void drawLegendMark(cv::Mat& img, const LegendEntry& e, cv::Point at);
void dashedLine(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& colour, int thickness, double dash = 8);
// A step from `base` of about 1/target of `range` among 1, 2, 5 x 10^k.
double niceStep(double range, int target);

}  // namespace climbcover::render
