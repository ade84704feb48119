#include "climbcover/grid/surface_reduce.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "climbcover/core/error.hpp"

namespace climbcover {

static_assert(sizeof(SurfaceSample) == 20, "binning budgets 20 bytes per sample");

float skinReference(const std::vector<float>& skin, const GridGeometry& g, int i, int j, int reach) {
  const float own = skin[g.index(i, j)];
  if (std::isfinite(own)) return own;
  // Nearest skin cell in each direction; 1/d weights make this linear
  // interpolation between two opposite neighbours.
  double sum = 0, weight = 0;
  const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
  for (int dir = 0; dir < 4; ++dir) {
    for (int d = 1; d <= reach; ++d) {
      const int jj = j + dj[dir] * d;
      if (jj < 0 || jj >= g.j_max) break;
      if (di[dir] != 0 && d >= g.i_max) break;  // went round the whole circle
      const float r = skin[g.index(g.wrapRow(i + di[dir] * d), jj)];
      if (std::isfinite(r)) {
        sum += r / d;
        weight += 1.0 / d;
        break;
      }
    }
  }
  return weight > 0 ? float(sum / weight) : std::numeric_limits<float>::quiet_NaN();
}

SurfaceReport reduceSurface(const SampleSource& source, const LabelTable& labels, const FootprintSettings& settings,
                            GridAssets& grid) {
  const GridGeometry& g = grid.geometry;
  if (source.cells() != g.cells() || grid.label.size() != g.cells() || grid.radius.size() != g.cells() ||
      grid.normal.size() != 3 * g.cells())
    throw std::invalid_argument("reduceSurface: the grid is not sized to the sample source");
  if (!(settings.attach_tol > 0)) throw std::invalid_argument("reduceSurface: attach_tol must be > 0");
  if (settings.skin_reach < 0) throw std::invalid_argument("reduceSurface: skin_reach must be >= 0");

  const RoleTable roles = sampleRoles(labels);
  const std::ptrdiff_t cells = std::ptrdiff_t(g.cells());
  std::vector<std::uint8_t> has_attached(g.cells(), 0);
  SurfaceReport rep;
  std::size_t skin_cells = 0, unlabelled = 0;
  int unknown = 256;  // smallest unknown label seen, so the error message is deterministic

  auto store = [&grid](std::size_t c, float rho, LabelId l, const Eigen::Vector3f& n) {
    grid.label[c] = l;
    grid.radius[c] = rho;
    grid.normal[3 * c + 0] = n.x();
    grid.normal[3 * c + 1] = n.y();
    grid.normal[3 * c + 2] = n.z();
  };

  // Pass 1: the skin.
#pragma omp parallel
  {
    std::vector<SurfaceSample> all, skin;
#pragma omp for schedule(dynamic, 4096) reduction(+ : skin_cells, unlabelled) reduction(min : unknown)
    for (std::ptrdiff_t c = 0; c < cells; ++c) {
      source.gather(std::size_t(c), all);
      skin.clear();
      for (const SurfaceSample& s : all) {
        switch (roles[s.label]) {
          case SampleRole::kSkin:
            if (!s.footprint_only) skin.push_back(s);
            break;
          case SampleRole::kAttached: has_attached[std::size_t(c)] = 1; break;
          case SampleRole::kIgnored: ++unlabelled; break;
          case SampleRole::kUnknown: unknown = std::min(unknown, int(s.label)); break;
        }
      }
      if (skin.empty()) continue;
      const CellValue v = reduceCell(skin.data(), skin.data() + skin.size(), labels, settings.rule);
      store(std::size_t(c), v.rho, v.label, v.normal);
      ++skin_cells;
    }
  }
  if (unknown < 256) throw InputError("label " + std::to_string(unknown) + " is not in the label table");
  rep.skin_cells = skin_cells;
  rep.points_unlabelled = unlabelled;

  // Pass 2: footprints, against a snapshot of the skin radii.
  const std::vector<float> skin_radius = grid.radius;
  std::vector<std::size_t> todo;
  for (std::size_t c = 0; c < g.cells(); ++c)
    if (has_attached[c]) todo.push_back(c);
  std::vector<std::uint8_t>().swap(has_attached);

  const std::ptrdiff_t n_todo = std::ptrdiff_t(todo.size());
  const float tol = float(settings.attach_tol);
  std::size_t footprint = 0, off_skin = 0, under_skin = 0, no_skin = 0;
#pragma omp parallel
  {
    std::vector<SurfaceSample> all, kept;
#pragma omp for schedule(dynamic, 256) reduction(+ : footprint, off_skin, under_skin, no_skin)
    for (std::ptrdiff_t t = 0; t < n_todo; ++t) {
      const std::size_t c = todo[std::size_t(t)];
      const CellIndex ij = g.cell(c);
      const float ref = skinReference(skin_radius, g, ij.i, ij.j, settings.skin_reach);
      source.gather(c, all);
      kept.clear();
      for (const SurfaceSample& s : all) {
        if (roles[s.label] != SampleRole::kAttached) continue;
        if (!std::isfinite(ref)) ++no_skin;
        else if (s.rho > ref + tol) ++off_skin;
        else if (s.rho < ref - tol) ++under_skin;
        else kept.push_back(s);
      }
      if (kept.empty()) continue;
      const CellValue v = reduceCell(kept.data(), kept.data() + kept.size(), labels, settings.rule);
      if (std::isfinite(skin_radius[c])) grid.label[c] = v.label;  // R and N stay the skin's
      else store(c, v.rho, v.label, v.normal);
      ++footprint;
    }
  }
  rep.footprint_cells = footprint;
  rep.points_off_skin = off_skin;
  rep.points_under_skin = under_skin;
  rep.points_no_skin = no_skin;
  return rep;
}

}  // namespace climbcover
