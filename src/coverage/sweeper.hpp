// The sensor line's sweep between two poses (sweep.hpp's model), for
// countPasses in sweep.cpp, which cuts the path into parts and runs one
// Sweeper per thread. Internal to the coverage library.
#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <vector>

#include "climbcover/coverage/sweep.hpp"
#include "turn_fan.hpp"

namespace climbcover::skin::detail {

constexpr double kTwoPi = 2 * M_PI;

inline double wrapPi(double a) { return a - kTwoPi * std::floor((a + M_PI) / kTwoPi); }

inline Eigen::Vector3d unitOr(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback) {
  const double n = v.norm();
  return n > 1e-12 && std::isfinite(n) ? Eigen::Vector3d(v / n) : fallback;
}

// Tangent direction of travel at a pose: the heading with its normal part
// removed (the +x of the frame when the heading is along the normal).
inline Eigen::Vector3d tangent(const SensorPose& p) {
  const Eigen::Vector3d n = unitOr(p.normal, Eigen::Vector3d::UnitZ());
  Eigen::Vector3d t = p.heading - p.heading.dot(n) * n;
  if (t.norm() < 1e-9) t = Eigen::Vector3d::UnitX() - n.x() * n;
  if (t.norm() < 1e-9) t = Eigen::Vector3d::UnitY() - n.y() * n;
  return t.normalized();
}

// The samples' (theta, z) apart from the rest of SkinSample, for the inside
// tests' locality; built once and shared by every thread's Sweeper (a copy
// each was a megabyte of fresh pages per thread).
struct SampleCoords {
  explicit SampleCoords(const SkinSamples& skin) : th(skin.size()), ax(skin.size()) {
    for (std::size_t n = 0; n < skin.size(); ++n) {
      th[n] = skin.samples[n].theta;
      ax[n] = skin.samples[n].axial;
    }
  }
  std::vector<float> th, ax;
};

class Sweeper {
 public:
  // `coords` null: a dry sweeper, which keeps only the travel, the sweep
  // count and the scanning distance (the state a later part starts from)
  // and tests no sample.
  Sweeper(const SkinSamples& skin, const SweepSettings& st, const SampleCoords* coords)
      : skin_(skin), st_(st), g_(skin.geometry), dry_(coords == nullptr) {
    half_ = st.sensor_width / 2;
    k_ = std::max(1, st.points_per_half);
    gap_ = st.pass_gap > 0 ? st.pass_gap : half_;
    if (dry_) return;
    th_ = coords->th.data();
    ax_ = coords->ax.data();
    result_.passes.assign(skin.size(), 0);
    last_sweep_.assign(skin.size(), -1);
    last_travel_.assign(skin.size(), 0);
  }

  // The footprint at a pose: 2K+1 points in (theta, z), theta unwrapped to
  // lie within pi of `theta_ref`.
  void footprint(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const Eigen::Vector3d& t, double theta_ref,
                 std::vector<Eigen::Vector2d>& out) const {
    const Eigen::Vector3d y = n.cross(t).normalized();
    out.resize(std::size_t(2 * k_ + 1));
    for (int m = -k_; m <= k_; ++m) {
      Eigen::Vector3d q = p + (double(m) / k_) * half_ * y;
      if (st_.projector) q = st_.projector->project(q);
      // toCylindrical without its rho (a hypot per point; the same theta and
      // axial, bit for bit).
      const Eigen::Vector3d d = q - skin_.frame.origin();
      const double theta = std::atan2(skin_.frame.ey().dot(d), skin_.frame.ex().dot(d));
      out[std::size_t(m + k_)] = {theta_ref + wrapPi(theta - theta_ref), skin_.frame.ez().dot(d)};
    }
  }

  void motion(const SensorPose& a, const SensorPose& b, bool scan) {
    const Eigen::Vector3d na = unitOr(a.normal, Eigen::Vector3d::UnitZ()), nb = unitOr(b.normal, na);
    const Eigen::Vector3d ta = tangent(a), tb = tangent(b);
    // The turn about the normal from ta to tb (b's tangent carried to a's plane).
    const Eigen::Vector3d tb_in_a = unitOr(tb - tb.dot(na) * na, ta);
    const double phi = std::atan2(ta.cross(tb_in_a).dot(na), ta.dot(tb_in_a));
    const int steps = std::max(1, int(std::ceil(std::abs(phi) / st_.max_turn_rad)));
    const double dist = (b.position - a.position).norm();
    if (!scan) {
      travel_ += dist + std::abs(phi) * half_;
      in_sweep_ = false;
      return;
    }
    // Standing still (a run of one waypoint driven straight through: no
    // turn but the normals' rounding, ~1e-9 rad): nothing moves, so no
    // sweep starts, as on the track, where the robot drives through.
    if (dist == 0 && std::abs(phi) < 1e-6) return;
    if (!in_sweep_) {
      ++sweep_;
      in_sweep_ = true;
    }
    // Travel per step: centre distance plus the line ends' turning. One
    // expression for both kinds of sweeper, so that a dry one sums the same
    // doubles in the same order as the one it stands for.
    const double step_travel = dist / steps + std::abs(phi) / steps * half_;
    if (dry_) {
      for (int k = 1; k <= steps; ++k) travel_ += step_travel;
      result_.scanning_travel_m += dist;
      return;
    }
    const double theta_ref = skin_.frame.toCylindrical(a.position).theta;
    if (dist == 0 && steps >= 2 && st_.fan_turns && turnInPlace(a.position, na, nb, ta, phi, steps, step_travel, theta_ref))
      return;
    footprint(a.position, na, ta, theta_ref, prev_);
    for (int k = 1; k <= steps; ++k) {
      const double f = double(k) / steps;
      const Eigen::Vector3d p = a.position + f * (b.position - a.position);
      const Eigen::Vector3d n = unitOr((1 - f) * na + f * nb, na);
      const Eigen::Vector3d t0 = Eigen::AngleAxisd(f * phi, na) * ta;
      const Eigen::Vector3d t = unitOr(t0 - t0.dot(n) * n, ta);
      footprint(p, n, t, theta_ref, next_);
      sweepBetween(travel_, travel_ + step_travel);
      travel_ += step_travel;
      std::swap(prev_, next_);
    }
    result_.scanning_travel_m += dist;
  }

  // Where a sweeper stands between motions: travel, sweep number, scanning
  // distance. A dry sweeper's state after the motions before a part is the
  // state one sweeper over the whole path would have there.
  struct State {
    double travel = 0, scanning = 0;
    int sweep = -1;
    bool in_sweep = false;
  };
  State state() const { return {travel_, result_.scanning_travel_m, sweep_, in_sweep_}; }
  // Continues from `s`. The samples' own state (last sweep and travel)
  // stays: a later part's sweeps have higher numbers, so a sample's first
  // hit there is a new pass, as it would be in one sweeper.
  void resumeAt(const State& s) {
    travel_ = s.travel;
    sweep_ = s.sweep;
    in_sweep_ = s.in_sweep;
    result_.scanning_travel_m = s.scanning;
  }

  SweepResult take() {
    result_.sweeps = std::size_t(sweep_ + 1);
    return std::move(result_);
  }

 private:
  // The two triangles of each quadrilateral between consecutive footprints.
  // A sample's state depends only on its own hits, and every hit of one step
  // has the same (t0, t1), a second hit in a step changing nothing: so what
  // counts is the set of samples some triangle of the step covers, in any
  // order. The two triangles of a quad are tested in one visit of the cells
  // they overlap, and only the strata of each cell that the triangles' box
  // can reach are visited (grid skins; their samples lie in their stratum):
  // the same hits as testing every sample of every cell of each triangle's
  // box (what this did until issue 15), at a third of the visits.
  void sweepBetween(double t0, double t1) {
    for (int m = 0; m < 2 * k_; ++m) {
      const std::size_t u = std::size_t(m), v = u + 1;
      Triangle tri[2] = {triangle(prev_[u], prev_[v], next_[v]), triangle(prev_[u], next_[v], next_[u])};
      quad(tri, t0, t1);
    }
  }

  // A turn in place as one fan (turn_fan.hpp): the footprints of every
  // step, their triangles indexed by direction from the centre, and each
  // sample of the turn's box tested once against the triangles its
  // direction selects. The same footprints, triangles and travel sums as
  // the steps would make. False (nothing done) when the footprints do not
  // share their centre bit for bit or the fan cannot be indexed.
  bool turnInPlace(const Eigen::Vector3d& p, const Eigen::Vector3d& na, const Eigen::Vector3d& nb,
                   const Eigen::Vector3d& ta, double phi, int steps, double step_travel, double theta_ref) {
    const std::size_t width = std::size_t(2 * k_ + 1);
    fan_points_.resize(width * std::size_t(steps + 1));
    footprint(p, na, ta, theta_ref, next_);
    std::copy(next_.begin(), next_.end(), fan_points_.begin());
    for (int k = 1; k <= steps; ++k) {
      const double f = double(k) / steps;
      const Eigen::Vector3d n = unitOr((1 - f) * na + f * nb, na);
      const Eigen::Vector3d t0 = Eigen::AngleAxisd(f * phi, na) * ta;
      const Eigen::Vector3d t = unitOr(t0 - t0.dot(n) * n, ta);
      footprint(p, n, t, theta_ref, next_);
      std::copy(next_.begin(), next_.end(), fan_points_.begin() + std::ptrdiff_t(width * std::size_t(k)));
    }
    const auto at = [&](int k, int m) -> const Eigen::Vector2d& {
      return fan_points_[width * std::size_t(k) + std::size_t(m)];
    };
    const Eigen::Vector2d centre = at(0, k_);
    for (int k = 1; k <= steps; ++k)
      if (at(k, k_) != centre) return false;
    const int mid = steps / 2;
    fan_.start(centre, at(mid, 0) - centre, at(mid, 2 * k_) - centre);
    for (int k = 1; k <= steps; ++k)
      for (int m = 0; m < 2 * k_; ++m) {  // as sweepBetween: prev = step k - 1, next = step k
        const Eigen::Vector2d &pu = at(k - 1, m), &pv = at(k - 1, m + 1), &nu = at(k, m), &nv = at(k, m + 1);
        const int side = m < k_ ? 0 : 1;
        const Triangle t0 = triangle(pu, pv, nv), t1 = triangle(pu, nv, nu);
        if (t0.valid) fan_.add(t0, k - 1, side);
        if (t1.valid) fan_.add(t1, k - 1, side);
      }
    if (!fan_.index()) return false;
    // The steps' travel, summed as the steps sum it.
    fan_t_.resize(std::size_t(steps) + 1);
    fan_t_[0] = travel_;
    for (int k = 1; k <= steps; ++k) fan_t_[std::size_t(k)] = fan_t_[std::size_t(k) - 1] + step_travel;
    travel_ = fan_t_[std::size_t(steps)];
    fanCells();
    ++result_.fanned_turns;
    return true;
  }

  // Every sample of the cells under the fan's triangles, tested once.
  void fanCells() {
    const std::vector<Triangle>& tris = fan_.triangles();
    if (tris.empty()) return;
    int r0 = INT_MAX, r1 = INT_MIN, j0 = INT_MAX, j1 = INT_MIN;
    double th0 = INFINITY, th1 = -INFINITY, z0 = INFINITY, z1 = -INFINITY;
    for (const Triangle& t : tris) {
      r0 = std::min(r0, t.r0), r1 = std::max(r1, t.r1), j0 = std::min(j0, t.j0), j1 = std::max(j1, t.j1);
      th0 = std::min(th0, t.th0), th1 = std::max(th1, t.th1), z0 = std::min(z0, t.z0), z1 = std::max(z1, t.z1);
    }
    for (int r = r0; r <= r1; ++r) {
      const int row = g_.wrapRow(r);
      const double offset = double(r - row) * g_.dtheta;
      for (int j = j0; j <= j1; ++j) {
        CellRange cr;
        if (!cellRange(row, j, offset, th0, th1, z0, z1, cr)) continue;
        forEachSample(cr, offset, [&](std::size_t n, double x, double y) {
          if (x < th0 || x > th1 || y < z0 || y > z1) return;  // no triangle's box holds it
          // covers: a step tests a sample only in the cells of its
          // triangles' boxes (a float theta may stray past its cell).
          fan_.forEachCandidate(x, y, [&](const Triangle& t, int step) {
            if (t.covers(r, j) && t.inside(x, y)) hit(n, fan_t_[std::size_t(step)], fan_t_[std::size_t(step) + 1]);
          });
        });
      }
    }
  }

  void hit(std::size_t s, double t0, double t1) {
    if (last_sweep_[s] == sweep_ && t0 - last_travel_[s] <= gap_) {
      last_travel_[s] = t1;
      return;
    }
    if (result_.passes[s] < std::numeric_limits<std::uint16_t>::max()) ++result_.passes[s];
    last_sweep_[s] = sweep_;
    last_travel_[s] = t1;
  }

  using Triangle = detail::Triangle;
  Triangle triangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) const {
    return detail::makeTriangle(g_, a, b, c);
  }

  // The strata [lo, hi] of `n` strata of width 1 / `inv_w` from `base` that
  // hold a sample whose float coordinate can lie in [v0, v1]: widened by far
  // more than a float's rounding of the coordinate (2^-24 of it) and the
  // reciprocal's (a multiplication instead of a division: the range only
  // prunes, the inside test decides, so the hits are the same).
  static void strata(double v0, double v1, double base, double inv_w, int n, int& lo, int& hi) {
    const double margin = (std::max(std::abs(v0), std::abs(v1)) + 1) * 0x1p-20;
    lo = std::max(0, int(std::floor((v0 - margin - base) * inv_w)));
    hi = std::min(n - 1, int(std::floor((v1 + margin - base) * inv_w)));
  }

  // The samples of cell (row, j) in the strata that a box [th0, th1] x
  // [z0, z1] (unwrapped by `offset`) can reach: sample a * n_axial + b from
  // `begin` for a in [a0, a1], b in [b0, b1]. False when the cell has none.
  struct CellRange {
    std::size_t begin = 0;
    int a0 = 0, a1 = 0, b0 = 0, b1 = 0, n_axial = 0;
  };
  bool cellRange(int row, int j, double offset, double th0, double th1, double z0, double z1, CellRange& r) const {
    const std::size_t c = g_.index(row, j);
    r.begin = skin_.cell_begin[c];
    const std::size_t count = skin_.cell_begin[c + 1] - r.begin;
    if (count == 0) return false;
    r.a0 = 0, r.a1 = 0, r.b0 = 0, r.b1 = int(count) - 1, r.n_axial = int(count);
    if (skin_.in_strata) {  // sample a * n_axial + b in stratum (a, b)
      const SkinSamples::Lattice l = skin_.lattice[c];
      // Sample coordinates are floats of the absolute theta; the box is unwrapped by `offset`.
      strata(th0 - offset, th1 - offset, g_.theta_min + row * g_.dtheta, l.n_theta * inv_dtheta_, l.n_theta, r.a0, r.a1);
      strata(z0, z1, g_.z_min + j * g_.dz, l.n_axial * inv_dz_, l.n_axial, r.b0, r.b1);
      r.n_axial = l.n_axial;
    }
    return true;
  }

  // f(sample, its unwrapped theta, its z) for each sample of the range.
  template <class F>
  void forEachSample(const CellRange& cr, double offset, F&& f) const {
    for (int a = cr.a0; a <= cr.a1; ++a)
      for (int b = cr.b0; b <= cr.b1; ++b) {
        const std::size_t n = cr.begin + std::size_t(a) * std::size_t(cr.n_axial) + std::size_t(b);
        f(n, double(th_[n]) + offset, double(ax_[n]));
      }
  }

  void quad(const Triangle (&tri)[2], double t0, double t1) {
    int r0 = INT_MAX, r1 = INT_MIN, j0 = INT_MAX, j1 = INT_MIN;
    for (const Triangle& t : tri)
      if (t.valid) r0 = std::min(r0, t.r0), r1 = std::max(r1, t.r1), j0 = std::min(j0, t.j0), j1 = std::max(j1, t.j1);
    for (int r = r0; r <= r1; ++r) {
      const int row = g_.wrapRow(r);
      const double offset = double(r - row) * g_.dtheta;
      for (int j = j0; j <= j1; ++j) {
        const bool use0 = tri[0].covers(r, j), use1 = tri[1].covers(r, j);
        if (!use0 && !use1) continue;
        // The box of the triangles that cover the cell.
        double th0 = INFINITY, th1 = -INFINITY, z0 = INFINITY, z1 = -INFINITY;
        for (int k = 0; k < 2; ++k)
          if (k == 0 ? use0 : use1)
            th0 = std::min(th0, tri[k].th0), th1 = std::max(th1, tri[k].th1), z0 = std::min(z0, tri[k].z0),
            z1 = std::max(z1, tri[k].z1);
        CellRange cr;
        if (!cellRange(row, j, offset, th0, th1, z0, z1, cr)) continue;
        forEachSample(cr, offset, [&](std::size_t n, double x, double y) {
          if ((use0 && tri[0].inside(x, y)) | (use1 && tri[1].inside(x, y))) hit(n, t0, t1);
        });
      }
    }
  }

  const SkinSamples& skin_;
  const SweepSettings& st_;
  const GridGeometry& g_;
  bool dry_ = false;
  double half_ = 0, gap_ = 0, travel_ = 0;
  double inv_dtheta_ = 1 / g_.dtheta, inv_dz_ = 1 / g_.dz;
  int k_ = 1, sweep_ = -1;
  bool in_sweep_ = false;
  const float* th_ = nullptr;  // SampleCoords'
  const float* ax_ = nullptr;
  std::vector<int> last_sweep_;
  std::vector<double> last_travel_;
  std::vector<Eigen::Vector2d> prev_, next_;
  std::vector<Eigen::Vector2d> fan_points_;  // a turn's footprints, step by step
  std::vector<double> fan_t_;                // travel at each step's start (and the end)
  detail::TurnFan fan_;
  SweepResult result_;
};

}  // namespace climbcover::skin::detail
