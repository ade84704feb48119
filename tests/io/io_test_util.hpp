// Shared fixtures for the io tests: a temporary folder, a small but
// non-trivial grid (odd frame, custom label, NaN cells, negative normal
// components) and a PNG writer for images OpenCV cannot produce (palette,
// tRNS), so that the label-image refusals are tested on real files.
#pragma once
#include <gtest/gtest.h>

#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "climbcover/core/error.hpp"
#include "climbcover/io/assets_io.hpp"
#include "climbcover/io/atomic_dir.hpp"

namespace climbcover::iotest {

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "climbcover-io-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& s) const { return path_ / s; }

 private:
  std::filesystem::path path_;
};

// Expects `f` to throw InputError whose message contains every fragment.
template <class F>
void expectInputError(F&& f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown; expected one mentioning " << fragments.front();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const auto& frag : fragments) EXPECT_NE(msg.find(frag), std::string::npos) << "message: " << msg << "\nmissing: " << frag;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "message spans lines: " << msg;
  }
}

// Every regular file of `dir` by name, with its bytes: round trips compare
// these before and after.
inline std::map<std::string, std::string> bytesOf(const std::filesystem::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file()) out[e.path().filename().string()] = io::readFile(e.path());
  return out;
}

// Bit-for-bit equality: NaN payloads and -0 count.
inline bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

inline constexpr LabelId kPylon = 9;

// A 40 x 25 grid: seam at -pi, frame from a non-unit, non-orthogonal
// axis/up pair (so CylFrame's normalisation really rounds), every label of
// a small table present, empty cells with NaN radius and zero normals.
inline io::AssetsFile sampleAssets(int i_max = 40, int j_max = 25) {
  io::AssetsFile a;
  GridAssets& g = a.grid;
  GridGeometry geo;
  geo.i_max = i_max;
  geo.j_max = j_max;
  geo.dtheta = 2 * M_PI / i_max;
  geo.dz = 0.24;
  geo.theta_min = -M_PI;
  geo.z_min = -3.1;
  g.frame = CylFrame({1.5, -0.25, 1e-3}, {0.3, -2.0, 0.7}, {0.1, 0.2, 3.0});
  g.labels.add({kPylon, "pylon", {200, 120, 40}, false, true}, "test");
  g.resize(geo);
  for (int i = 0; i < i_max; ++i)
    for (int j = 0; j < j_max; ++j) {
      const std::size_t k = geo.index(i, j);
      LabelId l = label::kFuselage;
      if (j == 0 || j == j_max - 1) l = label::kEmpty;
      else if (j == 1) l = label::kNose;
      else if (i == i_max / 4 && j > 3) l = label::kWindow;
      else if (i == 3 * i_max / 4 && j >= 8 && j < 12) l = label::kWing;
      else if (i == 3 * i_max / 4 && j == 12) l = kPylon;
      else if (j == j_max - 2) l = label::kRearStabilizer;
      g.label[k] = l;
      if (l == label::kEmpty) continue;  // NaN radius, zero normal
      g.radius[k] = float(2.0 + 0.01 * i + 0.001 * j);
      const Eigen::Vector3d n = g.frame.radial(geo.theta(i));
      g.normal[3 * k] = float(n.x());
      g.normal[3 * k + 1] = float(n.y());
      g.normal[3 * k + 2] = float(n.z());
    }
  a.source = {{"input", "models/test/cylinder.ac"},
              {"sha256", io::sha256Hex("cylinder")},
              {"rules", "data/test/rules.yaml"},
              {"options", {{"dtheta_deg", 9.0}, {"dz", 0.24}, {"surface", "paper"}}},
              {"holes", {{"filled", 3}, {"empty", 2}}}};
  a.history = nlohmann::json::array();
  return a;
}

// --- PNG bytes built by hand -------------------------------------------------

inline std::uint32_t crc32(const std::string& s) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : s) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xffffffffu;
}

inline std::string be32(std::uint32_t v) {
  return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

inline std::string chunk(const std::string& type, const std::string& data) {
  return be32(std::uint32_t(data.size())) + type + data + be32(crc32(type + data));
}

// zlib stream of stored (uncompressed) deflate blocks.
inline std::string zlibStored(const std::string& raw) {
  std::string out = "\x78\x01";
  std::size_t off = 0;
  do {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - off);
    const bool last = off + n == raw.size();
    out += char(last ? 1 : 0);
    out += char(n & 0xff);
    out += char(n >> 8);
    out += char(~n & 0xff);
    out += char((~n >> 8) & 0xff);
    out += raw.substr(off, n);
    off += n;
  } while (off < raw.size());
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  return out + be32(b << 16 | a);
}

// A PNG of `w` x `h` with the given depth/colour type; `row_bytes` bytes of
// pixel data per row, all `fill`. `extra` chunks go before IDAT.
inline std::string handPng(std::uint32_t w, std::uint32_t h, int depth, int color_type, std::size_t row_bytes,
                           char fill = 0, const std::string& extra = "") {
  std::string ihdr = be32(w) + be32(h);
  ihdr += char(depth);
  ihdr += char(color_type);
  ihdr += std::string(3, '\0');
  std::string raw;
  for (std::uint32_t r = 0; r < h; ++r) raw += '\0' + std::string(row_bytes, fill);  // filter type 0
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + extra + chunk("IDAT", zlibStored(raw)) +
         chunk("IEND", "");
}

}  // namespace climbcover::iotest
