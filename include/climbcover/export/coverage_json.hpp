// The unscanned patches of a coverage result (coverage.json, written by
// `climbcover coverage` into the plan folder), read for export: the cells
// each patch covers, so the glTF scene and the bag can show them as a red
// mesh on the skin. Only the part export draws is read.
#pragma once
#include <string>
#include <vector>

#include "climbcover/core/grid.hpp"

namespace climbcover::io {

inline constexpr const char* kCoverageJsonFile = "coverage.json";

// Every cell of every unscanned patch, in file order, without repeats.
// Throws InputError naming `source` when the text is not JSON, lacks the
// patches, or a cell lies outside `geometry`.
std::vector<CellIndex> readUnscannedCells(const std::string& text, const std::string& source,
                                          const GridGeometry& geometry);

}  // namespace climbcover::io
