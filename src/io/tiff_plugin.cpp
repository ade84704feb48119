// The entry point of climbcover-tiff.so: the libtiff encoder and decoder
// (tiff_codec.hpp) as a table. Built only into the plugin.
#include "climbcover/io/plugin.hpp"
#include "tiff_codec.hpp"

namespace {
using climbcover::io::tiff::PluginTable;
const PluginTable table{PluginTable::kAbi, &climbcover::io::tiff::encodeLibtiff, &climbcover::io::tiff::decodeLibtiff};
}  // namespace

CLIMBCOVER_PLUGIN_ENTRY(climbcover_tiff_plugin, table)
