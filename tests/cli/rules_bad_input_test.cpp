// Rules::load as a user meets it through `inspect --rules` and `prepare
// --rules` (issue 7, rules files): exit 2, one line naming the file and the
// line where the problem is.
#include "bad_input.hpp"

namespace fs = std::filesystem;
using namespace climbcover::clitest;

TEST(RulesBadInput, EachBrokenRulesFileNamesItsLine) {
  Scratch s;
  const std::string mesh = exampleDir() + "aircraft.obj";
  const struct {
    const char* name;
    const char* text;
    std::vector<std::string> fragments;  // besides the file's path
  } cases[] = {
      {"yaml.yaml", "parts:\n  - {match: fuse, label: fuselage\n", {":3", "invalid YAML"}},
      {"tabs.yaml", "parts:\n\t- {match: fuse, label: fuselage}\n", {"invalid YAML"}},
      {"regex.yaml", "parts:\n  - {match: fuse, label: fuselage}\n  - {match: 'wing(', label: wing}\n",
       {":3", "invalid regular expression \"wing(\""}},
      {"label.yaml", "parts:\n  - {match: fuse, label: spaceship}\n", {":2", "unknown label 'spaceship'", "known: empty"}},
      {"default.yaml", "parts: []\ndefault: spaceship\n", {"unknown label 'spaceship'"}},
      {"colour.yaml",
       "labels:\n  - {name: pylon, color: [200, 120, 40]}\n  - {name: strut, color: [200, 120, 40]}\nparts: []\n",
       {":3", "colour"}},
      {"paper-colour.yaml", "labels:\n  - {name: blue, color: [0, 0, 255]}\nparts: []\n", {":2", "colour"}},
      {"missing.yaml", "labels: []\n", {"missing list 'parts'"}},
  };
  for (const auto& c : cases) {
    const fs::path f = s.file(c.name, c.text);
    std::vector<std::string> want{f.string()};
    want.insert(want.end(), c.fragments.begin(), c.fragments.end());
    SCOPED_TRACE(c.name);
    expectRefused(s, {"inspect", mesh, "--rules", f.string()}, want);
    // prepare loads the rules the same way; once is enough to show it (each run costs a second).
    if (std::string(c.name) == "regex")
      expectRefused(s, {"prepare", mesh, "--rules", f.string(), "-q", "-o", (s / "a").string()}, want);
  }
  expectRefused(s, {"inspect", mesh, "--rules", (s / "absent.yaml").string()}, {(s / "absent.yaml").string()});
  EXPECT_FALSE(fs::exists(s / "a"));
}
