// Fuzz harness: grid.json text -> parseGridJson (see harness.hpp).
#include <cmath>

#include "climbcover/core/error.hpp"
#include "climbcover/io/assets_io.hpp"
#include "harness.hpp"

namespace climbcover::fuzz {

int gridJson(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // A small --max-cells: an accepted header must respect it, and a fuzzer
  // reaches the limit's edge with short numbers.
  io::AssetLimits limits;
  limits.max_cells = 1'000'000;
  io::GridHeader h;
  try {
    h = io::parseGridJson(text, "fuzz/grid.json", limits);
  } catch (const InputError&) {
    return 0;
  }
  // Accepted: the geometry is one the rest of the program can rely on.
  const GridGeometry& g = h.geometry;
  if (g.i_max <= 0 || g.j_max <= 0 || g.cells() > limits.max_cells)
    throw InvariantBroken("accepted a grid size outside the limits");
  if (!std::isfinite(g.dtheta) || !std::isfinite(g.dz) || g.dz <= 0 ||
      std::abs(g.i_max * g.dtheta - 2 * M_PI) > 1e-5)
    throw InvariantBroken("accepted a geometry that does not close on itself");
  if (h.labels.all().empty() || !h.labels.find(label::kEmpty))
    throw InvariantBroken("accepted a label table without the empty label");
  // Every accepted header must write back: the printer must not throw.
  io::AssetsFile a;
  a.grid.geometry = g;
  a.grid.frame = h.frame;
  a.grid.labels = h.labels;
  a.stored_frame = h.stored_frame;
  a.source = h.source;
  a.history = h.history;
  (void)io::gridJsonText(a);
  return 0;
}

}  // namespace climbcover::fuzz
