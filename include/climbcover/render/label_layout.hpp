// Where the text labels of a figure go, so that none hides another: each
// label takes the first of its candidate centres at which its box lies
// inside `bounds` and overlaps no box placed before it, trying its full
// text first and then each shorter form over all candidates. The labels are
// placed in the order given, so a caller puts first those with the fewest
// places to go (a small area before a large one). A label that fits at none
// of its candidates goes, in its full text, to the nearest clear place
// around its first candidate (its anchor) that covers no label's anchor,
// and is drawn with a leader line to the anchor, as on a map. Only a label
// with no such place within `kLeaderReach` takes its first candidate anyway,
// marked `clear = false`: overlapping is better than missing.
#pragma once
#include <opencv2/core.hpp>
#include <vector>

namespace climbcover::render {

struct LabelRequest {
  std::vector<cv::Size> sizes;     // box of each form of the text, the preferred first
  std::vector<cv::Point> centres;  // candidate box centres, the preferred first
};

struct PlacedLabel {
  cv::Rect box;
  std::size_t form = 0;  // index into `sizes`
  bool clear = false;    // inside the bounds and over no earlier label
  bool leader = false;   // away from its candidates: draw a line to `anchor`
  cv::Point anchor;      // the first candidate
};

// How far (pixels) from its anchor a leader label may go.
inline constexpr int kLeaderReach = 200;

// Boxes that touch along an edge do not overlap.
bool overlaps(const cv::Rect& a, const cv::Rect& b);

// One result per request, in the same order. A request without candidates
// or sizes gets an empty box. A clear label keeps `gap` pixels from every
// earlier one: two white boxes that touch read as one.
std::vector<PlacedLabel> placeLabels(const std::vector<LabelRequest>& requests, const cv::Rect& bounds, int gap = 3);

}  // namespace climbcover::render
