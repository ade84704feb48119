#include "climbcover/export/number_format.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace climbcover::io {

void appendFixed(std::string& out, double value, int decimals) {
  if (!std::isfinite(value)) {
    out += "nan";  // never written for valid assets (every waypoint has a radius)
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

std::string fixed(double value, int decimals) {
  std::string s;
  appendFixed(s, value, decimals);
  return s;
}

}  // namespace climbcover::io
