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
  for (const char* part : {"fuselage", "Wing_L", "door1", "", "a_very_long_part_name_0123456789_with_tail"}) {
    const RuleDecision d = r.classify(part, "material");
    if (!d.drop && !r.labels().find(d.label)) throw InvariantBroken("rules gave a label outside their table");
    if (d.rule.empty()) throw InvariantBroken("a decision without the rule that made it");
  }
  return 0;
}

}  // namespace climbcover::fuzz
