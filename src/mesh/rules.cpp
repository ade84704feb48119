#include "climbcover/mesh/rules.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <regex>

#include "climbcover/core/error.hpp"
#include "climbcover/io/atomic_dir.hpp"

namespace climbcover {

struct Rules::Rule {
  std::string pattern;
  std::regex re;
  RuleDecision decision;
};

std::size_t Rules::size() const { return rules_.size(); }
Rules::Rules() = default;
Rules::~Rules() = default;
Rules::Rules(const Rules&) = default;
Rules& Rules::operator=(const Rules&) = default;
Rules::Rules(Rules&&) noexcept = default;
Rules& Rules::operator=(Rules&&) noexcept = default;

namespace {

// libstdc++'s regex compiler reads the number of a back-reference (\12) or
// of a repeat count (a{3,12}) into a long without checking for overflow (a
// signed overflow, found by the fuzzer), so such numbers longer than 9
// digits are refused before it sees them. Every backslash counts, escaped or
// not: its escape grammar has corners (\c takes the next character, even a
// backslash) that a second scanner would get wrong. Nothing in a part name
// needs ten digits after a backslash or a brace.
std::string numberTooLong(const std::string& pattern) {
  for (std::size_t k = 0; k < pattern.size(); ++k) {
    const char c = pattern[k];
    if (c != '\\' && c != '{' && c != ',') continue;
    std::size_t e = k + 1;
    while (e < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[e]))) ++e;
    if (e - k - 1 > 9)
      return "the number " + pattern.substr(k + 1, 12) + "... after '" + std::string(1, c) + "' is too large";
  }
  return "";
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

Rules Rules::parse(const std::string& text, const std::string& source) {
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
      Rule rule;
      rule.pattern = parseString(n, "match", source);
      const std::string desc = "rule " + std::to_string(index) + " \"" + rule.pattern + "\"";
      if (const std::string why = numberTooLong(rule.pattern); !why.empty())
        throw InputError(where(source, n), "invalid regular expression \"" + rule.pattern + "\": " + why);
      try {
        rule.re = std::regex(rule.pattern, std::regex::ECMAScript | std::regex::icase | std::regex::optimize);
      } catch (const std::regex_error& e) {
        throw InputError(where(source, n), "invalid regular expression \"" + rule.pattern + "\": " + e.what());
      }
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

Rules Rules::load(const std::filesystem::path& file) { return parse(io::readFile(file), file.string()); }

Rules Rules::builtin() {
  // Order matters: specific names before the generic ones they contain
  // (winglet before wing, door before fuselage).
  return parse(R"(parts:
  - {match: "gear|light|antenna|probe|pitot|wheel|tyre|tire", drop: true}
  - {match: "door|hatch|panel_access", label: hatch}
  - {match: "window", label: window}
  - {match: "radome|nose", label: nose}
  - {match: "fuse|body|fairing|tail_cone|tailcone", label: fuselage}
  - {match: "winglet|sharklet", label: winglet}
  - {match: "wing|flap|aileron|slat|spoiler", label: wing}
  - {match: "engine|pylon|nacelle|fan|cowl", label: engine}
  - {match: "stabili[sz]er|fin|rudder|elevator|tail", label: rear_stabilizer}
default: drop
)",
               "built-in rules");
}

int Rules::match(const std::string& part, const std::string& material) const {
  for (std::size_t k = 0; k < rules_.size(); ++k) {
    const std::regex& re = rules_[k].re;
    if (std::regex_search(part, re) || (!material.empty() && std::regex_search(material, re))) return int(k);
  }
  return -1;
}

const RuleDecision& Rules::decision(int index) const {
  return index >= 0 && std::size_t(index) < rules_.size() ? rules_[std::size_t(index)].decision : default_;
}

RuleDecision Rules::classify(const std::string& part, const std::string& material) const {
  return decision(match(part, material));
}

}  // namespace climbcover
