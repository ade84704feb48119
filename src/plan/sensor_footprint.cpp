#include "climbcover/plan/sensor_footprint.hpp"

#include <algorithm>
#include <cmath>

#include <new>

#include "climbcover/core/huge_pages.hpp"

namespace climbcover {
namespace {

// Direction of travel at cell n of a run: towards the next cell, or from the
// previous one at the run's end.
void direction(const std::vector<CellIndex>& c, std::size_t n, int& di, int& dj) {
  if (c.size() < 2) {
    di = dj = 0;
    return;
  }
  const CellIndex a = n + 1 < c.size() ? c[n] : c[n - 1], b = n + 1 < c.size() ? c[n + 1] : c[n];
  di = b.i - a.i;
  dj = b.j - a.j;
}

}  // namespace

SensorFootprint::SensorFootprint(const GridAssets& a, double width)
    : g_(a.geometry), width_(width), radius_(a.radius.data()) {
  const GridGeometry& g = a.geometry;
  const std::size_t n = g.cells();
  col_m_.reset(new double[n]);
  arc_.reset(new double[n]);
  stamp_.reset(static_cast<std::uint32_t*>(std::calloc(n == 0 ? 1 : n, sizeof(std::uint32_t))));
  if (!stamp_) throw std::bad_alloc();
  detail::adviseHugePages(col_m_.get(), n * sizeof(double));
  detail::adviseHugePages(arc_.get(), n * sizeof(double));
  detail::adviseHugePages(stamp_.get(), n * sizeof(std::uint32_t));
  const auto rho = [&](int i, int j) { return double(a.radius[g.index(i, j)]); };
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t k = g.index(i, j);
      const double r = rho(i, j);
      const double before = j > 0 ? rho(i, j - 1) : NAN, after = j + 1 < g.j_max ? rho(i, j + 1) : NAN;
      double slope = 0;
      if (std::isfinite(before) && std::isfinite(after))
        slope = (after - before) / 2;
      else if (std::isfinite(r) && std::isfinite(after))
        slope = after - r;
      else if (std::isfinite(r) && std::isfinite(before))
        slope = r - before;
      col_m_[k] = std::sqrt(g.dz * g.dz + slope * slope);
      if (j > 0) {
        const double step = std::isfinite(before) && std::isfinite(r) ? r - before : 0;
        arc_[k] = arc_[k - 1] + std::sqrt(g.dz * g.dz + step * step);
      } else {
        arc_[k] = 0;
      }
    }
}

bool SensorFootprint::covers(CellIndex at, int di, int dj, std::size_t k) const {
  const CellIndex c = g_.cell(k);
  const std::size_t ka = g_.index(at);
  const double half = width_ / 2;
  if (k == ka) return true;
  if (dj == 0) {  // the meridian band of row at.i (line()'s first branch)
    if (c.i != at.i) return false;
    const double d = arc_[k] - arc_[ka];
    return std::abs(d) <= half + 1e-9;
  }
  const double rm = rowMetres(ka), cm = col_m_[ka];
  if (di == 0) {  // the row band of column at.j, across the seam
    if (c.j != at.j) return false;
    const int m = int(std::floor(half / rm + 1e-9));
    if (2 * std::int64_t(m) + 1 >= g_.i_max) return true;
    const int d = std::abs(c.i - at.i), around = std::min(d, g_.i_max - d);
    return around <= m;
  }
  // The samples of line()'s diagonal branch, s in [-samples, samples] at
  // t = clamp(s step): only those near where the line's column (or row, on
  // the ring) rounds to k's are tested, each exactly as line() does.
  const double tu = di * rm, tv = dj * cm;
  const double n = std::sqrt(tu * tu + tv * tv);
  const double nu = -tv / n, nv = tu / n;
  const double step = 0.5 * std::min(rm, cm);
  const int samples = int(std::ceil(half / step));
  const auto hits = [&](int s) {
    const double t = std::clamp(s * step, -half, half);
    const int i = at.i + int(std::lround(t * nu / rm));
    const int j = at.j + int(std::lround(t * nv / cm));
    if (j != c.j || g_.wrapRow(i) != c.i) return false;
    const double along = (i - at.i) * rm * nu + (j - at.j) * cm * nv;
    return std::abs(along) <= half + 1e-9;
  };
  // Samples s whose t * rate lies within [centre - 0.5, centre + 0.5],
  // widened by two samples against rounding.
  const auto window = [&](double rate, double centre) {
    double lo = (centre - 0.5) / rate, hi = (centre + 0.5) / rate;
    if (lo > hi) std::swap(lo, hi);
    const double s_lo = std::max(-double(samples), std::floor(lo / step) - 2);
    const double s_hi = std::min(double(samples), std::ceil(hi / step) + 2);
    for (double s = s_lo; s <= s_hi; ++s)
      if (hits(int(s))) return true;
    return false;
  };
  const double a = nu / rm, b = nv / cm;  // rows and columns per metre along the line
  // Every sample has |t| <= half, so its column offset rounds from at most
  // half |b|: a cell farther along the axis is never under the line.
  if (std::abs(c.j - at.j) > half * std::abs(b) + 1) return false;
  if (hits(-samples) || hits(samples)) return true;  // the clamped ends
  if (std::abs(b) >= std::abs(a)) return window(b, double(c.j - at.j));
  // The line crosses rows faster than columns and may wind round the ring:
  // every row offset congruent to k's.
  const double reach = half * std::abs(a) + 1;
  const int oi = c.i - at.i;
  const int wraps = int(std::ceil(reach / g_.i_max)) + 1;
  for (int w = -wraps; w <= wraps; ++w) {
    const double centre = double(oi + w * g_.i_max);
    if (std::abs(centre) > reach) continue;
    if (window(a, centre)) return true;
  }
  return false;
}

void SensorFootprint::addRun(const std::vector<CellIndex>& cells, std::vector<std::uint16_t>& count) {
  ++generation_;
  for (std::size_t n = 0; n < cells.size(); ++n) {
    int di, dj;
    direction(cells, n, di, dj);
    line(cells[n], di, dj, [&](std::size_t k) {
      std::uint32_t& stamp = stamp_.get()[k];
      if (stamp == generation_) return;
      stamp = generation_;
      if (count[k] < 0xffff) ++count[k];
    });
  }
}

}  // namespace climbcover
