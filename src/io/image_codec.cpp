// PNG with libpng and float TIFF (image_codec.hpp says why not OpenCV's
// imgcodecs; tiff_codec.hpp why libtiff is a plugin). libpng reports errors
// through a callback that long-jumps out of its error handler, so nothing
// with a destructor lives between setjmp and the calls into it. Its messages
// are kept, never printed (the CLI promises one line on stderr).
#include "climbcover/io/image_codec.hpp"

#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <vector>

#include "climbcover/io/plugin.hpp"
#include "image_limits.hpp"
#include "tiff_codec.hpp"

namespace climbcover::io {
namespace {

// ---- PNG ------------------------------------------------------------------

struct PngState {
  std::string* out = nullptr;        // encoding
  const std::string* in = nullptr;   // decoding
  std::size_t pos = 0;
  char message[200] = "";
};

[[noreturn]] void pngError(png_structp png, png_const_charp msg) {
  auto* s = static_cast<PngState*>(png_get_error_ptr(png));
  std::snprintf(s->message, sizeof s->message, "%s", msg ? msg : "libpng error");
  png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}

void pngWrite(png_structp png, png_bytep data, png_size_t n) {
  static_cast<PngState*>(png_get_io_ptr(png))->out->append(reinterpret_cast<const char*>(data), n);
}
void pngFlush(png_structp) {}

void pngRead(png_structp png, png_bytep data, png_size_t n) {
  auto* s = static_cast<PngState*>(png_get_io_ptr(png));
  if (s->in->size() - s->pos < n) png_error(png, "truncated PNG data");
  std::memcpy(data, s->in->data() + s->pos, n);
  s->pos += n;
}

// The libpng calls of an encode, after setjmp; false when libpng failed.
bool pngEncodeRows(png_structp png, png_infop info, const Image& m, int level, PngFilters filters,
                   png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  // As OpenCV 4.6's PngEncoder with IMWRITE_PNG_COMPRESSION: the level, the
  // default strategy, libpng's default filters and buffer size; BGR order
  // swapped by libpng.
  png_set_write_fn(png, png_get_error_ptr(png), pngWrite, pngFlush);
  png_set_compression_level(png, level);
  png_set_compression_strategy(png, 0 /* Z_DEFAULT_STRATEGY */);
  if (filters == PngFilters::up) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  const int ch = m.channels();
  png_set_IHDR(png, info, png_uint_32(m.cols), png_uint_32(m.rows), 8,
               ch == 1 ? PNG_COLOR_TYPE_GRAY : ch == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_bgr(png);
  png_write_image(png, rows);
  png_write_end(png, info);
  return true;
}

struct PngHeader {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
  bool trns = false;
};

bool pngReadHeader(png_structp png, png_infop info, PngHeader& h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  png_get_IHDR(png, info, &h.width, &h.height, &h.bit_depth, &h.color_type, nullptr, nullptr, nullptr);
  png_bytep trans = nullptr;
  int num_trans = 0;
  png_color_16p trans_values = nullptr;
  png_get_tRNS(png, info, &trans, &num_trans, &trans_values);
  h.trns = num_trans > 0;
  return true;
}

// The transforms of OpenCV 4.6's PngDecoder::readData for IMREAD_UNCHANGED.
bool pngReadRows(png_structp png, png_infop info, const PngHeader& h, int channels, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  if (h.bit_depth == 16) png_set_swap(png);  // little-endian host
  if (channels < 4)
    png_set_strip_alpha(png);
  else
    png_set_tRNS_to_alpha(png);
  if (h.color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((h.color_type & PNG_COLOR_MASK_COLOR) == 0 && h.bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if ((h.color_type & PNG_COLOR_MASK_COLOR) && channels > 1)
    png_set_bgr(png);
  else if (channels > 1)
    png_set_gray_to_rgb(png);
  else
    png_set_rgb_to_gray(png, 1, 0.299, 0.587);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

}  // namespace

std::string encodePng(const Image& image, int level, PngFilters filters) {
  if (image.depth() != ImageDepth::u8 || (image.channels() != 1 && image.channels() != 3 && image.channels() != 4) ||
      image.empty())
    throw ImageCodecError("PNG encoding needs an 8-bit image of 1, 3 or 4 channels");
  std::string out;
  PngState state;
  state.out = &out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, pngError, pngWarning);
  if (!png) throw ImageCodecError("out of memory for the PNG encoder");
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows(std::size_t(image.rows));
  for (int y = 0; y < image.rows; ++y) rows[std::size_t(y)] = const_cast<png_bytep>(image.ptr(y));
  const bool ok = info && pngEncodeRows(png, info, image, std::clamp(level, 0, 9), filters, rows.data());
  png_destroy_write_struct(&png, &info);
  if (!ok) throw ImageCodecError(std::string("libpng error: ") + state.message);
  return out;
}

Image decodePng(const std::string& bytes) {
  PngState state;
  state.in = &bytes;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, pngError, pngWarning);
  if (!png) throw ImageCodecError("out of memory for the PNG decoder");
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw ImageCodecError("out of memory for the PNG decoder");
  }
  png_set_read_fn(png, &state, pngRead);
  PngHeader h;
  Image m;
  bool ok = pngReadHeader(png, info, h);
  if (ok) {
    int channels = 1;
    switch (h.color_type) {
      case PNG_COLOR_TYPE_RGB:
      case PNG_COLOR_TYPE_PALETTE: channels = h.trns ? 4 : 3; break;
      case PNG_COLOR_TYPE_GRAY_ALPHA:
      case PNG_COLOR_TYPE_RGB_ALPHA: channels = 4; break;
      default: channels = 1;
    }
    if (!sizeWithinOpenCvLimits(h.width, h.height)) {
      ok = false;
      std::snprintf(state.message, sizeof state.message, "invalid image size");
    } else {
      m.create(int(h.height), int(h.width), channels, h.bit_depth == 16 ? ImageDepth::u16 : ImageDepth::u8);
      std::vector<png_bytep> rows(h.height);
      for (int y = 0; y < m.rows; ++y) rows[std::size_t(y)] = m.ptr(y);
      ok = pngReadRows(png, info, h, m.channels(), rows.data());
    }
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) throw ImageCodecError(std::string("libpng error: ") + state.message);
  return m;
}

// Float TIFF: the plain files without libtiff, the rest and all writing
// through the plugin (tiff_codec.hpp).
namespace {
const tiff::PluginTable& tiffPlugin() {
  return plugin<tiff::PluginTable>(tiff::kPluginFile, tiff::kPluginEntry, "writing TIFF files and reading compressed ones (libtiff)");
}
}  // namespace

std::string encodeFloatTiff(const Image& image) { return tiffPlugin().encode(image); }

Image decodeFloatTiff(const std::string& bytes) {
  Image m;
  if (tiff::decodeBaseline(bytes, m)) return m;
  return tiffPlugin().decode(bytes);
}
}  // namespace climbcover::io
