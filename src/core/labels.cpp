#include "climbcover/core/labels.hpp"

#include <algorithm>
#include <cctype>

#include "climbcover/core/error.hpp"

namespace climbcover {
namespace {
std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

LabelTable LabelTable::paper() {
  LabelTable t;
  // Colours follow Table 1's colour names; empty is black.
  t.labels_ = {
      {label::kEmpty, "empty", {0, 0, 0}, false, false},
      {label::kNose, "nose", {0, 100, 0}, false, false},
      {label::kFuselage, "fuselage", {0, 0, 255}, true, false},
      {label::kWindow, "window", {255, 0, 255}, true, false},
      {label::kEngine, "engine", {128, 128, 128}, false, true},
      {label::kRearStabilizer, "rear_stabilizer", {0, 255, 255}, false, true},
      {label::kWing, "wing", {255, 255, 0}, false, true},
      {label::kWinglet, "winglet", {255, 165, 0}, false, true},
      {label::kHatch, "hatch", {0, 255, 0}, false, false},
  };
  return t;
}

const LabelInfo* LabelTable::find(LabelId id) const {
  auto it = std::lower_bound(labels_.begin(), labels_.end(), id,
                             [](const LabelInfo& l, LabelId v) { return l.id < v; });
  return (it != labels_.end() && it->id == id) ? &*it : nullptr;
}

const LabelInfo* LabelTable::find(const std::string& name) const {
  const std::string n = lower(name);
  for (const auto& l : labels_)
    if (l.name == n) return &l;
  return nullptr;
}

const LabelInfo* LabelTable::findColor(const Rgb& color) const {
  for (const auto& l : labels_)
    if (l.color == color) return &l;
  return nullptr;
}

bool LabelTable::traversable(LabelId id) const {
  const LabelInfo* l = find(id);
  return l != nullptr && l->traversable;
}

std::string LabelTable::name(LabelId id) const {
  const LabelInfo* l = find(id);
  return l ? l->name : "label" + std::to_string(int(id));
}

void LabelTable::add(const LabelInfo& info, const std::string& source) {
  LabelInfo l = info;
  l.name = lower(l.name);
  if (l.name.empty()) throw InputError(source, "label with an empty name");
  for (char c : l.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      throw InputError(source, "label name '" + l.name + "' may hold only letters, digits and '_'");
  if (l.id == label::kEmpty) throw InputError(source, "label id 0 is reserved for 'empty'");
  if (find(l.id)) throw InputError(source, "label id " + std::to_string(int(l.id)) + " is already '" + find(l.id)->name + "'");
  if (find(l.name)) throw InputError(source, "label '" + l.name + "' is defined twice");
  if (const LabelInfo* c = findColor(l.color))
    throw InputError(source, "label '" + l.name + "' has the same colour as '" + c->name + "'");
  labels_.push_back(l);
  std::sort(labels_.begin(), labels_.end(), [](const LabelInfo& a, const LabelInfo& b) { return a.id < b.id; });
}

LabelId LabelTable::nextFreeId(const std::string& source) const {
  for (int id = 9; id <= 255; ++id)
    if (!find(LabelId(id))) return LabelId(id);
  throw InputError(source, "too many labels (at most 255)");
}

bool LabelTable::operator==(const LabelTable& o) const {
  if (labels_.size() != o.labels_.size()) return false;
  for (std::size_t k = 0; k < labels_.size(); ++k) {
    const auto &a = labels_[k], &b = o.labels_[k];
    if (a.id != b.id || a.name != b.name || a.color != b.color || a.traversable != b.traversable ||
        a.attached != b.attached)
      return false;
  }
  return true;
}

}  // namespace climbcover
