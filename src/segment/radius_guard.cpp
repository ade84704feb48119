#include "climbcover/segment/radius_guard.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace climbcover {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + v.size() / 2;
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

using Vec5 = Eigen::Matrix<double, 5, 1>;

Vec5 basis(double t) {
  Vec5 b;
  b << 1, std::cos(t), std::sin(t), std::cos(2 * t), std::sin(2 * t);
  return b;
}

// Robust fit of r(theta) = a0 + a1 cos + b1 sin + a2 cos 2 + b2 sin 2: from
// the median, reweighted least squares with Tukey's biweight on a MAD scale,
// so the minority of appendage cells gets weight 0 and does not pull it.
Vec5 fitSection(const std::vector<Vec5>& bs, const std::vector<double>& r) {
  Vec5 a = Vec5::Zero();
  a(0) = median(r);
  std::vector<double> res(r.size()), absres(r.size());
  for (int it = 0; it < 20; ++it) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      res[k] = r[k] - bs[k].dot(a);
      absres[k] = std::abs(res[k]);
    }
    // 4.685 x 1.4826 x MAD; the floor keeps a perfect section from weighting
    // only its exact cells (2 cm: a grid's sampling noise).
    const double c = 4.685 * std::max(1.4826 * median(absres), 0.02);
    Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
    Vec5 y = Vec5::Zero();
    for (std::size_t k = 0; k < r.size(); ++k) {
      const double u = res[k] / c;
      if (std::abs(u) >= 1) continue;
      const double w = (1 - u * u) * (1 - u * u);
      A.noalias() += w * bs[k] * bs[k].transpose();
      y.noalias() += w * r[k] * bs[k];
    }
    const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> ldlt(A);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || ldlt.rcond() < 1e-9) break;
    const Vec5 next = ldlt.solve(y);
    const double step = (next - a).cwiseAbs().maxCoeff();
    a = next;
    if (step < 1e-5) break;
  }
  return a;
}

}  // namespace

RadiusGuard checkRadius(const GridAssets& grid, const RadiusGuardSettings& s) {
  const GridGeometry& g = grid.geometry;
  RadiusGuard r;
  auto walkable = [&](std::size_t c) { return grid.labels.traversable(grid.label[c]) && std::isfinite(grid.radius[c]); };
  std::vector<std::uint8_t> suspect(g.cells(), 0);  // bit 1: neighbour jump, bit 2: off the model
  // Neighbour jumps: along theta (periodic) and along the axis.
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t c = g.index(i, j);
      if (!walkable(c)) continue;
      const std::size_t next[2] = {g.index(g.wrapRow(i + 1), j), j + 1 < g.j_max ? g.index(i, j + 1) : c};
      for (std::size_t n : next) {
        if (n == c || !walkable(n)) continue;
        const double d = std::abs(double(grid.radius[c]) - double(grid.radius[n]));
        r.max_jump = std::max(r.max_jump, d);
        if (d > s.max_jump) {
          ++r.jump_pairs;
          suspect[grid.radius[c] > grid.radius[n] ? c : n] |= 1;
        }
      }
    }
  // The skin model: each column's section fitted on its own traversable cells.
  std::vector<Vec5> row_basis(std::size_t(std::max(g.i_max, 0))), bs;
  for (int i = 0; i < g.i_max; ++i) row_basis[std::size_t(i)] = basis(g.theta(i));
  std::vector<double> rad;
  std::vector<int> rows;
  for (int j = 0; j < g.j_max; ++j) {
    bs.clear(), rad.clear(), rows.clear();
    unsigned sectors = 0;
    for (int i = 0; i < g.i_max; ++i) {
      const std::size_t c = g.index(i, j);
      if (!walkable(c)) continue;
      const double t = g.theta(i);
      bs.push_back(row_basis[std::size_t(i)]), rad.push_back(grid.radius[c]), rows.push_back(i);
      const int oct = int(std::floor((t + M_PI) / (M_PI / 4)));
      sectors |= 1u << (((oct % 8) + 8) % 8);
    }
    if (!rows.empty()) ++r.columns;
    if (int(rows.size()) < s.min_cells || __builtin_popcount(sectors) < s.min_sectors) continue;
    ++r.model_columns;
    const Vec5 a = fitSection(bs, rad);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const double dev = std::abs(rad[k] - bs[k].dot(a));
      r.max_deviation = std::max(r.max_deviation, dev);
      if (dev > s.max_deviation) suspect[g.index(rows[k], j)] |= 2;
    }
  }
  // Counts, the axial range, and the shortest arc of rows holding the cells.
  std::vector<std::uint8_t> row_hit(std::size_t(std::max(g.i_max, 0)), 0);
  bool first = true;
  for (std::size_t c = 0; c < g.cells(); ++c) {
    if (!suspect[c]) continue;
    ++r.suspect_cells;
    r.jump_cells += suspect[c] & 1;
    r.model_cells += (suspect[c] >> 1) & 1;
    const CellIndex ij = g.cell(c);
    row_hit[std::size_t(ij.i)] = 1;
    const double z = g.axial(ij.j);
    r.z_lo = first ? z : std::min(r.z_lo, z);
    r.z_hi = first ? z : std::max(r.z_hi, z);
    first = false;
  }
  if (!first) {
    // The largest run of rows without a cell (periodic); the arc is the rest.
    int best_len = -1, best_end = 0;  // run ends just before row best_end
    for (int start = 0; start < g.i_max; ++start) {
      if (row_hit[std::size_t(start)] || !row_hit[std::size_t(g.wrapRow(start - 1))]) continue;
      int len = 0;
      while (len < g.i_max && !row_hit[std::size_t(g.wrapRow(start + len))]) ++len;
      if (len > best_len) best_len = len, best_end = g.wrapRow(start + len);
    }
    if (best_len < 0) best_len = 0, best_end = 0;  // every row: the whole circle from row 0
    const int lo = best_end, span = g.i_max - best_len - 1;
    double t = g.theta(lo) * 180 / M_PI;
    while (t >= 180) t -= 360;
    while (t < -180) t += 360;
    r.theta_lo_deg = t;
    r.theta_hi_deg = t + span * g.dtheta * 180 / M_PI;
  }
  return r;
}

std::string RadiusGuard::warning() const {
  if (ok()) return {};
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "%zu traversable cells of R jump off the skin (%zu neighbour pairs over the limit, largest %.2f m; "
                "%zu cells off the skin model, largest %.2f m) at "
                "theta %.0f .. %.0f deg, axial %.2f .. %.2f m: an appendage is read as skin; "
                "use prepare --segment auto or geometry, or name its part in --rules",
                suspect_cells, jump_pairs, max_jump, model_cells, max_deviation, theta_lo_deg, theta_hi_deg, z_lo,
                z_hi);
  return buf;
}

}  // namespace climbcover
