#include "synthetic_grid.hpp"

#include <algorithm>
#include <cstdint>

namespace climbcover::bench {

GridAssets resampleWideBody(const GridAssets& src) {
  const GridGeometry& s = src.geometry;
  GridAssets out;
  out.frame = src.frame;
  out.labels = src.labels;
  // Same seam and axial start as the source; the axis spans the source's length.
  const double dz = s.dz * s.j_max / kWideCols;
  out.resize(GridGeometry::ring(kWideRows, kWideCols, dz, s.z_min, s.theta_min));
  for (int i = 0; i < kWideRows; ++i) {
    const int si = int(std::int64_t(i) * s.i_max / kWideRows);
    for (int j = 0; j < kWideCols; ++j) {
      const int sj = int(std::int64_t(j) * s.j_max / kWideCols);
      const std::size_t k = out.geometry.index(i, j), sk = s.index(si, sj);
      out.label[k] = src.label[sk];
      out.radius[k] = src.radius[sk];
      for (int c = 0; c < 3; ++c) out.normal[3 * k + c] = src.normal[3 * sk + c];
    }
  }
  return out;
}

GridAssets randomRectangles(int rectangles, unsigned seed) {
  GridAssets out;
  out.resize(GridGeometry::ring(kWideRows, kWideCols, kWideDz, -28.5));
  const GridGeometry& g = out.geometry;
  for (int i = 0; i < g.i_max; ++i) {
    const Eigen::Vector3d n = out.frame.radial(g.theta(i));
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t k = g.index(i, j);
      out.label[k] = label::kFuselage;
      out.radius[k] = 2.8f;
      for (int c = 0; c < 3; ++c) out.normal[3 * k + c] = float(n[c]);
    }
  }
  std::uint64_t state = seed;
  const auto next = [&](int lo, int hi) {  // uniform enough in [lo, hi]
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + int((state >> 33) % std::uint64_t(hi - lo + 1));
  };
  for (int r = 0; r < rectangles; ++r) {
    const int rows = next(20, 400), cols = next(50, 800);
    const int i0 = next(0, g.i_max - rows), j0 = next(0, g.j_max - cols);
    for (int i = i0; i < i0 + rows; ++i)
      std::fill_n(&out.label[g.index(i, j0)], cols, label::kHatch);
  }
  return out;
}

}  // namespace climbcover::bench
