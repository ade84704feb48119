#include "climbcover/grid/binning.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "climbcover/core/error.hpp"

namespace climbcover {

BinnedCloud binCloud(const LabelledCloud& cloud, const CylFrame& frame, const GridGeometry& g, double z_lo,
                     double z_hi) {
  constexpr std::uint32_t kOutside = std::numeric_limits<std::uint32_t>::max();
  if (g.cells() >= kOutside) throw InputError("grid", "2^32 cells or more");
  if (cloud.labels.size() != cloud.size()) throw InputError("cloud", "labels and points differ in number");

  const std::ptrdiff_t n = std::ptrdiff_t(cloud.size());
  std::vector<std::uint32_t> cell_of(cloud.size());

  // Cylindrical coordinates written out rather than through
  // CylFrame::toCylindrical, to use sqrt, several times faster than hypot
  // (the radii differ by at most an ulp).
  const Eigen::Vector3d o = frame.origin(), ex = frame.ex(), ey = frame.ey(), ez = frame.ez();
  struct Polar {
    double x, y, axial, rho;
  };
  auto polar = [&](std::size_t k) {
    const Eigen::Vector3d d = cloud.points[k].cast<double>() - o;
    Polar p{ex.dot(d), ey.dot(d), ez.dot(d), 0};
    p.rho = std::sqrt(p.x * p.x + p.y * p.y);
    return p;
  };

  // Pass 0: the cell of every point (independent per point, so parallel
  // without changing the result).
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const Polar p = polar(std::size_t(k));
    if (!(p.axial >= z_lo && p.axial <= z_hi) || !std::isfinite(p.rho)) {
      cell_of[std::size_t(k)] = kOutside;
      continue;
    }
    int j = g.colOf(p.axial);
    if (j >= g.j_max) j = g.j_max - 1;  // z_hi on the grid's far edge
    if (j < 0) j = 0;
    cell_of[std::size_t(k)] = std::uint32_t(g.index(g.rowOf(std::atan2(p.y, p.x)), j));
  }

  // Pass 1: histogram into offsets[cell + 1], then prefix sum so that
  // offsets[cell] is the cell's first slot.
  BinnedCloud out;
  std::vector<std::size_t> offsets(g.cells() + 1, 0);
  for (std::uint32_t c : cell_of) {
    if (c == kOutside) ++out.points_outside;
    else ++offsets[std::size_t(c) + 1];
  }
  for (std::size_t c = 1; c < offsets.size(); ++c) offsets[c] += offsets[c - 1];

  // Pass 2: stable scatter. Bumping offsets[cell] as a cursor leaves it at
  // the cell's end, i.e. the next cell's start; shifting by one restores it.
  // The radius is computed again rather than kept from pass 0: arithmetic is
  // cheaper than touching 4 more bytes per point of fresh memory.
  std::vector<SurfaceSample> samples(cloud.size() - out.points_outside);
  const bool normals = cloud.hasNormals();
  for (std::size_t k = 0; k < cloud.size(); ++k) {
    if (cell_of[k] == kOutside) continue;
    SurfaceSample& s = samples[offsets[cell_of[k]]++];
    s.rho = float(polar(k).rho);
    s.label = cloud.labels[k];
    if (normals) s.normal = cloud.normals[k];
  }
  for (std::size_t c = offsets.size() - 1; c > 0; --c) offsets[c] = offsets[c - 1];
  offsets[0] = 0;

  out.samples = PackedSamples(std::move(offsets), std::move(samples));
  return out;
}

}  // namespace climbcover
