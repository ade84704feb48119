#include "climbcover/grid/samples.hpp"

#include <stdexcept>

namespace climbcover {

PackedSamples::PackedSamples(std::vector<std::size_t> offsets, std::vector<SurfaceSample> samples)
    : offsets_(std::move(offsets)), samples_(std::move(samples)) {
  if (offsets_.empty() || offsets_.front() != 0 || offsets_.back() != samples_.size())
    throw std::invalid_argument("PackedSamples: offsets must run from 0 to the number of samples");
  for (std::size_t k = 1; k < offsets_.size(); ++k)
    if (offsets_[k] < offsets_[k - 1]) throw std::invalid_argument("PackedSamples: offsets must not decrease");
}

void PackedSamples::gather(std::size_t cell, std::vector<SurfaceSample>& out) const {
  out.assign(samples_.begin() + std::ptrdiff_t(offsets_[cell]), samples_.begin() + std::ptrdiff_t(offsets_[cell + 1]));
}

}  // namespace climbcover
