#include "contours.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>

namespace climbcover {

namespace {

// Chain-code directions 0..7 as (dx, dy): east, then counter-clockwise on
// screen (y grows downwards), as OpenCV's.
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, -1, -1, -1, 0, 1, 1, 1};

// Cell marks in the padded work image: 0 background, 1 not yet on a traced
// border, 2 on a traced border, kRight on a traced border with background to
// its right (where a later raster scan must not start a hole border).
constexpr std::int8_t kTraced = 2;
constexpr std::int8_t kRight = std::int8_t(-126);  // 2 with the sign bit

// Follows the border through `start` (a set cell) and appends its cells.
// `hole`: the border of a hole, entered from its background cell to the
// right; else an outer border, entered from the background to the left.
void follow(std::int8_t* start, std::ptrdiff_t step, ContourPoint pt, bool hole, std::vector<ContourPoint>& out) {
  std::ptrdiff_t delta[16];
  for (int s = 0; s < 16; ++s) delta[s] = kDx[s & 7] + kDy[s & 7] * step;

  // First set neighbour clockwise from the background cell we came from.
  const int from = hole ? 0 : 4;
  int s = from;
  std::int8_t* first;
  do {
    s = (s - 1) & 7;
    first = start + delta[s];
  } while (*first == 0 && s != from);

  if (s == from) {  // an isolated cell
    *start = kRight;
    out.push_back(pt);
    return;
  }
  std::int8_t* cur = start;
  for (;;) {
    // Next set neighbour counter-clockwise from the previous cell.
    const int back = s;
    std::int8_t* next = nullptr;
    for (s = back + 1; s <= back + 8; ++s) {
      next = cur + delta[s];
      if (*next != 0) break;
    }
    s &= 7;
    if (unsigned(s - 1) < unsigned(back))
      *cur = kRight;  // the scan passed east of cur: background there
    else if (*cur == 1)
      *cur = kTraced;
    out.push_back(pt);
    pt.x += kDx[s];
    pt.y += kDy[s];
    if (next == start && cur == first) break;
    cur = next;
    s = (s + 4) & 7;
  }
}

}  // namespace

std::vector<std::vector<ContourPoint>> findContoursList(int rows, int cols, const std::uint8_t* mask) {
  std::vector<std::vector<ContourPoint>> found;
  if (rows <= 0 || cols <= 0) return found;
  // One background cell of padding all round, so that neighbours never leave
  // the buffer and the outside counts as background.
  const std::ptrdiff_t step = cols + 2;
  std::vector<std::int8_t> img(std::size_t(step) * std::size_t(rows + 2), 0);
  for (int i = 0; i < rows; ++i) {
    const std::uint8_t* m = mask + std::size_t(i) * std::size_t(cols);
    std::int8_t* r = img.data() + (i + 1) * step + 1;
    for (int j = 0; j < cols; ++j) r[j] = m[j] != 0 ? 1 : 0;
  }
  for (int y = 1; y <= rows; ++y) {
    std::int8_t* row = img.data() + y * step;
    int prev = 0;
    for (int x = 1; x <= cols; ++x) {
      // Most of a row repeats `prev` (one region of a 10 M-cell grid is
      // called per region): skip it eight cells at a time.
      const std::uint64_t same = 0x0101010101010101ull * std::uint8_t(prev);
      for (std::uint64_t word; x + 8 <= cols + 1; x += 8) {
        std::memcpy(&word, row + x, 8);
        if (word != same) break;
      }
      const int p = row[x];
      if (p == prev) continue;
      bool hole;
      if (prev == 0 && p == 1)
        hole = false;  // entering an untraced set run: an outer border
      else if (p == 0 && prev >= 1)
        hole = true;  // leaving a set run not marked kRight: a hole border
      else {
        prev = p;
        continue;
      }
      const int x0 = x - (hole ? 1 : 0);
      found.emplace_back();
      follow(row + x0, step, {x0 - 1, y - 1}, hole, found.back());
      prev = row[x];  // tracing may have marked the cell the scan stands on
    }
  }
  // OpenCV links each new contour in front of the list.
  std::reverse(found.begin(), found.end());
  return found;
}

}  // namespace climbcover
