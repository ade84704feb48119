// One cell of the unfolded grid from the surface samples that fall in it
// (paper section 3.2): R = the largest radius among the cell's samples,
// L = that sample's label, ties in radius broken by a majority vote of the
// labels in the cell.
//
// A sample is whatever a sample source produces for a cell: a cloud point
// binned into the cell (the paper's rule) or a ray hit at the cell centre
// (the exact surface mode). Both modes reduce cells with this code.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include "climbcover/core/labels.hpp"

namespace climbcover {

struct SurfaceSample {
  float rho = 0;                                     // radius in the frame, metres
  LabelId label = label::kEmpty;
  // A sample of a part's surface somewhere in the cell rather than at its
  // centre (the exact mode's area samples): it may make an attached part's
  // footprint but never sets the skin's R (surface_reduce.hpp). Sits in the
  // padding after `label`: a sample stays 20 bytes.
  bool footprint_only = false;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // mesh coordinates; zero when unknown

  SurfaceSample() = default;
  // {rho, label, normal} as before the flag existed, so the flag can stay in
  // the padding without reordering the fields every caller names.
  SurfaceSample(float rho_, LabelId label_, const Eigen::Vector3f& normal_ = Eigen::Vector3f::Zero(),
                bool footprint_only_ = false)
      : rho(rho_), label(label_), footprint_only(footprint_only_), normal(normal_) {}
};

struct CellValue {
  float rho = std::numeric_limits<float>::quiet_NaN();  // R
  LabelId label = label::kEmpty;                        // L
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();     // N
  bool valid() const { return label != label::kEmpty; }
};

enum class TieBreak {
  kMajority,  // the paper's rule: the tied label most frequent in the cell
  kObstacle,  // conservative: a tied non-traversable label first, then majority
};
// "majority" | "obstacle"; throws InputError naming `--tie-break` otherwise.
TieBreak parseTieBreak(const std::string& text);
std::string tieBreakName(TieBreak t);

// The part a label plays in the unfolding.
enum class SampleRole : std::uint8_t {
  kIgnored,   // label 0: no surface
  kSkin,      // non-attached labels (nose, fuselage, window, hatch...): the surface R follows
  kAttached,  // parts standing off the skin (wing, engine, stabilizer...): footprint only
  kUnknown,   // not in the label table
};
using RoleTable = std::array<SampleRole, 256>;
RoleTable sampleRoles(const LabelTable& labels);

struct ReduceRule {
  TieBreak tie_break = TieBreak::kMajority;
  // Radii within tie_tol of the largest count as identical. Float
  // coordinates of an aircraft-sized cloud (tens of metres from its origin)
  // carry a few micrometres of rounding, so points of one surface differ by
  // that much; 10 micrometres is still far below any geometric meaning.
  float tie_tol = 1e-5f;
};

// Reduces samples [first, last). Label 0 samples and samples with a
// non-finite radius are skipped; a range with none left gives an invalid
// CellValue. Among the tied labels the
// vote counts every sample of the range; equal votes go to the smaller label
// id, so the result does not depend on the order of the samples. N is the
// normal of the sample that set R, or, when several samples of the winning
// label tie for R, their normalised mean normal.
CellValue reduceCell(const SurfaceSample* first, const SurfaceSample* last, const LabelTable& labels,
                     const ReduceRule& rule = {});

}  // namespace climbcover
