#include "climbcover/grid/enclosure.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace climbcover {
namespace {

// The cells of label a, closed (dilated, then eroded) by a square of
// 2k+1 cells, theta periodic; beyond the axial ends counts as inside for
// the erosion, so that the ends do not eat the outline. A square is the
// product of a row and a column segment, so each sweep runs along theta,
// then along the axis: 2(2k+1) reads per cell rather than (2k+1)^2.
std::vector<std::uint8_t> closedMask(const GridAssets& grid, LabelId a, int k) {
  const GridGeometry& g = grid.geometry;
  std::vector<std::uint8_t> mask(g.cells(), 0);
  for (std::size_t c = 0; c < g.cells(); ++c) mask[c] = grid.label[c] == a;
  if (k <= 0) return mask;
  // One segment of 2k+1 cells along theta (along_theta) or the axis.
  auto segment = [&](const std::vector<std::uint8_t>& in, bool dilate, bool along_theta) {
    std::vector<std::uint8_t> out(in.size(), 0);
    for (int i = 0; i < g.i_max; ++i)
      for (int j = 0; j < g.j_max; ++j) {
        bool any = false, all = true;
        for (int d = -k; d <= k; ++d) {
          bool v;
          if (along_theta) {
            v = in[g.index(g.wrapRow(i + d), j)] != 0;
          } else {
            const int jj = j + d;
            v = jj < 0 || jj >= g.j_max ? !dilate : in[g.index(i, jj)] != 0;
          }
          any = any || v;
          all = all && v;
        }
        out[g.index(i, j)] = dilate ? any : all;
      }
    return out;
  };
  auto sweep = [&](const std::vector<std::uint8_t>& in, bool dilate) {
    return segment(segment(in, dilate, true), dilate, false);
  };
  return sweep(sweep(mask, true), false);
}

}  // namespace

EnclosureReport fillEnclosed(GridAssets& grid, int close_cells) {
  const GridGeometry& g = grid.geometry;
  EnclosureReport rep;
  if (g.cells() == 0) return rep;

  std::array<bool, 256> present{};
  for (LabelId l : grid.label) present[l] = true;

  std::vector<std::uint8_t> outside;  // reached from an axial end without crossing A
  std::vector<std::size_t> queue;     // flat BFS queue, reused: no per-cell allocation
  for (const LabelInfo& info : grid.labels.all()) {
    if (!info.attached || !present[info.id]) continue;
    const LabelId a = info.id;
    // The outline, closed over gaps of up to 2 * close_cells cells when asked.
    const std::vector<std::uint8_t> wall = closedMask(grid, a, close_cells);
    // Only the columns [j0, j1] that hold A cells can hold cells enclosed by
    // A: every column outside them is a full ring of non-A cells, connected
    // to the axial end on its side. So the flood runs in that slab, seeded
    // from its two end columns (whose non-A cells touch such a ring, or are
    // the grid's edge); a wing root is a few metres of a long fuselage.
    int j0 = g.j_max, j1 = -1;
    for (int i = 0; i < g.i_max; ++i)
      for (int j = 0; j < g.j_max; ++j)
        if (wall[g.index(i, j)]) {
          j0 = std::min(j0, j);
          j1 = std::max(j1, j);
        }
    if (j1 < 0) continue;  // covered by an enclosing part's pass
    const int width = j1 - j0 + 1;
    outside.assign(std::size_t(g.i_max) * std::size_t(width), 0);  // slab-local, row-major
    queue.clear();
    auto visit = [&](int i, int j) {
      const std::size_t s = std::size_t(i) * std::size_t(width) + std::size_t(j - j0);
      if (outside[s] || wall[g.index(i, j)]) return;
      outside[s] = 1;
      queue.push_back(s);
    };
    for (int i = 0; i < g.i_max; ++i) {
      visit(i, j0);
      visit(i, j1);
    }
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int i = int(queue[head] / std::size_t(width)), j = j0 + int(queue[head] % std::size_t(width));
      visit(g.wrapRow(i + 1), j);
      visit(g.wrapRow(i - 1), j);
      if (j + 1 <= j1) visit(i, j + 1);
      if (j - 1 >= j0) visit(i, j - 1);
    }
    for (int i = 0; i < g.i_max; ++i)
      for (int j = j0; j <= j1; ++j) {
        const std::size_t c = g.index(i, j);
        if (!outside[std::size_t(i) * std::size_t(width) + std::size_t(j - j0)] && grid.label[c] != a) {
          grid.label[c] = a;
          ++rep.cells_filled;
        }
      }
  }
  return rep;
}

}  // namespace climbcover
