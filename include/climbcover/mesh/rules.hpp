// Part rules: which label each named part of a mesh gets.
//
// An ordered list of case-insensitive regular expressions (RE2 syntax: that of
// ECMAScript and PCRE without back-references or look-around) searched in the
// part name and in the material name; the first rule that
// matches wins and either assigns a label or drops the part. Unmatched parts
// get the default. A rules file may also add labels to the paper's table.
//
//   labels:
//     - {name: pylon, color: [200, 120, 40], traversable: false, attached: true}
//   parts:
//     - {match: "gear|light", drop: true}
//     - {match: "fuse|body|fairing", label: fuselage}
//   default: drop          # or a label name
#pragma once
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "climbcover/core/labels.hpp"

namespace climbcover {

struct RuleDecision {
  bool drop = true;
  LabelId label = label::kEmpty;
  std::string rule;  // human description: `rule 3 "wing"` or `default`
};

class Rules {
 public:
  // Parses YAML text; `source` names the file in error messages.
  static Rules parse(const std::string& yaml, const std::string& source);
  static Rules load(const std::filesystem::path& file);
  // Built-in rules for common English part names (the example aircraft's
  // naming), used when no rules file is given.
  static Rules builtin();

  RuleDecision classify(const std::string& part, const std::string& material) const;
  // The same rules, except that a default of `drop` becomes `label`, its
  // decision described as "default (kept to segment)": `prepare --segment auto|geometry`
  // keeps the parts no rule names (a body named "388" or "77W") to segment
  // them, instead of dropping them.
  Rules keepingUnnamed(LabelId label) const;
  const LabelTable& labels() const { return labels_; }
  const std::string& source() const { return source_; }
  std::size_t size() const;

  Rules();
  ~Rules();
  Rules(const Rules&);
  Rules& operator=(const Rules&);
  Rules(Rules&&) noexcept;
  Rules& operator=(Rules&&) noexcept;

 private:
  // Rule (src/mesh/rule.hpp) holds a compiled RE2. parse and classify, the
  // members that need yaml-cpp or RE2, are RulesYaml's (rules_yaml.cpp) and
  // reach the binary through the mesh plugin (mesh/mesh_plugin.hpp); the
  // rest of the class is plain data, compiled everywhere.
  friend struct RulesYaml;
  struct Rule;
  std::vector<Rule> rules_;
  LabelTable labels_ = LabelTable::paper();
  RuleDecision default_;
  std::string source_;
};

}  // namespace climbcover
