#include "climbcover/core/labels.hpp"

#include <gtest/gtest.h>

#include <set>

#include "climbcover/core/error.hpp"

using namespace climbcover;

TEST(LabelTable, PaperTableHasTable1Traversability) {
  const LabelTable t = LabelTable::paper();
  ASSERT_EQ(t.all().size(), 9u);
  EXPECT_TRUE(t.traversable(label::kFuselage));
  EXPECT_TRUE(t.traversable(label::kWindow));
  for (LabelId id : {label::kEmpty, label::kNose, label::kEngine, label::kRearStabilizer, label::kWing,
                     label::kWinglet, label::kHatch})
    EXPECT_FALSE(t.traversable(id)) << t.name(id);
  EXPECT_EQ(t.find("Rear_Stabilizer")->id, label::kRearStabilizer);
  EXPECT_FALSE(t.traversable(200));  // unknown ids are never traversable
}

TEST(LabelTable, ColoursAndNamesAreUnique) {
  const LabelTable t = LabelTable::paper();
  std::set<Rgb> colours;
  std::set<std::string> names;
  for (const auto& l : t.all()) {
    colours.insert(l.color);
    names.insert(l.name);
    EXPECT_EQ(t.findColor(l.color)->id, l.id);
  }
  EXPECT_EQ(colours.size(), t.all().size());
  EXPECT_EQ(names.size(), t.all().size());
}

TEST(LabelTable, AddRejectsCollisions) {
  LabelTable t = LabelTable::paper();
  EXPECT_THROW(t.add({9, "Fuselage", {1, 2, 3}, true}, "r.yaml"), InputError);
  EXPECT_THROW(t.add({2, "pylon", {1, 2, 3}, false}, "r.yaml"), InputError);
  EXPECT_THROW(t.add({9, "pylon", {0, 0, 255}, false}, "r.yaml"), InputError);
  EXPECT_THROW(t.add({0, "pylon", {1, 2, 3}, false}, "r.yaml"), InputError);
  EXPECT_THROW(t.add({9, "py lon", {1, 2, 3}, false}, "r.yaml"), InputError);
  EXPECT_EQ(t.nextFreeId("r.yaml"), 9);
  t.add({9, "Pylon", {1, 2, 3}, false}, "r.yaml");
  EXPECT_EQ(t.find("pylon")->id, 9);
  EXPECT_EQ(t.nextFreeId("r.yaml"), 10);
  try {
    t.add({10, "pylon2", {1, 2, 3}, false}, "r.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("r.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("pylon"), std::string::npos);
  }
}
