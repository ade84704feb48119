// Rules without yaml-cpp and RE2: the plain-data members, and parse and
// classify through rulesBackend() (mesh/mesh_plugin.hpp), which is the
// mesh plugin in the climbcover binary and rules_yaml.cpp directly in the
// plugin itself and in the tests that link climbcover_mesh.
#include "climbcover/mesh/rules.hpp"

#include "climbcover/io/atomic_dir.hpp"
#include "climbcover/mesh/mesh_plugin.hpp"
#include "rule.hpp"

namespace climbcover {

std::size_t Rules::size() const { return rules_.size(); }
Rules::Rules() = default;
Rules::~Rules() = default;
Rules::Rules(const Rules&) = default;
Rules& Rules::operator=(const Rules&) = default;
Rules::Rules(Rules&&) noexcept = default;
Rules& Rules::operator=(Rules&&) noexcept = default;

Rules Rules::parse(const std::string& text, const std::string& source) {
  return mesh_plugin::rulesBackend().parse(text, source);
}

RuleDecision Rules::classify(const std::string& part, const std::string& material) const {
  return mesh_plugin::rulesBackend().classify(*this, part, material);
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

Rules Rules::keepingUnnamed(LabelId label) const {
  Rules r = *this;
  if (r.default_.drop) r.default_ = RuleDecision{false, label, "default (kept to segment)"};  // segment_mesh.cpp
  return r;
}

}  // namespace climbcover
