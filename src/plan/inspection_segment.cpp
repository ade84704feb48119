#include "climbcover/plan/inspection_segment.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "climbcover/plan/traversability.hpp"

namespace climbcover {
namespace {

// An axial run (row i, columns s..e) that holds no lattice column.
struct Orphan {
  int i, s, e;
};

}  // namespace

std::vector<InspectionSegment> sampleSegments(const Traversability& t) {
  const GridGeometry& g = t.geometry;
  const int dj = t.delta_j;
  if (dj < 1) throw std::invalid_argument("sampleSegments: delta_j must be at least 1");
  const std::uint8_t* free = t.free.data();
  const std::size_t stride = std::size_t(g.j_max);
  std::vector<InspectionSegment> out;

  // Lattice columns: every maximal free run along i. The column is walked
  // with a stride of j_max, but only one column in delta_j is visited.
  for (int j = 0; j < g.j_max; j += dj) {
    const std::uint8_t* col = free + j;
    int i = 0;
    while (i < g.i_max) {
      if (!col[std::size_t(i) * stride]) {
        ++i;
        continue;
      }
      const int first = i;
      while (i < g.i_max && col[std::size_t(i) * stride]) ++i;
      out.push_back({j, first, i - 1, false, false});
    }
  }

  // Orphan axial runs, row by row (contiguous memory), kept per row in
  // ascending s so that one can be found by column with a binary search.
  std::vector<Orphan> orphans;
  std::vector<std::size_t> row_begin(std::size_t(g.i_max) + 1, 0);
  for (int i = 0; i < g.i_max; ++i) {
    row_begin[std::size_t(i)] = orphans.size();
    const std::uint8_t* row = free + g.index(i, 0);
    int j = 0;
    while (j < g.j_max) {
      const std::uint8_t* hit = static_cast<const std::uint8_t*>(std::memchr(row + j, 1, std::size_t(g.j_max - j)));
      if (!hit) break;
      const int s = int(hit - row);
      j = s;
      while (j < g.j_max && row[j]) ++j;
      const int e = j - 1;
      const int lattice = ((s + dj - 1) / dj) * dj;  // first lattice column >= s
      if (lattice > e) orphans.push_back({i, s, e});
    }
  }
  row_begin[std::size_t(g.i_max)] = orphans.size();

  std::vector<std::size_t> todo(orphans.size());
  for (std::size_t k = 0; k < todo.size(); ++k) todo[k] = k;
  std::sort(todo.begin(), todo.end(), [&](std::size_t a, std::size_t b) {
    const Orphan &x = orphans[a], &y = orphans[b];
    return x.s != y.s ? x.s < y.s : x.i < y.i;
  });
  std::vector<std::uint8_t> covered(orphans.size(), 0);
  for (std::size_t k : todo) {
    if (covered[k]) continue;
    const Orphan& o = orphans[k];
    const int m = o.s + (o.e - o.s) / 2;
    const std::uint8_t* col = free + m;
    int a = o.i, b = o.i;
    while (a > 0 && col[std::size_t(a - 1) * stride]) --a;
    while (b + 1 < g.i_max && col[std::size_t(b + 1) * stride]) ++b;
    out.push_back({m, a, b, false, true});
    // Every orphan crossed by the new segment is covered by it.
    for (int r = a; r <= b; ++r) {
      const auto first = orphans.begin() + std::ptrdiff_t(row_begin[std::size_t(r)]);
      const auto last = orphans.begin() + std::ptrdiff_t(row_begin[std::size_t(r) + 1]);
      auto it = std::upper_bound(first, last, m, [](int col_m, const Orphan& x) { return col_m < x.s; });
      if (it == first) continue;
      --it;
      if (it->e >= m) covered[std::size_t(it - orphans.begin())] = 1;
    }
  }

  sortSegments(out);
  return out;
}

void sortSegments(std::vector<InspectionSegment>& out) {
  std::sort(out.begin(), out.end(), [](const InspectionSegment& x, const InspectionSegment& y) {
    return x.j != y.j ? x.j < y.j : x.i_first < y.i_first;
  });
}

std::vector<InspectionSegment> latticeSegments(const Traversability& t, const std::vector<int>& columns) {
  const GridGeometry& g = t.geometry;
  std::vector<InspectionSegment> out;
  for (int j : columns) {
    int i = 0;
    while (i < g.i_max) {
      if (!t.isFree(i, j)) {
        ++i;
        continue;
      }
      const int first = i;
      while (i < g.i_max && t.isFree(i, j)) ++i;
      out.push_back({j, first, i - 1, false, false});
    }
  }
  return out;
}

InspectionSegment segmentThrough(const Traversability& t, CellIndex c) {
  int a = c.i, b = c.i;
  while (a > 0 && t.isFree(a - 1, c.j)) --a;
  while (b + 1 < t.geometry.i_max && t.isFree(b + 1, c.j)) ++b;
  return {c.j, a, b, false, true};
}

}  // namespace climbcover
