// Segmentation from geometry (issue 17): which triangles of a mesh are the
// fuselage skin and which are appendages (wings, fin, stabilizers, nacelles,
// pylons, fairings, antennas), when the mesh does not name its parts.
//
//   skin model (skin_model.hpp)  ->  every triangle with a vertex farther
//   than `tolerance` outside it is appendage  ->  appendage triangles
//   grouped into connected pieces (shared vertices, welded by position)  ->
//   each piece classed from its axial position, azimuth, reach and
//   flatness  ->  new mesh parts with the class's label.
//
// The pieces then go down the path of named attached parts unchanged: the
// unfolding keeps only their footprint on the skin (surface_reduce.hpp), so
// their surface never enters R.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "climbcover/core/frame.hpp"
#include "climbcover/core/labels.hpp"
#include "climbcover/mesh/labelled_mesh.hpp"
#include "climbcover/segment/skin_model.hpp"

namespace climbcover {

enum class SegmentMode {
  kAuto,      // rules' labels kept; parts no rule names and skin parts carrying appendages are segmented
  kGeometry,  // part names ignored (only the rules' drops stay): every kept part segmented
  kRules,     // the rules alone (no segmentation)
};
SegmentMode parseSegmentMode(const std::string& text);  // InputError naming --segment
std::string segmentModeName(SegmentMode m);

// The label of appendages that are neither wing, stabilizer nor engine: an
// attached, non-traversable obstacle. Added to the table only when used.
inline constexpr const char* kAppendageLabel = "appendage";

struct SegmentSettings {
  SegmentMode mode = SegmentMode::kAuto;
  // Metres outside the skin model beyond which a vertex is appendage; <= 0:
  // 5 % of the barrel radius, at least 0.1 m.
  double tolerance = 0;
  // Auto mode: a part the rules named is segmented only when one of its
  // pieces reaches this far out (relative to the barrel radius), so that
  // a fuselage part with a small bulge is left as the rules labelled it.
  double significant_reach = 0.5;
  // Sheet-like pieces reaching out less than this (relative to the barrel
  // radius) are bumps of the skin, not obstacles: a belly fairing, a
  // blister. They stay skin (R follows them; the guard's 1 m limit is far
  // above them). A compact solid as short (a stowed boom, an antenna) is an
  // obstacle when clear of twice the tolerance (piece_class.cpp).
  double bump_reach = 0.25;
  // Hysteresis (relative to the tolerance), as for scans: a piece takes in
  // the triangles joined to it (shared vertices, welded) whose farthest
  // vertex is beyond this, so that the triangles of a thin root that stay
  // within the tolerance (a stabilizer's trailing edge meeting the tail
  // cone) go with it rather than become skin; 1: none. The A330-MRTT with
  // names ignored: IoU 0.61 without, 0.748 at 0.3, 0.752 at 0.2, 0.797 at
  // 0.1; at 0.1 the 787's fin merged into another piece, at 0 the pieces
  // chained into the skin (0.22). 0.3 keeps a margin from both.
  double root_grow = 0.3;
  // The other half of the hysteresis (relative to the tolerance): a piece
  // also takes in the triangles joined to it that have a vertex deeper than
  // this inside the skin. They are the piece running on inside the body (a
  // wing box, a tailplane's carry-through), which a part name would have
  // kept with the piece: as skin they entered the body's frame fit and lost
  // the hidden root that the unfolding keeps within attach_tol under the
  // skin. The A330-MRTT with names ignored: IoU 0.748 without, 0.972 at 1
  // (0.987 at 0.3, 0.959 at 2, 0.868 at 8). 1: as far in as out.
  double root_deep = 1.0;
  SkinModelSettings skin;
};

// One appendage piece, as `inspect` and the summary list it.
struct Appendage {
  LabelId label = label::kEmpty;
  std::string part;         // the part its first triangle came from
  std::size_t triangles = 0;      // a cloud's piece: points
  double area = 0;          // m^2
  double z_lo = 0, z_hi = 0;  // axial range in the frame
  double azimuth_deg = 0;   // area-weighted direction from the skin's centre; 90 = top
  double reach = 0;         // largest distance outside the skin model, m
  double flatness = 0;      // sqrt(smallest / middle eigenvalue) of its area: 0 = a plate
  double width = 0;         // sqrt(middle eigenvalue) of its area, m: a rod's is its thickness, a sheet's its breadth
};

struct SegmentReport {
  bool ran = false;              // a skin model was fitted and some part was examined
  bool changed = false;          // some triangle changed label
  double tolerance = 0;          // as used
  double barrel_radius = 0;
  int fitted_slices = 0;
  std::size_t skin_triangles = 0;       // of a cloud (segment_cloud.hpp): points
  std::size_t appendage_triangles = 0;  // of a cloud: points
  std::size_t bumps = 0;         // pieces left as skin (bump_reach)
  std::size_t stray_points = 0;  // clouds: points of appendage clusters too small to be one, dropped
  std::vector<Appendage> pieces; // largest area first
};

// Segments `mesh` in `frame`, measuring against a skin model fitted to
// `skin_points` (dense samples of the segmented surface). `segmentable[p]`
// says which parts may be cut; in auto mode a part with a rule label is cut
// only when it carries a significant piece (settings.significant_reach),
// the parts Rules::keepingUnnamed kept always. Appendage triangles move to new parts
// named "<part>/<class> <k>" (rule "geometry: ..."); skin triangles of a
// part whose label is attached move to a part labelled fuselage. May add
// the "appendage" label to `labels`. Throws InputError when `skin_points`
// hold no closed section (not a fuselage: a wing alone, a flat plate).
SegmentReport segmentMesh(LabelledMesh& mesh, LabelTable& labels, const CylFrame& frame,
                          const std::vector<Eigen::Vector3d>& skin_points, const std::vector<bool>& segmentable,
                          const SegmentSettings& settings);

}  // namespace climbcover
