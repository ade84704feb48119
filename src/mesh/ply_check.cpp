#include "ply_check.hpp"

#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "climbcover/core/error.hpp"

namespace climbcover::detail {
namespace {

// Bytes of a PLY scalar type name, 0 when unknown.
int typeSize(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}
bool isSigned(const std::string& t) { return t == "char" || t == "short" || t == "int" || t[0] == 'i'; }
bool isFloat(const std::string& t) { return t == "float" || t == "double" || t[0] == 'f'; }

struct Property {
  bool list = false;
  std::string count_type, type;  // count_type only for lists
};
struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> props;
};

enum class Format { kAscii, kLittle, kBig };

// Reads the list count of a binary record at `p` (bounds already checked).
std::int64_t readCount(const unsigned char* p, const std::string& type, bool little) {
  const int n = typeSize(type);
  std::uint64_t v = 0;
  for (int k = 0; k < n; ++k) v |= std::uint64_t(p[little ? k : n - 1 - k]) << (8 * k);
  if (isSigned(type) && n < 8 && (v >> (8 * n - 1)) & 1) return -1;  // negative
  return std::int64_t(v);
}

class AsciiTokens {
 public:
  AsciiTokens(const std::string& s, std::size_t off) : s_(s), off_(off) {}
  // The next whitespace-separated token, or false at the end of the file.
  bool next(std::string& tok) {
    while (off_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[off_]))) ++off_;
    if (off_ >= s_.size()) return false;
    const std::size_t start = off_;
    while (off_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[off_]))) ++off_;
    tok.assign(s_, start, std::min<std::size_t>(off_ - start, 64));
    return true;
  }

 private:
  const std::string& s_;
  std::size_t off_;
};

bool isNumber(const std::string& tok, bool integer) {
  if (tok.empty()) return false;
  char* end = nullptr;
  errno = 0;
  if (integer) {
    const long long v = std::strtoll(tok.c_str(), &end, 10);
    return *end == '\0' && errno == 0 && v >= 0;
  }
  std::strtod(tok.c_str(), &end);
  return *end == '\0';
}

}  // namespace

bool looksLikePly(const std::string& bytes, const std::string& ext) {
  if (ext == ".ply") return true;
  // assimp recognises the magic in any case ("plY" too), so must we.
  auto lower = [&](std::size_t k) { return char(std::tolower(static_cast<unsigned char>(bytes[k]))); };
  return bytes.size() >= 3 && lower(0) == 'p' && lower(1) == 'l' && lower(2) == 'y';
}

void checkPly(const std::string& bytes, const std::string& source) {
  // --- header ---------------------------------------------------------------
  std::size_t off = 0, line_no = 0;
  Format format = Format::kAscii;
  bool have_format = false, ended = false;
  std::vector<Element> elements;
  while (!ended) {
    const std::size_t eol = bytes.find('\n', off);
    if (eol == std::string::npos)
      throw InputError(source, "truncated PLY: the header has no 'end_header' line");
    std::string line = bytes.substr(off, std::min<std::size_t>(eol - off, 4096));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    off = eol + 1;
    ++line_no;
    const std::string where = "PLY header line " + std::to_string(line_no);
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (line_no == 1) {
      if (word != "ply" && word != "PLY") throw InputError(source, "is not a PLY file (no 'ply' magic line)");
      continue;
    }
    if (word.empty() || word == "comment" || word == "obj_info") continue;
    if (word == "format") {
      std::string f;
      ls >> f;
      if (f == "ascii") format = Format::kAscii;
      else if (f == "binary_little_endian") format = Format::kLittle;
      else if (f == "binary_big_endian") format = Format::kBig;
      else throw InputError(source, where + ": unknown format '" + f + "'");
      have_format = true;
    } else if (word == "element") {
      Element e;
      std::string count;
      ls >> e.name >> count;
      if (e.name.empty() || !isNumber(count, true))
        throw InputError(source, where + ": expected 'element NAME COUNT'");
      errno = 0;
      e.count = std::strtoull(count.c_str(), nullptr, 10);
      if (errno) throw InputError(source, where + ": element count " + count + " is too large");
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) throw InputError(source, where + ": property before any element");
      Property p;
      std::string t, name;
      ls >> t;
      if (t == "list") {
        p.list = true;
        ls >> p.count_type >> p.type >> name;
        if (typeSize(p.count_type) == 0 || isFloat(p.count_type))
          throw InputError(source, where + ": list count type '" + p.count_type + "' is not an integer type");
      } else {
        p.type = t;
        ls >> name;
      }
      if (typeSize(p.type) == 0) throw InputError(source, where + ": unknown property type '" + p.type + "'");
      if (name.empty()) throw InputError(source, where + ": property without a name");
      elements.back().props.push_back(p);
    } else if (word == "end_header") {
      ended = true;
    } else {
      throw InputError(source, where + ": unexpected '" + word.substr(0, 32) + "'");
    }
  }
  if (!have_format) throw InputError(source, "PLY header has no 'format' line");

  // --- body: every declared record must be there ------------------------------
  auto missing = [&](const Element& e, std::uint64_t r) {
    return InputError(source, "truncated PLY: element '" + e.name + "' declares " + std::to_string(e.count) +
                                  " records, the file ends in record " + std::to_string(r + 1));
  };
  if (format == Format::kAscii) {
    AsciiTokens toks(bytes, off);
    std::string tok;
    for (const Element& e : elements) {
      if (e.props.empty()) continue;  // records without properties take no text
      for (std::uint64_t r = 0; r < e.count; ++r)
        for (const Property& p : e.props) {
          if (!toks.next(tok)) throw missing(e, r);
          std::uint64_t items = 1;
          if (p.list) {
            if (!isNumber(tok, true))
              throw InputError(source, "PLY element '" + e.name + "' record " + std::to_string(r + 1) +
                                           ": list count '" + tok + "' is not a non-negative integer");
            items = std::strtoull(tok.c_str(), nullptr, 10);
          }
          for (std::uint64_t k = 0; k < items; ++k) {
            if (p.list && !toks.next(tok)) throw missing(e, r);
            if (!isNumber(tok, false))
              throw InputError(source, "PLY element '" + e.name + "' record " + std::to_string(r + 1) + ": '" +
                                           tok + "' is not a number");
          }
        }
    }
    return;
  }
  const bool little = format == Format::kLittle;
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t n = bytes.size();
  for (const Element& e : elements) {
    if (e.props.empty()) continue;
    bool fixed = true;
    std::uint64_t record = 0;
    for (const Property& q : e.props) {
      fixed = fixed && !q.list;
      record += std::uint64_t(typeSize(q.type));
    }
    if (fixed) {  // no lists: the element's size is known without walking it
      if (e.count > (n - off) / record) throw missing(e, (n - off) / record);
      off += std::size_t(e.count * record);
      continue;
    }
    for (std::uint64_t r = 0; r < e.count; ++r)
      for (const Property& q : e.props) {
        if (!q.list) {
          if (n - off < std::size_t(typeSize(q.type))) throw missing(e, r);
          off += std::size_t(typeSize(q.type));
          continue;
        }
        const std::size_t cs = std::size_t(typeSize(q.count_type));
        if (n - off < cs) throw missing(e, r);
        const std::int64_t items = readCount(p + off, q.count_type, little);
        off += cs;
        if (items < 0)
          throw InputError(source, "PLY element '" + e.name + "' record " + std::to_string(r + 1) +
                                       ": negative list count");
        if (std::uint64_t(items) > (n - off) / std::size_t(typeSize(q.type))) throw missing(e, r);
        off += std::size_t(items) * std::size_t(typeSize(q.type));
      }
  }
}

}  // namespace climbcover::detail
