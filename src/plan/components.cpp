#include "components.hpp"

#include <cstddef>
#include <vector>

namespace climbcover {

namespace {

// Union-find over provisional labels with parent[x] <= x, so that each root
// is the smallest (earliest in raster order) provisional label of its set.
struct Forest {
  std::vector<std::int32_t> parent{0};
  std::int32_t add() {
    parent.push_back(std::int32_t(parent.size()));
    return parent.back();
  }
  std::int32_t find(std::int32_t x) {
    while (parent[std::size_t(x)] != x) {
      parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
      x = parent[std::size_t(x)];
    }
    return x;
  }
  std::int32_t join(std::int32_t a, std::int32_t b) {
    a = find(a), b = find(b);
    if (a < b) return parent[std::size_t(b)] = a;
    return parent[std::size_t(a)] = b;
  }
};

}  // namespace

int labelComponents8(int rows, int cols, const std::uint8_t* mask, std::int32_t* labels) {
  Forest f;
  f.parent.reserve(1024);
  for (int i = 0; i < rows; ++i) {
    const std::uint8_t* m = mask + std::size_t(i) * std::size_t(cols);
    std::int32_t* l = labels + std::size_t(i) * std::size_t(cols);
    const std::int32_t* up = i > 0 ? l - cols : nullptr;
    for (int j = 0; j < cols; ++j) {
      if (m[j] == 0) {
        l[j] = 0;
        continue;
      }
      // Decision tree of the 8-neighbourhood scanned so far: the cell above
      // touches all the others, so when it is set no merge is needed; the
      // left and upper-left cells touch each other and were merged earlier.
      const std::int32_t u = up ? up[j] : 0;
      if (u != 0) {
        l[j] = u;
        continue;
      }
      const std::int32_t ur = up && j + 1 < cols ? up[j + 1] : 0;
      const std::int32_t left = j > 0 ? l[j - 1] : 0;
      const std::int32_t ul = up && j > 0 ? up[j - 1] : 0;
      const std::int32_t w = left != 0 ? left : ul;
      if (ur != 0) {
        l[j] = w != 0 ? f.join(ur, w) : ur;
      } else {
        l[j] = w != 0 ? w : f.add();
      }
    }
  }
  // Roots are their sets' smallest provisional labels, and provisional
  // labels were handed out in raster order: numbering roots in label order
  // numbers the components by their first cell.
  std::vector<std::int32_t> final_id(f.parent.size(), 0);
  int n = 0;
  for (std::size_t x = 1; x < f.parent.size(); ++x) {
    const std::int32_t p = f.parent[x];
    final_id[x] = p == std::int32_t(x) ? ++n : final_id[std::size_t(f.find(p))];
  }
  const std::size_t cells = std::size_t(rows) * std::size_t(cols);
  for (std::size_t k = 0; k < cells; ++k) labels[k] = final_id[std::size_t(labels[k])];
  return n;
}

}  // namespace climbcover
