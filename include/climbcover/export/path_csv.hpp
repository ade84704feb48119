// path.csv (plan output version 1): one row per waypoint in travel order,
//   kind,segment,i,j,theta,axial,x,y,z,nx,ny,nz
// kind is `inspect` or `connect`; segment is the inspection segment's index
// in sampling order (for `connect`, the segment the row leads to); theta in
// radians and axial in metres are the cell centre (grid.json's convention);
// x, y, z (metres) and nx, ny, nz are the waypoint's 3D point and unit
// normal in the mesh's coordinates. Six decimals (a micrometre), LF line ends.
#pragma once
#include <string>

#include "climbcover/plan/planner.hpp"

namespace climbcover::io {

inline constexpr const char* kPathCsvHeader = "kind,segment,i,j,theta,axial,x,y,z,nx,ny,nz";

std::string pathCsv(const GridGeometry& geometry, const Plan& plan);

}  // namespace climbcover::io
