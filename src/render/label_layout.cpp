#include "climbcover/render/label_layout.hpp"

#include <cmath>

namespace climbcover::render {

namespace {

cv::Rect boxAt(const cv::Point& c, const cv::Size& s) { return {c.x - s.width / 2, c.y - s.height / 2, s.width, s.height}; }

}  // namespace

bool overlaps(const cv::Rect& a, const cv::Rect& b) { return (a & b).area() > 0; }

std::vector<PlacedLabel> placeLabels(const std::vector<LabelRequest>& requests, const cv::Rect& bounds, int gap) {
  std::vector<PlacedLabel> out(requests.size());
  std::vector<cv::Rect> taken;
  taken.reserve(requests.size());
  std::vector<cv::Point> anchors;
  for (const LabelRequest& r : requests)
    if (!r.centres.empty()) anchors.push_back(r.centres.front());
  // Linear in the labels placed so far: figures carry tens of labels, and
  // callers cap the candidates.
  const auto clearAt = [&](const cv::Rect& b) {
    if ((b & bounds) != b) return false;
    const cv::Rect room(b.x - gap, b.y - gap, b.width + 2 * gap, b.height + 2 * gap);
    for (const cv::Rect& t : taken)
      if (overlaps(room, t)) return false;
    return true;
  };
  for (std::size_t k = 0; k < requests.size(); ++k) {
    const LabelRequest& r = requests[k];
    if (r.centres.empty() || r.sizes.empty()) continue;
    PlacedLabel& l = out[k];
    l.anchor = r.centres.front();
    l.box = boxAt(l.anchor, r.sizes.front());
    for (std::size_t f = 0; f < r.sizes.size() && !l.clear; ++f)
      for (const cv::Point& c : r.centres)
        if (const cv::Rect b = boxAt(c, r.sizes[f]); clearAt(b)) {
          l.box = b, l.form = f, l.clear = true;
          break;
        }
    // Rings round the anchor, 3 px apart, 24 directions on each, starting to
    // the right: the nearest clear place that hides no anchor.
    for (int radius = 3; radius <= kLeaderReach && !l.clear; radius += 3)
      for (int a = 0; a < 24; ++a) {
        const double t = a * (2 * M_PI / 24);
        const cv::Point c(l.anchor.x + int(std::lround(radius * std::cos(t))),
                          l.anchor.y + int(std::lround(radius * std::sin(t))));
        const cv::Rect b = boxAt(c, r.sizes.front());
        bool hides = false;
        for (const cv::Point& p : anchors) hides = hides || b.contains(p);
        if (!hides && clearAt(b)) {
          l.box = b, l.form = 0, l.clear = true, l.leader = true;
          break;
        }
      }
    taken.push_back(l.box);
  }
  return out;
}

}  // namespace climbcover::render
