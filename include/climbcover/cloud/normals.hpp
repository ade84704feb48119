// Surface normals of the cloud (paper's grid N, section 4.2), estimated with
// PCL (OpenMP) by PCA over each point's neighbours, then turned to point
// away from the fuselage axis.
#pragma once
#include "climbcover/core/cloud.hpp"
#include "climbcover/core/frame.hpp"

namespace climbcover {

struct NormalSettings {
  int k_neighbours = 0;   // > 0: k nearest; else radius search with `radius`
  double radius = 0.0;    // metres; used when k_neighbours <= 0
};

// Fills cloud.normals (unit, outward: n . radial >= 0). Points whose
// neighbourhood is degenerate get the radial direction.
void estimateNormals(LabelledCloud& cloud, const CylFrame& frame, const NormalSettings& settings);

// Turns existing normals outward (n . radial >= 0); zero or non-finite
// normals become the radial direction.
void orientOutward(LabelledCloud& cloud, const CylFrame& frame);

}  // namespace climbcover
