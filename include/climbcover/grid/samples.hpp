// Surface samples grouped by grid cell: what the unfolding reduces.
//
// The paper's rule gets them by binning a cloud (binCloud, binning.hpp);
// the exact surface mode gets them by casting a ray through each cell centre
// and packing the hits (PackedSamples). reduceSurface (surface_reduce.hpp)
// reads either through this interface.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "climbcover/grid/cell_reduce.hpp"

namespace climbcover {

class SampleSource {
 public:
  virtual ~SampleSource() = default;
  // Number of cells; must equal the grid's cells().
  virtual std::size_t cells() const = 0;
  // Replaces `out` with the samples of `cell`. Called concurrently from
  // several threads (each with its own `out`), so it must not mutate shared
  // state.
  virtual void gather(std::size_t cell, std::vector<SurfaceSample>& out) const = 0;
};

// Samples in one array, cell by cell (compressed-row layout): cell k holds
// samples()[offsets()[k] .. offsets()[k+1]).
class PackedSamples final : public SampleSource {
 public:
  PackedSamples() = default;
  // Sequential building: push() the samples of cell 0, endCell(), then of
  // cell 1, endCell(), ... exactly cells times.
  explicit PackedSamples(std::size_t expected_cells) { offsets_.reserve(expected_cells + 1); }
  void push(const SurfaceSample& s) { samples_.push_back(s); }
  void endCell() { offsets_.push_back(samples_.size()); }

  // Parallel building: the caller fills both arrays. Throws
  // std::invalid_argument unless offsets is non-decreasing, starts at 0 and
  // ends at samples.size().
  PackedSamples(std::vector<std::size_t> offsets, std::vector<SurfaceSample> samples);

  std::size_t cells() const override { return offsets_.size() - 1; }
  void gather(std::size_t cell, std::vector<SurfaceSample>& out) const override;
  const std::vector<std::size_t>& offsets() const { return offsets_; }
  const std::vector<SurfaceSample>& samples() const { return samples_; }

 private:
  std::vector<std::size_t> offsets_{0};
  std::vector<SurfaceSample> samples_;
};

}  // namespace climbcover
