#include "climbcover/render/label_layout.hpp"

namespace climbcover::render {

namespace {

cv::Rect boxAt(const cv::Point& c, const cv::Size& s) { return {c.x - s.width / 2, c.y - s.height / 2, s.width, s.height}; }

}  // namespace

bool overlaps(const cv::Rect& a, const cv::Rect& b) { return (a & b).area() > 0; }

std::vector<PlacedLabel> placeLabels(const std::vector<LabelRequest>& requests, const cv::Rect& bounds, int gap) {
  std::vector<PlacedLabel> out(requests.size());
  std::vector<cv::Rect> taken;
  taken.reserve(requests.size());
  for (std::size_t k = 0; k < requests.size(); ++k) {
    const LabelRequest& r = requests[k];
    if (r.centres.empty() || r.sizes.empty()) continue;
    out[k].box = boxAt(r.centres.front(), r.sizes.front());
    // Linear in the labels placed so far: figures carry tens of labels, and
    // callers cap the candidates.
    for (std::size_t f = 0; f < r.sizes.size() && !out[k].clear; ++f)
      for (const cv::Point& c : r.centres) {
        const cv::Rect b = boxAt(c, r.sizes[f]);
        if ((b & bounds) != b) continue;
        const cv::Rect room(b.x - gap, b.y - gap, b.width + 2 * gap, b.height + 2 * gap);
        bool free = true;
        for (const cv::Rect& t : taken) free = free && !overlaps(room, t);
        if (free) {
          out[k] = {b, f, true};
          break;
        }
      }
    taken.push_back(out[k].box);
  }
  return out;
}

}  // namespace climbcover::render
