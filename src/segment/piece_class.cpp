#include "piece_class.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "climbcover/core/error.hpp"

namespace climbcover::segment_detail {
namespace {
// A piece is a lifting surface (wing, fin, stabilizer) when its area is a
// plate: the smallest spread at most this fraction of the middle one.
constexpr double kPlate = 0.35;
// Pieces centred behind this fraction of the body length are the tail's.
constexpr double kTailStart = 0.6;
// A compact piece reaching this many skin tolerances out is an obstacle
// even below bump_reach (isBump).
constexpr double kSolidClearance = 2.0;
// A fuselage is long: a closed body shorter than this many diameters (a
// sphere, an engine pod alone) is refused rather than unfolded into nonsense.
constexpr double kMinSlenderness = 2.0;
}  // namespace

bool slender(const SkinModel& skin) {
  return skin.fitted() && skin.zMax() - skin.zMin() >= kMinSlenderness * 2 * skin.maxRadius();
}

void requireFuselage(const SkinModel& skin, const std::string& remedy) {
  if (!skin.fitted())
    throw InputError("not a fuselage: no cross-section along the axis is a closed curve (a wing or a plate alone?); " +
                     remedy);
  if (!slender(skin)) {
    char size[96];
    std::snprintf(size, sizeof size, "%.1f m long and %.1f m across", skin.zMax() - skin.zMin(), 2 * skin.maxRadius());
    throw InputError(std::string("not a fuselage: the body is ") + size + " (a fuselage is at least " +
                     std::to_string(int(kMinSlenderness)) + " diameters long); " + remedy);
  }
}

void begin(SegmentReport& rep, const SkinModel& skin, const SegmentSettings& s) {
  rep.ran = true;
  rep.fitted_slices = skin.fittedSlices();
  rep.barrel_radius = skin.maxRadius();
  rep.tolerance = s.tolerance > 0 ? s.tolerance : std::max(0.1, 0.05 * skin.maxRadius());
}

void ShapeSums::addArea(const Eigen::Vector3d& c, double area) {
  area_ += area;
  mean_ += area * c;
  second_ += area * c * c.transpose();
  const Eigen::Vector3d d = c - frame_.origin();
  const Eigen::Vector2d xy(frame_.ex().dot(d), frame_.ey().dot(d));
  if (xy.norm() > 0) dir_ += area * xy.normalized();
}

void ShapeSums::addExtent(const Eigen::Vector3d& p, double outside) {
  const double z = frame_.ez().dot(p - frame_.origin());
  z_lo_ = std::min(z_lo_, z);
  z_hi_ = std::max(z_hi_, z);
  reach_ = std::max(reach_, outside);
}

void ShapeSums::finish(Appendage& a) const {
  a.area = area_;
  a.z_lo = z_lo_;
  a.z_hi = z_hi_;
  a.reach = reach_;
  a.azimuth_deg = std::atan2(dir_.y(), dir_.x()) * 180 / M_PI;
  a.flatness = 0;
  if (area_ > 0) {
    const Eigen::Vector3d mean = mean_ / area_;
    const Eigen::Matrix3d cov = second_ / area_ - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    const Eigen::Vector3d ev = es.eigenvalues().cwiseMax(0.0);  // ascending
    a.flatness = ev[1] > 0 ? std::sqrt(ev[0] / ev[1]) : 0;
    a.width = std::sqrt(ev[1]);
  }
}

bool isBump(const Appendage& a, const SegmentReport& rep, const SegmentSettings& s) {
  if (a.reach >= s.bump_reach * rep.barrel_radius) return false;
  // A solid stands out at least as far as it is broad (a stowed boom: 0.20 m
  // wide, 0.45 m out). A swelling is broader than it is high, whatever its
  // flatness: the A350's wing-body fairing sides (0.85 m wide, 0.67 m out,
  // flatness 0.45) as obstacles ringed the belly with footprint and cut 594
  // of its cells off the plan.
  const bool solid = a.flatness >= kPlate && a.width <= a.reach;
  return !solid || a.reach < kSolidClearance * rep.tolerance;
}

LabelId appendageLabel(LabelTable& labels) {
  if (const LabelInfo* l = labels.find(kAppendageLabel)) return l->id;
  LabelInfo info;
  info.id = labels.nextFreeId("segmentation");
  info.name = kAppendageLabel;
  info.color = {160, 32, 240};
  info.traversable = false;
  info.attached = true;
  labels.add(info, "segmentation");
  return info.id;
}

LabelId classify(const Appendage& a, double z_lo, double z_hi, double radius, const SegmentSettings& s,
                 LabelTable& labels) {
  if (a.reach < s.significant_reach * radius) return appendageLabel(labels);  // fairing, antenna, blister
  const double t = z_hi > z_lo ? (0.5 * (a.z_lo + a.z_hi) - z_lo) / (z_hi - z_lo) : 0.5;
  if (a.flatness < kPlate) return t > kTailStart ? label::kRearStabilizer : label::kWing;
  return label::kEngine;
}

}  // namespace climbcover::segment_detail
