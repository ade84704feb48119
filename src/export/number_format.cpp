#include "climbcover/export/number_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace climbcover::io {

namespace {

constexpr std::uint64_t kPow10[] = {1,          10,          100,          1000,          10000,
                                    100000,     1000000,     10000000,     100000000,     1000000000};

// The characters std::to_chars(fixed, decimals) gives, for |value| < 2^31 and
// decimals <= 9, from the exact binary value in 128-bit integers: value =
// m * 2^e, so value * 10^d = m * 10^d * 2^e, rounded half to even as
// to_chars rounds the exact value. to_chars took most of the time of writing
// path.csv, poses.csv and path.ply (docs/performance.md, "Writes"); this is
// several times faster, and tests/export/number_format_test.cpp checks it
// against to_chars digit for digit, ties included.
bool appendFixedFast(std::string& out, double value, int decimals) {
  if (decimals < 0 || decimals > 9 || !(std::fabs(value) < 2147483648.0)) return false;
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  const int biased = int((bits >> 52) & 0x7ff);
  std::uint64_t m = bits & ((std::uint64_t(1) << 52) - 1);
  if (biased != 0) m |= std::uint64_t(1) << 52;       // normal: the hidden bit
  const int shift = biased != 0 ? 1075 - biased : 1074;  // |value| = m / 2^shift, exactly
  using u128 = unsigned __int128;
  const u128 n = u128(m) * kPow10[decimals];                 // < 2^83
  std::uint64_t q = 0;
  if (value == 0 || shift >= 100) {  // shift >= 22 since |value| < 2^31
    q = 0;  // n < 2^83 < half of 2^shift
  } else {
    const u128 one = u128(1) << shift;
    q = std::uint64_t(n >> shift);
    const u128 r = n & (one - 1), half = one >> 1;
    if (r > half || (r == half && (q & 1))) ++q;
  }
  char buf[32];
  char* p = buf + sizeof buf;
  std::uint64_t whole = q / kPow10[decimals], part = q % kPow10[decimals];
  for (int k = 0; k < decimals; ++k, part /= 10) *--p = char('0' + part % 10);
  if (decimals > 0) *--p = '.';
  do {
    *--p = char('0' + whole % 10);
    whole /= 10;
  } while (whole);
  if (value < 0 && q != 0) *--p = '-';  // "-0.000" is written "0.000"
  out.append(p, std::size_t(buf + sizeof buf - p));
  return true;
}

}  // namespace

void appendFixedExact(std::string& out, double value, int decimals) {
  if (!std::isfinite(value)) {
    out += "nan";
    return;
  }
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), value, std::chars_format::fixed, decimals);
  if (r.ec != std::errc()) throw std::runtime_error("number too large to format");
  const char* begin = buf;
  if (*begin == '-') {  // "-0.000" -> "0.000"
    bool zero = true;
    for (const char* c = begin + 1; c != r.ptr; ++c) zero = zero && (*c == '0' || *c == '.');
    if (zero) ++begin;
  }
  out.append(begin, std::size_t(r.ptr - begin));
}

void appendFixed(std::string& out, double value, int decimals) {
  if (!std::isfinite(value)) {
    out += "nan";  // never written for valid assets (every waypoint has a radius)
    return;
  }
  if (!appendFixedFast(out, value, decimals)) appendFixedExact(out, value, decimals);
}

std::string fixed(double value, int decimals) {
  std::string s;
  appendFixed(s, value, decimals);
  return s;
}

}  // namespace climbcover::io
