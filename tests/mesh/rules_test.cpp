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

TEST(Rules, PatternsStdRegexCouldNotCompileSafelyAreRefusedWithTheRuleLine) {
  // RE2 has no back-references or look-around, and refuses repeat counts
  // over 1000 and patterns that would compile to more than 1 MB.
  for (const char* pattern :
       {"a{1001}", "((((a{100}){100}){100}){100})", "\\c\\\\11111111111111111111", "(wing)\\1", "wing(?=let)"}) {
    const std::string e = errorOf(std::string("parts:\n  - {match: '") + pattern + "', label: wing}\n");
    EXPECT_EQ(e.rfind("r.yaml:2: invalid regular expression \"" + std::string(pattern) + "\": ", 0), 0u)
        << pattern << ": " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  // Found by fuzz_rules while rules used std::regex: libstdc++ reads the
  // digits of a repeat count into a long without an overflow check. RE2
  // checks, and reads a count too long to be one as text.
  for (const char* pattern : {"a{11111111111111111111}", "a{1,99999999999999999999}"}) {
    const Rules r = Rules::parse(std::string("parts:\n  - {match: '") + pattern + "', label: wing}\n", "r.yaml");
    EXPECT_EQ(r.classify(std::string("x") + pattern, "").label, label::kWing) << pattern;
    EXPECT_TRUE(r.classify("aaaa", "").drop) << pattern;
  }
  // What a user writes is untouched: counts, classes, escapes, anchors,
  // and long digit runs as plain text.
  const Rules r = Rules::parse(
      "parts:\n  - {match: '^door\\d{1,3}$', label: hatch}\n  - {match: 'skin_20240101123456', label: fuselage}\n"
      "  - {match: '\\bwing[-_ ]?(left|right)\\b', label: wing}\n",
      "r.yaml");
  EXPECT_EQ(r.classify("door12", "").label, label::kHatch);
  EXPECT_TRUE(r.classify("door1234", "").drop);
  EXPECT_EQ(r.classify("skin_20240101123456", "").label, label::kFuselage);
  EXPECT_EQ(r.classify("Outer WING-Left", "").label, label::kWing);
  EXPECT_TRUE(r.classify("wingleft2", "").drop);
}

TEST(Rules, APatternThatBacktracksExponentiallyInStdRegexMatchesALongNameAtOnce) {
  // fuzz_rules made std::regex hang on patterns like these against a run of
  // a's (2^n paths); RE2 walks the name once. A return is the oracle: under
  // std::regex this test would not end.
  const Rules r = Rules::parse(
      "parts:\n  - {match: '(a|a)*b', label: wing}\n  - {match: '((a+)+)+c', label: engine}\n"
      "  - {match: '(a*)*(a*)*d', label: window}\ndefault: fuselage\n",
      "r.yaml");
  const std::string run(100000, 'a');
  EXPECT_EQ(r.classify(run, run).label, label::kFuselage);
  EXPECT_EQ(r.classify(run + "b", "").label, label::kWing);
  EXPECT_EQ(r.classify(run + "c", "").label, label::kEngine);
  EXPECT_EQ(r.classify("", run + "d").label, label::kWindow);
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
