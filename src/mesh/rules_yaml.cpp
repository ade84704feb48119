// The members of Rules that need yaml-cpp and RE2 (rule.hpp): built into the
// mesh plugin and the tests, never into the climbcover binary, which reaches
// them through rulesBackend() (mesh/mesh_plugin.hpp).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <memory>

#include <re2/re2.h>

#include "climbcover/core/error.hpp"
#include "rule.hpp"

namespace climbcover {

namespace {

// RE2, not std::regex: RE2 matches in time linear in the name whatever the
// pattern, and bounds the memory a pattern may compile to. libstdc++'s
// std::regex backtracks exponentially on patterns like (a|a)*b, cannot be
// interrupted, and overflows a long on long repeat and back-reference
// numbers; the fuzzer found all three in rules files. What RE2 gives up,
// back-references and look-around, no part-name rule needs.
std::shared_ptr<const re2::RE2> compile(const std::string& pattern) {
  re2::RE2::Options o;
  o.set_case_sensitive(false);
  o.set_log_errors(false);  // the error goes into our one-line message instead
  o.set_max_mem(std::int64_t(1) << 20);  // 1 MB: part-name patterns need a few KB
  return std::make_shared<const re2::RE2>(pattern, o);
}

std::string where(const std::string& source, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? source + ":" + std::to_string(m.line + 1) : source;
}

Rgb parseColor(const YAML::Node& n, const std::string& source) {
  if (!n.IsSequence() || n.size() != 3) throw InputError(where(source, n), "'color' must be [r, g, b]");
  Rgb c{};
  for (std::size_t k = 0; k < 3; ++k) {
    int v = -1;
    try {
      v = n[k].as<int>();
    } catch (const YAML::Exception&) {
    }
    if (v < 0 || v > 255) throw InputError(where(source, n), "colour components must be integers from 0 to 255");
    c[k] = std::uint8_t(v);
  }
  return c;
}

bool parseBool(const YAML::Node& n, const char* key, bool fallback, const std::string& source) {
  if (!n[key]) return fallback;
  try {
    return n[key].as<bool>();
  } catch (const YAML::Exception&) {
    throw InputError(where(source, n[key]), std::string("'") + key + "' must be true or false");
  }
}

std::string parseString(const YAML::Node& n, const char* key, const std::string& source) {
  if (!n[key] || !n[key].IsScalar()) throw InputError(where(source, n), std::string("missing '") + key + "'");
  return n[key].as<std::string>();
}

RuleDecision labelDecision(const LabelTable& t, const std::string& name, const YAML::Node& n,
                           const std::string& source, const std::string& rule) {
  const LabelInfo* l = t.find(name);
  if (!l) {
    std::string known;
    for (const auto& k : t.all()) known += (known.empty() ? "" : ", ") + k.name;
    throw InputError(where(source, n), "unknown label '" + name + "' (known: " + known + ")");
  }
  return {false, l->id, rule};
}

}  // namespace

Rules RulesYaml::parse(const std::string& text, const std::string& source) {
  Rules r;
  r.source_ = source;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1), "invalid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(source, "expected a map with 'parts' (and optionally 'labels', 'default')");
  for (const auto& kv : root) {
    // A key can be any YAML node ("? [a, b]: c"); only plain names are ours.
    if (!kv.first.IsScalar())
      throw InputError(where(source, kv.first), "keys must be plain names (expected parts, labels, default)");
    const std::string key = kv.first.Scalar();
    if (key != "parts" && key != "labels" && key != "default")
      throw InputError(where(source, kv.first), "unknown key '" + key + "' (expected parts, labels, default)");
  }
  try {
    if (const YAML::Node labels = root["labels"]) {
      if (!labels.IsSequence()) throw InputError(where(source, labels), "'labels' must be a list");
      for (const auto& n : labels) {
        if (!n.IsMap()) throw InputError(where(source, n), "each label must be a map {name, color, traversable}");
        LabelInfo info;
        info.name = parseString(n, "name", source);
        info.color = n["color"] ? parseColor(n["color"], source)
                                : throw InputError(where(source, n), "label '" + info.name + "' has no 'color'");
        info.traversable = parseBool(n, "traversable", false, source);
        info.attached = parseBool(n, "attached", false, source);
        if (n["id"]) {
          int id = -1;
          try {
            id = n["id"].as<int>();
          } catch (const YAML::Exception&) {
          }
          if (id < 1 || id > 255) throw InputError(where(source, n["id"]), "label id must be from 1 to 255");
          info.id = LabelId(id);
        } else {
          info.id = r.labels_.nextFreeId(source);
        }
        r.labels_.add(info, where(source, n));
      }
    }
    const YAML::Node parts = root["parts"];
    if (!parts || !parts.IsSequence()) throw InputError(source, "missing list 'parts'");
    int index = 0;
    for (const auto& n : parts) {
      ++index;
      if (!n.IsMap()) throw InputError(where(source, n), "each part rule must be a map {match, label} or {match, drop}");
      Rules::Rule rule;
      rule.pattern = parseString(n, "match", source);
      const std::string desc = "rule " + std::to_string(index) + " \"" + rule.pattern + "\"";
      rule.re = compile(rule.pattern);
      if (!rule.re->ok())
        throw InputError(where(source, n), "invalid regular expression \"" + rule.pattern + "\": " + rule.re->error());
      const bool drop = parseBool(n, "drop", false, source);
      if (drop == bool(n["label"]))
        throw InputError(where(source, n), desc + " needs exactly one of 'label' or 'drop: true'");
      rule.decision = drop ? RuleDecision{true, label::kEmpty, desc}
                           : labelDecision(r.labels_, parseString(n, "label", source), n, source, desc);
      r.rules_.push_back(std::move(rule));
    }
    const YAML::Node def = root["default"];
    const std::string d = def ? def.as<std::string>() : std::string("drop");
    r.default_ = d == "drop" ? RuleDecision{true, label::kEmpty, "default"}
                             : labelDecision(r.labels_, d, def, source, "default");
  } catch (const YAML::Exception& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1), "invalid rules: " + e.msg);
  }
  return r;
}

RuleDecision RulesYaml::classify(const Rules& rules, const std::string& part, const std::string& material) {
  for (const Rules::Rule& r : rules.rules_)
    if (re2::RE2::PartialMatch(part, *r.re) || (!material.empty() && re2::RE2::PartialMatch(material, *r.re)))
      return r.decision;
  return rules.default_;
}

}  // namespace climbcover
