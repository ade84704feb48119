#include "climbcover/plan/tour.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace climbcover {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Visit {
  int c, o;
};

class Search {
 public:
  Search(const TourProblem& p, const TourSettings& s, TourReport& r) : p_(p), settings_(s), report_(r) {
    rev_.resize(p.clusters.size());
    for (std::size_t c = 0; c < p.clusters.size(); ++c)
      for (int o = 0; o < 4; ++o) rev_[c][std::size_t(o)] = p.reversedOption(c, o);
    // The matrix with a row for the start (its edges) and a column for the
    // end (0): every link one load, the tour's two ends included.
    const std::size_t n = p.portals, w = n + 1;
    ext_.assign(w * w, 0.0);
    for (std::size_t a = 0; a < n; ++a) std::copy_n(&p.cost[a * n], n, &ext_[a * w]);
    for (std::size_t b = 0; b < n; ++b) ext_[n * w + b] = p.startEdge(int(b));
  }

  int entry(const Visit& v) const { return p_.clusters[std::size_t(v.c)][std::size_t(v.o)].entry; }
  int exit(const Visit& v) const { return p_.clusters[std::size_t(v.c)][std::size_t(v.o)].exit; }
  double internal(const Visit& v) const { return p_.clusters[std::size_t(v.c)][std::size_t(v.o)].internal; }
  int rev(const Visit& v) const { return rev_[std::size_t(v.c)][std::size_t(v.o)]; }
  // Cost of going from a (nullptr: the start) into b (nullptr: the end).
  double link(const Visit* a, const Visit* b) const {
    if (!b) return 0.0;
    if (!a) return p_.startEdge(entry(*b));
    return p_.edge(exit(*a), entry(*b));
  }
  double cost(const std::vector<Visit>& t) const {
    double sum = 0;
    for (std::size_t k = 0; k < t.size(); ++k) sum += link(k ? &t[k - 1] : nullptr, &t[k]) + internal(t[k]);
    return sum;
  }
  bool spent() const { return report_.iterations >= settings_.max_iterations; }

  // b reversed, each cluster run backwards; false when one cannot be.
  bool runBackwards(std::vector<Visit>& b) const {
    std::reverse(b.begin(), b.end());
    for (Visit& v : b) {
      v.o = rev(v);
      if (v.o < 0) return false;
    }
    return true;
  }

  // The options of a fixed order, optimally (Viterbi over 4 per cluster).
  void chooseOptions(std::vector<Visit>& t) const {
    const std::size_t n = t.size();
    if (n == 0) return;
    std::vector<std::array<double, 4>> best(n);
    std::vector<std::array<int, 4>> from(n);
    for (int o = 0; o < 4; ++o) {
      const Visit v{t[0].c, o};
      best[0][std::size_t(o)] = link(nullptr, &v) + internal(v);
    }
    for (std::size_t k = 1; k < n; ++k)
      for (int o = 0; o < 4; ++o) {
        const Visit v{t[k].c, o};
        double b = kInf;
        int arg = 0;
        for (int q = 0; q < 4; ++q) {
          const Visit u{t[k - 1].c, q};
          const double x = best[k - 1][std::size_t(q)] + link(&u, &v);
          if (x < b) b = x, arg = q;
        }
        best[k][std::size_t(o)] = b + internal(v);
        from[k][std::size_t(o)] = arg;
      }
    int o = int(std::min_element(best[n - 1].begin(), best[n - 1].end()) - best[n - 1].begin());
    for (std::size_t k = n; k-- > 0;) {
      t[k].o = o;
      o = from[k][std::size_t(o)];
    }
  }

  // 2-opt: t[i..j] reversed, each cluster run backwards. First improvement.
  // Prefix sums of the links and internal costs, forwards and with every
  // cluster reversed, make each candidate O(1) (a direct sum was O(j - i),
  // most of the solver's time on 30 clusters); rebuilt after each move.
  bool twoOpt(std::vector<Visit>& t) {
    const std::size_t n = t.size();
    bool improved = false;
    prefixes(t);
    for (std::size_t i = 0; i + 1 < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        if (spent()) return improved;
        ++report_.iterations;
        if (bad_[j + 1] != bad_[i]) continue;  // a cluster in the stretch cannot run backwards
        // link(before, x) and link(y, after) from the portal arrays.
        const double* from_before = i ? p_.cost.data() + std::size_t(exit_[i - 1]) * p_.portals : nullptr;
        const auto in = [&](int e) { return from_before ? from_before[e] : p_.startEdge(e); };
        const auto out = [&](int x) { return j + 1 < n ? p_.edge(x, entry_[j + 1]) : 0.0; };
        const double old_cost = in(entry_[i]) + out(exit_[j]) + (fwd_link_[j] - fwd_link_[i]) +
                                (fwd_internal_[j + 1] - fwd_internal_[i]);
        const double new_cost = in(back_entry_[j]) + out(back_exit_[i]) + (back_link_[j] - back_link_[i]) +
                                (back_internal_[j + 1] - back_internal_[i]);
        if (new_cost < old_cost - 1e-9 * (1.0 + std::fabs(old_cost))) {
          std::reverse(t.begin() + std::ptrdiff_t(i), t.begin() + std::ptrdiff_t(j) + 1);
          for (std::size_t k = i; k <= j; ++k) t[k].o = rev(t[k]);
          improved = true;  // and scan on from here: restarting at i = 0 costs O(n^2) per move
          prefixes(t);
        }
      }
    return improved;
  }

  // fwd_link_[k]: links t[0] -> ... -> t[k]; back_link_[k]: the same stretch
  // run backwards (t[x+1] reversed -> t[x] reversed); *_internal_[k]: the
  // internal costs of t[0..k); bad_[k]: clusters of t[0..k) with no reverse.
  void prefixes(const std::vector<Visit>& t) {
    const std::size_t n = t.size();
    back_.resize(n);
    fwd_link_.assign(n + 1, 0.0);
    back_link_.assign(n + 1, 0.0);
    fwd_internal_.assign(n + 1, 0.0);
    back_internal_.assign(n + 1, 0.0);
    bad_.assign(n + 1, 0);
    entry_.resize(n);
    exit_.resize(n);
    back_entry_.resize(n);
    back_exit_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      back_[k] = {t[k].c, rev(t[k])};
      const bool ok = back_[k].o >= 0;
      if (!ok) back_[k].o = t[k].o;
      entry_[k] = entry(t[k]), exit_[k] = exit(t[k]);
      back_entry_[k] = entry(back_[k]), back_exit_[k] = exit(back_[k]);
      bad_[k + 1] = bad_[k] + (ok ? 0 : 1);
      fwd_internal_[k + 1] = fwd_internal_[k] + internal(t[k]);
      back_internal_[k + 1] = back_internal_[k] + internal(back_[k]);
    }
    for (std::size_t k = 1; k < n; ++k) {
      fwd_link_[k] = fwd_link_[k - 1] + link(&t[k - 1], &t[k]);
      back_link_[k] = back_link_[k - 1] + link(&back_[k], &back_[k - 1]);
    }
  }

  // Or-opt: t[i..i+len) moved to another place, forwards or backwards.
  // After a move the scan goes on with the next block.
  bool orOpt(std::vector<Visit>& t) {
    const std::size_t n = t.size();
    bool improved = false;
    for (std::size_t len = 1; len <= 3 && len < n; ++len)
      for (std::size_t i = 0; i + len <= n && !spent(); ++i) improved = moveBlock(t, len, i) || improved;
    return improved;
  }

  // Each candidate is priced from arrays of portals built once per block
  // (the rest's exits and entries, and its links, the one across the gap
  // being the `removed` link's replacement): a few loads instead of four
  // link() calls through the clusters (most of the solver's time at 100 000
  // candidates). Same sums in the same order, so the same moves.
  bool moveBlock(std::vector<Visit>& t, std::size_t len, std::size_t i) {
    const std::size_t n = t.size();
    const Visit* before = i ? &t[i - 1] : nullptr;
    const Visit* after = i + len < n ? &t[i + len] : nullptr;
    double removed = link(before, &t[i]) + link(&t[i + len - 1], after) - link(before, after);
    const std::size_t m = n - len;
    // rest = t without the block (m >= 1: orOpt moves blocks shorter than
    // the tour). Inserting it between rest[q-1] and rest[q], q = 0 .. m,
    // adds ext_[row_[q] + entry] + ext_[exit + col_[q]] and drops
    // rest_link_[q], with row_[q] the row of rest[q-1]'s exit (the start's
    // for q = 0) and col_[q] rest[q]'s entry (the end's for q = m).
    const std::size_t w = p_.portals + 1, end = p_.portals;
    row_.resize(m + 1);
    col_.resize(m + 1);
    rest_link_.resize(m + 1);
    row_[0] = end * w;
    for (std::size_t x = 0; x < m; ++x) {
      const Visit& v = t[x < i ? x : x + len];
      row_[x + 1] = std::size_t(exit(v)) * w;
      col_[x] = std::size_t(entry(v));
    }
    col_[m] = end;
    for (std::size_t q = 0; q <= m; ++q) rest_link_[q] = ext_[row_[q] + col_[q]];
    const double threshold = -1e-9 * (1.0 + std::fabs(removed));
    std::size_t iterations = report_.iterations;  // written back on every way out
    const std::size_t cap = settings_.max_iterations;
    // A single cluster is tried with each of its 4 options (a node move and
    // a direction flip at once); a longer block forwards and backwards.
    const int variants = len == 1 ? 4 : 2;
    for (int dir = 0; dir < variants; ++dir) {
      std::vector<Visit>& b = scratch_;
      b.assign(t.begin() + std::ptrdiff_t(i), t.begin() + std::ptrdiff_t(i + len));
      double inside_old = 0, inside_new = 0;
      for (std::size_t k = 0; k + 1 < b.size(); ++k) inside_old += link(&b[k], &b[k + 1]);
      for (const Visit& v : b) inside_old += internal(v);
      if (len == 1) {
        b[0].o = dir;
      } else if (dir == 1) {
        if (!runBackwards(b)) continue;
      }
      for (std::size_t k = 0; k + 1 < b.size(); ++k) inside_new += link(&b[k], &b[k + 1]);
      for (const Visit& v : b) inside_new += internal(v);
      const double* into_b = ext_.data() + entry(b.front());            // [row_[q]]
      const double* out_of_b = ext_.data() + std::size_t(exit(b.back())) * w;  // [col_[q]]
      // The candidates, q = 0 .. m in order but `skip` (back where it
      // was); the first that gains is taken. The budget allows `avail`
      // more: those below `stop`.
      const std::size_t skip = (len == 1 ? dir == t[i].o : dir == 0) ? i : m + 1;
      const std::size_t count = skip <= m ? m : m + 1, avail = cap > iterations ? cap - iterations : 0;
      const std::size_t stop = avail >= count ? m + 1 : avail + (skip < avail ? 1 : 0);
      // First q in [lo, hi) whose insertion gains, else hi.
      const auto first = [&](std::size_t lo, std::size_t hi) {
        for (std::size_t q = lo; q < hi; ++q) {
          const double added = into_b[row_[q]] + out_of_b[col_[q]] - rest_link_[q];
          const double delta = added - removed + inside_new - inside_old;
          if (delta < threshold) return q;
        }
        return hi;
      };
      const std::size_t cut = std::min(skip, stop);
      std::size_t q = first(0, cut);
      if (q == cut && skip + 1 < stop) q = first(skip + 1, stop);
      const bool found = q < stop && q != skip;
      const std::size_t evaluated = (found ? q + 1 : stop) - (skip < (found ? q : stop) ? 1 : 0);
      iterations += evaluated;
      if (found) {
        report_.iterations = iterations;
        const auto rest = [&](std::size_t x) -> const Visit& { return t[x < i ? x : x + len]; };
        std::vector<Visit> next;
        next.reserve(n);
        for (std::size_t x = 0; x < m; ++x) {
          if (x == q) next.insert(next.end(), b.begin(), b.end());
          next.push_back(rest(x));
        }
        if (q == m) next.insert(next.end(), b.begin(), b.end());
        t.swap(next);
        return true;
      }
      if (avail < count) {  // spent within this variant
        report_.iterations = iterations;
        return false;
      }
    }
    report_.iterations = iterations;
    return false;
  }

  // Iterated local search: from the best tour, a deterministic random
  // double bridge (three cuts, the middle stretches swapped), then local
  // search; kept when cheaper. Escapes the local optima of 2-opt and Or-opt.
  void kick(std::vector<Visit>& best) {
    const std::size_t n = best.size();
    if (n < 4) return;
    std::mt19937 rng(12345);
    double best_cost = cost(best);
    for (std::size_t k = 0; k < settings_.kicks && !spent(); ++k) {
      std::size_t cut[3];
      for (std::size_t& c : cut) c = 1 + rng() % (n - 1);
      std::sort(cut, cut + 3);
      if (cut[0] == cut[1] || cut[1] == cut[2]) continue;
      std::vector<Visit> t;
      t.reserve(n);
      t.insert(t.end(), best.begin(), best.begin() + std::ptrdiff_t(cut[0]));
      t.insert(t.end(), best.begin() + std::ptrdiff_t(cut[1]), best.begin() + std::ptrdiff_t(cut[2]));
      t.insert(t.end(), best.begin() + std::ptrdiff_t(cut[0]), best.begin() + std::ptrdiff_t(cut[1]));
      t.insert(t.end(), best.begin() + std::ptrdiff_t(cut[2]), best.end());
      improve(t);
      const double c = cost(t);
      if (c < best_cost - 1e-9 * (1.0 + std::fabs(best_cost))) best_cost = c, best = t;
    }
  }

  void improve(std::vector<Visit>& t) {
    double current = kInf;
    for (;;) {
      chooseOptions(t);
      const double c = cost(t);
      // Rounding can make a move look like a gain that the exact sum does
      // not confirm: stop rather than cycle.
      if (!(c < current - 1e-12 * (1.0 + std::fabs(c)))) break;
      current = c;
      bool moved = false;
      while (!spent() && orOpt(t)) moved = true;
      while (!spent() && twoOpt(t)) moved = true;
      if (!moved) break;
    }
    if (spent()) report_.converged = false;
  }

  std::vector<Visit> nearestNeighbour(int first) const {
    const std::size_t n = p_.clusters.size();
    std::vector<std::uint8_t> used(n, 0);
    std::vector<Visit> t;
    Visit v{first, 0};
    double b = kInf;
    for (int o = 0; o < 4; ++o) {
      const Visit u{first, o};
      const double x = link(nullptr, &u) + internal(u);
      if (x < b) b = x, v = u;
    }
    t.push_back(v);
    used[std::size_t(first)] = 1;
    while (t.size() < n) {
      Visit best{-1, 0};
      b = kInf;
      for (std::size_t c = 0; c < n; ++c) {
        if (used[c]) continue;
        for (int o = 0; o < 4; ++o) {
          const Visit u{int(c), o};
          const double x = link(&t.back(), &u) + internal(u);
          if (x < b || best.c < 0) b = x, best = u;
        }
      }
      used[std::size_t(best.c)] = 1;
      t.push_back(best);
    }
    return t;
  }

 private:
  const TourProblem& p_;
  const TourSettings& settings_;
  TourReport& report_;
  std::vector<std::array<int, 4>> rev_;
  std::vector<Visit> scratch_, back_;
  std::vector<int> entry_, exit_, back_entry_, back_exit_;  // twoOpt: portals of t[k] and back_[k]
  std::vector<double> ext_;  // (portals + 1)^2: cost, a start row, an end column
  std::vector<std::size_t> row_, col_;  // moveBlock: per insertion place in the tour without the block
  std::vector<double> rest_link_;
  std::vector<double> fwd_link_, back_link_, fwd_internal_, back_internal_;
  std::vector<std::uint32_t> bad_;
};

}  // namespace

int TourProblem::reversedOption(std::size_t c, int o) const {
  const TourOption& x = clusters[c][std::size_t(o)];
  for (int r = 0; r < 4; ++r) {
    const TourOption& y = clusters[c][std::size_t(r)];
    if (y.entry == x.exit && y.exit == x.entry) return r;
  }
  return -1;
}

double tourCost(const TourProblem& p, const Tour& t) {
  double sum = 0;
  for (std::size_t k = 0; k < t.order.size(); ++k) {
    const TourOption& v = p.clusters[std::size_t(t.order[k])][std::size_t(t.option[k])];
    if (k == 0) {
      sum += p.startEdge(v.entry);
    } else {
      const TourOption& u = p.clusters[std::size_t(t.order[k - 1])][std::size_t(t.option[k - 1])];
      sum += p.edge(u.exit, v.entry);
    }
    sum += v.internal;
  }
  return sum;
}

Tour solveTour(const TourProblem& p, const std::vector<int>& seed, const TourSettings& settings, TourReport* report) {
  TourReport local;
  TourReport& r = report ? *report : local;
  r = {};
  const std::size_t n = p.clusters.size();
  Tour out;
  if (n == 0) return out;
  if (p.cost.size() != p.portals * p.portals || (!p.start_cost.empty() && p.start_cost.size() != p.portals))
    throw std::invalid_argument("solveTour: the cost matrix does not match the portals");
  Search s(p, settings, r);
  std::vector<std::vector<Visit>> starts;
  if (seed.size() == n) {
    std::vector<Visit> t;
    for (int c : seed) t.push_back({c, 0});
    starts.push_back(std::move(t));
  }
  // Small problems (up to 16 clusters) start from every cluster: cheap, and
  // it is where a handful of constructions most often share one local optimum.
  std::size_t nn = starts.empty() ? std::max<std::size_t>(1, settings.restarts) : settings.restarts;
  if (n <= 16 && settings.restarts > 0) nn = n;
  nn = std::min(n, nn);
  for (std::size_t k = 0; k < nn; ++k) starts.push_back(s.nearestNeighbour(int(k * n / nn)));
  std::vector<Visit> best;
  double best_cost = kInf;
  for (std::vector<Visit>& t : starts) {
    s.improve(t);
    const double c = s.cost(t);
    if (c < best_cost) best_cost = c, best = t;
  }
  s.kick(best);
  for (const Visit& v : best) {
    out.order.push_back(v.c);
    out.option.push_back(v.o);
  }
  out.cost = tourCost(p, out);
  return out;
}

}  // namespace climbcover
