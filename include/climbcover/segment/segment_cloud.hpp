// Segmentation of an unlabelled point cloud, a scan (issue 17): the same
// skin model and classes as a mesh's (segment_mesh.hpp), with the points
// grouped into pieces by Euclidean clustering instead of mesh connectivity.
//
//   skin model fitted to every point  ->  points farther than `tolerance`
//   outside it are appendage, grown by hysteresis down to the root  ->
//   appendage points clustered (Euclidean,
//   a few point spacings: the cloud plugin's PCL, passed in as `cluster`)
//   ->  each cluster described and classed as a mesh piece is  ->  its
//   points take the class's label.
//
// Labelled so, the points go down the path of a labelled cloud unchanged:
// the unfolding keeps only the appendages' footprints on the skin.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "climbcover/core/cloud.hpp"
#include "climbcover/core/frame.hpp"
#include "climbcover/core/labels.hpp"
#include "climbcover/segment/segment_mesh.hpp"

namespace climbcover {

// Cluster ids per point (-1: in a cluster of fewer than `min_points`), for
// points nearer than `tolerance` metres chained together; ids numbered by
// first point. climbcover::euclideanClusters (cloud/clusters.hpp) is one.
using Clusterer = std::function<std::vector<std::int32_t>(const std::vector<Eigen::Vector3f>& points, double tolerance,
                                                          std::size_t min_points)>;

struct CloudSegmentSettings {
  // Cluster tolerance in point spacings (the spacing: the square root of
  // the skin area per skin point): enough to chain a noisy surface, far
  // below the gap the skin band leaves between two appendages.
  double cluster_spacings = 2.5;
  // Appendage clusters with fewer points are strays (a scanner's flying
  // pixels): their points are dropped (label empty), never skin, since one
  // stray far out would set its cell's radius.
  std::size_t min_points = 10;
  // Hysteresis (as in edge detection): points beyond `tolerance` seed an
  // appendage, which grows through the points beyond grow * tolerance
  // connected to it. A mesh's triangles that cross the tolerance carry
  // their root down to the skin; the points of a scan's root band, between
  // the skin and the tolerance, would otherwise stay skin and the footprint
  // shrink to the ring where the appendage leaves the band. The low
  // threshold is grow * tolerance or, if higher, grow_noise_sds robust
  // standard deviations of the skin points' distances to the model above
  // their median: above the scan's noise, so that the skin does not grow
  // into the appendages, and as low as the noise allows, so that a root's
  // thin trailing edge, a few centimetres off the skin, is appendage (the
  // example scan: 5.8 mm sd, threshold 17 mm; at 0.3 * tolerance, 42 mm,
  // the roots' trailing edges stayed skin, IoU 0.84 rather than 0.86).
  double grow = 0.1;
  double grow_noise_sds = 3.0;
};

// Segments the points labelled fuselage of `cloud` (all of a scan's) in
// `frame`. Appendage points take their class's label; Appendage::triangles
// counts points. May add the "appendage" label to `labels`. Throws
// InputError when the points are no fuselage (no closed section, shorter
// than two diameters) or too few.
SegmentReport segmentCloud(LabelledCloud& cloud, LabelTable& labels, const CylFrame& frame,
                           const SegmentSettings& settings, const Clusterer& cluster,
                           const CloudSegmentSettings& cloud_settings = {});

}  // namespace climbcover
