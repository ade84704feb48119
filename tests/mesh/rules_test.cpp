#include "climbcover/mesh/rules.hpp"

#include <gtest/gtest.h>

#include "climbcover/core/error.hpp"

using namespace climbcover;

namespace {
std::string errorOf(const std::string& yaml) {
  try {
    Rules::parse(yaml, "r.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Rules, FirstMatchWinsCaseInsensitive) {
  const Rules r = Rules::parse(R"(parts:
  - {match: "winglet", label: winglet}
  - {match: "wing", label: wing}
  - {match: "GEAR", drop: true}
default: fuselage
)",
                               "r.yaml");
  EXPECT_EQ(r.classify("Left_Winglet", "").label, label::kWinglet);  // earlier rule wins over "wing"
  EXPECT_FALSE(r.classify("Left_Winglet", "").drop);
  EXPECT_EQ(r.classify("WING_R", "").label, label::kWing);
  EXPECT_TRUE(r.classify("nose_gear", "").drop);
  const RuleDecision d = r.classify("cabin", "");
  EXPECT_FALSE(d.drop);
  EXPECT_EQ(d.label, label::kFuselage);
  EXPECT_EQ(d.rule, "default");
}

TEST(Rules, MaterialNameIsMatchedToo) {
  const Rules r = Rules::parse("parts:\n  - {match: 'glass', label: window}\ndefault: drop\n", "r.yaml");
  EXPECT_EQ(r.classify("object12", "cockpit_glass").label, label::kWindow);
  EXPECT_TRUE(r.classify("object12", "paint").drop);
}

TEST(Rules, DefaultIsDropWhenAbsent) {
  const Rules r = Rules::parse("parts:\n  - {match: 'fuse', label: fuselage}\n", "r.yaml");
  EXPECT_TRUE(r.classify("engine", "").drop);
  EXPECT_EQ(r.size(), 1u);
}

TEST(Rules, ExtraLabelsGetFreeIdsAndCanBeUsed) {
  const Rules r = Rules::parse(R"(labels:
  - {name: pylon, color: [200, 120, 40], traversable: false, attached: true}
  - {name: antenna_base, color: [10, 20, 30]}
parts:
  - {match: "pylon", label: pylon}
default: drop
)",
                               "r.yaml");
  const LabelInfo* p = r.labels().find("pylon");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->id, 9);
  EXPECT_TRUE(p->attached);
  EXPECT_FALSE(p->traversable);
  EXPECT_EQ(r.labels().find("antenna_base")->id, 10);
  EXPECT_EQ(r.classify("pylon_left", "").label, 9);
}

TEST(Rules, BadRulesAreClearErrorsNamingTheFile) {
  const std::string cases[] = {
      "parts: [ {match: 'a', label: fuselage}",          // invalid YAML
      "parts:\n  - {match: '(unclosed', label: wing}\n",  // invalid regex
      "parts:\n  - {match: 'a', label: spaceship}\n",     // unknown label
      "parts:\n  - {match: 'a'}\n",                       // neither label nor drop
      "parts:\n  - {match: 'a', label: wing, drop: true}\n",
      "labels:\n  - {name: blue2, color: [0, 0, 255]}\nparts: []\n",  // duplicated colour (fuselage's)
      "labels:\n  - {name: x, color: [0, 0, 256]}\nparts: []\n",
      "labels:\n  - {name: wing, color: [1, 2, 3]}\nparts: []\n",  // duplicated name
      "parts:\n  - {match: 'a', label: wing}\ndefault: spaceship\n",
      "prts: []\n",
      "- just a list\n",
      "? [parts, labels]\n: []\n",  // a key that is not a name (found by fuzz_rules)
      "",
  };
  for (const auto& c : cases) {
    const std::string e = errorOf(c);
    EXPECT_NE(e.find("r.yaml"), std::string::npos) << "no clear error for:\n" << c << "\ngot: " << e;
  }
  EXPECT_NE(errorOf("parts:\n  - {match: '(unclosed', label: wing}\n").find("regular expression"), std::string::npos);
  EXPECT_NE(errorOf("parts:\n  - {match: 'a', label: spaceship}\n").find("spaceship"), std::string::npos);
  EXPECT_NE(errorOf("\n\nparts: [ {match: 'a'").find("r.yaml:"), std::string::npos);  // with a line number
}

TEST(Rules, NumbersThatWouldOverflowTheRegexCompilerAreRefused) {
  // Found by fuzz_rules: libstdc++ reads \<digits> and {<digits>} into a
  // long without an overflow check.
  for (const char* pattern : {"\\1111111111111111111111", "a{11111111111111111111}", "a{1,99999999999999999999}"}) {
    const std::string e = errorOf(std::string("parts:\n  - {match: '") + pattern + "', label: wing}\n");
    EXPECT_EQ(e.rfind("r.yaml:2: invalid regular expression", 0), 0u) << pattern << ": " << e;
    EXPECT_NE(e.find("is too large"), std::string::npos) << pattern << ": " << e;
  }
  // Through \c, which takes the next character (a backslash here) as its
  // own, the digits still reach the compiler as a back-reference.
  EXPECT_NE(errorOf("parts:\n  - {match: '\\c\\\\11111111111111111111', label: wing}\n").find("is too large"),
            std::string::npos);
  // What a user writes is untouched: counts, escapes, and long digit runs
  // as plain text.
  const Rules r = Rules::parse(
      "parts:\n  - {match: 'door\\d{1,3}', label: hatch}\n  - {match: 'skin_20240101123456', label: fuselage}\n",
      "r.yaml");
  EXPECT_EQ(r.classify("door12", "").label, label::kHatch);
  EXPECT_EQ(r.classify("skin_20240101123456", "").label, label::kFuselage);
}

TEST(Rules, BuiltinRulesLabelCommonNames) {
  const Rules r = Rules::builtin();
  EXPECT_EQ(r.classify("fuselage", "").label, label::kFuselage);
  EXPECT_EQ(r.classify("door_left_1", "").label, label::kHatch);
  EXPECT_EQ(r.classify("winglet_right", "").label, label::kWinglet);
  EXPECT_EQ(r.classify("wing_left", "").label, label::kWing);
  EXPECT_EQ(r.classify("vertical_stabilizer", "").label, label::kRearStabilizer);
  EXPECT_TRUE(r.classify("main_gear", "").drop);
}
