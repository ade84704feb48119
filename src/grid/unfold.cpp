#include "climbcover/grid/unfold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "climbcover/core/error.hpp"
#include "climbcover/grid/axis_frame.hpp"
#include "climbcover/grid/binning.hpp"
#include "climbcover/grid/enclosure.hpp"
#include "climbcover/grid/holes.hpp"
#include "climbcover/grid/surface_reduce.hpp"

namespace climbcover {
namespace {

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

void validate(const UnfoldSettings& s) {
  if (!(std::isfinite(s.dtheta_deg) && s.dtheta_deg > 0 && std::lround(360.0 / s.dtheta_deg) >= 3))
    throw InputError("--dtheta-deg", "must be > 0 and give at least 3 rows (<= 120 degrees), got " + num(s.dtheta_deg));
  if (!(std::isfinite(s.dz) && s.dz > 0)) throw InputError("--dz", "must be > 0, got " + num(s.dz));
  if (!std::isfinite(s.seam_deg)) throw InputError("--seam-deg", "must be a finite angle");
  if (s.z_range && !(std::isfinite((*s.z_range)[0]) && std::isfinite((*s.z_range)[1]) &&
                     (*s.z_range)[1] > (*s.z_range)[0]))
    throw InputError("--z-range", "needs two finite values z0 < z1, got " + num((*s.z_range)[0]) + " " +
                                      num((*s.z_range)[1]));
  if (!std::isfinite(s.attach_tol)) throw InputError("--attach-tol", "must be finite");
  if (s.max_cells == 0) throw InputError("--max-cells", "must be at least 1");
  if (s.skin_reach < 0) throw InputError("skin reach", "must be >= 0");
  if (s.hole_max_gap < 1) throw InputError("hole gap", "must be >= 1");
}

BodyExtent bodyExtent(const LabelledCloud& cloud, const CylFrame& frame, const LabelTable& labels) {
  const std::array<bool, 256> body = bodyLabels(cloud, labels);
  const Eigen::Vector3d o = frame.origin(), ez = frame.ez();
  double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo, rho2_max = 0;
  std::size_t points = 0;
  const std::ptrdiff_t n = std::ptrdiff_t(cloud.size());
  // Min, max and count reductions: the same result on any number of threads.
#pragma omp parallel for schedule(static) reduction(min : z_lo) reduction(max : z_hi, rho2_max) reduction(+ : points)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    if (!body[cloud.labels[std::size_t(k)]]) continue;
    const Eigen::Vector3d d = cloud.points[std::size_t(k)].cast<double>() - o;
    const double axial = ez.dot(d), rho2 = (d - axial * ez).squaredNorm();
    if (!std::isfinite(axial) || !std::isfinite(rho2)) continue;
    z_lo = std::min(z_lo, axial);
    z_hi = std::max(z_hi, axial);
    rho2_max = std::max(rho2_max, rho2);
    ++points;
  }
  BodyExtent e;
  e.points = points;
  if (points > 0) {
    e.z_lo = z_lo;
    e.z_hi = z_hi;
    e.rho_max = std::sqrt(rho2_max);
  }
  return e;
}

std::array<double, 2> axialRange(const UnfoldSettings& s, const BodyExtent& body) {
  if (s.z_range) return *s.z_range;
  if (body.points == 0)
    throw InputError("no fuselage-labelled points (nor any traversable-labelled point) to set the grid's axial extent; "
                     "give --z-range");
  return {body.z_lo, body.z_hi};
}

GridGeometry makeGeometry(const UnfoldSettings& s, double z0, double z1) {
  validate(s);
  GridGeometry g;
  g.i_max = int(std::lround(360.0 / s.dtheta_deg));
  g.dtheta = 2.0 * M_PI / g.i_max;  // so that the grid closes exactly on itself
  g.dz = s.dz;
  g.theta_min = s.seam_deg / 180.0 * M_PI - 2.0 * M_PI;
  g.z_min = z0;
  // In double: a tiny dz over a long extent must be refused, not overflow.
  const double columns = std::max(1.0, std::ceil((z1 - z0) / s.dz));
  const double cells = columns * double(g.i_max);
  if (!(cells <= double(s.max_cells)))
    throw InputError("--max-cells", "a grid of " + num(double(g.i_max)) + " x " + num(columns) + " = " + num(cells) +
                                        " cells exceeds the limit of " + num(double(s.max_cells)) +
                                        "; use a coarser --dtheta-deg or --dz, a shorter --z-range, or raise --max-cells");
  g.j_max = int(columns);
  return g;
}

double attachTolerance(const UnfoldSettings& s, const GridGeometry& g, double rho_max) {
  return s.attach_tol > 0 ? s.attach_tol : std::max(g.dz, rho_max * g.dtheta);
}

UnfoldResult unfoldSamples(const SampleSource& source, const CylFrame& frame, const GridGeometry& geometry,
                           const LabelTable& labels, const UnfoldSettings& settings, double attach_tol) {
  UnfoldResult out;
  GridAssets& grid = out.grid;
  grid.frame = frame;
  grid.labels = labels;
  grid.resize(geometry);

  FootprintSettings fp;
  fp.attach_tol = attach_tol;
  fp.skin_reach = settings.skin_reach;
  fp.rule.tie_break = settings.tie_break;
  const SurfaceReport surface = reduceSurface(source, labels, fp, grid);
  const EnclosureReport enclosure = fillEnclosed(grid, settings.close_footprints);
  HoleSettings hs;
  hs.max_gap = settings.hole_max_gap;
  const HoleReport holes = fillHoles(grid, hs);

  UnfoldReport& r = out.report;
  for (LabelId l : grid.label) ++r.cells_per_label[l];
  r.attach_tol = attach_tol;
  r.points_off_skin = surface.points_off_skin;
  r.points_under_skin = surface.points_under_skin;
  r.points_no_skin = surface.points_no_skin;
  r.points_unlabelled = surface.points_unlabelled;
  r.skin_cells = surface.skin_cells;
  r.footprint_cells = surface.footprint_cells;
  r.enclosed_cells_filled = enclosure.cells_filled;
  r.holes_filled = holes.holes_filled;
  r.holes_left_empty = holes.holes_left_empty;
  r.radius_filled = holes.radius_filled;
  r.labelled_without_radius = holes.labelled_without_radius;
  return out;
}

UnfoldResult unfold(const LabelledCloud& cloud, const CylFrame& frame, const LabelTable& labels,
                    const UnfoldSettings& settings) {
  validate(settings);
  if (cloud.labels.size() != cloud.size()) throw InputError("cloud", "labels and points differ in number");
  // Every label must be known, also those of points outside the grid, so
  // that a typo in a hand-labelled cloud is an error wherever it is.
  std::array<bool, 256> seen{};
  for (LabelId l : cloud.labels) seen[l] = true;
  for (int l = 1; l < 256; ++l)
    if (seen[l] && !labels.find(LabelId(l)))
      throw InputError("cloud", "label " + std::to_string(l) + " is not in the label table");

  const BodyExtent body = bodyExtent(cloud, frame, labels);
  const std::array<double, 2> range = axialRange(settings, body);
  const GridGeometry g = makeGeometry(settings, range[0], range[1]);
  const BinnedCloud bins = binCloud(cloud, frame, g, range[0], range[1]);
  UnfoldResult out =
      unfoldSamples(bins.samples, frame, g, labels, settings, attachTolerance(settings, g, body.rho_max));
  out.report.points_total = cloud.size();
  out.report.points_outside_extent = bins.points_outside;
  return out;
}

}  // namespace climbcover
