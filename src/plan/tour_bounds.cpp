// The tour's lower bound (tourLowerBound, with the assignment relaxation)
// and the exact optimum for small problems (exactTour, the tests' oracle):
// tour.hpp. Apart from the solver in tour.cpp, which uses neither.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "climbcover/plan/tour.hpp"

namespace climbcover {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Minimum-cost perfect assignment of rows to columns of the N x N matrix
// `c` (row-major), by the Hungarian method with potentials (O(N^3)).
double minAssignment(const std::vector<double>& c, std::size_t n) {
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<std::size_t> row_of(n + 1, 0), way(n + 1, 0);  // column -> row (1-based, 0: none)
  for (std::size_t i = 1; i <= n; ++i) {
    row_of[0] = i;
    std::size_t j0 = 0;
    std::vector<double> minv(n + 1, kInf);
    std::vector<char> used(n + 1, 0);
    do {
      used[j0] = 1;
      const std::size_t i0 = row_of[j0];
      double delta = kInf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = c[(i0 - 1) * n + (j - 1)] - u[i0] - v[j];
        if (cur < minv[j]) minv[j] = cur, way[j] = j0;
        if (minv[j] < delta) delta = minv[j], j1 = j;
      }
      for (std::size_t j = 0; j <= n; ++j)
        if (used[j]) u[row_of[j]] += delta, v[j] -= delta;
        else minv[j] -= delta;
      j0 = j1;
    } while (row_of[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      row_of[j0] = row_of[j1];
      j0 = j1;
    } while (j0);
  }
  double total = 0;
  for (std::size_t j = 1; j <= n; ++j) total += c[(row_of[j] - 1) * n + (j - 1)];
  return total;
}

// The assignment relaxation: every cluster has exactly one successor and
// one predecessor, another cluster or a dummy that stands for the start
// (its edges into a cluster: the start edge, or nothing with a free start)
// and for the end (every cluster may be last, at no cost). Edge i -> j
// costs the cheapest exit of i to an entry of j plus the internal cost of
// the option that entry starts, so each cluster's internal cost is counted
// with its entry. A tour is one such assignment (a single cycle through
// the dummy), so the optimum bounds every tour; unlike the per-cluster
// minima below, two clusters cannot both count the same cheapest successor.
double assignmentBound(const TourProblem& p) {
  const std::size_t n = p.clusters.size(), N = n + 1;
  constexpr double kBig = 1e15;  // no edge (an unreachable pair): never chosen while another exists
  std::vector<double> c(N * N, kBig);
  const auto into = [&](std::size_t j, auto&& edge) {  // min over j's options of edge(entry) + internal
    double best = kInf;
    for (const TourOption& o : p.clusters[j]) best = std::min(best, edge(o.entry) + o.internal);
    return best;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      double best = kInf;
      for (const TourOption& oi : p.clusters[i])
        best = std::min(best, into(j, [&](int entry) { return p.edge(oi.exit, entry); }));
      if (std::isfinite(best)) c[i * N + j] = best;
    }
  for (std::size_t j = 0; j < n; ++j) {
    const double s = into(j, [&](int entry) { return p.startEdge(entry); });
    if (std::isfinite(s)) c[n * N + j] = s;
    c[j * N + n] = 0;  // any cluster may be the last
  }
  const double a = minAssignment(c, N);
  return a < kBig / 2 ? a : 0;
}

}  // namespace

double tourLowerBound(const TourProblem& p) {
  const std::size_t n = p.clusters.size(), m = p.portals;
  if (n == 0) return 0;
  std::vector<int> owner_entry(m, -1), owner_exit(m, -1);
  for (std::size_t c = 0; c < n; ++c)
    for (const TourOption& o : p.clusters[c]) {
      owner_entry[std::size_t(o.entry)] = int(c);
      owner_exit[std::size_t(o.exit)] = int(c);
    }
  // Cheapest way into each entry portal, and out of each exit portal, from
  // or to another cluster.
  std::vector<double> in(m, kInf), out(m, kInf);
  for (std::size_t a = 0; a < m; ++a) {
    if (owner_exit[a] < 0) continue;
    for (std::size_t b = 0; b < m; ++b) {
      if (owner_entry[b] < 0 || owner_entry[b] == owner_exit[a]) continue;
      const double x = p.cost[a * m + b];
      in[b] = std::min(in[b], x);
      out[a] = std::min(out[a], x);
    }
  }
  const bool fixed = !p.start_cost.empty();
  double min_start = kInf;
  if (fixed)
    for (std::size_t b = 0; b < m; ++b)
      if (owner_entry[b] >= 0) {
        in[b] = std::min(in[b], p.start_cost[b]);
        min_start = std::min(min_start, p.start_cost[b]);
      }
  double sum_in = 0, sum_out = 0, spare_in = 0, spare_out = 0;
  for (std::size_t c = 0; c < n; ++c) {
    double a_in = kInf, a_out = kInf, b = kInf;
    for (const TourOption& o : p.clusters[c]) {
      b = std::min(b, o.internal);
      a_in = std::min(a_in, o.internal + in[std::size_t(o.entry)]);
      a_out = std::min(a_out, o.internal + out[std::size_t(o.exit)]);
    }
    if (n == 1) a_in = fixed ? a_in : b, a_out = b;
    sum_in += a_in;
    sum_out += a_out;
    spare_in = std::max(spare_in, a_in - b);
    spare_out = std::max(spare_out, a_out - b);
  }
  // Free start: one cluster is entered from nowhere; always one is left to
  // nowhere (the last), and a fixed start adds its own edge.
  const double lb_in = fixed ? sum_in : sum_in - spare_in;
  const double lb_out = sum_out - spare_out + (fixed ? min_start : 0.0);
  return std::max(n == 1 ? lb_in : std::max(lb_in, lb_out), assignmentBound(p));
}

Tour exactTour(const TourProblem& p) {
  const std::size_t n = p.clusters.size();
  Tour out;
  if (n == 0) return out;
  if (n > 16) throw std::invalid_argument("exactTour: more than 16 clusters");
  const std::size_t full = (std::size_t(1) << n) - 1, states = n * 4;
  std::vector<double> dp((full + 1) * states, kInf);
  std::vector<std::int16_t> from((full + 1) * states, -1);
  for (std::size_t c = 0; c < n; ++c)
    for (int o = 0; o < 4; ++o) {
      const TourOption& v = p.clusters[c][std::size_t(o)];
      dp[(std::size_t(1) << c) * states + c * 4 + std::size_t(o)] = p.startEdge(v.entry) + v.internal;
    }
  for (std::size_t mask = 1; mask <= full; ++mask)
    for (std::size_t s = 0; s < states; ++s) {
      const double here = dp[mask * states + s];
      if (here == kInf) continue;
      const std::size_t c = s / 4;
      const TourOption& u = p.clusters[c][s % 4];
      for (std::size_t d = 0; d < n; ++d) {
        if (mask & (std::size_t(1) << d)) continue;
        const std::size_t next = mask | (std::size_t(1) << d);
        for (int o = 0; o < 4; ++o) {
          const TourOption& v = p.clusters[d][std::size_t(o)];
          const double x = here + p.edge(u.exit, v.entry) + v.internal;
          double& slot = dp[next * states + d * 4 + std::size_t(o)];
          if (x < slot) {
            slot = x;
            from[next * states + d * 4 + std::size_t(o)] = std::int16_t(s);
          }
        }
      }
    }
  std::size_t s = 0;
  for (std::size_t k = 1; k < states; ++k)
    if (dp[full * states + k] < dp[full * states + s]) s = k;
  std::size_t mask = full;
  std::vector<int> order, option;
  for (;;) {
    order.push_back(int(s / 4));
    option.push_back(int(s % 4));
    const std::int16_t f = from[mask * states + s];
    mask &= ~(std::size_t(1) << (s / 4));
    if (f < 0) break;
    s = std::size_t(f);
  }
  std::reverse(order.begin(), order.end());
  std::reverse(option.begin(), option.end());
  out.order = order;
  out.option = option;
  out.cost = tourCost(p, out);
  return out;
}

}  // namespace climbcover
