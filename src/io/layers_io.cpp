// The three image layers of the grid assets, encoded in memory by
// image_codec (libpng, libtiff), which writes the bytes OpenCV 4.6 wrote:
// - float TIFFs uncompressed (4.6 ignored IMWRITE_TIFF_COMPRESSION for
//   floats; without the parameter it picked lossy LogLuv for 3 channels,
//   which turns negative normal components into 0);
// - 3 channels stored as RGB, channels 0 and 2 swapped on write and back on
//   read, so channel 0 of the Mat is nx;
// - 8-bit Mats are BGR: labels.png is written from a BGR Mat so that the
//   file holds the label colours as RGB.
// Decode failures become an InputError naming the file, with libpng's or
// libtiff's reason; neither library prints anything (image_codec.cpp).
#include <algorithm>

#include <array>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "climbcover/core/error.hpp"
#include "climbcover/io/assets_io.hpp"
#include "climbcover/io/image_codec.hpp"
#include "cell_text.hpp"
#include "image_probe.hpp"

namespace climbcover::io {
namespace {

std::string encode(const Image& m, const char* what) {
  try {
    return m.depth() == ImageDepth::f32 ? encodeFloatTiff(m) : encodePng(m, 6);
  } catch (const ImageCodecError& e) {
    throw std::runtime_error(std::string("cannot encode ") + what + ": " + e.what());
  }
}

Image decode(const std::string& bytes, const std::string& source, bool tiff) {
  Image m;
  try {
    m = tiff ? decodeFloatTiff(bytes) : decodePng(bytes);
  } catch (const ImageCodecError& e) {
    throw InputError(source, std::string("cannot be decoded (corrupt or unsupported image): ") + e.what());
  }
  return m;
}

std::string sizeText(std::uint32_t w, std::uint32_t h) {
  return std::to_string(w) + " columns x " + std::to_string(h) + " rows";
}

void checkSize(std::uint32_t w, std::uint32_t h, const GridGeometry& g, const std::string& source) {
  if (w != std::uint32_t(g.j_max) || h != std::uint32_t(g.i_max))
    throw InputError(source, "is " + sizeText(w, h) + ", expected " + sizeText(std::uint32_t(g.j_max), std::uint32_t(g.i_max)) +
                                 " (j_max x i_max from grid.json)");
}

// Float TIFF of `channels` channels and exactly the grid's size.
Image decodeFloatTiff(const std::string& bytes, const GridGeometry& g, int channels, const std::string& source) {
  const detail::TiffInfo t = detail::probeTiff(bytes, source);
  checkSize(t.width, t.height, g, source);
  if (t.samples_per_pixel != channels)
    throw InputError(source, "has " + std::to_string(t.samples_per_pixel) + " channel(s), expected " +
                                 std::to_string(channels));
  // LogLuv first: it also reports its samples as 16-bit integers.
  if (t.compression == 34676 || t.compression == 34677)
    throw InputError(source, "is LogLuv-compressed, which is lossy (negative values become 0); write it "
                             "with IMWRITE_TIFF_COMPRESSION");
  if (t.bits_per_sample != 32 || t.sample_format != 3)
    throw InputError(source, "holds " + detail::tiffSampleName(t) + " samples, expected 32-bit float");
  Image m = decode(bytes, source, true);
  if (m.depth() != ImageDepth::f32 || m.channels() != channels || m.rows != g.i_max || m.cols != g.j_max)
    throw InputError(source, "decodes to an unexpected image (" + std::to_string(m.cols) + "x" +
                                 std::to_string(m.rows) + ", " + std::to_string(m.channels()) + " channels)");
  return m;
}

using detail::rgbText;

std::string cellText(const GridGeometry& g, std::size_t idx) {
  const CellIndex c = g.cell(idx);
  return detail::cellText(int(c.i), int(c.j));
}

// "<source>: N <kind> cells <problem>; first at (row i, column j)<detail>"
[[noreturn]] void cellError(const std::string& source, std::size_t count, const std::string& kind,
                            const std::string& problem, const GridGeometry& g, std::size_t first,
                            const std::string& detail) {
  throw InputError(source, std::to_string(count) + " " + kind + (count == 1 ? "cell " : "cells ") + problem +
                               "; first at " + cellText(g, first) + detail);
}

std::string baseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

void checkGeometryForLayers(const GridAssets& grid) {
  const std::size_t n = grid.geometry.cells();
  if (grid.geometry.i_max <= 0 || grid.geometry.j_max <= 0 || grid.label.size() != n || grid.radius.size() != n ||
      grid.normal.size() != 3 * n)
    throw std::invalid_argument("grid layers do not match the geometry (" + std::to_string(grid.geometry.i_max) +
                                " x " + std::to_string(grid.geometry.j_max) + " cells)");
}

}  // namespace

std::string encodeLabelsPng(const GridAssets& grid) {
  checkGeometryForLayers(grid);
  std::array<const LabelInfo*, 256> lut{};
  for (const auto& l : grid.labels.all()) lut[l.id] = &l;
  Image m(grid.geometry.i_max, grid.geometry.j_max, 3, ImageDepth::u8);
  std::uint8_t* px = m.ptr(0);
  for (std::size_t k = 0; k < grid.label.size(); ++k) {
    const LabelInfo* l = lut[grid.label[k]];
    if (!l)
      throw std::invalid_argument("cell " + cellText(grid.geometry, k) + " has label id " +
                                  std::to_string(int(grid.label[k])) + ", which is not in the label table");
    px[3 * k] = l->color[2], px[3 * k + 1] = l->color[1], px[3 * k + 2] = l->color[0];  // BGR -> RGB file
  }
  // Level 6: label images are mostly long runs; higher levels gain little.
  return encode(m, "labels.png");
}

std::vector<LabelId> decodeLabelsPng(const std::string& bytes, const GridGeometry& g, const LabelTable& labels,
                                     const std::string& source) {
  const detail::PngInfo info = detail::probePng(bytes, source);
  checkSize(info.width, info.height, g, source);
  if (info.color_type != 2)
    throw InputError(source, "is a " + detail::pngColorTypeName(info.color_type) +
                                 " PNG; expected 8-bit RGB without alpha (each pixel a label colour)");
  if (info.bit_depth != 8)
    throw InputError(source, "is a " + std::to_string(info.bit_depth) + "-bit PNG; expected 8-bit RGB");
  if (info.has_trns) throw InputError(source, "has a transparency (tRNS) chunk; expected plain 8-bit RGB");
  const Image m = decode(bytes, source, false);
  if (m.depth() != ImageDepth::u8 || m.channels() != 3 || m.rows != g.i_max || m.cols != g.j_max)
    throw InputError(source, "decodes to an unexpected image (" + std::to_string(m.channels()) + " channels)");

  std::vector<LabelId> out(g.cells());
  const std::uint8_t* px = m.ptr(0);
  std::size_t unknown = 0, first = 0;
  Rgb last_rgb{};
  const LabelInfo* last = nullptr;  // label images are mostly runs: cache the last hit
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Rgb rgb{px[3 * k + 2], px[3 * k + 1], px[3 * k]};
    if (!last || rgb != last_rgb) {
      last = labels.findColor(rgb);
      last_rgb = rgb;
    }
    if (!last) {
      if (unknown++ == 0) first = k;
      continue;
    }
    out[k] = last->id;
  }
  if (unknown > 0) {
    const Rgb c{px[3 * first + 2], px[3 * first + 1], px[3 * first]};
    throw InputError(source, std::to_string(unknown) + (unknown == 1 ? " pixel has" : " pixels have") +
                                 " a colour that is no label's; first at " + cellText(g, first) + ": RGB " +
                                 rgbText(c));
  }
  return out;
}

std::string encodeRadiusTiff(const GridAssets& grid) {
  checkGeometryForLayers(grid);
  Image m(grid.geometry.i_max, grid.geometry.j_max, 1, ImageDepth::f32);
  std::copy(grid.radius.begin(), grid.radius.end(), m.ptr<float>());
  return encode(m, "radius.tiff");
}

std::string encodeNormalsTiff(const GridAssets& grid) {
  checkGeometryForLayers(grid);
  Image m(grid.geometry.i_max, grid.geometry.j_max, 3, ImageDepth::f32);
  std::copy(grid.normal.begin(), grid.normal.end(), m.ptr<float>());
  return encode(m, "normals.tiff");
}

std::vector<float> decodeRadiusTiff(const std::string& bytes, const GridGeometry& g, const std::string& source) {
  const Image m = decodeFloatTiff(bytes, g, 1, source);
  const float* p = m.ptr<float>(0);
  return std::vector<float>(p, p + g.cells());
}

std::vector<float> decodeNormalsTiff(const std::string& bytes, const GridGeometry& g, const std::string& source) {
  const Image m = decodeFloatTiff(bytes, g, 3, source);
  const float* p = m.ptr<float>(0);
  return std::vector<float>(p, p + 3 * g.cells());
}

void validateLayers(const GridAssets& grid, const LayerSources& src) {
  checkGeometryForLayers(grid);
  const GridGeometry& g = grid.geometry;
  const std::size_t n = g.cells();

  std::size_t bad = 0, first = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (!grid.labels.find(grid.label[k]) && bad++ == 0) first = k;
  if (bad) cellError(src.labels, bad, "", "with a label id that is not in the label table", g, first,
                     ": id " + std::to_string(int(grid.label[first])));

  bad = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const float r = grid.radius[k];
    if (!std::isnan(r) && !(std::isfinite(r) && r >= 0) && bad++ == 0) first = k;
  }
  if (bad) {
    std::ostringstream v;
    v << grid.radius[first];
    cellError(src.radius, bad, "", "with an infinite or negative radius (expected metres, or NaN for no surface)", g,
              first, ": " + v.str());
  }

  bad = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (std::isnan(grid.radius[k]) && grid.labels.traversable(grid.label[k]) && bad++ == 0) first = k;
  // Cross-layer rules name both files: either may be the one that is wrong.
  if (bad) cellError(src.radius, bad, "traversable ", "without a radius (NaN here, traversable in " +
                     baseName(src.labels) + ")", g, first, ", labelled '" + grid.labels.name(grid.label[first]) + "'");

  std::size_t nonfinite = 0, nonunit = 0, first_nf = 0, first_nu = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const float* v = &grid.normal[3 * k];
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
      if (nonfinite++ == 0) first_nf = k;
      continue;
    }
    const double len2 = double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2];
    if (!std::isnan(grid.radius[k]) && std::abs(len2 - 1.0) > 2e-3 && nonunit++ == 0) first_nu = k;
  }
  auto vec = [&](std::size_t k) {
    std::ostringstream s;
    s << ": (" << grid.normal[3 * k] << ", " << grid.normal[3 * k + 1] << ", " << grid.normal[3 * k + 2] << ")";
    return s.str();
  };
  if (nonfinite) cellError(src.normals, nonfinite, "", "with a normal that is not finite", g, first_nf, vec(first_nf));
  if (nonunit)
    cellError(src.normals, nonunit, "", "with a normal that is not unit length although " + baseName(src.radius) +
              " gives them a surface", g, first_nu, vec(first_nu));
}

}  // namespace climbcover::io
