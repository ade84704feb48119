// Choosing the cylindrical frame of the unfolding (issue 3, pipeline item 3).
//
// The paper defines "a central axis z" by hand. Here the default is automatic:
// the axis of the fuselage's constant-section barrel, fitted to the centres
// of its cross-sections starting from the principal direction of the
// fuselage-labelled points (axis_fit.hpp: the principal direction alone is
// tilted by an upswept tail cone), oriented nose to tail, through the foot
// of the points' centroid on that axis. Automatic choices depend only on the
// shape of the labelled cloud, so a rigid motion of the cloud moves the frame
// with it and the unfolded grid does not change (given the same `up` in the
// moved coordinates).
#pragma once
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>

#include "climbcover/core/cloud.hpp"
#include "climbcover/core/frame.hpp"
#include "climbcover/core/labels.hpp"

namespace climbcover {

enum class AxisChoice { kAuto, kPlusX, kMinusX, kPlusY, kMinusY, kPlusZ, kMinusZ, kVector };

// The value of `--axis`: "auto", a signed coordinate axis ("x", "+x", "-y",
// ...), or an explicit vector "ax,ay,az".
struct AxisSpec {
  AxisChoice choice = AxisChoice::kAuto;
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();  // unit; unused for kAuto

  // Case-insensitive; throws InputError naming `--axis` on anything else
  // (including a zero or non-finite vector).
  static AxisSpec parse(const std::string& text);
  static AxisSpec fromVector(const Eigen::Vector3d& v);  // throws InputError on a zero vector
  // Canonical text: "auto", "+x", "-z", or "ax,ay,az".
  std::string name() const;
};

struct FrameSettings {
  AxisSpec axis;
  // Default: +y, or +z when the axis runs along y (y is its largest-magnitude
  // component). Must not be parallel to the axis (InputError naming `--up`).
  std::optional<Eigen::Vector3d> up;
  // Default: the foot of the body points' centroid (see bodyLabels) on the
  // fitted barrel axis, which for an explicit axis direction is the barrel's
  // centre line in that direction; the centroid itself when no barrel
  // section can be fitted.
  std::optional<Eigen::Vector3d> origin;
};

// The labels whose points stand for the fuselage body when choosing the frame
// and the grid's axial extent: the label named "fuselage" when the cloud holds
// any such point, otherwise every traversable label. Entry [id] is true for a
// body label. All false when the cloud has neither.
std::array<bool, 256> bodyLabels(const LabelledCloud& cloud, const LabelTable& labels);

// Throws InputError "no fuselage-labelled points" when the settings need the
// body points (auto axis, or no explicit origin) and there are none.
CylFrame chooseFrame(const LabelledCloud& cloud, const LabelTable& labels, const FrameSettings& settings);

}  // namespace climbcover
