// Labelled point clouds on disk, through PCL: PCD (binary, PointXYZL or
// PointXYZLNormal) and PLY (as CloudCompare writes them: a per-point
// `label` or `scalar_label` property, integer or float-valued).
#pragma once
#include <filesystem>

#include "climbcover/core/cloud.hpp"
#include "climbcover/core/labels.hpp"

namespace climbcover {

// Reads a .pcd or .ply file with x, y, z and a label field (normals too when
// present: normal_x/y/z or nx/ny/nz). Throws InputError naming the file when
// it cannot be read, has no label field, holds non-finite points, or a label
// that `labels` does not know (with the count and the first offender).
LabelledCloud readLabelledCloud(const std::filesystem::path& file, const LabelTable& labels,
                                std::size_t max_points = 200'000'000);

// A scan as it comes: the same reading, but a file without a label field is
// accepted (issue 17); its points are then all labelled fuselage, for
// segmentation to find the appendages, and `labelled` is false.
struct CloudRead {
  LabelledCloud cloud;
  bool labelled = true;
};
CloudRead readCloud(const std::filesystem::path& file, const LabelTable& labels, std::size_t max_points = 200'000'000);

// Writes binary PCD (by extension .pcd) or binary PLY (.ply), with normals
// when the cloud has them. Atomic: written beside the target, then renamed.
void writeLabelledCloud(const std::filesystem::path& file, const LabelledCloud& cloud);

}  // namespace climbcover
