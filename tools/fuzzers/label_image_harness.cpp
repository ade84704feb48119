// Fuzz harness: a PNG -> decodeLabelsPng and decodeLabelImage (harness.hpp).
//
// Both readers check every chunk's CRC before libpng sees the bytes, and a
// mutation almost never keeps a CRC right. So when the first byte is odd the
// harness rewrites the CRCs of the mutated chunks first: the mutations then
// reach libpng, OpenCV and our pixel checks instead of stopping at the probe.
#include <array>
#include <limits>

#include "climbcover/core/error.hpp"
#include "climbcover/io/assets_io.hpp"
#include "climbcover/io/label_image.hpp"
#include "harness.hpp"

namespace climbcover::fuzz {
namespace {

std::uint32_t crc32(const unsigned char* p, std::size_t n) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t k = 0; k < 256; ++k) {
      std::uint32_t c = k;
      for (int b = 0; b < 8; ++b) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[k] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (std::size_t k = 0; k < n; ++k) c = table[(c ^ p[k]) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

void fixCrcs(std::string& s) {
  auto* p = reinterpret_cast<unsigned char*>(s.data());
  std::size_t off = 8;
  while (off + 12 <= s.size()) {
    const std::uint32_t len = std::uint32_t(p[off]) << 24 | std::uint32_t(p[off + 1]) << 16 |
                              std::uint32_t(p[off + 2]) << 8 | p[off + 3];
    if (len > s.size() - off - 12) return;
    const std::uint32_t c = crc32(p + off + 4, std::size_t(len) + 4);
    unsigned char* q = p + off + 8 + len;
    q[0] = c >> 24, q[1] = c >> 16, q[2] = c >> 8, q[3] = c;
    off += 12 + std::size_t(len);
  }
}

// The grid the image is read against: 4 rows x 3 columns, a hatch, a window
// and a cell without surface, so transparency, snapping and the
// "traversable label on no surface" rule all have something to act on.
const GridAssets& grid() {
  static const GridAssets g = [] {
    GridAssets a;
    a.resize(GridGeometry::ring(4, 3, 0.5));
    for (std::size_t k = 0; k < a.label.size(); ++k) {
      a.label[k] = label::kFuselage;
      a.radius[k] = 2.0f;
      a.normal[3 * k] = 1.0f;
    }
    a.label[4] = label::kHatch;
    a.label[7] = label::kWindow;
    a.label[11] = label::kEmpty;
    a.radius[11] = std::numeric_limits<float>::quiet_NaN();
    return a;
  }();
  return g;
}

void checkLabels(const std::vector<LabelId>& labels, const GridAssets& g) {
  if (labels.size() != g.geometry.cells()) throw InvariantBroken("decoded label grid has the wrong size");
  for (LabelId l : labels)
    if (!g.labels.find(l)) throw InvariantBroken("decoded a label that is not in the table");
}

}  // namespace

int labelImage(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] & 1) fixCrcs(bytes);
  const bool snap = data[0] & 2;
  const GridAssets& g = grid();
  try {
    checkLabels(io::decodeLabelsPng(bytes, g.geometry, g.labels, "fuzz/labels.png"), g);
  } catch (const InputError&) {
  }
  try {
    const io::DecodedLabelImage d = io::decodeLabelImage(bytes, g, snap, "fuzz/edit.png");
    checkLabels(d.label, g);
    if (d.scale < 1 || d.transparent > d.label.size()) throw InvariantBroken("implausible decode statistics");
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace climbcover::fuzz
