#include "image_probe.hpp"

#include <array>
#include <cctype>
#include <cstring>

#include "climbcover/core/error.hpp"

namespace climbcover::io::detail {
namespace {

std::uint32_t be32(const unsigned char* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | std::uint32_t(p[3]);
}

std::uint32_t crc32(const unsigned char* p, std::size_t n) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (std::size_t k = 0; k < n; ++k) c = table[(c ^ p[k]) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

// Bounds-checked little/big-endian reads of a TIFF buffer.
struct TiffReader {
  const std::string& b;
  bool little;
  const std::string& source;
  std::uint32_t u16(std::size_t off) const {
    need(off, 2);
    const auto* p = reinterpret_cast<const unsigned char*>(b.data()) + off;
    return little ? std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 : std::uint32_t(p[0]) << 8 | std::uint32_t(p[1]);
  }
  std::uint32_t u32(std::size_t off) const {
    need(off, 4);
    const auto* p = reinterpret_cast<const unsigned char*>(b.data()) + off;
    return little ? std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24
                  : be32(p);
  }
  void need(std::size_t off, std::size_t n) const {
    if (off > b.size() || b.size() - off < n) throw InputError(source, "truncated TIFF (header points past the end)");
  }
};

}  // namespace

std::string pngColorTypeName(int color_type) {
  switch (color_type) {
    case 0: return "greyscale";
    case 2: return "RGB";
    case 3: return "palette (indexed-colour)";
    case 4: return "greyscale with alpha";
    case 6: return "RGBA (with alpha)";
    default: return "unknown colour type " + std::to_string(color_type);
  }
}

PngInfo probePng(const std::string& bytes, const std::string& source) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t n = bytes.size();
  if (n == 0) throw InputError(source, "is empty (expected a PNG image)");
  if (n < 8 || std::memcmp(p, sig, 8) != 0) throw InputError(source, "is not a PNG file (bad signature)");
  PngInfo info;
  std::size_t off = 8;
  bool first = true, idat = false, iend = false;
  while (!iend) {
    if (n - off < 12) throw InputError(source, "truncated PNG (ends inside a chunk header; no IEND chunk)");
    const std::uint32_t len = be32(p + off);
    if (len > 0x7fffffffu || n - off - 12 < len) throw InputError(source, "truncated PNG (a chunk runs past the end of the file)");
    const unsigned char* type = p + off + 4;
    std::string name(reinterpret_cast<const char*>(type), 4);
    for (auto& c : name)
      if (!std::isalpha(static_cast<unsigned char>(c))) c = '?';  // only letters are valid chunk types
    if (crc32(type, len + 4) != be32(p + off + 8 + len))
      throw InputError(source, "corrupt PNG (CRC mismatch in chunk '" + name + "')");
    const unsigned char* data = p + off + 8;
    if (first) {
      if (name != "IHDR" || len != 13) throw InputError(source, "corrupt PNG (first chunk is not IHDR)");
      info.width = be32(data);
      info.height = be32(data + 4);
      info.bit_depth = data[8];
      info.color_type = data[9];
      if (info.width == 0 || info.height == 0) throw InputError(source, "PNG has zero width or height");
      first = false;
    } else if (name == "IDAT") {
      idat = true;
    } else if (name == "tRNS") {
      info.has_trns = true;
    } else if (name == "IEND") {
      iend = true;
    }
    off += 12 + std::size_t(len);
  }
  if (!idat) throw InputError(source, "corrupt PNG (no image data)");
  return info;
}

TiffInfo probeTiff(const std::string& bytes, const std::string& source) {
  if (bytes.empty()) throw InputError(source, "is empty (expected a TIFF image)");
  if (bytes.size() < 8) throw InputError(source, "is not a TIFF file (too short)");
  bool little;
  if (bytes.compare(0, 2, "II") == 0)
    little = true;
  else if (bytes.compare(0, 2, "MM") == 0)
    little = false;
  else
    throw InputError(source, "is not a TIFF file (bad byte-order mark)");
  TiffReader r{bytes, little, source};
  const std::uint32_t magic = r.u16(2);
  if (magic == 43) throw InputError(source, "is a BigTIFF; expected a classic TIFF");
  if (magic != 42) throw InputError(source, "is not a TIFF file (bad magic number)");
  const std::size_t ifd = r.u32(4);
  const std::uint32_t entries = r.u16(ifd);
  TiffInfo t;
  bool have_w = false, have_h = false;
  for (std::uint32_t k = 0; k < entries; ++k) {
    const std::size_t e = ifd + 2 + 12 * std::size_t(k);
    const std::uint32_t tag = r.u16(e), type = r.u16(e + 2), count = r.u32(e + 4);
    // SHORT (3) or LONG (4) scalar values live in the entry itself; for a
    // per-sample array longer than 4 bytes the entry holds its offset, and
    // the first element is enough (we require all samples alike anyway).
    auto value = [&]() -> std::uint32_t {
      if (count == 0) throw InputError(source, "corrupt TIFF (empty tag " + std::to_string(tag) + ")");
      if (type == 3) return count <= 2 ? r.u16(e + 8) : r.u16(r.u32(e + 8));
      if (type == 4) return count <= 1 ? r.u32(e + 8) : r.u32(r.u32(e + 8));
      throw InputError(source, "corrupt TIFF (tag " + std::to_string(tag) + " has unexpected type " +
                                   std::to_string(type) + ")");
    };
    switch (tag) {
      case 256: t.width = value(); have_w = true; break;
      case 257: t.height = value(); have_h = true; break;
      case 258: t.bits_per_sample = int(value()); break;
      case 277: t.samples_per_pixel = int(value()); break;
      case 339: t.sample_format = int(value()); break;
      case 259: t.compression = int(value()); break;
      default: break;
    }
  }
  if (!have_w || !have_h || t.width == 0 || t.height == 0) throw InputError(source, "TIFF has no width or height");
  return t;
}

std::string tiffSampleName(const TiffInfo& t) {
  const std::string kind = t.sample_format == 3   ? "float"
                           : t.sample_format == 2 ? "signed integer"
                           : t.sample_format == 1 ? "unsigned integer"
                                                  : "sample format " + std::to_string(t.sample_format);
  return std::to_string(t.bits_per_sample) + "-bit " + kind;
}

}  // namespace climbcover::io::detail
