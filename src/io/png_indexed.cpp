#include "climbcover/io/png_indexed.hpp"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "deflate_rle.hpp"

namespace climbcover::io {
namespace {

void put32(std::string& out, std::uint32_t v) {
  const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  out.append(b, 4);
}

// length, type, data, CRC of type and data (PNG spec 5.3).
void chunk(std::string& out, const char type[4], const std::uint8_t* data, std::size_t n) {
  put32(out, std::uint32_t(n));
  const std::size_t at = out.size();
  out.append(type, 4);
  if (n) out.append(reinterpret_cast<const char*>(data), n);
  const auto* p = reinterpret_cast<const Bytef*>(out.data() + at);
  put32(out, std::uint32_t(crc32_z(crc32_z(0, nullptr, 0), p, 4 + n)));
}

// Colour -> palette index, open addressing over 512 slots (at most 256 keys:
// never more than half full). Keys are 24-bit colours + 1, 0 = empty.
class Palette {
 public:
  // The index of `c`, added if new; -1 once a 257th colour is met.
  int index(std::uint32_t c) {
    std::size_t s = (c * 2654435761u) >> 23;  // 9 bits
    for (;; s = (s + 1) & 511) {
      if (slot_[s] == c + 1) return int(value_[s]);
      if (slot_[s] == 0) break;
    }
    if (colours_.size() == 256) return -1;
    slot_[s] = c + 1;
    value_[s] = std::uint8_t(colours_.size());
    colours_.push_back(c);
    return int(colours_.size()) - 1;
  }
  // PLTE's bytes: R, G, B per entry.
  std::vector<std::uint8_t> plte() const {
    std::vector<std::uint8_t> b;
    for (std::uint32_t c : colours_) b.insert(b.end(), {std::uint8_t(c >> 16), std::uint8_t(c >> 8), std::uint8_t(c)});
    return b;
  }

 private:
  std::array<std::uint32_t, 512> slot_{};
  std::array<std::uint8_t, 512> value_{};
  std::vector<std::uint32_t> colours_;
};

}  // namespace

std::optional<std::string> encodePngIndexed(const std::uint8_t* bgr, std::size_t stride, int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("encodePngIndexed: empty image");
  const std::size_t w = std::size_t(width);
  // Filtered scanlines: filter byte 2 (up), then each index less the one
  // above it (the row above the first is zeros, PNG spec 9.2), streamed
  // into the deflater row by row: no buffer of the whole image.
  std::vector<std::uint8_t> prev(w, 0), cur(w), filtered(w);
  Palette palette;
  RleDeflater z;
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* p = bgr + std::size_t(y) * stride;
    z.run(2, 1);
    // A row like the one above (most of a figure drawn several pixels per
    // cell) filters to zeros and has the same indices: one memcmp, one run.
    if (y > 0 && std::memcmp(p, p - stride, 3 * w) == 0) {
      z.run(0, w);
      continue;
    }
    // Runs of one colour are most of a figure: look each run up once. And
    // most of a row that differs from the one above does not: blocks of 16
    // pixels equal to the block above take its indices.
    constexpr std::size_t kBlock = 16;
    std::uint32_t last = 0xffffffffu;
    int last_index = 0;
    for (std::size_t x = 0; x < w; ++x, p += 3) {
      if (y > 0 && x % kBlock == 0 && x + kBlock <= w && std::memcmp(p, p - stride, 3 * kBlock) == 0) {
        std::memcpy(&cur[x], &prev[x], kBlock);
        x += kBlock - 1;
        p += 3 * (kBlock - 1);
        continue;
      }
      // Four bytes read at once, the fourth (the next pixel's) masked off;
      // the row's last pixel byte by byte, as it may end the buffer.
      static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the load below assumes a little-endian host");
      std::uint32_t c;
      if (x + 1 < w) {
        std::memcpy(&c, p, 4);
        c &= 0xffffffu;  // little-endian: B, G, R -> 0xRRGGBB
      } else {
        c = std::uint32_t(p[2]) << 16 | std::uint32_t(p[1]) << 8 | p[0];
      }
      if (c != last) {
        last = c;
        last_index = palette.index(c);
        if (last_index < 0) return std::nullopt;
      }
      cur[x] = std::uint8_t(last_index);
    }
    for (std::size_t x = 0; x < w; ++x) filtered[x] = std::uint8_t(cur[x] - prev[x]);
    z.bytes(filtered.data(), w);
    std::swap(prev, cur);
  }
  const std::vector<std::uint8_t> idat = z.finish();

  std::string out("\x89PNG\r\n\x1a\n", 8);
  std::uint8_t ihdr[13] = {};
  for (int k = 0; k < 4; ++k) {
    ihdr[k] = std::uint8_t(std::uint32_t(width) >> (24 - 8 * k));
    ihdr[4 + k] = std::uint8_t(std::uint32_t(height) >> (24 - 8 * k));
  }
  ihdr[8] = 8;  // bit depth
  ihdr[9] = 3;  // colour type: palette; compression, filter, interlace: 0
  chunk(out, "IHDR", ihdr, sizeof ihdr);
  const std::vector<std::uint8_t> plte = palette.plte();
  chunk(out, "PLTE", plte.data(), plte.size());
  chunk(out, "IDAT", idat.data(), idat.size());
  chunk(out, "IEND", nullptr, 0);
  return out;
}

}  // namespace climbcover::io
