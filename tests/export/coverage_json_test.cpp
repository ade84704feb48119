// Reading a coverage result's unscanned patches: every cell once, in file
// order; a broken file is an InputError naming it.
#include "climbcover/export/coverage_json.hpp"

#include <gtest/gtest.h>

#include "climbcover/core/error.hpp"

namespace climbcover {
namespace {

TEST(CoverageJson, UnscannedCellsInFileOrderWithoutRepeats) {
  const GridGeometry g = GridGeometry::ring(10, 8, 0.2);
  const auto cells = io::readUnscannedCells(
      R"({"skin_area_m2": 3, "unscanned_patches": [{"area_m2": 1, "cells": [[1, 2], [1, 3]]}, {"cells": [[1, 3], [9, 7]]}]})",
      "coverage.json", g);
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[0], (CellIndex{1, 2}));
  EXPECT_EQ(cells[1], (CellIndex{1, 3}));
  EXPECT_EQ(cells[2], (CellIndex{9, 7}));
  EXPECT_TRUE(io::readUnscannedCells(R"({"unscanned_patches": []})", "c", g).empty());
}

TEST(CoverageJson, BrokenFilesAreNamedWithWhatIsWrong) {
  const GridGeometry g = GridGeometry::ring(10, 8, 0.2);
  const std::pair<const char*, const char*> cases[] = {
      {"{", "not valid JSON"},
      {"[]", "unscanned_patches"},
      {R"({"unscanned_patches": 3})", "unscanned_patches"},
      {R"({"unscanned_patches": [{}]})", "\"cells\""},
      {R"({"unscanned_patches": [{"cells": [[1]]}]})", "[i, j]"},
      {R"({"unscanned_patches": [{"cells": [[1.5, 2]]}]})", "[i, j]"},
      {R"({"unscanned_patches": [{"cells": [[10, 0]]}]})", "outside the 10 x 8 grid"},
      {R"({"unscanned_patches": [{"cells": [[0, -1]]}]})", "outside"},
  };
  for (const auto& [text, want] : cases) {
    try {
      io::readUnscannedCells(text, "plan/coverage.json", g);
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("plan/coverage.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << text << " -> " << e.what();
    }
  }
}

}  // namespace
}  // namespace climbcover
