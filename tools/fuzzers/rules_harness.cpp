// Fuzz harness: rules YAML -> Rules::parse, then classify (harness.hpp).
#include "climbcover/core/error.hpp"
#include "climbcover/mesh/rules.hpp"
#include "harness.hpp"

namespace climbcover::fuzz {

int rules(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Rules r;
  try {
    r = Rules::parse(text, "fuzz/rules.yaml");
  } catch (const InputError&) {
    return 0;
  }
  // Accepted rules must classify any part name, and only into their table.
  // RE2 matches in time linear in the name, so a long run of one letter
  // (on which std::regex backtracked for ever: regex-exponential-
  // backtracking-*.yaml) must return as quickly as a short name.
  static const std::string run(4096, 'a');
  for (const std::string& part : {std::string("Wg1"), std::string("fu"), std::string(), std::string("a_"), run}) {
    const RuleDecision d = r.classify(part, run);
    if (!d.drop && !r.labels().find(d.label)) throw InvariantBroken("rules gave a label outside their table");
    if (d.rule.empty()) throw InvariantBroken("a decision without the rule that made it");
  }
  return 0;
}

}  // namespace climbcover::fuzz
