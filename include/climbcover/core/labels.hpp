// Semantic labels (the paper's Table 1) and their traversability.
//
// A label is a small integer id stored per cell of the label grid G. Id 0 is
// "empty" (no surface; never traversable). Ids 1..8 are the paper's labels.
// A rules file may add labels with ids 9..255.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace climbcover {

using LabelId = std::uint8_t;
using Rgb = std::array<std::uint8_t, 3>;

// Paper's Table 1 ids, kept as named constants so code never uses magic ints.
namespace label {
inline constexpr LabelId kEmpty = 0;
inline constexpr LabelId kNose = 1;
inline constexpr LabelId kFuselage = 2;
inline constexpr LabelId kWindow = 3;
inline constexpr LabelId kEngine = 4;
inline constexpr LabelId kRearStabilizer = 5;
inline constexpr LabelId kWing = 6;
inline constexpr LabelId kWinglet = 7;
inline constexpr LabelId kHatch = 8;
}  // namespace label

struct LabelInfo {
  LabelId id = 0;
  std::string name;  // lower_snake_case, unique
  Rgb color{0, 0, 0};  // unique per label: the label image is read back by colour
  bool traversable = false;
  // An attached part (wing, engine, stabilizer, winglet) stands off the skin:
  // prepare keeps only its footprint on the skin. Skin labels (nose,
  // fuselage, window, hatch) are false.
  bool attached = false;
};

class LabelTable {
 public:
  // The paper's Table 1 plus id 0 = empty.
  static LabelTable paper();

  const std::vector<LabelInfo>& all() const { return labels_; }
  const LabelInfo* find(LabelId id) const;
  const LabelInfo* find(const std::string& name) const;  // case-insensitive
  const LabelInfo* findColor(const Rgb& color) const;
  bool traversable(LabelId id) const;
  // Name for messages; "label<id>" when unknown.
  std::string name(LabelId id) const;

  // Adds a label; throws InputError naming `source` when the name, id or
  // colour collides with an existing label or the id is 0.
  void add(const LabelInfo& info, const std::string& source);
  // Next id not in use (>= 9); throws when all 255 are taken.
  LabelId nextFreeId(const std::string& source) const;

  bool operator==(const LabelTable& o) const;

 private:
  std::vector<LabelInfo> labels_;  // sorted by id
};

}  // namespace climbcover
