// Label image round trip (issue 5): export the label grid as a PNG a person
// can paint in any image editor, with a GIMP palette and a legend so they
// paint only with valid colours, and import the painted image back.
//
// Import rules (decided here, tested in tests/io/label_image_test.cpp):
// - size: the grid's j_max x i_max, or an exact integer multiple N of both
//   (an export with --scale N); each N x N block must be one colour.
// - colour: every opaque pixel must be a label's colour exactly; otherwise
//   the import fails with the count and the first few (row, column, colour)
//   and changes nothing. With `snap`, unknown colours take the nearest label
//   colour (squared RGB distance; ties go to the lower id) and the number of
//   pixels moved is reported. Snapping happens per pixel; then, on a scaled
//   image, a block that is still mixed (an anti-aliased edge across it)
//   takes its most common colour, and the number of such blocks is
//   reported. Without snap a mixed block is refused.
// - alpha: a pixel with alpha 0 keeps the cell's current label (paint on a
//   transparent layer); any other alpha counts as opaque, because editors
//   leave partly transparent pixels at brush edges whose colour is meant.
// - PNG kinds: 8-bit RGB/RGBA as is; greyscale (1-16 bit) as grey RGB;
//   palette expanded to RGB (exact, the palette holds the RGB values);
//   16-bit samples only when every sample is an exact 8-bit value times 257
//   (what an 8-bit image saved as 16-bit holds), otherwise refused.
// - a traversable label painted on a cell without surface (NaN radius) is
//   refused: plan would need a radius there.
#pragma once
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "climbcover/core/grid.hpp"

namespace climbcover::io {

// --- export -------------------------------------------------------------------

// The label image: 8-bit RGB PNG, each cell an N x N block of its label's
// colour (N = scale >= 1). At scale 1 the bytes equal labels.png's.
std::string encodeLabelImage(const GridAssets& grid, int scale);
// GIMP palette text: "GIMP Palette", "Name: <name>", "Columns: ...", then
// one "R G B<TAB>name" line per label in id order.
std::string labelPaletteGpl(const LabelTable& labels, const std::string& name);
// Legend PNG: one row per label with its colour swatch, id, name and
// whether the robot may drive on it.
std::string encodeLegendPng(const LabelTable& labels);

struct ExportedFiles {
  std::filesystem::path image, palette, legend;  // FILE.png, FILE.gpl, FILE-legend.png
};
// Writes the three files beside `image` (each atomically). Throws
// InputError naming a file that cannot be written; std::invalid_argument
// for scale < 1 or a grid too large to scale.
ExportedFiles exportLabelImage(const GridAssets& grid, const std::filesystem::path& image, int scale);

// --- import -------------------------------------------------------------------

struct DecodedLabelImage {
  std::vector<LabelId> label;  // the new label grid (row-major, as GridAssets)
  int scale = 1;
  std::size_t snapped = 0;      // pixels whose colour --snap moved
  std::size_t transparent = 0;  // cells that kept their label through alpha 0
  std::size_t majority = 0;     // --snap: mixed blocks decided by their most common colour
};
// Decodes an edited label image against the current grid (its size, table
// and labels for transparent cells). Throws InputError naming `source`.
DecodedLabelImage decodeLabelImage(const std::string& bytes, const GridAssets& current, bool snap,
                                   const std::string& source);

struct ImportResult {
  std::size_t changed = 0;                       // cells whose label changed
  std::map<std::string, std::size_t> per_label;  // new label name -> cells changed to it
  std::size_t snapped = 0, transparent = 0, majority = 0;
  int scale = 1;
  bool written = false;  // false when no cell changed: the folder is untouched
};
// Reads the assets folder, decodes `image`, and when cells change rewrites
// the folder atomically (writeAssets) with the new labels, radius and
// normals as they were, and a history entry
//   {"action":"import-labels","input":path,"sha256":hex,"changed":{name:n}}.
ImportResult importLabelImage(const std::filesystem::path& assets_dir, const std::filesystem::path& image,
                              bool snap);

}  // namespace climbcover::io
