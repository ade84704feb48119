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
  // The names are kept to three characters: std::regex backtracks
  // exponentially on some patterns ((a|a)*b) and cannot be interrupted, so
  // with longer names the fuzzer reports, as timeouts, what the product
  // stops by matching in a child process under a deadline
  // (ImportSettings::match_timeout_s, AssimpIsolated.APatternThatBacktracks...).
  for (const char* part : {"Wg1", "fu", "", "a_"}) {
    const RuleDecision d = r.classify(part, "m");
    if (!d.drop && !r.labels().find(d.label)) throw InvariantBroken("rules gave a label outside their table");
    if (d.rule.empty()) throw InvariantBroken("a decision without the rule that made it");
  }
  return 0;
}

}  // namespace climbcover::fuzz
