#include "off_check.hpp"

#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "climbcover/core/error.hpp"

namespace climbcover::detail {
namespace {

// The content lines of the file: comments and blank lines skipped, each
// split into (at most a few hundred) tokens; numbered as in the file.
class Lines {
 public:
  explicit Lines(const std::string& s) : s_(s) {}
  bool next(std::vector<std::string>& toks, std::size_t& line_no) {
    while (off_ < s_.size()) {
      std::size_t eol = s_.find('\n', off_);
      if (eol == std::string::npos) eol = s_.size();
      ++line_;
      toks.clear();
      std::size_t k = off_;
      const std::size_t end = std::min(eol, s_.find('#', off_));
      while (k < end && toks.size() < 256) {
        while (k < end && std::isspace(static_cast<unsigned char>(s_[k]))) ++k;
        const std::size_t start = k;
        while (k < end && !std::isspace(static_cast<unsigned char>(s_[k]))) ++k;
        if (k > start) toks.push_back(s_.substr(start, std::min<std::size_t>(k - start, 64)));
      }
      off_ = eol + 1;
      if (!toks.empty()) {
        line_no = line_;
        return true;
      }
    }
    return false;
  }

 private:
  const std::string& s_;
  std::size_t off_ = 0, line_ = 0;
};

bool isHeader(const std::string& t) {
  std::size_t k = 0;
  if (t.compare(k, 2, "ST") == 0) k += 2;
  if (k < t.size() && t[k] == 'C') ++k;
  if (k < t.size() && t[k] == 'N') ++k;
  return t.compare(k, std::string::npos, "OFF") == 0;
}

bool unsignedInt(const std::string& t, std::uint64_t& v) {
  if (t.empty() || !std::isdigit(static_cast<unsigned char>(t[0]))) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtoull(t.c_str(), &end, 10);
  return *end == '\0' && errno == 0;
}

bool number(const std::string& t) {
  char* end = nullptr;
  std::strtod(t.c_str(), &end);
  return !t.empty() && *end == '\0';
}

}  // namespace

bool looksLikeOff(const std::string& bytes, const std::string& ext) {
  if (ext == ".off") return true;
  std::size_t k = 0;
  while (k < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[k]))) ++k;
  std::size_t e = k;
  while (e < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[e]))) ++e;
  return e > k && isHeader(bytes.substr(k, e - k));
}

void checkOff(const std::string& bytes, const std::string& source) {
  Lines lines(bytes);
  std::vector<std::string> t;
  std::size_t no = 0;
  auto at = [&](const std::string& what) { return InputError(source, "OFF line " + std::to_string(no) + ": " + what); };
  if (!lines.next(t, no)) throw InputError(source, "OFF file holds nothing");
  std::size_t first = 0;  // where the counts start on this line
  if (isHeader(t[0])) {
    first = 1;
    if (t.size() == 1) {  // counts on the next line
      if (!lines.next(t, no)) throw InputError(source, "OFF file ends after its header");
      first = 0;
    }
  } else if (t[0].find("OFF") != std::string::npos) {
    throw at("unsupported OFF variant '" + t[0] + "' (4OFF, nOFF and binary OFF are not read)");
  }
  std::uint64_t nv = 0, nf = 0;
  if (t.size() < first + 2 || !unsignedInt(t[first], nv) || !unsignedInt(t[first + 1], nf))
    throw at("expected the vertex and face counts");
  if (nv == 0 || nf == 0) throw at("an OFF mesh needs at least one vertex and one face");
  if (nv > bytes.size() || nf > bytes.size()) throw at("counts larger than the file can hold");
  for (std::uint64_t v = 0; v < nv; ++v) {
    if (!lines.next(t, no))
      throw InputError(source, "truncated OFF: " + std::to_string(nv) + " vertices declared, " + std::to_string(v) +
                                   " present");
    if (t.size() < 3) throw at("a vertex needs 3 coordinates");
    for (const auto& x : t)
      if (!number(x)) throw at("'" + x + "' is not a number");
  }
  for (std::uint64_t f = 0; f < nf; ++f) {
    if (!lines.next(t, no))
      throw InputError(source, "truncated OFF: " + std::to_string(nf) + " faces declared, " + std::to_string(f) +
                                   " present");
    std::uint64_t k = 0;
    if (!unsignedInt(t[0], k) || k == 0) throw at("a face starts with its number of corners (1 to 9)");
    if (k > 9) throw at("a face with " + std::to_string(k) + " corners; the OFF reader takes at most 9");
    if (t.size() < 1 + k) throw at("the face claims " + std::to_string(k) + " corners and lists fewer");
    for (std::size_t c = 1; c <= k; ++c) {
      std::uint64_t idx = 0;
      if (!unsignedInt(t[c], idx) || idx >= nv)
        throw at("corner '" + t[c] + "' is not a vertex index below " + std::to_string(nv));
    }
    for (std::size_t c = k + 1; c < t.size(); ++c)
      if (!number(t[c])) throw at("'" + t[c] + "' is not a number");
  }
}

}  // namespace climbcover::detail
