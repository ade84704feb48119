// One part rule of Rules (mesh/rules.hpp). Shared by rules.cpp, compiled into
// the binary without RE2, and rules_yaml.cpp, which makes and matches the
// RE2: a shared_ptr to an incomplete RE2 copies and destroys without its
// definition (its deleter was made where the RE2 was).
#pragma once
#include <memory>
#include <string>

#include "climbcover/mesh/rules.hpp"

namespace re2 {
class RE2;
}

namespace climbcover {

struct Rules::Rule {
  std::string pattern;
  // Shared: RE2 objects cannot be copied, and a compiled one is immutable.
  std::shared_ptr<const re2::RE2> re;
  RuleDecision decision;
};

// What Rules needs of yaml-cpp and RE2 (rules_yaml.cpp): a friend of Rules.
struct RulesYaml {
  static Rules parse(const std::string& text, const std::string& source);
  static RuleDecision classify(const Rules& rules, const std::string& part, const std::string& material);
};

}  // namespace climbcover
