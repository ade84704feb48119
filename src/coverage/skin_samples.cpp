#include "climbcover/coverage/skin_samples.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "climbcover/core/error.hpp"
#include "jitter.hpp"

namespace climbcover::skin {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMaxSamples = std::size_t(1) << 31;
constexpr int kMaxStrataPerSide = 4096;

double radiusAt(const GridAssets& a, int i, int j) {
  const float r = a.radius[a.geometry.index(i, j)];
  return std::isfinite(r) ? double(r) : kNaN;
}

// The cell (i, j) holding (theta, axial), the fractions (u, v) in [0, 1)
// within it, the neighbour towards which the point lies and the weights.
struct Stencil {
  int i = 0, j = 0, in = 0, jn = 0;  // jn == j when beyond the axial ends
  double a = 0, b = 0;               // weight of the neighbour row / column, in [0, 0.5]
  double sa = 1, sb = 1;             // direction of the neighbour (+1 or -1)
};

Stencil stencil(const GridGeometry& g, double theta, double axial) {
  Stencil s;
  const double fu = (theta - g.theta_min) / g.dtheta;
  const double fl = std::floor(fu);
  s.i = g.wrapRow(int(fl));
  const double u = fu - fl;
  s.j = std::clamp(int(std::floor((axial - g.z_min) / g.dz)), 0, g.j_max - 1);
  const double v = (axial - g.z_min) / g.dz - s.j;
  s.sa = u < 0.5 ? -1 : 1;
  s.a = std::abs(u - 0.5);
  s.in = g.wrapRow(s.i + int(s.sa));
  s.sb = v < 0.5 ? -1 : 1;
  s.b = std::min(std::abs(v - 0.5), 0.5);
  s.jn = s.j + int(s.sb);
  if (s.jn < 0 || s.jn >= g.j_max) s.jn = s.j;
  return s;
}

SurfacePoint evaluate(const GridAssets& as, const Stencil& s) {
  const GridGeometry& g = as.geometry;
  const double r00 = radiusAt(as, s.i, s.j);
  if (!std::isfinite(r00)) return {kNaN, kNaN, kNaN};
  // A neighbour without surface continues the cell's own R (flat), so a
  // patch beside a hole keeps its radius instead of falling to zero.
  double r10 = radiusAt(as, s.in, s.j), r01 = radiusAt(as, s.i, s.jn), r11 = radiusAt(as, s.in, s.jn);
  if (!std::isfinite(r10)) r10 = r00;
  if (!std::isfinite(r01)) r01 = r00;
  if (!std::isfinite(r11)) r11 = r10 + r01 - r00;
  const double a = s.a, b = s.b;
  SurfacePoint p;
  p.rho = (1 - a) * (1 - b) * r00 + a * (1 - b) * r10 + (1 - a) * b * r01 + a * b * r11;
  p.drho_dtheta = s.sa * ((1 - b) * (r10 - r00) + b * (r11 - r01)) / g.dtheta;
  p.drho_dz = s.jn == s.j ? 0 : s.sb * ((1 - a) * (r01 - r00) + a * (r11 - r10)) / g.dz;
  return p;
}

Eigen::Vector3d normalAt(const GridAssets& as, const Stencil& s, double theta) {
  const auto n = [&](int i, int j) -> Eigen::Vector3d {
    const Eigen::Vector3d v = as.normalAt(i, j);
    return v.allFinite() ? v : Eigen::Vector3d::Zero();
  };
  Eigen::Vector3d n00 = n(s.i, s.j), n10 = n(s.in, s.j), n01 = n(s.i, s.jn), n11 = n(s.in, s.jn);
  if (n10.isZero()) n10 = n00;
  if (n01.isZero()) n01 = n00;
  if (n11.isZero()) n11 = n00;
  const double a = s.a, b = s.b;
  const Eigen::Vector3d m = (1 - a) * (1 - b) * n00 + a * (1 - b) * n10 + (1 - a) * b * n01 + a * b * n11;
  return m.norm() > 1e-6 ? Eigen::Vector3d(m.normalized()) : as.frame.radial(theta);
}

// |P_theta| and |P_z| of the parametrisation at one point.
void sideLengths(const SurfacePoint& p, double& per_rad, double& per_m) {
  per_rad = std::hypot(p.rho, p.drho_dtheta);
  per_m = std::hypot(1.0, p.drho_dz);
}

}  // namespace

namespace {

// Which labels are traversable, by id: one load per cell instead of the
// table's search (LabelTable::traversable, the same answer).
using TraversableById = std::array<bool, 256>;

TraversableById traversableById(const LabelTable& labels) {
  TraversableById t{};
  for (int id = 0; id < 256; ++id) t[std::size_t(id)] = labels.traversable(LabelId(id));
  return t;
}

// cellLattice for a cell known to be traversable skin.
SkinSamples::Lattice skinLattice(const GridAssets& assets, std::size_t c, double spacing) {
  // As many strata as the cell's longest side needs, the sides measured at
  // the four quarter points (the slope differs on each side of the centre).
  const GridGeometry& g = assets.geometry;
  const CellIndex ci = g.cell(c);
  double len_theta = 0, len_z = 0;
  for (const double fu : {0.25, 0.75})
    for (const double fv : {0.25, 0.75}) {
      const SurfacePoint p =
          evaluate(assets, stencil(g, g.theta_min + (ci.i + fu) * g.dtheta, g.z_min + (ci.j + fv) * g.dz));
      double per_rad = 0, per_m = 0;
      sideLengths(p, per_rad, per_m);
      len_theta = std::max(len_theta, per_rad * g.dtheta);
      len_z = std::max(len_z, per_m * g.dz);
    }
  const auto strata = [&](double len) {
    return std::uint16_t(std::clamp(int(std::ceil(len / spacing - 1e-9)), 1, kMaxStrataPerSide));
  };
  return {strata(len_theta), strata(len_z)};
}

}  // namespace

SkinSamples::Lattice cellLattice(const GridAssets& assets, std::size_t c, double spacing) {
  if (!assets.labels.traversable(assets.label[c]) || !std::isfinite(assets.radius[c])) return {};
  return skinLattice(assets, c, spacing);
}

double SkinSamples::area() const {
  double a = 0;
  for (const SkinSample& s : samples) a += s.area;
  return a;
}

std::size_t SkinSamples::cellOf(std::size_t sample) const {
  const auto it = std::upper_bound(cell_begin.begin(), cell_begin.end(), std::uint32_t(sample));
  return std::size_t(it - cell_begin.begin()) - 1;
}

SurfacePoint gridSurface(const GridAssets& assets, double theta, double axial) {
  const GridGeometry& g = assets.geometry;
  if (axial < g.z_min || axial > g.z_min + g.j_max * g.dz || !std::isfinite(theta)) return {kNaN, kNaN, kNaN};
  return evaluate(assets, stencil(g, theta, axial));
}

SkinSamples skinFromGrid(const GridAssets& assets, const SkinSamplingSettings& settings) {
  if (!(settings.spacing > 0) || !std::isfinite(settings.spacing))
    throw InputError("--spacing", "must be a positive length in metres");
  const GridGeometry& g = assets.geometry;
  SkinSamples skin;
  skin.geometry = g;
  skin.frame = assets.frame;
  skin.labels = assets.labels;
  skin.spacing = settings.spacing;
  skin.lattice.assign(g.cells(), {});
  skin.cell_begin.assign(g.cells() + 1, 0);

  const TraversableById trav = traversableById(assets.labels);
  std::size_t total = 0;
  for (std::size_t c = 0; c < g.cells(); ++c) {
    skin.cell_begin[c] = std::uint32_t(total);
    if (trav[assets.label[c]] && std::isfinite(assets.radius[c]))
      skin.lattice[c] = skinLattice(assets, c, settings.spacing);
    total += std::size_t(skin.lattice[c].n_theta) * skin.lattice[c].n_axial;
    if (total >= kMaxSamples)
      throw InputError("--spacing", "gives more than 2^31 skin samples on this grid; use a larger spacing");
  }
  skin.cell_begin[g.cells()] = std::uint32_t(total);
  skin.samples.resize(total);

  skin.has_points = settings.surface_points;
  skin.in_strata = true;
  double rho_max = 0;
#pragma omp parallel for schedule(dynamic, 4) reduction(max : rho_max) if (settings.parallel)
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t c = g.index(i, j);
      const SkinSamples::Lattice l = skin.lattice[c];
      std::size_t k = skin.cell_begin[c];
      const double dt = g.dtheta / l.n_theta, dz = g.dz / l.n_axial;
      for (int a = 0; a < l.n_theta; ++a)
        for (int b = 0; b < l.n_axial; ++b, ++k) {
          const auto [xu, xv] = jitter(settings.seed, c, std::size_t(a) * l.n_axial + b);
          const double theta = g.theta_min + i * g.dtheta + (a + xu) * dt;
          const double axial = g.z_min + j * g.dz + (b + xv) * dz;
          const Stencil st = stencil(g, theta, axial);
          const SurfacePoint p = evaluate(assets, st);
          SkinSample& s = skin.samples[k];
          // The area element of the parametrisation, |P_theta x P_z|.
          const double da = std::sqrt(p.rho * p.rho * (1 + p.drho_dz * p.drho_dz) + p.drho_dtheta * p.drho_dtheta);
          s.area = float(da * dt * dz);
          s.theta = float(theta);
          s.axial = float(axial);
          s.label = assets.label[c];
          rho_max = std::max(rho_max, p.rho);
          if (!settings.surface_points) continue;
          s.position = assets.frame.toCartesian(p.rho, theta, axial).cast<float>();
          s.normal = normalAt(assets, st, theta).cast<float>();
        }
    }
  skin.rho_max = rho_max;
  return skin;
}

}  // namespace climbcover::skin
