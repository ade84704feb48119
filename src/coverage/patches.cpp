#include "climbcover/coverage/patches.hpp"

#include "climbcover/core/union_find.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>

namespace climbcover::skin {
namespace {

// Per cell, the distance (m, along cell centres, 8-neighbour Dijkstra) to the
// nearest obstacle cell and that cell's label.
void obstacleField(const GridAssets& a, std::vector<double>& dist, std::vector<LabelId>& nearest) {
  const GridGeometry& g = a.geometry;
  dist.assign(g.cells(), std::numeric_limits<double>::infinity());
  nearest.assign(g.cells(), label::kEmpty);
  double rho_sum = 0;
  std::size_t rho_n = 0;
  for (float r : a.radius)
    if (std::isfinite(r)) rho_sum += r, ++rho_n;
  const double rho_mean = rho_n ? rho_sum / double(rho_n) : 1.0;
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (std::size_t c = 0; c < g.cells(); ++c)
    if (a.label[c] != label::kEmpty && !a.labels.traversable(a.label[c])) {
      dist[c] = 0;
      nearest[c] = a.label[c];
      q.push({0, c});
    }
  while (!q.empty()) {
    const auto [d, c] = q.top();
    q.pop();
    if (d > dist[c]) continue;
    const CellIndex ci = g.cell(c);
    const float rc = a.radius[c];
    const double arc = (std::isfinite(rc) ? double(rc) : rho_mean) * g.dtheta;
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        if ((di == 0 && dj == 0) || ci.j + dj < 0 || ci.j + dj >= g.j_max) continue;
        const std::size_t n = g.index(g.wrapRow(ci.i + di), ci.j + dj);
        const double nd = d + std::hypot(di * arc, dj * g.dz);
        if (nd < dist[n]) {
          dist[n] = nd;
          nearest[n] = nearest[c];
          q.push({nd, n});
        }
      }
  }
}

}  // namespace

std::vector<UnscannedPatch> unscannedPatches(const SkinSamples& skin, const std::vector<std::uint16_t>& passes,
                                             const GridAssets& assets) {
  if (passes.size() != skin.size()) throw std::invalid_argument("unscannedPatches: one pass count per sample expected");
  if (!(skin.geometry == assets.geometry)) throw std::invalid_argument("unscannedPatches: skin and assets differ");
  const GridGeometry& g = skin.geometry;
  // Strata: per cell an n_theta x n_axial lattice, numbered cell by cell.
  std::vector<std::uint32_t> first(g.cells() + 1, 0);
  for (std::size_t c = 0; c < g.cells(); ++c)
    first[c + 1] = first[c] + std::uint32_t(skin.lattice[c].n_theta) * skin.lattice[c].n_axial;
  const auto stratumOf = [&](std::size_t c, double theta, double axial) -> std::uint32_t {
    const SkinSamples::Lattice l = skin.lattice[c];
    const CellIndex ci = g.cell(c);
    double u = (theta - g.theta_min) / g.dtheta - ci.i;
    u -= std::floor(u / double(g.i_max)) * g.i_max;  // theta may be a turn away
    if (u >= g.i_max - 1) u -= g.i_max;
    const double v = (axial - g.z_min) / g.dz - ci.j;
    const int a = std::clamp(int(std::floor(u * l.n_theta)), 0, l.n_theta - 1);
    const int b = std::clamp(int(std::floor(v * l.n_axial)), 0, l.n_axial - 1);
    return first[c] + std::uint32_t(a * l.n_axial + b);
  };
  std::vector<std::uint8_t> open(first.back(), 0);
  std::vector<std::uint32_t> sample_stratum(skin.size());
  for (std::size_t c = 0; c < g.cells(); ++c)
    for (std::size_t n = skin.cell_begin[c]; n < skin.cell_begin[c + 1]; ++n) {
      sample_stratum[n] = stratumOf(c, skin.samples[n].theta, skin.samples[n].axial);
      if (passes[n] == 0) open[sample_stratum[n]] = 1;
    }
  UnionFind uf(open.size());
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t c = g.index(i, j);
      const SkinSamples::Lattice l = skin.lattice[c];
      for (int a = 0; a < l.n_theta; ++a)
        for (int b = 0; b < l.n_axial; ++b) {
          const std::uint32_t s = first[c] + std::uint32_t(a * l.n_axial + b);
          if (!open[s]) continue;
          // Forward half of the 8 neighbours (the rest join from the other side).
          for (const auto& [da, db] : {std::pair{1, -1}, {1, 0}, {1, 1}, {0, 1}}) {
            double u = (a + 0.5 + da) / l.n_theta, v = (b + 0.5 + db) / l.n_axial;
            int ni = i, nj = j;
            if (u >= 1) ++ni, u -= 1;
            if (v >= 1) ++nj, v -= 1;
            if (v < 0) --nj, v += 1;
            if (nj < 0 || nj >= g.j_max) continue;
            ni = g.wrapRow(ni);
            const std::size_t nc = g.index(ni, nj);
            const SkinSamples::Lattice nl = skin.lattice[nc];
            if (nl.n_theta == 0) continue;
            const int na = std::clamp(int(std::floor(u * nl.n_theta)), 0, nl.n_theta - 1);
            const int nb = std::clamp(int(std::floor(v * nl.n_axial)), 0, nl.n_axial - 1);
            const std::uint32_t t = first[nc] + std::uint32_t(na * nl.n_axial + nb);
            if (open[t]) uf.unite(s, t);
            // A stratum that is wider than its neighbour's touches several of them.
            if (da == 1 && db == 0 && nl.n_axial > l.n_axial) {
              const double v0 = double(b) / l.n_axial, v1 = double(b + 1) / l.n_axial;
              for (int k = int(std::floor(v0 * nl.n_axial)); k < nl.n_axial && k < std::ceil(v1 * nl.n_axial); ++k) {
                const std::uint32_t tk = first[nc] + std::uint32_t(na * nl.n_axial + k);
                if (open[tk]) uf.unite(s, tk);
              }
            }
            if (da == 0 && db == 1 && nl.n_theta > l.n_theta) {
              const double u0 = double(a) / l.n_theta, u1 = double(a + 1) / l.n_theta;
              for (int k = int(std::floor(u0 * nl.n_theta)); k < nl.n_theta && k < std::ceil(u1 * nl.n_theta); ++k) {
                const std::uint32_t tk = first[nc] + std::uint32_t(k * nl.n_axial + nb);
                if (open[tk]) uf.unite(s, tk);
              }
            }
          }
        }
    }

  std::vector<double> dist;
  std::vector<LabelId> nearest;
  obstacleField(assets, dist, nearest);
  struct Acc {
    double area = 0, c = 0, s = 0, z = 0, best = std::numeric_limits<double>::infinity();
    Eigen::Vector3d p{0, 0, 0};
    std::size_t n = 0;
    LabelId obstacle = label::kEmpty;
  };
  std::vector<std::int32_t> patch_of(open.size(), -1);
  std::vector<Acc> acc;
  for (std::size_t n = 0; n < skin.size(); ++n) {
    if (passes[n] != 0) continue;
    const std::uint32_t root = uf.find(sample_stratum[n]);
    if (patch_of[root] < 0) {
      patch_of[root] = std::int32_t(acc.size());
      acc.emplace_back();
    }
    Acc& a = acc[std::size_t(patch_of[root])];
    const SkinSample& sm = skin.samples[n];
    a.area += sm.area;
    a.c += sm.area * std::cos(double(sm.theta));
    a.s += sm.area * std::sin(double(sm.theta));
    a.z += sm.area * sm.axial;
    a.p += double(sm.area) * sm.position.cast<double>();
    ++a.n;
    const std::size_t cell = skin.cellOf(n);
    if (dist[cell] < a.best) {
      a.best = dist[cell];
      a.obstacle = nearest[cell];
    }
  }
  std::vector<UnscannedPatch> out;
  out.reserve(acc.size());
  for (const Acc& a : acc) {
    UnscannedPatch p;
    p.area_m2 = a.area;
    p.samples = a.n;
    const double w = a.area > 0 ? a.area : 1;
    double th = std::atan2(a.s, a.c);
    th = g.theta_min + std::fmod(std::fmod(th - g.theta_min, 2 * M_PI) + 2 * M_PI, 2 * M_PI);
    p.theta = th;
    p.axial = a.z / w;
    p.position = a.p / w;
    p.cell = {g.rowOf(th), std::clamp(g.colOf(p.axial), 0, g.j_max - 1)};
    p.nearest_obstacle = a.obstacle;
    p.obstacle_distance_m = std::isfinite(a.best) ? a.best : 0;
    out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const UnscannedPatch& x, const UnscannedPatch& y) {
    if (x.area_m2 != y.area_m2) return x.area_m2 > y.area_m2;
    if (x.theta != y.theta) return x.theta < y.theta;
    return x.axial < y.axial;
  });
  return out;
}

}  // namespace climbcover::skin
