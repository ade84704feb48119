// PNG and float TIFF with libpng and libtiff (image_codec.hpp says why not
// OpenCV's imgcodecs). Both libraries report errors through callbacks: libpng
// long-jumps out of its error handler, so nothing with a destructor lives
// between setjmp and the calls into it; libtiff returns failure codes. Their
// messages are kept, never printed (the CLI promises one line on stderr).
#include "climbcover/io/image_codec.hpp"

#include <png.h>
#include <tiffio.h>

#include <algorithm>
#include <csetjmp>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <vector>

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
bool pngEncodeRows(png_structp png, png_infop info, const cv::Mat& m, int level, PngFilters filters,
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

// ---- TIFF -----------------------------------------------------------------

struct TiffMemory {
  std::string* out = nullptr;
  const std::string* in = nullptr;
  toff_t pos = 0;
};

thread_local std::string tiff_message;

void tiffHandler(const char* module, const char* fmt, va_list ap) {
  char buf[200];
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  if (tiff_message.empty()) tiff_message = buf;
}
void tiffWarning(const char*, const char*, va_list) {}

tsize_t tiffRead(thandle_t h, tdata_t data, tsize_t n) {
  auto* m = static_cast<TiffMemory*>(h);
  if (!m->in || m->pos >= m->in->size()) return 0;
  const tsize_t k = tsize_t(std::min<toff_t>(toff_t(n), m->in->size() - m->pos));
  std::memcpy(data, m->in->data() + m->pos, std::size_t(k));
  m->pos += toff_t(k);
  return k;
}
tsize_t tiffWrite(thandle_t h, tdata_t data, tsize_t n) {
  auto* m = static_cast<TiffMemory*>(h);
  if (!m->out) return -1;
  if (m->out->size() < m->pos + toff_t(n)) m->out->resize(std::size_t(m->pos) + std::size_t(n));
  std::memcpy(&(*m->out)[std::size_t(m->pos)], data, std::size_t(n));
  m->pos += toff_t(n);
  return n;
}
toff_t tiffSize(thandle_t h) {
  auto* m = static_cast<TiffMemory*>(h);
  return m->in ? m->in->size() : m->out->size();
}
toff_t tiffSeek(thandle_t h, toff_t off, int whence) {
  auto* m = static_cast<TiffMemory*>(h);
  const toff_t base = whence == SEEK_SET ? 0 : whence == SEEK_CUR ? m->pos : tiffSize(h);
  m->pos = base + off;
  return m->pos;
}
int tiffClose(thandle_t) { return 0; }
int tiffMap(thandle_t, tdata_t*, toff_t*) { return 0; }
void tiffUnmap(thandle_t, tdata_t, toff_t) {}

// libtiff's handlers are process-wide; ours only keep the message.
struct TiffHandlers {
  TiffHandlers() {
    tiff_message.clear();
    err_ = TIFFSetErrorHandler(tiffHandler);
    warn_ = TIFFSetWarningHandler(tiffWarning);
  }
  ~TiffHandlers() {
    TIFFSetErrorHandler(err_);
    TIFFSetWarningHandler(warn_);
  }
  TIFFErrorHandler err_, warn_;
};

[[noreturn]] void tiffFail(const char* what) {
  throw ImageCodecError(std::string("libtiff error: ") + (tiff_message.empty() ? what : tiff_message));
}

}  // namespace

std::string encodePng(const cv::Mat& image, int level, PngFilters filters) {
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3 && image.channels() != 4) ||
      image.empty())
    throw ImageCodecError("PNG encoding needs an 8-bit image of 1, 3 or 4 channels");
  std::string out;
  PngState state;
  state.out = &out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, pngError, pngWarning);
  if (!png) throw ImageCodecError("out of memory for the PNG encoder");
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows(std::size_t(image.rows));
  for (int y = 0; y < image.rows; ++y) rows[std::size_t(y)] = const_cast<png_bytep>(image.ptr<png_byte>(y));
  const bool ok = info && pngEncodeRows(png, info, image, std::clamp(level, 0, 9), filters, rows.data());
  png_destroy_write_struct(&png, &info);
  if (!ok) throw ImageCodecError(std::string("libpng error: ") + state.message);
  return out;
}

// OpenCV's imdecode refused images over these limits (CV_IO_MAX_IMAGE_WIDTH,
// _HEIGHT and _PIXELS, imgcodecs/src/loadsave.cpp) before allocating; the
// readers that replaced it keep them, so a header that claims a huge image
// is refused as undecodable instead of asking for hundreds of gigabytes
// (a fuzz input claims 309 GB).
static bool sizeWithinOpenCvLimits(std::uint64_t width, std::uint64_t height) {
  constexpr std::uint64_t kMaxSide = 1u << 20, kMaxPixels = 1u << 30;
  return width > 0 && height > 0 && width <= kMaxSide && height <= kMaxSide && width * height <= kMaxPixels;
}

cv::Mat decodePng(const std::string& bytes) {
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
  cv::Mat m;
  bool ok = pngReadHeader(png, info, h);
  if (ok) {
    int type = CV_8UC1;
    switch (h.color_type) {
      case PNG_COLOR_TYPE_RGB:
      case PNG_COLOR_TYPE_PALETTE: type = h.trns ? CV_8UC4 : CV_8UC3; break;
      case PNG_COLOR_TYPE_GRAY_ALPHA:
      case PNG_COLOR_TYPE_RGB_ALPHA: type = CV_8UC4; break;
      default: type = CV_8UC1;
    }
    if (h.bit_depth == 16) type = CV_MAKETYPE(CV_16U, CV_MAT_CN(type));
    if (!sizeWithinOpenCvLimits(h.width, h.height)) {
      ok = false;
      std::snprintf(state.message, sizeof state.message, "invalid image size");
    } else {
      m.create(int(h.height), int(h.width), type);
      std::vector<png_bytep> rows(h.height);
      for (int y = 0; y < m.rows; ++y) rows[std::size_t(y)] = m.ptr<png_byte>(y);
      ok = pngReadRows(png, info, h, m.channels(), rows.data());
    }
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) throw ImageCodecError(std::string("libpng error: ") + state.message);
  return m;
}

std::string encodeFloatTiff(const cv::Mat& image) {
  if (image.depth() != CV_32F || (image.channels() != 1 && image.channels() != 3) || image.empty())
    throw ImageCodecError("float TIFF encoding needs a 1- or 3-channel 32-bit float image");
  const TiffHandlers handlers;
  std::string out;
  TiffMemory mem;
  mem.out = &out;
  TIFF* tif = TIFFClientOpen("memory", "w", &mem, tiffRead, tiffWrite, tiffSeek, tiffClose, tiffSize, tiffMap, tiffUnmap);
  if (!tif) tiffFail("TIFF encoding failed");
  const int ch = image.channels();
  const int width = image.cols, height = image.rows;
  // OpenCV 4.6's TiffEncoder::writeLibTiff: 8 KiB strips, contiguous
  // samples, RGB for three channels, no compression for floats.
  const std::size_t file_step = std::size_t(width) * std::size_t(ch) * 4;
  const int rows_per_strip = std::max(1, std::min(height, int((1 << 13) / file_step)));
  bool ok = TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, width) && TIFFSetField(tif, TIFFTAG_IMAGELENGTH, height) &&
            TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 32) && TIFFSetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_NONE) &&
            TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, ch > 1 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK) &&
            TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, ch) &&
            TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG) &&
            TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, rows_per_strip) &&
            TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, SAMPLEFORMAT_IEEEFP);
  std::vector<float> row(std::size_t(width) * std::size_t(ch));
  for (int y = 0; ok && y < height; ++y) {
    const float* src = image.ptr<float>(y);
    if (ch == 3)
      for (int x = 0; x < width; ++x) {
        row[3 * std::size_t(x)] = src[3 * x + 2];
        row[3 * std::size_t(x) + 1] = src[3 * x + 1];
        row[3 * std::size_t(x) + 2] = src[3 * x];
      }
    else
      std::memcpy(row.data(), src, row.size() * sizeof(float));
    ok = TIFFWriteScanline(tif, row.data(), std::uint32_t(y), 0) == 1;
  }
  if (ok) ok = TIFFWriteDirectory(tif) == 1;
  TIFFClose(tif);
  if (!ok) tiffFail("TIFF encoding failed");
  return out;
}

cv::Mat decodeFloatTiff(const std::string& bytes) {
  const TiffHandlers handlers;
  TiffMemory mem;
  mem.in = &bytes;
  TIFF* tif = TIFFClientOpen("memory", "rm", &mem, tiffRead, tiffWrite, tiffSeek, tiffClose, tiffSize, tiffMap, tiffUnmap);
  if (!tif) tiffFail("TIFF decoding failed");
  std::uint32_t w = 0, h = 0;
  std::uint16_t spp = 1, bps = 1, fmt = SAMPLEFORMAT_UINT, planar = PLANARCONFIG_CONTIG;
  TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &w);
  TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &h);
  TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &spp);
  TIFFGetFieldDefaulted(tif, TIFFTAG_BITSPERSAMPLE, &bps);
  TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLEFORMAT, &fmt);
  TIFFGetFieldDefaulted(tif, TIFFTAG_PLANARCONFIG, &planar);
  const char* problem = nullptr;
  if (!sizeWithinOpenCvLimits(w, h)) problem = "invalid image size";
  else if (bps != 32 || fmt != SAMPLEFORMAT_IEEEFP) problem = "not 32-bit float samples";
  else if (spp != 1 && spp != 3) problem = "not 1 or 3 samples per pixel";
  else if (planar != PLANARCONFIG_CONTIG && spp > 1) problem = "separate sample planes are not supported";
  if (problem) {
    TIFFClose(tif);
    throw ImageCodecError(std::string("libtiff error: ") + problem);
  }
  cv::Mat m(int(h), int(w), CV_MAKETYPE(CV_32F, spp));
  bool ok = true;
  if (TIFFIsTiled(tif)) {
    std::uint32_t tw = 0, th = 0;
    TIFFGetField(tif, TIFFTAG_TILEWIDTH, &tw);
    TIFFGetField(tif, TIFFTAG_TILELENGTH, &th);
    const tmsize_t tile_bytes = TIFFTileSize(tif);
    ok = tw > 0 && th > 0 && tile_bytes == tmsize_t(tw) * tmsize_t(th) * spp * 4;
    std::vector<float> tile(ok ? std::size_t(tile_bytes) / 4 : 0);
    for (std::uint32_t y0 = 0; ok && y0 < h; y0 += th)
      for (std::uint32_t x0 = 0; ok && x0 < w; x0 += tw) {
        ok = TIFFReadTile(tif, tile.data(), x0, y0, 0, 0) >= 0;
        for (std::uint32_t y = y0; ok && y < std::min(h, y0 + th); ++y)
          std::memcpy(m.ptr<float>(int(y)) + std::size_t(x0) * spp, &tile[std::size_t(y - y0) * tw * spp],
                      std::size_t(std::min(tw, w - x0)) * spp * 4);
      }
  } else {
    ok = TIFFScanlineSize(tif) == tmsize_t(w) * spp * 4;
    for (std::uint32_t y = 0; ok && y < h; ++y) ok = TIFFReadScanline(tif, m.ptr<float>(int(y)), y, 0) == 1;
  }
  TIFFClose(tif);
  if (!ok) tiffFail("TIFF decoding failed");
  if (spp == 3)
    for (int y = 0; y < m.rows; ++y) {
      float* p = m.ptr<float>(y);
      for (int x = 0; x < m.cols; ++x) std::swap(p[3 * x], p[3 * x + 2]);  // RGB file -> BGR Mat, as OpenCV
    }
  return m;
}

}  // namespace climbcover::io
