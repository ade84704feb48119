// `climbcover labels`: the label image round trip. The rules live in
// io/label_image.hpp; this file parses options and prints what happened.
#include "labels_cmd.hpp"

#include <iostream>
#include <memory>

#include "climbcover/io/assets_io.hpp"
#include "climbcover/io/imaging_plugin.hpp"
#include "climbcover/io/label_image.hpp"

namespace climbcover::cli {
namespace {

struct LabelsOptions {
  std::string dir, image, output;
  int scale = 1;
  bool snap = false;
};

void runExport(const LabelsOptions& o, const Output& out) {
  // The legend is drawn in the imaging plugin: load it while the assets are read.
  const io::imaging::Preload imaging;
  const io::AssetsFile a = io::readAssets(o.dir);
  const io::ExportedFiles f = io::exportLabelImage(a.grid, o.output, o.scale);
  out.progress("labels: " + std::to_string(a.grid.geometry.j_max * o.scale) + " x " +
               std::to_string(a.grid.geometry.i_max * o.scale) + " pixels (" + std::to_string(o.scale) +
               " per cell) -> " + f.image.string() + "; palette " + f.palette.string() + "; legend " +
               f.legend.string());
}

void runImport(const LabelsOptions& o, const Output& out) {
  const io::ImportResult r = io::importLabelImage(o.dir, o.image, o.snap);
  std::string line = "labels: " + o.image + " (" + std::to_string(r.scale) + " pixel(s) per cell): ";
  if (!r.written) {
    line += "no cell changed; " + o.dir + " left as it was";
  } else {
    line += std::to_string(r.changed) + " cell(s) changed (";
    bool first = true;
    for (const auto& [name, n] : r.per_label) {
      line += (first ? "" : ", ") + name + " " + std::to_string(n);
      first = false;
    }
    line += "); " + o.dir + " updated";
  }
  if (o.snap) line += "; --snap moved " + std::to_string(r.snapped) + " pixel(s)";
  if (r.majority) line += " and decided " + std::to_string(r.majority) + " mixed block(s) by their most common colour";
  if (r.transparent) line += "; " + std::to_string(r.transparent) + " transparent cell(s) kept their label";
  out.progress(line);
}

}  // namespace

void addLabels(CLI::App& app, Output& out) {
  CLI::App* labels = app.add_subcommand("labels", "Edit the label grid as an image: export it, paint it, import it");
  labels->require_subcommand(1);

  auto e = std::make_shared<LabelsOptions>();
  CLI::App* ex = labels->add_subcommand(
      "export", "Write the label image FILE.png, a GIMP palette FILE.gpl and a legend FILE-legend.png");
  ex->add_option("assets", e->dir, "Grid assets folder (what prepare wrote)")->required();
  ex->add_option("-o,--output", e->output, "Label image to write (.png)")->required();
  ex->add_option("--scale", e->scale, "Pixels per cell along each side (nearest neighbour)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  ex->callback([e, &out] { runExport(*e, out); });

  auto i = std::make_shared<LabelsOptions>();
  CLI::App* im = labels->add_subcommand(
      "import", "Read an edited label image back into the assets (changes nothing unless every pixel is valid)");
  im->add_option("assets", i->dir, "Grid assets folder to update")->required();
  im->add_option("image", i->image, "Edited label image (.png), the grid's size or an integer multiple")->required();
  im->add_flag("--snap", i->snap, "Map colours that are no label's to the nearest label colour");
  im->callback([i, &out] { runImport(*i, out); });
}

}  // namespace climbcover::cli
