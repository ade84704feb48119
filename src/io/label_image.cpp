// Label image export and import (see label_image.hpp for the rules).
#include "climbcover/io/label_image.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include "climbcover/core/error.hpp"
#include "climbcover/io/assets_io.hpp"
#include "climbcover/io/atomic_dir.hpp"
#include "climbcover/io/image_codec.hpp"
#include "climbcover/io/imaging_plugin.hpp"
#include "cell_text.hpp"
#include "image_probe.hpp"

namespace fs = std::filesystem;

namespace climbcover::io {
namespace {

std::string pngBytes(const Image& m, const char* what) {
  try {
    return encodePng(m, 6);
  } catch (const ImageCodecError& e) {
    throw std::runtime_error(std::string("cannot encode ") + what + ": " + e.what());
  }
}

using detail::cellText;
using detail::rgbText;

// One decoded pixel: its RGB and whether alpha is 0.
struct Pixel {
  Rgb rgb{};
  bool clear = false;
};

// Any PNG OpenCV decodes with IMREAD_UNCHANGED, as RGB + "alpha is 0".
// OpenCV (libpng) already expands palette to RGB(A) and 1/2/4-bit grey to
// 8-bit; 16-bit samples stay 16-bit and are accepted only when exact.
std::vector<Pixel> toPixels(const Image& m, const std::string& source) {
  const int ch = m.channels();
  if (ch < 1 || ch > 4) throw InputError(source, "decodes to " + std::to_string(ch) + " channels; expected RGB");
  const bool wide = m.depth() == ImageDepth::u16;
  if (!wide && m.depth() != ImageDepth::u8) throw InputError(source, "has an unsupported sample type; expected an 8-bit PNG");
  std::vector<Pixel> out(std::size_t(m.rows) * std::size_t(m.cols));
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c) {
      std::array<int, 4> s{0, 0, 0, 255};
      for (int k = 0; k < ch; ++k) {
        int v = wide ? m.ptr<std::uint16_t>(r)[c * ch + k] : m.ptr<std::uint8_t>(r)[c * ch + k];
        if (wide) {
          // An 8-bit value v saved at 16 bits is v * 257; anything else is a
          // colour no label has, and rounding it would be a silent guess.
          if (v % 257 != 0)
            throw InputError(source, "is a 16-bit PNG whose sample " + std::to_string(v) + " at " + cellText(r, c) +
                                         " is not an 8-bit value (v * 257); save it as 8-bit RGB");
          v /= 257;
        }
        s[std::size_t(k)] = v;
      }
      Pixel& p = out[std::size_t(r) * std::size_t(m.cols) + std::size_t(c)];
      if (ch <= 2) {  // grey (+ alpha)
        p.rgb = {std::uint8_t(s[0]), std::uint8_t(s[0]), std::uint8_t(s[0])};
        p.clear = ch == 2 && s[1] == 0;
      } else {  // OpenCV order is BGR(A)
        p.rgb = {std::uint8_t(s[2]), std::uint8_t(s[1]), std::uint8_t(s[0])};
        p.clear = ch == 4 && s[3] == 0;
      }
    }
  return out;
}

std::uint32_t key(const Rgb& c) { return std::uint32_t(c[0]) << 16 | std::uint32_t(c[1]) << 8 | c[2]; }

const LabelInfo& nearest(const LabelTable& t, const Rgb& c) {
  const LabelInfo* best = &t.all().front();
  long best_d = LONG_MAX;
  for (const auto& l : t.all()) {
    long d = 0;
    for (int k = 0; k < 3; ++k) d += long(int(l.color[k]) - int(c[k])) * long(int(l.color[k]) - int(c[k]));
    if (d < best_d) best_d = d, best = &l;  // all() is sorted by id: ties keep the lower id
  }
  return *best;
}

}  // namespace

std::string encodeLabelImage(const GridAssets& grid, int scale) {
  if (scale < 1) throw std::invalid_argument("label image scale must be >= 1");
  // Scale 1 is labels.png itself, byte for byte.
  if (scale == 1) return encodeLabelsPng(grid);
  const GridGeometry& g = grid.geometry;
  if (std::int64_t(g.i_max) * scale > INT_MAX / 4 || std::int64_t(g.j_max) * scale > INT_MAX / 4)
    throw std::invalid_argument("label image scale " + std::to_string(scale) + " is too large for this grid");
  std::array<std::array<std::uint8_t, 3>, 256> lut{};  // BGR, as the codec takes it
  for (const auto& l : grid.labels.all()) lut[l.id] = {l.color[2], l.color[1], l.color[0]};
  encodeLabelsPng(grid);  // validates every label against the table, as at scale 1
  Image m(g.i_max * scale, g.j_max * scale, 3, ImageDepth::u8);
  for (int r = 0; r < m.rows; ++r) {
    std::uint8_t* row = m.ptr(r);
    for (int c = 0; c < m.cols; ++c) {
      const auto& bgr = lut[grid.label[g.index(r / scale, c / scale)]];
      std::copy(bgr.begin(), bgr.end(), row + 3 * c);
    }
  }
  return pngBytes(m, "label image");
}

std::string labelPaletteGpl(const LabelTable& labels, const std::string& name) {
  std::string s = "GIMP Palette\nName: " + name + "\nColumns: 3\n#\n";
  for (const auto& l : labels.all()) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%3d %3d %3d", int(l.color[0]), int(l.color[1]), int(l.color[2]));
    s += std::string(buf) + "\t" + l.name + "\n";
  }
  return s;
}

// Drawn with OpenCV's text, so in the imaging plugin (label_legend.cpp).
std::string encodeLegendPng(const LabelTable& labels) { return imaging::plugin().legendPng(labels); }

ExportedFiles exportLabelImage(const GridAssets& grid, const fs::path& image, int scale) {
  ExportedFiles f;
  f.image = image;
  const fs::path stem = image.parent_path() / image.stem();
  f.palette = fs::path(stem.string() + ".gpl");
  f.legend = fs::path(stem.string() + "-legend.png");
  // `-o edits/labels.png` into a folder that does not exist yet is normal.
  std::error_code ec;
  if (!f.image.parent_path().empty()) fs::create_directories(f.image.parent_path(), ec);
  if (ec) throw InputError(f.image.parent_path().string(), "cannot create the folder: " + ec.message());
  // Encode all three before writing any, so a bug cannot leave one behind.
  const std::string png = encodeLabelImage(grid, scale);
  const std::string gpl = labelPaletteGpl(grid.labels, "climbcover labels");
  const std::string legend = encodeLegendPng(grid.labels);
  writeFileAtomic(f.image, png);
  writeFileAtomic(f.palette, gpl);
  writeFileAtomic(f.legend, legend);
  return f;
}

DecodedLabelImage decodeLabelImage(const std::string& bytes, const GridAssets& cur, bool snap,
                                   const std::string& source) {
  const GridGeometry& g = cur.geometry;
  // The probe walks every chunk first: truncated or corrupt files are
  // refused here with a clear reason, and libpng never prints on stderr.
  const detail::PngInfo info = detail::probePng(bytes, source);
  const std::uint32_t w = info.width, h = info.height;
  const std::string expected = std::to_string(g.j_max) + " x " + std::to_string(g.i_max);
  if (w % std::uint32_t(g.j_max) != 0 || h % std::uint32_t(g.i_max) != 0 ||
      w / std::uint32_t(g.j_max) != h / std::uint32_t(g.i_max) || w == 0)
    throw InputError(source, "is " + std::to_string(w) + " x " + std::to_string(h) +
                                 " pixels; expected the grid's " + expected +
                                 " (columns x rows) or the same integer multiple of both");
  DecodedLabelImage out;
  out.scale = int(w / std::uint32_t(g.j_max));

  if (bytes.size() > std::size_t(INT_MAX)) throw InputError(source, "is too large (over 2 GB)");
  Image m;
  try {
    m = decodePng(bytes);
  } catch (const ImageCodecError&) {
    m.release();
  }
  if (m.empty() || std::uint32_t(m.cols) != w || std::uint32_t(m.rows) != h)
    throw InputError(source, "cannot be decoded as a PNG image (corrupt or unsupported)");
  const std::vector<Pixel> px = toPixels(m, source);

  // Per pixel: the label id, or kClear for alpha 0. Unknown colours are
  // counted (and snapped when asked); lookups are cached per colour.
  constexpr int kClear = 256, kUnknown = -1;
  std::vector<int> id(px.size());
  std::unordered_map<std::uint32_t, int> cache;
  std::size_t unknown = 0;
  std::string first;
  for (std::size_t k = 0; k < px.size(); ++k) {
    if (px[k].clear) {
      id[k] = kClear;
      continue;
    }
    auto it = cache.find(key(px[k].rgb));
    if (it == cache.end()) {
      const LabelInfo* l = cur.labels.findColor(px[k].rgb);
      it = cache.emplace(key(px[k].rgb), l ? int(l->id) : kUnknown).first;
    }
    id[k] = it->second;
    if (id[k] != kUnknown) continue;
    if (snap) {
      id[k] = nearest(cur.labels, px[k].rgb).id;
      ++out.snapped;
      continue;
    }
    if (unknown++ < 3)
      first += std::string(unknown == 1 ? "" : ", ") + cellText(int(k / w), int(k % w)) + " RGB " + rgbText(px[k].rgb);
  }
  if (unknown)
    throw InputError(source, std::to_string(unknown) + (unknown == 1 ? " pixel has" : " pixels have") +
                                 " a colour that is no label's (use the exported .gpl palette, or --snap); first: " +
                                 first);

  const int s = out.scale;
  out.label = cur.label;
  std::vector<int> votes;  // --snap: label (or kClear) -> pixels in the block
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      int v = id[std::size_t(i) * s * w + std::size_t(j) * s];
      bool mixed = false;
      for (int a = 0; a < s && !mixed; ++a)
        for (int b = 0; b < s && !mixed; ++b)
          mixed = id[(std::size_t(i) * s + a) * w + std::size_t(j) * s + b] != v;
      if (mixed && !snap)
        throw InputError(source, "cell (row " + std::to_string(i) + ", column " + std::to_string(j) + ") is the " +
                                     std::to_string(s) + " x " + std::to_string(s) + " block at pixels rows " +
                                     std::to_string(i * s) + "-" + std::to_string(i * s + s - 1) + ", columns " +
                                     std::to_string(j * s) + "-" + std::to_string(j * s + s - 1) +
                                     ", which mixes colours; paint each block in one colour (or use --snap)");
      if (mixed) {
        // An anti-aliased stroke across a scaled image leaves blocks that
        // are mixed even after snapping; --snap exists for exactly those
        // edges, so the block takes its most common colour (ties: lower id).
        votes.assign(kClear + 1, 0);
        for (int a = 0; a < s; ++a)
          for (int b = 0; b < s; ++b) ++votes[std::size_t(id[(std::size_t(i) * s + a) * w + std::size_t(j) * s + b])];
        v = int(std::max_element(votes.begin(), votes.end()) - votes.begin());
        ++out.majority;
      }
      if (v == kClear) ++out.transparent;
      else out.label[g.index(i, j)] = LabelId(v);
    }

  // validateLayers would refuse this later as the caller's bug; say it here
  // in terms of the image the person painted.
  std::size_t bad = 0, first_bad = 0;
  for (std::size_t k = 0; k < out.label.size(); ++k)
    if (out.label[k] != cur.label[k] && cur.labels.traversable(out.label[k]) && std::isnan(cur.radius[k]) &&
        bad++ == 0)
      first_bad = k;
  if (bad) {
    const CellIndex c = g.cell(first_bad);
    throw InputError(source, std::to_string(bad) + " cell(s) painted with a traversable label where there is no surface"
                                 " (no radius); first at cell " + cellText(c.i, c.j) + ", painted '" +
                                 cur.labels.name(out.label[first_bad]) + "'");
  }
  return out;
}

ImportResult importLabelImage(const fs::path& dir, const fs::path& image, bool snap) {
  AssetsFile a = readAssets(dir);
  const std::string bytes = readFile(image);
  const DecodedLabelImage d = decodeLabelImage(bytes, a.grid, snap, image.string());
  ImportResult r;
  r.scale = d.scale;
  r.snapped = d.snapped;
  r.transparent = d.transparent;
  r.majority = d.majority;
  for (std::size_t k = 0; k < d.label.size(); ++k)
    if (d.label[k] != a.grid.label[k]) {
      ++r.changed;
      ++r.per_label[a.grid.labels.name(d.label[k])];
    }
  if (r.changed == 0) return r;  // nothing to record: the folder stays byte-identical

  nlohmann::json changed = nlohmann::json::object();
  for (const auto& [name, n] : r.per_label) changed[name] = n;
  a.grid.label = d.label;
  a.history.push_back({{"action", "import-labels"},
                       {"input", image.string()},
                       {"sha256", sha256Hex(bytes)},
                       {"changed", changed}});
  // Files writeAssets does not write itself (prepare's cloud.pcd, anything
  // the user keeps there) are carried over into the new folder.
  writeAssets(dir, a, {}, Existing::update);
  r.written = true;
  return r;
}

}  // namespace climbcover::io
