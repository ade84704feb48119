// The FlightGear A330-MRTT from Debian's flightgear-data-ai (tools/fetch-models).
#include <gtest/gtest.h>

#include <filesystem>

#include "climbcover/mesh/mesh_import.hpp"

using namespace climbcover;
namespace fs = std::filesystem;

namespace {
const fs::path kModel = fs::path(CLIMBCOVER_SOURCE_DIR) / "models/a330-mrtt/Models/A330-MRTT.ac";
const fs::path kRules = fs::path(CLIMBCOVER_SOURCE_DIR) / "data/a330-mrtt/rules.yaml";
}  // namespace

TEST(RealModels, A330MrttImportsWithItsRules) {
  if (!fs::exists(kModel)) GTEST_SKIP() << kModel << " is absent: run tools/fetch-models";
  ImportStats st;
  const LabelledMesh m = importMesh(kModel, Rules::load(kRules), {}, &st);
  const Rules rules = Rules::load(kRules);
  std::size_t fuselage = 0, wing = 0, dropped = 0;
  for (const MeshPart& p : m.parts) {
    if (p.dropped) {
      ++dropped;
      continue;
    }
    if (p.label == label::kFuselage) fuselage += p.triangles;
    if (p.label == label::kWing) wing += p.triangles;
  }
  EXPECT_GT(fuselage, 1000u);
  EXPECT_GT(wing, 100u);
  EXPECT_GE(dropped, 1u);  // the engine-intake recesses
  // The fuselage spans about 56 m along x with a 5.6 m section.
  for (const MeshPart& p : m.parts)
    if (p.name == "fuselage") {
      EXPECT_NEAR(p.bbox_max.x() - p.bbox_min.x(), 56.4, 1.0);
      EXPECT_NEAR(p.bbox_max.z() - p.bbox_min.z(), 5.66, 0.2);
    }
  EXPECT_EQ(st.triangles_kept, m.faces.size());
}
