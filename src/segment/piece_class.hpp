// What the mesh and the cloud segmentation share once appendage pieces are
// found (internal to src/segment): the shape sums that describe a piece and
// the class read from them. A piece is described by weighted samples, the
// triangles' centroids by area for a mesh, the points by their share of
// the skin's area for a cloud, so that both give the same figures.
#pragma once
#include <Eigen/Core>

#include "climbcover/core/frame.hpp"
#include "climbcover/core/labels.hpp"
#include "climbcover/segment/segment_mesh.hpp"
#include "climbcover/segment/skin_model.hpp"

namespace climbcover::segment_detail {

class ShapeSums {
 public:
  explicit ShapeSums(const CylFrame& frame) : frame_(frame) {}
  // A sample of the piece's surface at c carrying `area` m^2.
  void addArea(const Eigen::Vector3d& c, double area);
  // A point of the piece, `outside` metres out of the skin model.
  void addExtent(const Eigen::Vector3d& p, double outside);
  // Fills area, z range, azimuth, reach and flatness of `a`.
  void finish(Appendage& a) const;

 private:
  const CylFrame& frame_;
  double area_ = 0, reach_ = 0;
  double z_lo_ = std::numeric_limits<double>::infinity(), z_hi_ = -std::numeric_limits<double>::infinity();
  Eigen::Vector2d dir_{0, 0};
  Eigen::Vector3d mean_{0, 0, 0};
  Eigen::Matrix3d second_ = Eigen::Matrix3d::Zero();
};

// A fitted model at least kMinSlenderness diameters long.
bool slender(const SkinModel& skin);
// Throws InputError (not a fuselage: a wing alone, a plate, a sphere),
// ending with `remedy`, unless the model is fitted and slender.
void requireFuselage(const SkinModel& skin, const std::string& remedy);
// Fills the report's model figures and the tolerance as used.
void begin(SegmentReport& rep, const SkinModel& skin, const SegmentSettings& s);

// A piece that stays skin: reaching out less than bump_reach of the barrel
// radius, and a sheet (flatness below the plate limit: a belly fairing, a
// blister follows the skin), a swelling broader (width) than it reaches
// out, or hardly out of the tolerance. A compact solid clear of the
// tolerance and standing out at least as far as it is broad (a stowed
// refuelling boom, an antenna, a probe) is an obstacle however short.
bool isBump(const Appendage& a, const SegmentReport& rep, const SegmentSettings& s);

// The "appendage" label, added to the table on first use.
LabelId appendageLabel(LabelTable& labels);

// The class of a piece from where it is and what shape it has
// (segment_mesh.hpp): z_lo..z_hi is the skin model's axial extent.
LabelId classify(const Appendage& a, double z_lo, double z_hi, double radius, const SegmentSettings& s,
                 LabelTable& labels);

}  // namespace climbcover::segment_detail
