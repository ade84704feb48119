#include "deflate_rle.hpp"

#include <array>
#include <cstring>

namespace climbcover::io {
namespace {

constexpr std::uint32_t kAdlerMod = 65521;
constexpr std::size_t kMaxMatch = 258;

std::uint32_t reverse(std::uint32_t code, int bits) {
  std::uint32_t r = 0;
  for (int k = 0; k < bits; ++k, code >>= 1) r = (r << 1) | (code & 1);
  return r;
}

// The fixed literal/length code of symbol s (RFC 1951, 3.2.6), bit-reversed
// for LSB-first packing.
struct Code {
  std::uint32_t code;
  int bits;
};
Code fixedCode(int s) {
  if (s < 144) return {reverse(0x30 + s, 8), 8};
  if (s < 256) return {reverse(0x190 + (s - 144), 9), 9};
  if (s < 280) return {reverse(s - 256, 7), 7};
  return {reverse(0xc0 + (s - 280), 8), 8};
}

// Per literal byte and per match length 3..258: the whole code as packed,
// the length symbol, its extra bits and distance code 0 (distance 1: five
// zero bits) included.
struct Tables {
  std::array<Code, 256> literal{};
  std::array<Code, kMaxMatch + 1> match{};
  Tables() {
    for (int v = 0; v < 256; ++v) literal[std::size_t(v)] = fixedCode(v);
    // RFC 1951 3.2.5: length symbols 257..285, base lengths and extra bits.
    static constexpr int kBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                      31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
    static constexpr int kExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                       2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    for (int s = 0; s < 29; ++s) {
      const int hi = s + 1 < 29 ? kBase[s + 1] - 1 : 258;
      for (int len = kBase[s]; len <= hi && len <= 258; ++len) {
        const Code c = fixedCode(257 + s);
        match[std::size_t(len)] = {c.code | (std::uint32_t(len - kBase[s]) << c.bits), c.bits + kExtra[s] + 5};
      }
    }
  }
};
const Tables& tables() {
  static const Tables t;
  return t;
}

// The length of the run of `v` from data[0], at most n.
std::size_t runLength(const std::uint8_t* data, std::size_t n, std::uint8_t v) {
  const std::uint64_t all = 0x0101010101010101ull * v;
  std::size_t k = 0;
  for (; k + 8 <= n; k += 8) {
    std::uint64_t w;
    std::memcpy(&w, data + k, 8);
    if (const std::uint64_t diff = w ^ all) return k + std::size_t(__builtin_ctzll(diff) / 8);  // little-endian
  }
  while (k < n && data[k] == v) ++k;
  return k;
}

}  // namespace

RleDeflater::RleDeflater() {
  out_ = {0x78, 0x01};  // deflate, 32 K window, no dictionary, "fastest" (RFC 1950: 0x7801 % 31 == 0)
  put(1 | (1 << 1), 3);  // BFINAL, BTYPE 01: fixed Huffman codes
}

void RleDeflater::flush32() {
  const std::uint8_t b[4] = {std::uint8_t(acc_), std::uint8_t(acc_ >> 8), std::uint8_t(acc_ >> 16),
                             std::uint8_t(acc_ >> 24)};
  out_.insert(out_.end(), b, b + 4);
  acc_ >>= 32;
  nbits_ -= 32;
}

void RleDeflater::literal(std::uint8_t v) {
  const Code c = tables().literal[v];
  put(c.code, c.bits);
  last_ = v;
}

void RleDeflater::matches(std::size_t n) {
  const Tables& t = tables();
  for (; n >= kMaxMatch + 3 || n == kMaxMatch; n -= kMaxMatch) put(t.match[kMaxMatch].code, t.match[kMaxMatch].bits);
  // 3..260 left: one match, or (259, 260) one of 256 and the rest below.
  if (n > kMaxMatch) {
    put(t.match[n - 3].code, t.match[n - 3].bits);
    n = 3;
  }
  if (n >= 3) {
    put(t.match[n].code, t.match[n].bits);
    return;
  }
  for (; n > 0; --n) literal(std::uint8_t(last_));
}

void RleDeflater::adlerRun(std::uint8_t v, std::size_t n) {
  if (n == 1) {  // most runs of a row that differs from the one above
    a_ += v;
    if (a_ >= kAdlerMod) a_ -= kAdlerMod;
    b_ += a_;
    if (b_ >= kAdlerMod) b_ -= kAdlerMod;
    return;
  }
  // n bytes v: b gains n a + v n (n + 1) / 2, a gains n v (RFC 1950 8.2):
  // in 64 bits below 2^24 bytes (2^64 / 255 / 2^47), else in 128.
  if (n < (std::size_t(1) << 24)) {
    const std::uint64_t nn = n;
    b_ = std::uint32_t((b_ + nn * a_ + v * (nn * (nn + 1) / 2)) % kAdlerMod);
    a_ = std::uint32_t((a_ + nn * v) % kAdlerMod);
    return;
  }
  using u128 = unsigned __int128;
  const u128 nn = n;
  b_ = std::uint32_t((b_ + nn * a_ + u128(v) * (nn * (nn + 1) / 2)) % kAdlerMod);
  a_ = std::uint32_t((a_ + nn * v) % kAdlerMod);
}

void RleDeflater::run(std::uint8_t value, std::size_t n) {
  if (n == 0) return;
  adlerRun(value, n);
  if (last_ != value) {
    literal(value);
    --n;
  }
  matches(n);
}

void RleDeflater::bytes(const std::uint8_t* data, std::size_t n) {
  for (std::size_t k = 0; k < n;) {
    const std::uint8_t v = data[k];
    if (k + 1 < n && data[k + 1] != v) {  // a lone byte: no run to measure
      run(v, 1);
      ++k;
      continue;
    }
    const std::size_t len = runLength(data + k, n - k, v);
    run(v, len);
    k += len;
  }
}

std::vector<std::uint8_t> RleDeflater::finish() {
  put(0, 7);  // end of block: symbol 256, seven zero bits
  while (nbits_ > 0) {
    out_.push_back(std::uint8_t(acc_));
    acc_ >>= 8;
    nbits_ -= 8;
  }
  nbits_ = 0;
  const std::uint32_t adler = (b_ << 16) | a_;
  for (int k = 3; k >= 0; --k) out_.push_back(std::uint8_t(adler >> (8 * k)));
  return std::move(out_);
}

}  // namespace climbcover::io
