#include "climbcover/export/plan_png.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include "climbcover/io/image_codec.hpp"
#include "climbcover/io/image_cv.hpp"
#include "climbcover/io/png_indexed.hpp"
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "climbcover/export/path_ply.hpp"

namespace climbcover::io {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.45;
constexpr int kMargin = 12;         // around everything
constexpr int kSeamBand = 22;       // text band above and below the map
constexpr int kLegendRow = 20;      // height of one legend entry or title line

cv::Scalar bgr(const Rgb& c) { return {double(c[2]), double(c[1]), double(c[0])}; }
const cv::Scalar kText{20, 20, 20};
const cv::Scalar kUnreachable{0, 0, 0};
const cv::Scalar kStart{0, 160, 0};
const cv::Scalar kSeam{0, 0, 0};

// Cell -> pixel mapping of the map: `scale` pixels per cell (below 1 when
// the grid is shrunk), map origin at (x0, y0).
struct Mapping {
  double scale = 1;
  int x0 = 0, y0 = 0, width = 0, height = 0;
  cv::Point centre(CellIndex c) const {
    return {x0 + int(std::floor((c.j + 0.5) * scale)), y0 + int(std::floor((c.i + 0.5) * scale))};
  }
};

// Anti-aliased text, its greys rounded to multiples of 4 (white stays
// white): the figure then holds few enough colours for a palette PNG
// (png_indexed.hpp), a third of the bytes to deflate. A step of 4 in 255 is
// below what the eye tells apart on text edges.
void text(cv::Mat& img, const std::string& s, cv::Point at) {
  cv::putText(img, s, at, kFont, kFontScale, kText, 1, cv::LINE_AA);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(s, kFont, kFontScale, 1, &baseline);
  const cv::Rect box = cv::Rect(at.x - 2, at.y - size.height - 2, size.width + 4, size.height + baseline + 4) &
                       cv::Rect(0, 0, img.cols, img.rows);
  for (int y = box.y; y < box.y + box.height; ++y) {
    auto* p = img.ptr<cv::Vec3b>(y);
    for (int x = box.x; x < box.x + box.width; ++x) {
      cv::Vec3b& c = p[x];
      if (c[0] == c[1] && c[1] == c[2]) c = cv::Vec3b::all(std::uint8_t(std::min(255, (c[0] + 2) & ~3)));
    }
  }
}

void dashedLine(cv::Mat& img, cv::Point a, cv::Point b, const cv::Scalar& colour, int thickness) {
  const int dash = 8;
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  for (double t = 0; t < length; t += 2 * dash) {
    const double t1 = std::min(length, t + dash);
    cv::Point p(a.x + int((b.x - a.x) * t / length), a.y + int((b.y - a.y) * t / length));
    cv::Point q(a.x + int((b.x - a.x) * t1 / length), a.y + int((b.y - a.y) * t1 / length));
    cv::line(img, p, q, colour, thickness, cv::LINE_8);
  }
}

// The label colours, one pixel per cell, paled where the robot may not go
// although the label is traversable (the dilation margin).
cv::Mat labelImage(const GridAssets& a, const Plan& p) {
  const GridGeometry& g = a.geometry;
  cv::Mat img(g.i_max, g.j_max, CV_8UC3);
  cv::Vec3b colour_of[256];
  for (int id = 0; id < 256; ++id) {
    const LabelInfo* l = a.labels.find(LabelId(id));
    const Rgb c = l ? l->color : Rgb{255, 255, 255};
    colour_of[id] = cv::Vec3b(c[2], c[1], c[0]);
  }
  for (int i = 0; i < g.i_max; ++i) {
    cv::Vec3b* row = img.ptr<cv::Vec3b>(i);
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t k = g.index(i, j);
      cv::Vec3b c = colour_of[a.label[k]];
      if (p.grids.traversable[k] && !p.grids.free[k])
        for (int ch = 0; ch < 3; ++ch) c[ch] = std::uint8_t((int(c[ch]) + 2 * 255) / 3);
      row[j] = c;
    }
  }
  return img;
}

int textWidth(const std::string& s) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, kFontScale, 1, &baseline).width;
}

std::vector<std::string> title(const Plan& p) {
  char a[160], b[160];
  if (p.spacing == PlanSpacing::paper)
    std::snprintf(a, sizeof(a), "climbcover plan: order %s, spacing paper (delta_j %d), %zu segments in %zu areas",
                  std::string(name(p.order)).c_str(), p.delta_j, p.stats.segments, p.stats.areas);
  else
    std::snprintf(a, sizeof(a),
                  "climbcover plan: order %s, spacing sensor (overlap %.2f m, clearance %.2f m), %zu segments in %zu "
                  "areas, %zu border passes",
                  std::string(name(p.order)).c_str(), p.overlap, p.clearance, p.stats.segments, p.stats.areas,
                  p.stats.border_passes);
  std::snprintf(b, sizeof(b), "path %.1f m (connecting %.1f m); %zu of %zu free cells covered", p.stats.path_length_m,
                p.stats.connecting_length_m, p.stats.coverage.covered_free_cells, p.stats.coverage.free_cells);
  return {a, b, "rows: theta (-180 deg at the top, +180 at the bottom); columns: axis z, nose on the left"};
}

}  // namespace

std::string planPng(const GridAssets& a, const Plan& p) {
  const GridGeometry& g = a.geometry;
  const int longest = std::max(g.i_max, g.j_max);
  Mapping m;
  if (longest > 4000)
    m.scale = 1.0 / std::ceil(double(longest) / 4000.0);
  else
    m.scale = std::clamp(2000 / longest, 1, 12);
  m.width = int(std::ceil(g.j_max * m.scale));
  m.height = int(std::ceil(g.i_max * m.scale));

  // Legend entries: the plan's colours, then the labels present.
  struct Entry {
    cv::Scalar colour;
    std::string label;
    int kind;  // 0 swatch, 1 line, 2 dashed line, 3 circle
  };
  std::vector<Entry> legend = {{bgr(kInspectColour), "inspection segment p_k", 1},
                               {bgr(kConnectColour), "connecting segment d_k1,k2", 1},
                               {bgr(kBorderColour), "border pass", 1},
                               {kStart, "start", 3},
                               {kSeam, "seam (theta = -180 = +180 deg)", 2},
                               {cv::Scalar(235, 235, 235),
                                p.spacing == PlanSpacing::paper ? "traversable, within delta_j of an obstacle"
                                                                : "traversable, within the clearance of an obstacle",
                                0}};
  if (!p.unreachable.empty())
    legend.push_back({kUnreachable, "unreachable segment (" + std::to_string(p.unreachable.size()) + ")", 1});
  std::vector<std::size_t> count(256, 0);
  for (LabelId l : a.label) ++count[l];
  for (const LabelInfo& l : a.labels.all())
    if (count[l.id] > 0)
      legend.push_back({bgr(l.color), l.name + (l.traversable ? "" : " (obstacle)"), 0});

  // Wide enough for the map, the title and two legend columns.
  const std::vector<std::string> lines = title(p);
  int legend_column = 0;
  for (const Entry& e : legend) legend_column = std::max(legend_column, 30 + textWidth(e.label) + 20);
  int canvas_width = std::max(m.width, 2 * legend_column);
  for (const std::string& l : lines) canvas_width = std::max(canvas_width, textWidth(l));
  canvas_width += 2 * kMargin;
  const int per_row = std::max(1, (canvas_width - 2 * kMargin) / legend_column);
  const int legend_rows = int((legend.size() + std::size_t(per_row) - 1) / std::size_t(per_row));
  const int title_height = int(lines.size()) * kLegendRow;
  m.x0 = kMargin;
  m.y0 = kMargin + title_height + kSeamBand;
  const int legend_y = m.y0 + m.height + kSeamBand + kLegendRow / 2;
  const int canvas_height = legend_y + legend_rows * kLegendRow + kMargin;
  // White: all bytes 255, one memset (a Scalar fill is a byte-by-byte loop,
  // 5.6 M instructions for the demo's 5.6 MB figure).
  cv::Mat canvas(canvas_height, canvas_width, CV_8UC3);
  std::memset(canvas.data, 255, canvas.total() * canvas.elemSize());

  for (std::size_t n = 0; n < lines.size(); ++n) text(canvas, lines[n], {kMargin, kMargin + 12 + int(n) * kLegendRow});

  const cv::Mat labels = labelImage(a, p);
  cv::Mat map = canvas(cv::Rect(m.x0, m.y0, m.width, m.height));
  if (m.scale >= 1) {
    // Whole pixels a cell: each cell row widened once, then copied to the
    // rows below it (a third of cv::resize's cost on the demo's figure).
    const int s = int(m.scale);
    for (int i = 0; i < labels.rows; ++i) {
      const cv::Vec3b* src = labels.ptr<cv::Vec3b>(i);
      cv::Vec3b* first = map.ptr<cv::Vec3b>(i * s);
      for (int x = 0; x < m.width; ++x) first[x] = src[x / s];
      for (int k = 1; k < s; ++k) std::memcpy(map.ptr(i * s + k), first, std::size_t(m.width) * 3);
    }
  } else {
    cv::Mat scaled;
    cv::resize(labels, scaled, cv::Size(m.width, m.height), 0, 0, cv::INTER_NEAREST);
    scaled.copyTo(map);
  }

  const int thick = std::max(1, int(m.scale / 3));
  // A chain of cells drawn as one line per straight stretch: a thick line
  // is a polygon and two round caps for OpenCV (12 k instructions each, a
  // third of drawing the demo's figure when drawn cell by cell).
  std::vector<CellIndex> chain;
  const auto drawChain = [&](const cv::Scalar& colour) {
    std::size_t from = 0;
    for (std::size_t n = 1; n < chain.size(); ++n) {
      const bool last = n + 1 == chain.size();
      const bool bends = !last && (chain[n + 1].i - chain[n].i != chain[n].i - chain[n - 1].i ||
                                   chain[n + 1].j - chain[n].j != chain[n].j - chain[n - 1].j);
      if (last || bends) {
        cv::line(canvas, m.centre(chain[from]), m.centre(chain[n]), colour, thick, cv::LINE_8);
        from = n;
      }
    }
  };
  for (const ConnectingSegment& c : p.connections) {
    chain.assign(1, c.from);
    chain.insert(chain.end(), c.cells.begin(), c.cells.end());
    chain.push_back(c.to);
    drawChain(bgr(kConnectColour));
  }
  for (int k : p.unreachable) {
    const InspectionSegment& s = p.segments[std::size_t(k)];
    cv::line(canvas, m.centre({s.i_first, s.j}), m.centre({s.i_last, s.j}), kUnreachable, thick, cv::LINE_8);
  }
  for (int k : p.sequence) {
    const InspectionSegment& s = p.segments[std::size_t(k)];
    cv::line(canvas, m.centre(s.begin()), m.centre(s.end()), bgr(kInspectColour), thick, cv::LINE_8);
  }
  for (const BorderPass& b : p.borders) {
    chain = b.cells;
    drawChain(bgr(kBorderColour));
    if (b.cells.size() == 1) cv::circle(canvas, m.centre(b.cells[0]), thick, bgr(kBorderColour), cv::FILLED, cv::LINE_8);
  }
  cv::circle(canvas, m.centre(p.start), std::max(4, int(2 * m.scale)), kStart, 2, cv::LINE_8);

  // The seam: the map's top and bottom edges are the same line on the aircraft.
  dashedLine(canvas, {m.x0, m.y0 - 2}, {m.x0 + m.width, m.y0 - 2}, kSeam, 2);
  dashedLine(canvas, {m.x0, m.y0 + m.height + 1}, {m.x0 + m.width, m.y0 + m.height + 1}, kSeam, 2);
  text(canvas, "seam, theta = -180 deg (the robot does not cross it)", {m.x0, m.y0 - 8});
  text(canvas, "seam, theta = +180 deg", {m.x0, m.y0 + m.height + 17});

  for (std::size_t n = 0; n < legend.size(); ++n) {
    const int x = kMargin + int(n % std::size_t(per_row)) * legend_column;
    const int y = legend_y + int(n / std::size_t(per_row)) * kLegendRow;
    const Entry& e = legend[n];
    const cv::Rect box(x, y, 24, 12);
    switch (e.kind) {
      case 0:
        cv::rectangle(canvas, box, e.colour, cv::FILLED);
        cv::rectangle(canvas, box, cv::Scalar(120, 120, 120), 1);
        break;
      case 1:
        cv::line(canvas, {x, y + 6}, {x + 24, y + 6}, e.colour, 3, cv::LINE_8);
        break;
      case 2:
        dashedLine(canvas, {x, y + 6}, {x + 24, y + 6}, e.colour, 2);
        break;
      default:
        cv::circle(canvas, {x + 12, y + 6}, 5, e.colour, 2, cv::LINE_8);
    }
    text(canvas, e.label, {x + 30, y + 11});
  }

  // Level 1 and the `up` filter: 8-9 times faster than OpenCV's level 6 with
  // adaptive filters on this 1880 x 998 figure (level 3: 4-5 times), 32 %
  // larger (111 kB, not 84; level 3: 105 kB). Every `plan` writes it. As a
  // palette PNG when it holds at most 256 colours (every plan of the usual
  // labels): a third of the bytes to filter and deflate.
  try {
    if (std::optional<std::string> indexed = encodePngIndexed(canvas.data, canvas.step, canvas.cols, canvas.rows))
      return std::move(*indexed);
    return encodePng(toImage(canvas), 1, PngFilters::up);
  } catch (const ImageCodecError& e) {
    throw std::runtime_error(std::string("PNG encoding failed: ") + e.what());
  }
}

}  // namespace climbcover::io
