#include "climbcover/render/map_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "climbcover/render/colormap.hpp"

namespace climbcover::render {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kMargin = 16;
constexpr int kTitleFirst = 30, kTitleLine = 22;  // heights of the title lines
constexpr int kAxisLeft = 70;                     // room for theta tick labels
constexpr int kAxisBelow = 52;                    // room for axial tick labels and the axis name
constexpr int kBarBand = 110;                     // colour bar and its tick labels
constexpr int kLegendRow = 22;
constexpr int kMinWidth = 1200;
const cv::Scalar kInk(20, 20, 20);

std::string format(double v, double step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : std::min(4, int(std::ceil(-std::log10(step) - 1e-9)));
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  std::string s = buf;
  if (s == "-0") s = "0";
  return s;
}

}  // namespace

cv::Scalar bgr(const Rgb& c) { return {double(c[2]), double(c[1]), double(c[0])}; }

void putLabel(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& colour,
              int thickness) {
  cv::putText(img, s, at, kFont, scale, colour, thickness, cv::LINE_AA);
}

int textWidth(const std::string& s, double scale, int thickness) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, scale, thickness, &baseline).width;
}

void dashedLine(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& colour, int thickness, double dash) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  if (length < 1e-9) return;
  for (double t = 0; t < length; t += 2 * dash) {
    const double t1 = std::min(length, t + dash);
    const cv::Point p(int(std::lround(a.x + (b.x - a.x) * t / length)), int(std::lround(a.y + (b.y - a.y) * t / length)));
    const cv::Point q(int(std::lround(a.x + (b.x - a.x) * t1 / length)),
                      int(std::lround(a.y + (b.y - a.y) * t1 / length)));
    cv::line(img, p, q, colour, thickness, cv::LINE_8);
  }
}

void drawLegendMark(cv::Mat& img, const LegendEntry& e, cv::Point at) {
  const int x = at.x, y = at.y;
  switch (e.mark) {
    case LegendMark::swatch:
      cv::rectangle(img, cv::Rect(x, y, 26, 14), e.colour, cv::FILLED);
      cv::rectangle(img, cv::Rect(x, y, 26, 14), cv::Scalar(120, 120, 120), 1);
      break;
    case LegendMark::line:
      cv::line(img, {x, y + 7}, {x + 26, y + 7}, e.colour, 3, cv::LINE_8);
      break;
    case LegendMark::thin_line:
      cv::line(img, {x, y + 7}, {x + 26, y + 7}, e.colour, 1, cv::LINE_8);
      break;
    case LegendMark::dashed:
      dashedLine(img, {double(x), y + 7.0}, {x + 26.0, y + 7.0}, e.colour, 2, 5);
      break;
    case LegendMark::circle:
      cv::circle(img, {x + 13, y + 7}, 6, e.colour, cv::FILLED, cv::LINE_8);
      break;
    case LegendMark::square:
      cv::rectangle(img, cv::Rect(x + 6, y, 14, 14), e.colour, 2);
      break;
    case LegendMark::arrow:
      cv::arrowedLine(img, {x, y + 7}, {x + 26, y + 7}, e.colour, 1, cv::LINE_8, 0, 0.3);
      break;
  }
}

double niceStep(double range, int target) {
  if (!(range > 0)) return 1;
  const double raw = range / std::max(1, target);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

MapFigure::MapFigure(const GridGeometry& geometry, std::vector<std::string> title, std::vector<LegendEntry> legend,
                     std::optional<ColourBar> bar)
    : geometry_(geometry), title_(std::move(title)), legend_(std::move(legend)), bar_(std::move(bar)) {
  // Whole pixels per cell while enlarging (every cell the same size), about
  // 1400 px across and at most 800 px down.
  const double fit = std::min(1400.0 / geometry_.j_max, 800.0 / geometry_.i_max);
  scale_ = fit >= 1 ? std::floor(fit) : fit;
  const int map_w = std::max(1, int(std::lround(geometry_.j_max * scale_)));
  const int map_h = std::max(1, int(std::lround(geometry_.i_max * scale_)));
  const int title_h = title_.empty() ? 0 : kTitleFirst + int(title_.size() - 1) * kTitleLine;
  const int right = bar_ ? kBarBand : 24;
  int width = kMargin + kAxisLeft + map_w + right + kMargin;
  for (std::size_t n = 0; n < title_.size(); ++n)
    width = std::max(width, 2 * kMargin + textWidth(title_[n], n == 0 ? 0.7 : 0.5, n == 0 ? 2 : 1));
  width = std::max(width, kMinWidth);
  legend_column_ = 0;
  for (const LegendEntry& e : legend_) legend_column_ = std::max(legend_column_, 34 + textWidth(e.text) + 24);
  legend_per_row_ = legend_column_ ? std::max(1, (width - 2 * kMargin) / legend_column_) : 1;
  const int legend_rows = int((legend_.size() + std::size_t(legend_per_row_) - 1) / std::size_t(legend_per_row_));
  // Centre the map horizontally when the canvas is wider than it needs.
  const int used = kAxisLeft + map_w + right;
  const int x0 = kMargin + kAxisLeft + std::max(0, (width - 2 * kMargin - used) / 2);
  map_ = cv::Rect(x0, kMargin + title_h + 22, map_w, map_h);
  legend_y_ = map_.y + map_h + kAxisBelow + 6;
  const int height = legend_y_ + legend_rows * kLegendRow + kMargin;
  canvas_ = cv::Mat(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
}

cv::Point2d MapFigure::pixel(double i, double j) const {
  return {map_.x + j * double(map_.width) / geometry_.j_max, map_.y + i * double(map_.height) / geometry_.i_max};
}

cv::Point MapFigure::centre(CellIndex c) const {
  const cv::Point2d p = pixel(c.i + 0.5, c.j + 0.5);
  return {int(std::floor(p.x)), int(std::floor(p.y))};
}

cv::Point2d MapFigure::pixelOf(double theta, double axial) const {
  const double turn = 2 * M_PI;
  double t = std::fmod(theta - geometry_.theta_min, turn);
  if (t < 0) t += turn;
  return pixel(t / geometry_.dtheta, (axial - geometry_.z_min) / geometry_.dz);
}

void MapFigure::paintCells(const cv::Mat& cells) {
  cv::Mat scaled;
  cv::resize(cells, scaled, map_.size(), 0, 0, cv::INTER_NEAREST);
  scaled.copyTo(canvas_(map_));
}

Figure MapFigure::finish() {
  cv::Mat& img = canvas_;
  // Title.
  int y = kMargin + 22;
  for (std::size_t n = 0; n < title_.size(); ++n) {
    putLabel(img, title_[n], {kMargin, y}, n == 0 ? 0.7 : 0.5, kInk, n == 0 ? 2 : 1);
    y += n == 0 ? kTitleFirst : kTitleLine;
  }
  cv::rectangle(img, cv::Rect(map_.x - 1, map_.y - 1, map_.width + 2, map_.height + 2), kInk, 1);

  // Theta axis (degrees), rows downward from theta_min.
  const double deg = 180 / M_PI;
  const double t0 = geometry_.theta_min * deg, span = geometry_.i_max * geometry_.dtheta * deg;
  const double t_step = map_.height >= 320 ? 45 : 90;
  for (double t = std::ceil(t0 / t_step - 1e-9) * t_step; t <= t0 + span + 1e-9; t += t_step) {
    const int py = int(std::lround(map_.y + (t - t0) / span * map_.height));
    cv::line(img, {map_.x - 7, py}, {map_.x - 1, py}, kInk, 1);
    const std::string s = format(t, t_step);
    putLabel(img, s, {map_.x - 10 - textWidth(s), py + 5});
  }
  putLabel(img, "theta (deg)", {map_.x - kAxisLeft + 2, map_.y - 6});

  // Axial axis (metres).
  const double z0 = geometry_.z_min, zspan = geometry_.j_max * geometry_.dz;
  const double z_step = niceStep(zspan, std::max(2, map_.width / 110));
  for (double z = std::ceil(z0 / z_step - 1e-9) * z_step; z <= z0 + zspan + 1e-9; z += z_step) {
    const int px = int(std::lround(map_.x + (z - z0) / zspan * map_.width));
    cv::line(img, {px, map_.y + map_.height}, {px, map_.y + map_.height + 6}, kInk, 1);
    const std::string s = format(z, z_step);
    putLabel(img, s, {px - textWidth(s) / 2, map_.y + map_.height + 22});
  }
  const std::string axial = "axial z (m), nose on the left";
  putLabel(img, axial, {map_.x + map_.width / 2 - textWidth(axial) / 2, map_.y + map_.height + 44});

  // Colour bar: low at the bottom, high at the top.
  if (bar_) {
    const int bx = map_.x + map_.width + 24, bw = 20;
    for (int r = 0; r < map_.height; ++r) {
      const double t = map_.height > 1 ? 1.0 - double(r) / (map_.height - 1) : 0.5;
      const cv::Vec3b c = colormap(t);
      cv::line(img, {bx, map_.y + r}, {bx + bw - 1, map_.y + r}, cv::Scalar(c[0], c[1], c[2]), 1);
    }
    cv::rectangle(img, cv::Rect(bx - 1, map_.y - 1, bw + 2, map_.height + 2), kInk, 1);
    const double range = bar_->high - bar_->low;
    const double step = niceStep(range > 0 ? range : 1, 5);
    for (double v = std::ceil(bar_->low / step - 1e-9) * step; v <= bar_->high + 1e-9 * step; v += step) {
      const double f = range > 0 ? (v - bar_->low) / range : 0.5;
      const int py = int(std::lround(map_.y + (1 - f) * (map_.height - 1)));
      cv::line(img, {bx + bw, py}, {bx + bw + 5, py}, kInk, 1);
      putLabel(img, format(v, step / 10), {bx + bw + 8, py + 5});
    }
    putLabel(img, bar_->label, {bx - 6, map_.y - 6});
  }

  for (std::size_t n = 0; n < legend_.size(); ++n) {
    const int x = kMargin + int(n % std::size_t(legend_per_row_)) * legend_column_;
    const int ly = legend_y_ + int(n / std::size_t(legend_per_row_)) * kLegendRow;
    drawLegendMark(img, legend_[n], {x, ly});
    putLabel(img, legend_[n].text, {x + 34, ly + 12});
  }
  return {canvas_, map_};
}

}  // namespace climbcover::render
