// bench_plot IN.csv OUT.png "title": a log-log plot of time against cells,
// one polyline per series, with a dashed line of slope 1 (linear growth)
// through the first point of the first series for reference. IN.csv has
// lines `series,cells,milliseconds` (no header), grouped in any order.
// OpenCV only, so that the run script needs nothing beyond the build.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Point {
  double cells, ms;
};

const cv::Scalar kColors[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44},  {40, 39, 214},  {189, 103, 148},
                              {75, 86, 140},  {194, 119, 227}, {127, 127, 127}, {34, 189, 188}, {207, 190, 23}};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_plot IN.csv OUT.png [title]\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "bench_plot: %s: cannot read\n", argv[1]);
    return 2;
  }
  std::vector<std::string> order;
  std::map<std::string, std::vector<Point>> series;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    std::stringstream s(line);
    std::string name, a, b;
    std::getline(s, name, ',');
    std::getline(s, a, ',');
    std::getline(s, b, ',');
    char* e1 = nullptr;
    char* e2 = nullptr;
    const double cells = std::strtod(a.c_str(), &e1), ms = std::strtod(b.c_str(), &e2);
    if (name.empty() || e1 == a.c_str() || e2 == b.c_str() || !(cells > 0) || !(ms > 0)) {
      std::fprintf(stderr, "bench_plot: %s: line %d is not series,cells,ms with positive numbers\n", argv[1], n);
      return 2;
    }
    if (!series.count(name)) order.push_back(name);
    series[name].push_back({cells, ms});
  }
  if (order.empty()) {
    std::fprintf(stderr, "bench_plot: %s: no data\n", argv[1]);
    return 2;
  }
  double x0 = 1e300, x1 = 0, y0 = 1e300, y1 = 0;
  for (auto& [name, pts] : series) {
    std::sort(pts.begin(), pts.end(), [](const Point& a, const Point& b) { return a.cells < b.cells; });
    for (const Point& p : pts) x0 = std::min(x0, p.cells), x1 = std::max(x1, p.cells), y0 = std::min(y0, p.ms), y1 = std::max(y1, p.ms);
  }
  // Whole decades around the data.
  const double lx0 = std::floor(std::log10(x0)), lx1 = std::ceil(std::log10(x1) + 1e-9);
  const double ly0 = std::floor(std::log10(y0)), ly1 = std::ceil(std::log10(y1) + 1e-9);
  const int W = 1100, H = 720, left = 90, right = 300, top = 50, bottom = 70;
  cv::Mat3b img(H, W, cv::Vec3b(255, 255, 255));
  const auto px = [&](double cells) { return left + (std::log10(cells) - lx0) / (lx1 - lx0) * (W - left - right); };
  const auto py = [&](double ms) { return H - bottom - (std::log10(ms) - ly0) / (ly1 - ly0) * (H - top - bottom); };
  const auto pt = [&](double c, double m) { return cv::Point(int(std::lround(px(c))), int(std::lround(py(m)))); };
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  for (double d = lx0; d <= lx1 + 1e-9; ++d) {
    const int x = int(std::lround(px(std::pow(10.0, d))));
    cv::line(img, {x, top}, {x, H - bottom}, cv::Scalar(225, 225, 225));
    cv::putText(img, "1e" + std::to_string(int(d)), {x - 18, H - bottom + 25}, font, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  for (double d = ly0; d <= ly1 + 1e-9; ++d) {
    const int y = int(std::lround(py(std::pow(10.0, d))));
    cv::line(img, {left, y}, {W - right, y}, cv::Scalar(225, 225, 225));
    std::ostringstream t;
    t << std::pow(10.0, d) << " ms";
    cv::putText(img, t.str(), {5, y + 5}, font, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::rectangle(img, {left, top}, {W - right, H - bottom}, cv::Scalar(0, 0, 0));
  cv::putText(img, "cells", {(left + W - right) / 2 - 20, H - 20}, font, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, argc > 3 ? argv[3] : "time against cells (log-log)", {left, 32}, font, 0.65, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  // Slope 1 through the first series' first point: linear growth.
  {
    const Point p = series[order.front()].front();
    const double ca = std::pow(10.0, lx0), cb = std::pow(10.0, lx1);
    cv::Point a = pt(ca, p.ms * ca / p.cells), b = pt(cb, p.ms * cb / p.cells);
    cv::clipLine(cv::Rect(left, top, W - left - right, H - top - bottom), a, b);
    const cv::Point2d dir = cv::Point2d(b - a) / std::max(1.0, cv::norm(b - a));
    for (double s = 0; s < cv::norm(b - a); s += 14)
      cv::line(img, a + cv::Point(dir * s), a + cv::Point(dir * std::min(s + 7, cv::norm(b - a))), cv::Scalar(150, 150, 150));
  }
  int k = 0;
  for (const std::string& name : order) {
    const cv::Scalar c = kColors[k % 10];
    const auto& pts = series[name];
    for (std::size_t n = 0; n < pts.size(); ++n) {
      cv::circle(img, pt(pts[n].cells, pts[n].ms), 4, c, cv::FILLED, cv::LINE_AA);
      if (n > 0) cv::line(img, pt(pts[n - 1].cells, pts[n - 1].ms), pt(pts[n].cells, pts[n].ms), c, 2, cv::LINE_AA);
    }
    const int y = top + 15 + 22 * k;
    cv::line(img, {W - right + 15, y - 4}, {W - right + 40, y - 4}, c, 2, cv::LINE_AA);
    cv::putText(img, name, {W - right + 48, y}, font, 0.48, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    ++k;
  }
  {
    const int y = top + 15 + 22 * k;
    cv::line(img, {W - right + 15, y - 4}, {W - right + 40, y - 4}, cv::Scalar(150, 150, 150), 1);
    cv::putText(img, "slope 1 (linear)", {W - right + 48, y}, font, 0.48, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  // Compressed PNG with fixed settings: same data, same bytes.
  if (!cv::imwrite(argv[2], img, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
    std::fprintf(stderr, "bench_plot: %s: cannot write\n", argv[2]);
    return 1;
  }
  return 0;
}
