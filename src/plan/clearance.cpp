#include "climbcover/plan/clearance.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "climbcover/core/error.hpp"
#include "large_buffer.hpp"

namespace climbcover {

std::vector<std::uint8_t> clearanceFree(const GridGeometry& g, const std::vector<std::uint8_t>& b,
                                        const std::vector<float>& radius, double clearance) {
  if (!(clearance >= 0) || !std::isfinite(clearance)) {
    std::ostringstream s;
    s << clearance;
    throw InputError("--clearance " + s.str(), "must be a distance in metres, 0 or more");
  }
  const int rows = g.i_max, cols = g.j_max;
  // Pass 1: per column, the periodic row distance to the nearest obstacle
  // cell, `none` when the column has none. Each direction sweeps the ring
  // twice and records on the second turn, so the distance wraps exactly.
  const std::int32_t none = rows + 1;
  std::vector<std::int32_t> v, run(std::size_t(cols), none);
  detail::assignLarge(v, g.cells(), none);
  const auto step = [&](int i, bool record) {
    const std::uint8_t* br = &b[g.index(i, 0)];
    std::int32_t* out = &v[g.index(i, 0)];
    for (int j = 0; j < cols; ++j) {
      std::int32_t& r = run[std::size_t(j)];
      r = br[j] ? std::min(none, r + 1) : 0;
      if (record) out[j] = std::min(out[j], r);
    }
  };
  for (int turn = 0; turn < 2; ++turn)
    for (int i = 0; i < rows; ++i) step(i, turn == 1);
  std::fill(run.begin(), run.end(), none);
  for (int turn = 0; turn < 2; ++turn)
    for (int i = rows - 1; i >= 0; --i) step(i, turn == 1);

  // Pass 2: a traversable cell is blocked when the nearest obstacle of some
  // column within reach lies at d <= clearance.
  const int reach = int(std::floor(clearance / g.dz));
  const double c2 = clearance * clearance;
  std::vector<std::uint8_t> free;
  detail::assignLarge(free, g.cells(), std::uint8_t(0));
  // Per row, the least row distance over each cell's window of columns
  // (van Herk / Gil-Werman: block prefix and suffix minima over the row
  // padded with `none`): where even that one lies farther than the
  // clearance across, no column of the window can block the cell (du^2 +
  // dv^2 >= du^2, rounding being monotone), and the cell is free without
  // the loop over 2 reach + 1 columns. Most cells are far from obstacles.
  const std::size_t w = std::size_t(2 * reach + 1), padded = std::size_t(cols) + 2 * std::size_t(reach);
  const std::size_t blocks = (padded + w - 1) / w * w;
  std::vector<std::int32_t> pre(blocks, none), suf(blocks, none);
  for (int i = 0; i < rows; ++i) {
    const std::int32_t* vr = &v[g.index(i, 0)];
    for (std::size_t q = 0; q < blocks; ++q) {
      const std::size_t col = q - std::size_t(reach);  // wraps below 0: a pad
      const std::int32_t x = q >= std::size_t(reach) && col < std::size_t(cols) ? vr[col] : none;
      pre[q] = q % w == 0 ? x : std::min(pre[q - 1], x);
    }
    for (std::size_t q = blocks; q-- > 0;) {
      const std::size_t col = q - std::size_t(reach);
      const std::int32_t x = q >= std::size_t(reach) && col < std::size_t(cols) ? vr[col] : none;
      suf[q] = q % w == w - 1 ? x : std::min(suf[q + 1], x);
    }
    for (int j = 0; j < cols; ++j) {
      const std::size_t k = g.index(i, j);
      if (!b[k]) continue;
      const double across = double(radius[k]) * g.dtheta;
      const std::int32_t nearest = std::min(suf[std::size_t(j)], pre[std::size_t(j) + w - 1]);
      if (nearest == none) {
        free[k] = 1;
        continue;
      }
      const double du_min = across * nearest;
      if (du_min * du_min > c2) {
        free[k] = 1;
        continue;
      }
      bool blocked = false;
      for (int jj = std::max(0, j - reach); jj <= std::min(cols - 1, j + reach) && !blocked; ++jj) {
        const std::int32_t rows_away = v[g.index(i, jj)];
        if (rows_away == none) continue;
        const double du = across * rows_away, dv = g.dz * (j - jj);
        blocked = du * du + dv * dv <= c2;
      }
      free[k] = blocked ? 0 : 1;
    }
  }
  return free;
}

}  // namespace climbcover
