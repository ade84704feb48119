// Float TIFF with libtiff (tiff_codec.hpp): built into the plugin
// climbcover-tiff.so and the tests, never into the climbcover binary.
// libtiff reports errors through callbacks and returns failure codes; its
// messages are kept, never printed (the CLI promises one line on stderr).
#include <tiffio.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <vector>

#include "climbcover/io/image_codec.hpp"
#include "image_limits.hpp"
#include "tiff_codec.hpp"

namespace climbcover::io::tiff {
namespace {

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

std::string encodeLibtiff(const Image& image) {
  if (image.depth() != ImageDepth::f32 || (image.channels() != 1 && image.channels() != 3) || image.empty())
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

Image decodeLibtiff(const std::string& bytes) {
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
  Image m(int(h), int(w), int(spp), ImageDepth::f32);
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
  if (spp == 3) swapRedBlue(m);
  return m;
}

}  // namespace climbcover::io::tiff
