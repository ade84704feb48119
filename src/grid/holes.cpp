#include "climbcover/grid/holes.hpp"

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace climbcover {
namespace {

struct Fill {
  bool ok = false;
  float rho = 0;
  LabelId label = label::kEmpty;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
};

class HoleFiller {
 public:
  HoleFiller(const GridAssets& grid, int max_gap) : a_(grid), g_(grid.geometry), max_gap_(max_gap) {}

  Fill compute(std::size_t c) const {
    const CellIndex ij = g_.cell(c);
    std::size_t ends[4];
    int n_ends = 0;
    double rho = 0, weight = 0;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    // Along theta (di) and along the axis (dj).
    for (int axis = 0; axis < 2; ++axis) {
      const int di = axis == 0 ? 1 : 0, dj = axis == 0 ? 0 : 1;
      int d_fwd = 0, d_back = 0;
      std::size_t fwd = 0, back = 0;
      if (!nearest(ij, di, dj, d_fwd, fwd) || !nearest(ij, -di, -dj, d_back, back)) continue;
      const int run = d_fwd + d_back - 1;  // surface-less cells between the two ends
      if (run > max_gap_) continue;
      const double span = d_fwd + d_back, w = 1.0 / run;
      // Linear interpolation: the nearer end weighs more.
      const double wf = d_back / span, wb = d_fwd / span;
      rho += w * (wf * a_.radius[fwd] + wb * a_.radius[back]);
      normal += w * (wf * normalOf(fwd) + wb * normalOf(back));
      weight += w;
      ends[n_ends++] = fwd;
      ends[n_ends++] = back;
    }
    Fill f;
    if (weight == 0) return f;
    f.ok = true;
    f.rho = float(rho / weight);
    if (normal.norm() > 1e-12) f.normal = normal.normalized().cast<float>();
    f.label = a_.label[c] != label::kEmpty ? a_.label[c] : vote(ij, ends, n_ends);
    return f;
  }

 private:
  bool hasSurface(std::size_t c) const { return std::isfinite(a_.radius[c]); }
  Eigen::Vector3d normalOf(std::size_t c) const {
    return {a_.normal[3 * c], a_.normal[3 * c + 1], a_.normal[3 * c + 2]};
  }

  // Nearest cell with a surface from ij in direction (di, dj), at most
  // max_gap + 1 steps away (a longer reach cannot close a short enough run).
  bool nearest(CellIndex ij, int di, int dj, int& dist, std::size_t& cell) const {
    for (int d = 1; d <= max_gap_ + 1; ++d) {
      const int j = ij.j + dj * d;
      if (j < 0 || j >= g_.j_max) return false;
      if (di != 0 && d >= g_.i_max) return false;
      const std::size_t c = g_.index(g_.wrapRow(ij.i + di * d), j);
      if (hasSurface(c)) {
        dist = d;
        cell = c;
        return true;
      }
    }
    return false;
  }

  LabelId vote(CellIndex ij, const std::size_t* ends, int n_ends) const {
    std::size_t voters[12];
    int n = 0;
    for (int k = 0; k < n_ends; ++k) voters[n++] = ends[k];
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        const int j = ij.j + dj;
        if ((di == 0 && dj == 0) || j < 0 || j >= g_.j_max) continue;
        if (di != 0 && g_.i_max < 2) continue;
        const std::size_t c = g_.index(g_.wrapRow(ij.i + di), j);
        bool is_end = false;  // an adjacent run end votes once, not twice
        for (int k = 0; k < n_ends; ++k) is_end = is_end || ends[k] == c;
        if (hasSurface(c) && !is_end) voters[n++] = c;
      }
    LabelId best = label::kEmpty;
    int best_votes = 0;
    bool best_obstacle = false;
    for (int k = 0; k < n; ++k) {
      const LabelId l = a_.label[voters[k]];
      int votes = 0;
      for (int m = 0; m < n; ++m) votes += a_.label[voters[m]] == l;
      const bool obstacle = !a_.labels.traversable(l);
      const bool better = best == label::kEmpty || votes > best_votes ||
                          (votes == best_votes && (obstacle != best_obstacle ? obstacle : l < best));
      if (better) {
        best = l;
        best_votes = votes;
        best_obstacle = obstacle;
      }
    }
    return best;
  }

  const GridAssets& a_;
  const GridGeometry& g_;
  int max_gap_;
};

}  // namespace

HoleReport fillHoles(GridAssets& grid, const HoleSettings& settings) {
  if (settings.max_gap < 1) throw std::invalid_argument("fillHoles: max_gap must be >= 1");
  std::vector<std::size_t> missing;
  for (std::size_t c = 0; c < grid.radius.size(); ++c)
    if (!std::isfinite(grid.radius[c])) missing.push_back(c);

  // Compute every fill from the unmodified grid, then apply.
  std::vector<Fill> fills(missing.size());
  {
    const HoleFiller filler(grid, settings.max_gap);
    const std::ptrdiff_t n = std::ptrdiff_t(missing.size());
#pragma omp parallel for schedule(dynamic, 1024)
    for (std::ptrdiff_t k = 0; k < n; ++k) fills[std::size_t(k)] = filler.compute(missing[std::size_t(k)]);
  }

  HoleReport rep;
  for (std::size_t k = 0; k < missing.size(); ++k) {
    const std::size_t c = missing[k];
    const Fill& f = fills[k];
    const bool was_empty = grid.label[c] == label::kEmpty;
    if (f.ok) {
      grid.label[c] = f.label;
      grid.radius[c] = f.rho;
      grid.normal[3 * c + 0] = f.normal.x();
      grid.normal[3 * c + 1] = f.normal.y();
      grid.normal[3 * c + 2] = f.normal.z();
      ++(was_empty ? rep.holes_filled : rep.radius_filled);
    } else {
      ++(was_empty ? rep.holes_left_empty : rep.labelled_without_radius);
    }
  }
  return rep;
}

}  // namespace climbcover
