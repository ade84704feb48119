#include "climbcover/grid/cell_reduce.hpp"

#include <cctype>
#include <cmath>

#include "climbcover/core/error.hpp"

namespace climbcover {

TieBreak parseTieBreak(const std::string& text) {
  std::string t = text;
  for (auto& c : t) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (t == "majority") return TieBreak::kMajority;
  if (t == "obstacle") return TieBreak::kObstacle;
  throw InputError("--tie-break", "'" + text + "' is not majority or obstacle");
}

std::string tieBreakName(TieBreak t) { return t == TieBreak::kMajority ? "majority" : "obstacle"; }

RoleTable sampleRoles(const LabelTable& labels) {
  RoleTable roles;
  roles.fill(SampleRole::kUnknown);
  for (const auto& info : labels.all())
    roles[info.id] = info.id == label::kEmpty ? SampleRole::kIgnored
                     : info.attached          ? SampleRole::kAttached
                                              : SampleRole::kSkin;
  roles[label::kEmpty] = SampleRole::kIgnored;
  return roles;
}

CellValue reduceCell(const SurfaceSample* first, const SurfaceSample* last, const LabelTable& labels,
                     const ReduceRule& rule) {
  CellValue out;
  // i_f = argmax rho over the cell's samples.
  // A sample without a finite radius carries no surface: skipped like label 0.
  auto usable = [](const SurfaceSample& s) { return s.label != label::kEmpty && std::isfinite(s.rho); };
  const SurfaceSample* best = nullptr;
  for (const SurfaceSample* s = first; s != last; ++s)
    if (usable(*s) && (best == nullptr || s->rho > best->rho)) best = s;
  if (best == nullptr) return out;

  // Fast path, by far the common case: no other label within the tie band.
  const float band = best->rho - rule.tie_tol;
  bool tied = false;
  for (const SurfaceSample* s = first; s != last && !tied; ++s)
    tied = usable(*s) && s->label != best->label && s->rho >= band;

  if (tied) {
    // Candidate labels are those with a sample in the band. Cells hold few
    // samples, so counting votes by rescanning beats a 256-entry histogram
    // that would have to be cleared for every cell.
    LabelId winner = label::kEmpty;
    std::size_t winner_votes = 0;
    bool winner_obstacle = false;
    for (const SurfaceSample* c = first; c != last; ++c) {
      if (!usable(*c) || !(c->rho >= band)) continue;
      bool seen = false;  // count each candidate label once
      for (const SurfaceSample* p = first; p != c && !seen; ++p) seen = p->label == c->label && p->rho >= band;
      if (seen) continue;
      std::size_t votes = 0;
      for (const SurfaceSample* s = first; s != last; ++s) votes += s->label == c->label && usable(*s);
      const bool obstacle = rule.tie_break == TieBreak::kObstacle && !labels.traversable(c->label);
      bool better;
      if (winner == label::kEmpty) better = true;
      else if (obstacle != winner_obstacle) better = obstacle;
      else if (votes != winner_votes) better = votes > winner_votes;
      else better = c->label < winner;
      if (better) {
        winner = c->label;
        winner_votes = votes;
        winner_obstacle = obstacle;
      }
    }
    best = nullptr;  // the winning label's outermost sample gives R and N
    for (const SurfaceSample* s = first; s != last; ++s)
      if (s->label == winner && usable(*s) && (best == nullptr || s->rho > best->rho)) best = s;
  }
  out.rho = best->rho;
  out.label = best->label;
  // N: the normal of the sample that set R. When several samples of the
  // winning label tie for it (points of one smooth surface, whose radii
  // differ only by float noise), their mean normal, so that the noise does
  // not pick one of them.
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  int tied_samples = 0;
  for (const SurfaceSample* s = first; s != last; ++s)
    if (s->label == best->label && usable(*s) && s->rho >= band) {
      sum += s->normal;
      ++tied_samples;
    }
  out.normal = tied_samples > 1 && sum.norm() > 0 ? Eigen::Vector3f(sum.normalized()) : best->normal;
  return out;
}

}  // namespace climbcover
