// The cloud stage as the climbcover binary calls it: PCL (and the VTK it
// pulls in) lives in the plugin climbcover-cloud.so, mapped by the first call
// of one of these functions (io/plugin.hpp). Only the commands that touch a
// point cloud load it: prepare (it writes cloud.pcd), densify, render of an
// assets folder with cloud.pcd, demo. Everything else starts without PCL.
//
// The boundary is plain data: LabelledCloud, LabelTable, CylFrame, paths.
// To add a PCL function: implement it in src/cloud/ (a normal function of
// climbcover_cloud, which the tests link directly), add a member to
// PluginTable (and bump kAbi), fill it in cloud_plugin.cpp, and add a
// forwarder here and in cloud_forward.cpp.
#pragma once
#include <cstdint>
#include <filesystem>

#include "climbcover/cloud/clusters.hpp"
#include "climbcover/cloud/cloud_io.hpp"
#include "climbcover/cloud/normals.hpp"
#include "climbcover/core/cloud.hpp"
#include "climbcover/core/labels.hpp"

namespace climbcover::cloud {

inline constexpr const char* kPluginFile = "climbcover-cloud.so";
inline constexpr const char* kPluginEntry = "climbcover_cloud_plugin";

struct PluginTable {
  static constexpr std::uint32_t kAbi = 2;
  std::uint32_t abi;
  LabelledCloud (*read_labelled_cloud)(const std::filesystem::path&, const LabelTable&, std::size_t max_points);
  void (*write_labelled_cloud)(const std::filesystem::path&, const LabelledCloud&);
  void (*estimate_normals)(LabelledCloud&, const CylFrame&, const NormalSettings&);
  CloudRead (*read_cloud)(const std::filesystem::path&, const LabelTable&, std::size_t max_points);
  std::vector<std::int32_t> (*euclidean_clusters)(const std::vector<Eigen::Vector3f>&, const ClusterSettings&);
};

// The same contracts as climbcover::readLabelledCloud, writeLabelledCloud,
// estimateNormals, readCloud and euclideanClusters (cloud_io.hpp, normals.hpp, clusters.hpp), through the plugin. They throw
// io::PluginError when the plugin is missing.
LabelledCloud readLabelledCloud(const std::filesystem::path& file, const LabelTable& labels,
                                std::size_t max_points = 200'000'000);
void writeLabelledCloud(const std::filesystem::path& file, const LabelledCloud& cloud);
void estimateNormals(LabelledCloud& cloud, const CylFrame& frame, const NormalSettings& settings);
CloudRead readCloud(const std::filesystem::path& file, const LabelTable& labels, std::size_t max_points = 200'000'000);
std::vector<std::int32_t> euclideanClusters(const std::vector<Eigen::Vector3f>& points, const ClusterSettings& settings);

}  // namespace climbcover::cloud
