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
// Two digits at a time: "00" .. "99".
struct DigitPairs {
  char d[200];
  constexpr DigitPairs() : d() {
    for (int k = 0; k < 100; ++k) d[2 * k] = char('0' + k / 10), d[2 * k + 1] = char('0' + k % 10);
  }
};
constexpr DigitPairs kPairs;

// Writes `count` digits of v (leading zeros kept) ending just before `end`.
char* digitsBackward(char* end, std::uint64_t v, int count) {
  for (; count >= 2; count -= 2, v /= 100) {
    end -= 2;
    std::memcpy(end, kPairs.d + 2 * (v % 100), 2);
  }
  if (count) *--end = char('0' + v % 10);
  return end;
}

// `decimals` a constant: its divisions become multiplications.
template <int decimals>
char* formatFixedFast(char* dst, double value) {
  if (!(std::fabs(value) < 2147483648.0)) return nullptr;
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
  const std::uint64_t whole = q / kPow10[decimals], part = q % kPow10[decimals];
  int whole_digits = 1;
  while (whole_digits < 10 && whole >= kPow10[whole_digits]) ++whole_digits;
  char* p = dst;
  if (value < 0 && q != 0) *p++ = '-';  // "-0.000" is written "0.000"
  p += whole_digits;
  digitsBackward(p, whole, whole_digits);
  if (decimals > 0) {
    *p++ = '.';
    p += decimals;
    digitsBackward(p, part, decimals);
  }
  return p;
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

char* formatFixed(char* dst, double value, int decimals) {
  if (!std::isfinite(value)) {
    std::memcpy(dst, "nan", 3);  // never written for valid assets (every waypoint has a radius)
    return dst + 3;
  }
  char* end = nullptr;
  switch (decimals) {  // the writers' counts, and the rest the tests meet
    case 0: end = formatFixedFast<0>(dst, value); break;
    case 1: end = formatFixedFast<1>(dst, value); break;
    case 2: end = formatFixedFast<2>(dst, value); break;
    case 3: end = formatFixedFast<3>(dst, value); break;
    case 4: end = formatFixedFast<4>(dst, value); break;
    case 5: end = formatFixedFast<5>(dst, value); break;
    case 6: end = formatFixedFast<6>(dst, value); break;
    case 7: end = formatFixedFast<7>(dst, value); break;
    case 8: end = formatFixedFast<8>(dst, value); break;
    case 9: end = formatFixedFast<9>(dst, value); break;
    default: break;
  }
  if (end) return end;
  std::string s;
  appendFixedExact(s, value, decimals);
  if (s.size() > kFixedMaxChars) throw std::runtime_error("number too large to format");
  std::memcpy(dst, s.data(), s.size());
  return dst + s.size();
}

void appendFixed(std::string& out, double value, int decimals) {
  char buf[kFixedMaxChars];
  out.append(buf, std::size_t(formatFixed(buf, value, decimals) - buf));
}

std::string fixed(double value, int decimals) {
  std::string s;
  appendFixed(s, value, decimals);
  return s;
}

}  // namespace climbcover::io
