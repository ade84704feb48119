// Grid assets on disk (format version 1, issue 3): the folder `prepare` writes
// and `plan`, `info` and the label editor read.
//
//   grid.json     geometry, frame, label table, layer file names, provenance
//   labels.png    8-bit RGB, i_max rows x j_max columns, the label's colour
//   radius.tiff   32-bit float, 1 channel, metres, NaN = no surface
//   normals.tiff  32-bit float, 3 channels, unit normals in mesh coordinates
//
// Channel order of normals.tiff: cv::imread(..., IMREAD_UNCHANGED) gives
// nx, ny, nz as channels 0, 1, 2. OpenCV stores a 3-channel TIFF as RGB and
// swaps on both write and read, so a reader that does not swap (tifffile,
// libtiff) sees the samples in the order nz, ny, nx.
//
// Output is deterministic: the same AssetsFile gives the same bytes, and
// write -> read -> write gives the same bytes again.
//
// Every refusal is an InputError whose one-line message names the file and
// the field, pixel or cell, e.g. `assets/grid.json: "i_max" must be a
// positive integer`.
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "climbcover/core/grid.hpp"
#include "climbcover/io/atomic_dir.hpp"

namespace climbcover::io {

inline constexpr const char* kGridFormat = "climbcover-grid";
inline constexpr int kGridVersion = 1;

struct AssetLimits {
  std::size_t max_cells = 50'000'000;  // --max-cells; checked before any layer is allocated
};

// The frame's "axis" and "up" exactly as a grid.json holds them. CylFrame
// normalises its inputs, which can move the last bit of ez/ey; writing
// ez()/ey() of a frame read back would then change the file by an ulp.
// writeAssets writes these values instead whenever they still rebuild
// grid.frame bit for bit, which keeps write -> read -> write byte-identical.
struct StoredFrame {
  Eigen::Vector3d axis{0, 0, 1}, up{0, 1, 0};
};

struct LayerFiles {
  std::string labels = "labels.png", radius = "radius.tiff", normals = "normals.tiff";
};

// Provenance keys that `summary` understands (all optional; any JSON allowed):
//   source: {"input": path, "sha256": hex, "rules": path, "options": {...},
//            "holes": {"filled": n, "empty": n}}
//   history: [{"action": "import-labels", "input": path, "sha256": hex, ...}, ...]
struct AssetsFile {
  GridAssets grid;
  nlohmann::json source = nlohmann::json::object();   // provenance: input file, sha256, options
  nlohmann::json history = nlohmann::json::array();   // later edits (label imports)
  std::optional<StoredFrame> stored_frame;            // set by readAssets; see StoredFrame
};

// grid.json without its layers: what parseGridJson returns.
struct GridHeader {
  GridGeometry geometry;
  CylFrame frame;
  StoredFrame stored_frame;
  LabelTable labels;
  LayerFiles layers;
  nlohmann::json source = nlohmann::json::object();
  nlohmann::json history = nlohmann::json::array();
};

// --- the folder -------------------------------------------------------------

// Reads and validates a whole assets folder.
AssetsFile readAssets(const std::filesystem::path& dir, const AssetLimits& limits = {});
// Validates, encodes everything in memory, then writes through AtomicDir: a
// failure leaves an existing folder at `dir` untouched.
// `extra`, when given, writes further files (prepare's cloud.pcd) into the
// temporary folder before it is renamed into place, so they land together;
// if it throws, nothing replaces `dir`. Invalid assets are the caller's bug:
// std::invalid_argument, before anything is written.
// An existing `dir` is replaced whole only when it holds nothing but assets
// files (assetsFolderKind), or with Existing::update (label import) keeps
// whatever else it holds, cloud.pcd included.
using ExtraFiles = std::function<void(const std::filesystem::path& tmp_dir)>;
void writeAssets(const std::filesystem::path& dir, const AssetsFile& assets, const ExtraFiles& extra = {},
                 Existing existing = Existing::replace);
// grid.json, labels.png, radius.tiff, normals.tiff and prepare's cloud.pcd.
const FolderKind& assetsFolderKind();

// --- the pieces, for reuse without the whole folder ---------------------------

// grid.json content (key order fixed: format, version, sizes, frame, labels,
// layers, source, history). Serialise with gridJsonText for the file's bytes.
nlohmann::ordered_json gridJson(const AssetsFile& assets);
std::string gridJsonText(const AssetsFile& assets);
// Parses and validates grid.json text; `source` names the file in messages.
GridHeader parseGridJson(const std::string& text, const std::string& source, const AssetLimits& limits = {});
// Checks a geometry as grid.json must hold it (positive sizes within the
// limit, i_max * dtheta == 2 pi within 1e-6, finite numbers).
void validateGeometry(const GridGeometry& g, const std::string& source, const AssetLimits& limits = {});

// labels.png bytes. Throws std::invalid_argument when a cell's label is not
// in the table (a bug in the caller, not bad input).
std::string encodeLabelsPng(const GridAssets& grid);
// Decodes a label image: must be an 8-bit RGB PNG of i_max rows by j_max
// columns whose every pixel has the colour of a label in `labels`. Refuses
// grey, palette, alpha and 16-bit PNGs, truncated or corrupt files and
// unknown colours (count and the first (row, column, colour)).
std::vector<LabelId> decodeLabelsPng(const std::string& bytes, const GridGeometry& g, const LabelTable& labels,
                                     const std::string& source);

// radius.tiff / normals.tiff bytes (uncompressed float TIFF, see layers_io.cpp).
std::string encodeRadiusTiff(const GridAssets& grid);
std::string encodeNormalsTiff(const GridAssets& grid);
// Decoders check size, sample type and channel count; values are checked by
// validateLayers.
std::vector<float> decodeRadiusTiff(const std::string& bytes, const GridGeometry& g, const std::string& source);
std::vector<float> decodeNormalsTiff(const std::string& bytes, const GridGeometry& g, const std::string& source);

// Where the layers come from, for messages.
struct LayerSources {
  std::string labels, radius, normals;
};
// Cross-layer rules: layer sizes match the geometry; every label is in the
// table; radius is NaN (no surface) or finite and >= 0; normals are finite,
// and unit length (within 1e-3) wherever there is a radius; no traversable
// cell lacks a radius.
void validateLayers(const GridAssets& grid, const LayerSources& sources);

// --- provenance and summary ------------------------------------------------

// SHA-256 (FIPS 180-4) as 64 lower-case hex digits.
std::string sha256Hex(const std::string& bytes);
// Same, streaming a file; throws InputError naming it when unreadable.
std::string sha256FileHex(const std::filesystem::path& file);

// The human summary `climbcover info` prints: grid size, resolution (deg,
// m), frame, cells per label (count and %), radius range, holes (when the
// source records them), source file and history.
std::string summary(const AssetsFile& assets);
// The same facts as JSON (for `info --json`).
nlohmann::ordered_json summaryJson(const AssetsFile& assets);

}  // namespace climbcover::io
