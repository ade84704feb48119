// Union-find (disjoint sets) over indices, shared by the mesh's pieces
// (segment_mesh.cpp), the scan's clusters (grid_clusters.cpp) and the
// unscanned patches of coverage (patches.cpp). Header-only, in core because
// the stages that use it do not link each other.
#pragma once
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace climbcover {

// Path halving; the smaller index becomes the root, so that the sets'
// roots do not depend on the order of the unions (deterministic output).
struct UnionFind {
  std::vector<std::uint32_t> p;
  explicit UnionFind(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) p[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace climbcover
