// The assets folder as a whole: read (validate everything, name the file)
// and write (validate, encode in memory, then replace the folder atomically).
#include "climbcover/io/assets_io.hpp"

#include <stdexcept>

#include "climbcover/core/error.hpp"
#include "climbcover/io/atomic_dir.hpp"

namespace fs = std::filesystem;

namespace climbcover::io {

AssetsFile readAssets(const fs::path& dir, const AssetLimits& limits) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw InputError(dir.string(), "no such assets folder");
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string(), "is not a folder (expected a grid assets folder)");
  const fs::path json_path = dir / "grid.json";
  if (!fs::exists(json_path, ec))
    throw InputError(json_path.string(), "is missing (is " + dir.string() + " a grid assets folder?)");
  GridHeader h = parseGridJson(readFile(json_path), json_path.string(), limits);

  AssetsFile a;
  a.grid.geometry = h.geometry;
  a.grid.frame = h.frame;
  a.grid.labels = std::move(h.labels);
  a.source = std::move(h.source);
  a.history = std::move(h.history);
  a.stored_frame = h.stored_frame;

  // Each layer is decoded (sizes checked against grid.json before any
  // pixel is allocated) and dropped from memory before the next one.
  const LayerSources src{(dir / h.layers.labels).string(), (dir / h.layers.radius).string(),
                         (dir / h.layers.normals).string()};
  a.grid.label = decodeLabelsPng(readFile(src.labels), h.geometry, a.grid.labels, src.labels);
  a.grid.radius = decodeRadiusTiff(readFile(src.radius), h.geometry, src.radius);
  a.grid.normal = decodeNormalsTiff(readFile(src.normals), h.geometry, src.normals);
  validateLayers(a.grid, src);
  return a;
}

const FolderKind& assetsFolderKind() {
  static const FolderKind kind{"an assets folder", {"grid.json", "labels.png", "radius.tiff", "normals.tiff", "cloud.pcd"}};
  return kind;
}

void writeAssets(const fs::path& dir, const AssetsFile& a, const ExtraFiles& extra, Existing existing) {
  // Invalid assets here are the caller's bug (prepare, label import), not
  // the user's input: std::invalid_argument, which the CLI reports as an
  // internal error. Nothing is written.
  const std::string where = "cannot write " + dir.string() + ": ";
  try {
    AssetLimits unlimited;
    unlimited.max_cells = std::size_t(-1);
    validateGeometry(a.grid.geometry, "grid geometry", unlimited);
    validateLayers(a.grid, {"labels", "radius", "normals"});
  } catch (const InputError& e) {
    throw std::invalid_argument(where + e.what());
  }
  if (!a.source.is_object()) throw std::invalid_argument(where + "\"source\" must be a JSON object");
  if (!a.history.is_array()) throw std::invalid_argument(where + "\"history\" must be a JSON array");

  // Encode everything first: a failure leaves no trace on disk.
  const std::string json = gridJsonText(a);
  const std::string labels = encodeLabelsPng(a.grid);
  const std::string radius = encodeRadiusTiff(a.grid);
  const std::string normals = encodeNormalsTiff(a.grid);

  // Updating rewrites the four files below and carries over the rest.
  static const FolderKind rewritten{"an assets folder", {"grid.json", "labels.png", "radius.tiff", "normals.tiff"}};
  AtomicDir out(dir, existing == Existing::update ? rewritten : assetsFolderKind(), existing);
  out.fill([&](const fs::path& tmp) {
    writeFile(tmp / "labels.png", labels);
    writeFile(tmp / "radius.tiff", radius);
    writeFile(tmp / "normals.tiff", normals);
    writeFile(tmp / "grid.json", json);
    if (extra) extra(tmp);
  });
  out.commit();
}

}  // namespace climbcover::io
