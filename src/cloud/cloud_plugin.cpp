// The entry point of climbcover-cloud.so: the table of the cloud stage's PCL
// functions (cloud_plugin.hpp). Built only into the plugin.
#include "climbcover/cloud/cloud_plugin.hpp"

#include "climbcover/cloud/cloud_io.hpp"
#include "climbcover/cloud/clusters.hpp"
#include "climbcover/io/plugin.hpp"

namespace {
const climbcover::cloud::PluginTable table{
    climbcover::cloud::PluginTable::kAbi,
    &climbcover::readLabelledCloud,
    &climbcover::writeLabelledCloud,
    &climbcover::estimateNormals,
    &climbcover::readCloud,
    &climbcover::euclideanClusters,
};
}  // namespace

CLIMBCOVER_PLUGIN_ENTRY(climbcover_cloud_plugin, table)
