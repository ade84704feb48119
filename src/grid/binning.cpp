#include "climbcover/grid/binning.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "climbcover/core/error.hpp"

namespace climbcover {
namespace {
constexpr std::uint8_t kRowBelow = 1, kRowAbove = 2, kColBelow = 4, kColAbove = 8;
}  // namespace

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
  // without changing the result), and which borders of it the point lies on.
  std::vector<std::uint8_t> sides(cloud.size(), 0);
  const double eps = kBorderTolerance;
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
    const double theta = std::atan2(p.y, p.x);
    const int i = g.rowOf(theta);
    cell_of[std::size_t(k)] = std::uint32_t(g.index(i, j));
    const double t_lo = g.theta_min + i * g.dtheta;
    std::uint8_t side = 0;
    if (g.i_max > 1) {
      if (std::abs(std::remainder(theta - t_lo, 2 * M_PI)) * p.rho <= eps) side |= kRowBelow;
      if (std::abs(std::remainder(t_lo + g.dtheta - theta, 2 * M_PI)) * p.rho <= eps) side |= kRowAbove;
    }
    const double z_cell = g.z_min + j * g.dz;
    if (j > 0 && std::abs(p.axial - z_cell) <= eps) side |= kColBelow;
    if (j + 1 < g.j_max && std::abs(z_cell + g.dz - p.axial) <= eps) side |= kColAbove;
    sides[std::size_t(k)] = side;
  }

  // The cells of point k: its own, then those across the borders it lies on
  // (at a corner, the diagonal one too), in a fixed order.
  auto cellsOf = [&](std::size_t k, std::uint32_t* out) {
    const CellIndex c = g.cell(cell_of[k]);
    const std::uint8_t side = sides[k];
    int rows[3] = {c.i, 0, 0}, cols[3] = {c.j, 0, 0}, nr = 1, nc = 1;
    if (side & kRowBelow) rows[nr++] = g.wrapRow(c.i - 1);
    if ((side & kRowAbove) && g.wrapRow(c.i + 1) != rows[nr - 1]) rows[nr++] = g.wrapRow(c.i + 1);
    if (side & kColBelow) cols[nc++] = c.j - 1;
    if (side & kColAbove) cols[nc++] = c.j + 1;
    int m = 0;
    for (int a = 0; a < nr; ++a)
      for (int b = 0; b < nc; ++b) out[m++] = std::uint32_t(g.index(rows[a], cols[b]));
    return m;
  };

  // Pass 1: histogram into offsets[cell + 1], then prefix sum so that
  // offsets[cell] is the cell's first slot.
  BinnedCloud out;
  std::vector<std::size_t> offsets(g.cells() + 1, 0);
  std::size_t total = 0;
  std::uint32_t cells[9];
  for (std::size_t k = 0; k < cloud.size(); ++k) {
    if (cell_of[k] == kOutside) {
      ++out.points_outside;
      continue;
    }
    const int m = sides[k] ? cellsOf(k, cells) : (cells[0] = cell_of[k], 1);
    for (int q = 0; q < m; ++q) ++offsets[std::size_t(cells[q]) + 1];
    total += std::size_t(m);
  }
  for (std::size_t c = 1; c < offsets.size(); ++c) offsets[c] += offsets[c - 1];

  // Pass 2: stable scatter. Bumping offsets[cell] as a cursor leaves it at
  // the cell's end, i.e. the next cell's start; shifting by one restores it.
  // The radius is computed again rather than kept from pass 0: arithmetic is
  // cheaper than touching 4 more bytes per point of fresh memory.
  std::vector<SurfaceSample> samples(total);
  const bool normals = cloud.hasNormals();
  for (std::size_t k = 0; k < cloud.size(); ++k) {
    if (cell_of[k] == kOutside) continue;
    SurfaceSample s;
    s.rho = float(polar(k).rho);
    s.label = cloud.labels[k];
    if (normals) s.normal = cloud.normals[k];
    const int m = sides[k] ? cellsOf(k, cells) : (cells[0] = cell_of[k], 1);
    for (int q = 0; q < m; ++q) samples[offsets[cells[q]]++] = s;
  }
  for (std::size_t c = offsets.size() - 1; c > 0; --c) offsets[c] = offsets[c - 1];
  offsets[0] = 0;

  out.samples = PackedSamples(std::move(offsets), std::move(samples));
  return out;
}

}  // namespace climbcover
