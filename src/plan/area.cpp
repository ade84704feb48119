#include "climbcover/plan/area.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

#include "climbcover/plan/traversability.hpp"

namespace climbcover {
namespace {

std::uint64_t pairKey(int n_ol, int n_or) {
  return (std::uint64_t(std::uint32_t(n_ol)) << 32) | std::uint64_t(std::uint32_t(n_or));
}

long long squaredDistance(CellIndex a, CellIndex b) {
  const long long di = a.i - b.i, dj = a.j - b.j;
  return di * di + dj * dj;
}

// The areas of one obstacle pair that may still grow, in ascending cpt.
struct PairAreas {
  int next_cpt = 0;
  std::vector<int> open;
};

}  // namespace

std::vector<int> AreaDecomposition::order() const {
  std::vector<int> out;
  out.reserve(area_of.size());
  for (const Area& a : areas) out.insert(out.end(), a.segments.begin(), a.segments.end());
  return out;
}

std::pair<int, int> obstaclePair(const InspectionSegment& s, const Traversability& t) {
  const int n_ol = s.i_first > 0 ? t.obstacleAt(s.i_first - 1, s.j) : -1;
  const int n_or = s.i_last < t.geometry.i_max - 1 ? t.obstacleAt(s.i_last + 1, s.j) : -1;
  return {n_ol, n_or};
}

AreaDecomposition decomposeAreas(const std::vector<InspectionSegment>& segments, const Traversability& t) {
  std::vector<int> previous(std::size_t(std::max(0, t.geometry.j_max)));
  for (std::size_t j = 0; j < previous.size(); ++j) previous[j] = int(j) - t.delta_j;
  return decomposeAreas(segments, t, previous);
}

AreaDecomposition decomposeAreas(const std::vector<InspectionSegment>& segments, const Traversability& t,
                                 const std::vector<int>& previous) {
  AreaDecomposition d;
  d.area_of.assign(segments.size(), -1);
  d.reversed.assign(segments.size(), 0);
  std::unordered_map<std::uint64_t, PairAreas> pairs;
  pairs.reserve(segments.size() / 4 + 16);

  for (std::size_t k = 0; k < segments.size(); ++k) {
    const InspectionSegment& s = segments[k];
    if (k > 0 && s.j < segments[k - 1].j)
      throw std::invalid_argument("decomposeAreas: segments must come in ascending j");
    const auto [n_ol, n_or] = obstaclePair(s, t);
    PairAreas& p = pairs[pairKey(n_ol, n_or)];

    // Drop the areas that fell more than delta_j behind: they are closed.
    const int before = previous[std::size_t(s.j)];
    std::size_t kept = 0;
    for (int m : p.open)
      if (d.areas[std::size_t(m)].last_j >= before) p.open[kept++] = m;
    p.open.resize(kept);

    int m = -1;
    for (int candidate : p.open) {
      if (d.areas[std::size_t(candidate)].last_j == before) {
        m = candidate;
        break;
      }
    }
    if (m < 0) {
      m = int(d.areas.size());
      Area a;
      a.id = {n_ol, n_or, p.next_cpt++};
      d.areas.push_back(std::move(a));
      p.open.push_back(m);  // highest cpt so far: `open` stays in cpt order
    }
    Area& area = d.areas[std::size_t(m)];
    if (!area.segments.empty()) {
      const int last = area.segments.back();
      const InspectionSegment& prev = segments[std::size_t(last)];
      const CellIndex q_last = d.reversed[std::size_t(last)] ? CellIndex{prev.i_first, prev.j}
                                                             : CellIndex{prev.i_last, prev.j};
      const CellIndex q_b{s.i_first, s.j}, q_e{s.i_last, s.j};
      d.reversed[k] = squaredDistance(q_last, q_e) < squaredDistance(q_last, q_b) ? 1 : 0;
    }
    area.segments.push_back(int(k));
    area.last_j = s.j;
    d.area_of[k] = m;
  }
  return d;
}

}  // namespace climbcover
