// grid.json: writing with a fixed key order, and a reader that refuses
// anything the rest of the program could trip over, with a message naming
// the field.
#include <cctype>
#include <climits>
#include <cmath>
#include <map>
#include <stdexcept>

#include "climbcover/core/error.hpp"
#include "climbcover/io/assets_io.hpp"

namespace climbcover::io {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

constexpr double kTwoPi = 2.0 * M_PI;
// Nesting deeper than this in "source"/"history" is refused: dumping and
// printing JSON recurse, and no provenance record needs more.
constexpr int kMaxDepth = 64;
// Axial coordinates beyond this are no aircraft (metres, relative to the
// frame origin); refusing them keeps cell centres exact enough to use.
constexpr double kMaxAxial = 1e6;

// A short rendering of an offending value for messages.
std::string shown(const json& v) {
  std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

struct Fields {
  const std::string& source;

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw InputError(source, field + " " + problem);
  }
  const json& need(const json& obj, const char* key, const std::string& field) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(field, "is missing");
    return *it;
  }
  int positiveInt(const json& obj, const char* key) const {
    const std::string f = std::string("\"") + key + "\"";
    const json& v = need(obj, key, f);
    if (!v.is_number_integer()) fail(f, "must be a positive integer (got " + shown(v) + ")");
    if (v.is_number_unsigned() ? v.get<std::uint64_t>() > std::uint64_t(INT_MAX) : v.get<std::int64_t>() > INT_MAX)
      fail(f, "is absurdly large (" + shown(v) + ")");
    if (v.get<std::int64_t>() <= 0) fail(f, "must be a positive integer (got " + shown(v) + ")");
    return int(v.get<std::int64_t>());
  }
  double number(const json& v, const std::string& field) const {
    if (!v.is_number()) fail(field, "must be a number (got " + shown(v) + ")");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(field, "must be finite");
    return d;
  }
  double number(const json& obj, const char* key) const {
    const std::string f = std::string("\"") + key + "\"";
    return number(need(obj, key, f), f);
  }
  Eigen::Vector3d vec3(const json& obj, const char* key, const std::string& parent) const {
    const std::string f = parent + ".\"" + key + "\"";
    const json& v = need(obj, key, f);
    if (!v.is_array() || v.size() != 3) fail(f, "must be an array of 3 numbers (got " + shown(v) + ")");
    return {number(v[0], f + "[0]"), number(v[1], f + "[1]"), number(v[2], f + "[2]")};
  }
  int byte(const json& v, const std::string& field) const {
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > 255)
      fail(field, "must be an integer from 0 to 255 (got " + shown(v) + ")");
    return int(v.get<std::int64_t>());
  }
  bool boolean(const json& obj, const char* key, const std::string& parent) const {
    const std::string f = parent + ".\"" + key + "\"";
    const json& v = need(obj, key, f);
    if (!v.is_boolean()) fail(f, "must be true or false (got " + shown(v) + ")");
    return v.get<bool>();
  }
  std::string string(const json& obj, const char* key, const std::string& parent) const {
    const std::string f = parent.empty() ? std::string("\"") + key + "\"" : parent + ".\"" + key + "\"";
    const json& v = need(obj, key, f);
    if (!v.is_string()) fail(f, "must be a string (got " + shown(v) + ")");
    return v.get<std::string>();
  }
};

// The axis/up pair to write: the stored pair when it still rebuilds the
// frame bit for bit (see StoredFrame), else the frame's own ez/ey.
StoredFrame frameToWrite(const AssetsFile& a) {
  const CylFrame& f = a.grid.frame;
  if (a.stored_frame) {
    try {
      const CylFrame g(f.origin(), a.stored_frame->axis, a.stored_frame->up);
      if (g.ex() == f.ex() && g.ey() == f.ey() && g.ez() == f.ez()) return *a.stored_frame;
    } catch (const std::invalid_argument&) {
    }
  }
  return {f.ez(), f.ey()};
}

ojson arr(const Eigen::Vector3d& v) { return ojson::array({v.x(), v.y(), v.z()}); }

LabelTable parseLabels(const json& root, const Fields& F) {
  const json& list = F.need(root, "labels", "\"labels\"");
  if (!list.is_array()) F.fail("\"labels\"", "must be an array of label objects");
  const LabelTable builtin = LabelTable::paper();
  LabelTable table = LabelTable::paper();
  std::map<int, std::size_t> ids;
  std::map<std::string, std::size_t> names;
  std::map<Rgb, std::size_t> colours;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string f = "\"labels\"[" + std::to_string(k) + "]";
    const json& e = list[k];
    if (!e.is_object()) F.fail(f, "must be an object {id, name, color, traversable, attached}");
    LabelInfo l;
    l.id = LabelId(F.byte(F.need(e, "id", f + ".\"id\""), f + ".\"id\""));
    l.name = F.string(e, "name", f);
    for (auto& c : l.name) c = char(std::tolower(static_cast<unsigned char>(c)));
    const json& c = F.need(e, "color", f + ".\"color\"");
    if (!c.is_array() || c.size() != 3) F.fail(f + ".\"color\"", "must be [r, g, b] (got " + shown(c) + ")");
    for (int i = 0; i < 3; ++i) l.color[i] = std::uint8_t(F.byte(c[i], f + ".\"color\"[" + std::to_string(i) + "]"));
    l.traversable = F.boolean(e, "traversable", f);
    const LabelInfo* known = builtin.find(l.id);
    // "attached" came after the first draft of the format: default
    // it from the built-in table (false for added labels) when absent.
    l.attached = e.contains("attached") ? F.boolean(e, "attached", f) : (known && known->attached);

    auto dup = [&](auto& seen, const auto& key, const std::string& what) {
      auto [it, fresh] = seen.emplace(key, k);
      if (!fresh) F.fail(f, "duplicates the " + what + " of \"labels\"[" + std::to_string(it->second) + "]");
    };
    dup(ids, int(l.id), "id " + std::to_string(int(l.id)));
    dup(names, l.name, "name '" + l.name + "'");
    dup(colours, l.color, "colour");
    if (known) {
      // The built-in labels (paper Table 1) are fixed; a file may only repeat them.
      if (known->name != l.name || known->color != l.color || known->traversable != l.traversable ||
          known->attached != l.attached)
        F.fail(f, "redefines built-in label " + std::to_string(int(l.id)) + " '" + known->name +
                      "' (name, colour, traversable and attached must match the built-in table)");
    } else {
      table.add(l, F.source + ": " + f);  // refuses clashes with built-ins the file does not list
    }
  }
  return table;
}

bool plainFileName(const std::string& s) {
  return !s.empty() && s != "." && s != ".." && s.find('/') == std::string::npos &&
         s.find('\\') == std::string::npos && s.find('\0') == std::string::npos;
}

}  // namespace

void validateGeometry(const GridGeometry& g, const std::string& source, const AssetLimits& limits) {
  const Fields F{source};
  if (g.i_max <= 0) F.fail("\"i_max\"", "must be a positive integer");
  if (g.j_max <= 0) F.fail("\"j_max\"", "must be a positive integer");
  if (g.cells() > limits.max_cells)
    F.fail("\"i_max\" x \"j_max\"", "= " + std::to_string(g.cells()) + " cells exceeds the limit of " +
                                        std::to_string(limits.max_cells) + " (--max-cells)");
  if (!std::isfinite(g.dtheta) || g.dtheta <= 0) F.fail("\"dtheta\"", "must be a positive number of radians");
  if (!std::isfinite(g.dz) || g.dz <= 0) F.fail("\"dz\"", "must be a positive number of metres");
  if (!(std::abs(g.i_max * g.dtheta - kTwoPi) <= 1e-6))
    F.fail("\"i_max\" * \"dtheta\"", "must be 2 pi (the rows span the whole circle); got " +
                                          std::to_string(g.i_max * g.dtheta));
  if (!std::isfinite(g.theta_min) || std::abs(g.theta_min) > 2 * kTwoPi)
    F.fail("\"theta_min\"", "must be an angle in radians within [-4 pi, 4 pi]");
  if (!std::isfinite(g.z_min) || std::abs(g.z_min) > kMaxAxial || std::abs(g.z_min + g.j_max * g.dz) > kMaxAxial)
    F.fail("\"z_min\"", "and \"j_max\" * \"dz\" must keep the grid within 1e6 m of the frame origin");
}

ojson gridJson(const AssetsFile& a) {
  const GridGeometry& g = a.grid.geometry;
  const StoredFrame fr = frameToWrite(a);
  ojson labels = ojson::array();
  for (const auto& l : a.grid.labels.all())
    labels.push_back(ojson{{"id", int(l.id)},
                           {"name", l.name},
                           {"color", {int(l.color[0]), int(l.color[1]), int(l.color[2])}},
                           {"traversable", l.traversable},
                           {"attached", l.attached}});
  ojson j;
  j["format"] = kGridFormat;
  j["version"] = kGridVersion;
  j["i_max"] = g.i_max;
  j["j_max"] = g.j_max;
  j["dtheta"] = g.dtheta;
  j["dz"] = g.dz;
  j["theta_min"] = g.theta_min;
  j["z_min"] = g.z_min;
  j["frame"] = ojson{{"origin", arr(a.grid.frame.origin())}, {"axis", arr(fr.axis)}, {"up", arr(fr.up)}};
  j["labels"] = std::move(labels);
  j["layers"] = ojson{{"labels", "labels.png"}, {"radius", "radius.tiff"}, {"normals", "normals.tiff"}};
  j["source"] = ojson(a.source);    // nlohmann::json keeps keys sorted: deterministic
  j["history"] = ojson(a.history);
  return j;
}

std::string gridJsonText(const AssetsFile& a) {
  // Doubles are dumped with the shortest digits that read back to the same
  // double. Invalid UTF-8 in provenance strings (file names are bytes on
  // Linux) is replaced rather than thrown on.
  return gridJson(a).dump(2, ' ', false, ojson::error_handler_t::replace) + "\n";
}

GridHeader parseGridJson(const std::string& text, const std::string& source, const AssetLimits& limits) {
  const Fields F{source};
  bool too_deep = false;
  json root;
  try {
    root = json::parse(text, [&](int depth, json::parse_event_t, json&) {
      if (depth > kMaxDepth) too_deep = true;
      return depth <= kMaxDepth;
    });
  } catch (const json::exception& e) {
    // Drop nlohmann's "[json.exception.parse_error.101] " tag; keep the where and why.
    std::string why = e.what();
    if (!why.empty() && why[0] == '[' && why.find("] ") != std::string::npos) why = why.substr(why.find("] ") + 2);
    // Its "last read" echoes raw bytes of the file: keep the terminal sane.
    for (auto& c : why)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    throw InputError(source, "invalid JSON: " + why);
  }
  if (too_deep) throw InputError(source, "JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
  if (!root.is_object()) throw InputError(source, "must hold a JSON object (a climbcover grid description)");

  const json& format = F.need(root, "format", "\"format\"");
  if (format != json(kGridFormat))
    F.fail("\"format\"", std::string("must be \"") + kGridFormat + "\" (got " + shown(format) + ")");
  const json& version = F.need(root, "version", "\"version\"");
  if (!version.is_number_integer()) F.fail("\"version\"", "must be an integer (got " + shown(version) + ")");
  if (version.get<std::int64_t>() != kGridVersion)
    F.fail("\"version\"", shown(version) + " is unknown (this climbcover reads version " +
                               std::to_string(kGridVersion) + ")");

  GridHeader h;
  GridGeometry& g = h.geometry;
  g.i_max = F.positiveInt(root, "i_max");
  g.j_max = F.positiveInt(root, "j_max");
  g.dtheta = F.number(root, "dtheta");
  g.dz = F.number(root, "dz");
  g.theta_min = F.number(root, "theta_min");
  g.z_min = F.number(root, "z_min");
  validateGeometry(g, source, limits);

  const json& frame = F.need(root, "frame", "\"frame\"");
  if (!frame.is_object()) F.fail("\"frame\"", "must be an object {origin, axis, up}");
  const Eigen::Vector3d origin = F.vec3(frame, "origin", "\"frame\"");
  h.stored_frame.axis = F.vec3(frame, "axis", "\"frame\"");
  h.stored_frame.up = F.vec3(frame, "up", "\"frame\"");
  if (!std::isfinite(h.stored_frame.axis.norm()) || !std::isfinite(h.stored_frame.up.norm()))
    F.fail("\"frame\"", "vectors are too large");
  try {
    h.frame = CylFrame(origin, h.stored_frame.axis, h.stored_frame.up);
  } catch (const std::invalid_argument& e) {
    F.fail("\"frame\"", std::string("is not a frame: ") + e.what());
  }

  h.labels = parseLabels(root, F);

  const json& layers = F.need(root, "layers", "\"layers\"");
  if (!layers.is_object()) F.fail("\"layers\"", "must be an object {labels, radius, normals}");
  h.layers.labels = F.string(layers, "labels", "\"layers\"");
  h.layers.radius = F.string(layers, "radius", "\"layers\"");
  h.layers.normals = F.string(layers, "normals", "\"layers\"");
  for (const auto& [key, name] : {std::pair<const char*, const std::string&>{"labels", h.layers.labels},
                                  {"radius", h.layers.radius},
                                  {"normals", h.layers.normals}})
    if (!plainFileName(name))
      F.fail(std::string("\"layers\".\"") + key + "\"", "must be a file name inside the assets folder (got \"" + name + "\")");

  if (auto it = root.find("source"); it != root.end()) {
    if (!it->is_object()) F.fail("\"source\"", "must be an object");
    h.source = *it;
  }
  if (auto it = root.find("history"); it != root.end()) {
    if (!it->is_array()) F.fail("\"history\"", "must be an array");
    h.history = *it;
  }
  return h;
}

}  // namespace climbcover::io
