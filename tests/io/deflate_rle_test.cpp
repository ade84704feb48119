// io/deflate_rle: the run-only deflate stream of plan.png. Oracle: zlib's
// inflate gives back exactly the bytes written, and zlib's adler32 is the
// stream's checksum (inflate checks it), for runs of every length around
// the code's limits (3 and 258), runs that continue the last byte, bytes
// with no run, and runs long enough to wrap the checksum's modulus.
#include "deflate_rle.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <random>
#include <vector>

namespace io = climbcover::io;

namespace {

// What zlib inflates `stream` to (fails the test on a bad stream).
std::vector<std::uint8_t> inflateAll(const std::vector<std::uint8_t>& stream, std::size_t expected) {
  std::vector<std::uint8_t> out(expected + 16);
  uLongf n = uLongf(out.size());
  const int rc = uncompress(out.data(), &n, stream.data(), uLong(stream.size()));
  EXPECT_EQ(rc, Z_OK) << "zlib cannot inflate the stream";
  out.resize(rc == Z_OK ? n : 0);
  return out;
}

// The stream of `data` written as runs (`as_runs`) or as bytes.
std::vector<std::uint8_t> deflate(const std::vector<std::uint8_t>& data, bool as_runs) {
  io::RleDeflater z;
  if (!as_runs) {
    z.bytes(data.data(), data.size());
    return z.finish();
  }
  for (std::size_t k = 0; k < data.size();) {
    std::size_t e = k;
    while (e < data.size() && data[e] == data[k]) ++e;
    z.run(data[k], e - k);
    k = e;
  }
  return z.finish();
}

}  // namespace

TEST(RleDeflate, EveryRunLengthInflatesBack) {
  // Runs of 1..600 bytes, each after a different byte and after the same
  // byte (a run continuing the last one), so every split of a run into
  // 258-byte matches and a remainder of 0, 1, 2 or 3.. bytes is met.
  for (std::size_t len = 1; len <= 600; ++len)
    for (const bool continues : {false, true}) {
      std::vector<std::uint8_t> data = {7, std::uint8_t(continues ? 9 : 8)};
      data.insert(data.end(), len, 9);
      data.push_back(1);
      for (const bool as_runs : {false, true})
        ASSERT_EQ(inflateAll(deflate(data, as_runs), data.size()), data) << len << (continues ? " continuing" : "");
    }
}

TEST(RleDeflate, RandomFiguresAndNoiseInflateBack) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> data;
    const int pieces = int(rng() % 50);
    for (int p = 0; p < pieces; ++p) {
      const std::uint8_t v = std::uint8_t(rng() % (trial % 2 ? 3 : 256));
      const std::size_t n = rng() % 4 == 0 ? rng() % 3000 : rng() % 8;
      data.insert(data.end(), n, v);
    }
    const std::vector<std::uint8_t> a = deflate(data, false), b = deflate(data, true);
    EXPECT_EQ(a, b) << "bytes() and run() write the same stream";
    ASSERT_EQ(inflateAll(a, data.size()), data) << trial;
  }
}

TEST(RleDeflate, EmptyAndLongRunsKeepTheChecksum) {
  // Nothing at all: a valid empty stream.
  EXPECT_TRUE(inflateAll(deflate(std::vector<std::uint8_t>(), false), 0).empty());
  // 3 M bytes in two runs: the checksum's sums wrap 65521 many times over.
  std::vector<std::uint8_t> data(1500000, 255);
  data.insert(data.end(), 1500001, 254);
  const std::vector<std::uint8_t> s = deflate(data, true);
  // 13 bits per 258 bytes (symbol 285, 8 bits, and distance code 0, 5).
  EXPECT_LE(s.size(), data.size() / 258 * 13 / 8 + 16) << "runs cost a code per 258 bytes";
  ASSERT_EQ(inflateAll(s, data.size()), data);
  const uLong adler = adler32(adler32(0, nullptr, 0), data.data(), uInt(data.size()));
  const std::size_t e = s.size();
  EXPECT_EQ(uLong(s[e - 4]) << 24 | uLong(s[e - 3]) << 16 | uLong(s[e - 2]) << 8 | uLong(s[e - 1]), adler);
}
