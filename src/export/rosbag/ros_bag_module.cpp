// climbcover-rosbag.so: the only code that includes ROS headers. A plugin
// (io/plugin.hpp) loaded by io::writeRosBag (ros_bag.cpp), so that librosbag
// and its dependencies are mapped by `export --ros` alone. See ros_bag.hpp.
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Path.h>
#include <rosbag/bag.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstdio>
#include <cstring>
#include <exception>

#include "climbcover/export/ros_bag.hpp"
#include "climbcover/io/plugin.hpp"

namespace {
using namespace climbcover::io;

geometry_msgs::Point point(const Eigen::Vector3d& p) {
  geometry_msgs::Point q;
  q.x = p.x();
  q.y = p.y();
  q.z = p.z();
  return q;
}

geometry_msgs::Pose pose(const ScenePose& p) {
  geometry_msgs::Pose q;
  q.position = point(p.position);
  q.orientation.x = p.orientation.x();
  q.orientation.y = p.orientation.y();
  q.orientation.z = p.orientation.z();
  q.orientation.w = p.orientation.w();
  return q;
}

std_msgs::ColorRGBA colour(const SceneColour& c) {
  std_msgs::ColorRGBA q;
  q.r = float(c[0] / 255.0);
  q.g = float(c[1] / 255.0);
  q.b = float(c[2] / 255.0);
  q.a = 1;
  return q;
}

std_msgs::Header header(const Scene& s, const ros::Time& t, std::uint32_t seq = 0) {
  std_msgs::Header h;
  h.seq = seq;
  h.stamp = t;
  h.frame_id = s.frame_id;
  return h;
}

visualization_msgs::Marker marker(const Scene& s, const ros::Time& t, const std::string& ns, int id, int type) {
  visualization_msgs::Marker m;
  m.header = header(s, t);
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1;
  m.scale.x = m.scale.y = m.scale.z = 1;
  m.color.a = 1;
  m.frame_locked = true;
  return m;
}

// A TRIANGLE_LIST with one colour per vertex (each triangle its part's).
visualization_msgs::Marker meshMarker(const Scene& s, const ros::Time& t, const std::string& ns, const SceneMesh& mesh) {
  visualization_msgs::Marker m = marker(s, t, ns, 0, visualization_msgs::Marker::TRIANGLE_LIST);
  m.points.reserve(mesh.triangles.size() * 3);
  m.colors.reserve(mesh.triangles.size() * 3);
  std::vector<std_msgs::ColorRGBA> part_colour;
  for (const ScenePart& p : mesh.parts) part_colour.push_back(colour(p.colour));
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k)
    for (std::uint32_t v : mesh.triangles[k]) {
      m.points.push_back(point(mesh.vertices[v]));
      m.colors.push_back(part_colour[mesh.triangle_part[k]]);
    }
  return m;
}

// rosbag writes a given connection header as it is, so it must carry the
// type, checksum and definition itself; "latching" makes `rosbag play`
// latch the plan's topics, so rviz shows them whenever it subscribes.
template <class M>
boost::shared_ptr<ros::M_string> connection(const std::string& topic, bool latched) {
  auto h = boost::make_shared<ros::M_string>();
  (*h)["topic"] = topic;
  (*h)["type"] = ros::message_traits::datatype<M>();
  (*h)["md5sum"] = ros::message_traits::md5sum<M>();
  (*h)["message_definition"] = ros::message_traits::definition<M>();
  (*h)["callerid"] = "/climbcover";
  (*h)["latching"] = latched ? "1" : "0";
  return h;
}

void write(const Scene& s, const char* file) {
  rosbag::Bag bag;
  bag.open(file, rosbag::bagmode::Write);
  bag.setCompression(rosbag::compression::Uncompressed);
  const ros::Time t0(kBagStartTime);

  nav_msgs::Path path;
  path.header = header(s, t0);
  for (std::size_t n = 0; n < s.path.size(); ++n) {
    geometry_msgs::PoseStamped p;
    p.header = header(s, t0, std::uint32_t(n));
    p.pose = pose(s.path[n]);
    path.poses.push_back(p);
  }
  bag.write("/climbcover/path", t0, path, connection<nav_msgs::Path>("/climbcover/path", true));

  visualization_msgs::MarkerArray segments;
  std::map<std::string, int> next_id;
  for (const ScenePolyline& line : s.passes) {
    auto m = marker(s, t0, line.kind, next_id[line.kind]++, visualization_msgs::Marker::LINE_STRIP);
    m.scale.x = s.line_width;
    m.color = colour(line.colour);
    for (const auto& p : line.points) m.points.push_back(point(p));
    segments.markers.push_back(m);
  }
  if (!s.path.empty())
    for (const auto& [ns, where, c] : {std::tuple{"start", s.start, kStartColour}, std::tuple{"end", s.end, kEndColour}}) {
      auto m = marker(s, t0, ns, 0, visualization_msgs::Marker::SPHERE);
      m.pose.position = point(where);
      m.scale.x = m.scale.y = m.scale.z = s.marker_diameter;
      m.color = colour(c);
      segments.markers.push_back(m);
    }
  bag.write("/climbcover/segments", t0, segments,
            connection<visualization_msgs::MarkerArray>("/climbcover/segments", true));

  bag.write("/climbcover/skin", t0, meshMarker(s, t0, "skin", s.skin),
            connection<visualization_msgs::Marker>("/climbcover/skin", true));
  if (!s.unscanned.triangles.empty())
    bag.write("/climbcover/unscanned", t0, meshMarker(s, t0, "unscanned", s.unscanned),
              connection<visualization_msgs::Marker>("/climbcover/unscanned", true));

  const auto track_connection = connection<geometry_msgs::PoseStamped>("/climbcover/track", false);
  for (std::size_t n = 0; n < s.track.size(); ++n) {
    const ros::Time t(kBagStartTime + s.track[n].time_s);
    geometry_msgs::PoseStamped p;
    p.header = header(s, t, std::uint32_t(n));
    p.pose = pose(s.track[n].pose);
    bag.write("/climbcover/track", t, p, track_connection);
  }
  bag.close();
}

}  // namespace

namespace {
int writeBag(const Scene& scene, const char* file, char* error, std::size_t error_size) {
  try {
    write(scene, file);
    return 0;
  } catch (const std::exception& e) {
    std::snprintf(error, error_size, "%s", e.what());
  } catch (...) {
    std::snprintf(error, error_size, "unknown error from rosbag");
  }
  return 1;
}

const RosBagPluginTable table{RosBagPluginTable::kAbi, &writeBag};
}  // namespace

CLIMBCOVER_PLUGIN_ENTRY(climbcover_rosbag_plugin, table)
