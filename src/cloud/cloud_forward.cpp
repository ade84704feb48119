// The forwarders of cloud_plugin.hpp: no PCL here, only the table loaded on
// first use. The climbcover binary links this, never climbcover_cloud.
#include "climbcover/cloud/cloud_plugin.hpp"

#include "climbcover/io/plugin.hpp"

namespace climbcover::cloud {
namespace {
const PluginTable& table() { return io::plugin<PluginTable>(kPluginFile, kPluginEntry, "point clouds (PCL)"); }
}  // namespace

LabelledCloud readLabelledCloud(const std::filesystem::path& file, const LabelTable& labels, std::size_t max_points) {
  return table().read_labelled_cloud(file, labels, max_points);
}

void writeLabelledCloud(const std::filesystem::path& file, const LabelledCloud& cloud) {
  table().write_labelled_cloud(file, cloud);
}

void estimateNormals(LabelledCloud& cloud, const CylFrame& frame, const NormalSettings& settings) {
  table().estimate_normals(cloud, frame, settings);
}

CloudRead readCloud(const std::filesystem::path& file, const LabelTable& labels, std::size_t max_points) {
  return table().read_cloud(file, labels, max_points);
}

std::vector<std::int32_t> euclideanClusters(const std::vector<Eigen::Vector3f>& points, const ClusterSettings& settings) {
  return table().euclidean_clusters(points, settings);
}

}  // namespace climbcover::cloud
