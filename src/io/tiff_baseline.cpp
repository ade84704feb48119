// The reader of plain float TIFFs (tiff_codec.hpp): the files encodeLibtiff
// and OpenCV write, read without libtiff. Anything outside that subset is
// declined, never refused: decodeFloatTiff then gives it to libtiff.
#include <cstring>

#include "image_limits.hpp"
#include "tiff_codec.hpp"

namespace climbcover::io::tiff {
namespace {

constexpr std::uint16_t kShort = 3, kLong = 4;

struct Bytes {
  const std::string& s;
  bool has(std::uint64_t off, std::uint64_t n) const { return off <= s.size() && n <= s.size() - off; }
  std::uint16_t u16(std::uint64_t off) const {
    std::uint16_t v;
    std::memcpy(&v, s.data() + off, 2);
    return v;  // little-endian host and file ("II" checked)
  }
  std::uint32_t u32(std::uint64_t off) const {
    std::uint32_t v;
    std::memcpy(&v, s.data() + off, 4);
    return v;
  }
};

struct Entry {
  std::uint16_t type = 0;
  std::uint32_t count = 0;
  std::uint64_t value_at = 0;  // where the values are: inline, or at the offset
};

// Value k of an entry of SHORTs or LONGs.
bool value(const Bytes& b, const Entry& e, std::uint32_t k, std::uint32_t& out) {
  const std::uint64_t size = e.type == kShort ? 2 : 4;
  if (k >= e.count || !b.has(e.value_at + k * size, size)) return false;
  out = e.type == kShort ? b.u16(e.value_at + k * size) : b.u32(e.value_at + k * size);
  return true;
}

// A SHORT or LONG entry with `count` values, all equal to `want` (when
// given); `out` gets the first.
bool single(const Bytes& b, const Entry& e, bool allow_long, std::uint32_t& out) {
  if (e.count != 1 || (e.type != kShort && !(allow_long && e.type == kLong))) return false;
  return value(b, e, 0, out);
}
bool allEqual(const Bytes& b, const Entry& e, std::uint32_t count, std::uint32_t want) {
  if (e.type != kShort || e.count != count) return false;
  for (std::uint32_t k = 0; k < count; ++k) {
    std::uint32_t v = 0;
    if (!value(b, e, k, v) || v != want) return false;
  }
  return true;
}

}  // namespace

bool decodeBaseline(const std::string& bytes, Image& image) {
  const Bytes b{bytes};
  if (!b.has(0, 8) || bytes.compare(0, 4, "II*\0", 4) != 0) return false;
  const std::uint64_t ifd = b.u32(4);
  if (!b.has(ifd, 2)) return false;
  const std::uint16_t n = b.u16(ifd);
  if (!b.has(ifd + 2, std::uint64_t(n) * 12 + 4) || b.u32(ifd + 2 + std::uint64_t(n) * 12) != 0) return false;
  // The tags encodeLibtiff writes, each once, in ascending order, and no other.
  constexpr std::uint16_t kTags[] = {256, 257, 258, 259, 262, 273, 277, 278, 279, 284, 339};
  constexpr int kCount = int(sizeof kTags / sizeof kTags[0]);
  if (n != kCount) return false;
  Entry e[kCount];
  for (int i = 0; i < kCount; ++i) {
    const std::uint64_t at = ifd + 2 + std::uint64_t(i) * 12;
    if (b.u16(at) != kTags[i]) return false;
    e[i].type = b.u16(at + 2);
    e[i].count = b.u32(at + 4);
    if (e[i].type != kShort && e[i].type != kLong) return false;
    const std::uint64_t size = std::uint64_t(e[i].count) * (e[i].type == kShort ? 2 : 4);
    e[i].value_at = size <= 4 ? at + 8 : b.u32(at + 8);
    if (!b.has(e[i].value_at, size)) return false;
  }
  std::uint32_t w = 0, h = 0, compression = 0, photometric = 0, spp = 0, rps = 0, planar = 0;
  if (!single(b, e[0], true, w) || !single(b, e[1], true, h) || !single(b, e[3], false, compression) ||
      !single(b, e[4], false, photometric) || !single(b, e[6], false, spp) || !single(b, e[7], true, rps) ||
      !single(b, e[9], false, planar))
    return false;
  if (!sizeWithinOpenCvLimits(w, h) || (spp != 1 && spp != 3) || compression != 1 || planar != 1 ||
      photometric != (spp == 3 ? 2u : 1u) || rps == 0 || rps > h)
    return false;
  if (!allEqual(b, e[2], spp, 32) || !allEqual(b, e[10], spp, 3)) return false;  // 32-bit IEEE float
  const std::uint32_t strips = (h + rps - 1) / rps;
  if (e[5].count != strips || e[8].count != strips) return false;
  const std::uint64_t row_bytes = std::uint64_t(w) * spp * 4;
  image.create(int(h), int(w), int(spp), ImageDepth::f32);
  for (std::uint32_t s = 0; s < strips; ++s) {
    std::uint32_t off = 0, count = 0;
    const std::uint32_t rows = std::min(rps, h - s * rps);
    if (!value(b, e[5], s, off) || !value(b, e[8], s, count) || count != rows * row_bytes || !b.has(off, count)) {
      image.release();
      return false;
    }
    for (std::uint32_t r = 0; r < rows; ++r)
      std::memcpy(image.ptr<float>(int(s * rps + r)), bytes.data() + off + r * row_bytes, row_bytes);
  }
  if (spp == 3) swapRedBlue(image);
  return true;
}

}  // namespace climbcover::io::tiff
