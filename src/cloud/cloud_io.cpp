// PCL is included only here, in normals.cpp and in clusters.cpp.
#include "climbcover/cloud/cloud_io.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <sstream>

#include "climbcover/core/error.hpp"

namespace climbcover {
namespace fs = std::filesystem;
namespace {

std::string lowerExt(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

const pcl::PCLPointField* field(const pcl::PCLPointCloud2& blob, std::initializer_list<const char*> names) {
  for (const char* n : names)
    for (const auto& f : blob.fields)
      if (f.name == n) return &f;
  return nullptr;
}

// Reads one scalar of any PCL datatype as double.
double scalar(const std::uint8_t* p, std::uint8_t type) {
  switch (type) {
    case pcl::PCLPointField::INT8: { std::int8_t v; std::memcpy(&v, p, 1); return v; }
    case pcl::PCLPointField::UINT8: return *p;
    case pcl::PCLPointField::INT16: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::UINT16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::INT32: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::UINT32: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::FLOAT32: { float v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::FLOAT64: { double v; std::memcpy(&v, p, 8); return v; }
    default: return std::nan("");
  }
}

std::size_t typeSize(std::uint8_t type) {
  switch (type) {
    case pcl::PCLPointField::INT8: case pcl::PCLPointField::UINT8: return 1;
    case pcl::PCLPointField::INT16: case pcl::PCLPointField::UINT16: return 2;
    case pcl::PCLPointField::FLOAT64: return 8;
    default: return 4;
  }
}

// PCL prints its own warnings and errors on stderr (one line per PLY
// property it skips, for instance); ours already name the file and say what
// is wrong, so PCL is kept quiet.
void quietPcl() { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }

}  // namespace

namespace {
CloudRead readAnyCloud(const fs::path& file, const LabelTable& labels, std::size_t max_points, bool require_labels) {
  quietPcl();
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(name, "no such file");
  if (fs::file_size(file, ec) == 0) throw InputError(name, "is empty (0 bytes)");
  const std::string ext = lowerExt(file);
  pcl::PCLPointCloud2 blob;
  int rc = -1;
  try {
    if (ext == ".pcd") {
      pcl::PCDReader r;
      rc = r.read(name, blob);
    } else if (ext == ".ply") {
      pcl::PLYReader r;
      rc = r.read(name, blob);
    } else {
      throw InputError(name, "unknown point cloud format '" + ext + "' (expected .pcd or .ply)");
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(name, std::string("cannot read point cloud: ") + e.what());
  }
  if (rc < 0) throw InputError(name, "cannot read point cloud (PCL could not parse it)");
  const std::size_t n = std::size_t(blob.width) * std::size_t(blob.height);
  if (n == 0) throw InputError(name, "holds no point");
  if (n > max_points) throw InputError(name, std::to_string(n) + " points, more than the limit " + std::to_string(max_points));
  if (blob.point_step == 0 || blob.data.size() < n * std::size_t(blob.point_step))
    throw InputError(name, "header announces " + std::to_string(n) + " points but the data is shorter");
  const pcl::PCLPointField* fx = field(blob, {"x"});
  const pcl::PCLPointField* fy = field(blob, {"y"});
  const pcl::PCLPointField* fz = field(blob, {"z"});
  const pcl::PCLPointField* fl = field(blob, {"label", "scalar_label", "scalar_Label", "Label", "classification"});
  if (!fx || !fy || !fz) throw InputError(name, "has no x, y, z fields");
  if (!fl && require_labels)
    throw InputError(name, "has no 'label' field (expected a per-point label, e.g. PCL PointXYZL)");
  const pcl::PCLPointField* fnx = field(blob, {"normal_x", "nx"});
  const pcl::PCLPointField* fny = field(blob, {"normal_y", "ny"});
  const pcl::PCLPointField* fnz = field(blob, {"normal_z", "nz"});
  const bool normals = fnx && fny && fnz;
  for (const pcl::PCLPointField* f : {fx, fy, fz, fl, fnx, fny, fnz})
    if (f && f->offset + typeSize(f->datatype) > blob.point_step) throw InputError(name, "field '" + f->name + "' lies outside the point record");

  CloudRead read;
  read.labelled = fl != nullptr;
  LabelledCloud& cloud = read.cloud;
  cloud.points.resize(n);
  cloud.labels.resize(n);
  if (normals) cloud.normals.resize(n);
  std::size_t bad_labels = 0;
  std::string first_bad;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint8_t* rec = blob.data.data() + k * blob.point_step;
    const double x = scalar(rec + fx->offset, fx->datatype), y = scalar(rec + fy->offset, fy->datatype),
                 z = scalar(rec + fz->offset, fz->datatype);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw InputError(name, "point " + std::to_string(k) + " has a non-finite coordinate");
    cloud.points[k] = Eigen::Vector3f(float(x), float(y), float(z));
    if (normals) {
      Eigen::Vector3f nv(float(scalar(rec + fnx->offset, fnx->datatype)), float(scalar(rec + fny->offset, fny->datatype)),
                         float(scalar(rec + fnz->offset, fnz->datatype)));
      cloud.normals[k] = nv.allFinite() && nv.norm() > 0 ? nv.normalized() : Eigen::Vector3f::Zero();
    }
    if (!fl) {
      cloud.labels[k] = label::kFuselage;  // a scan: everything may be skin until segmented
      continue;
    }
    const double l = scalar(rec + fl->offset, fl->datatype);
    const bool integral = std::isfinite(l) && l >= 0 && l <= 255 && l == std::floor(l);
    if (!integral || !labels.find(LabelId(l))) {
      if (bad_labels++ == 0) {
        std::ostringstream s;
        s << "point " << k << " has label " << l;
        first_bad = s.str();
      }
      continue;
    }
    cloud.labels[k] = LabelId(l);
  }
  if (bad_labels > 0)
    throw InputError(name, std::to_string(bad_labels) + " points have a label the label table does not know (" +
                               first_bad + ")");
  return read;
}
}  // namespace

LabelledCloud readLabelledCloud(const fs::path& file, const LabelTable& labels, std::size_t max_points) {
  return readAnyCloud(file, labels, max_points, true).cloud;
}

CloudRead readCloud(const fs::path& file, const LabelTable& labels, std::size_t max_points) {
  return readAnyCloud(file, labels, max_points, false);
}

void writeLabelledCloud(const fs::path& file, const LabelledCloud& cloud) {
  quietPcl();
  const std::string ext = lowerExt(file);
  if (ext != ".pcd" && ext != ".ply") throw InputError(file.string(), "cloud output must end in .pcd or .ply");
  const fs::path tmp = file.parent_path() / ("." + file.filename().string() + ".tmp");
  int rc = 0;
  auto save = [&](const auto& pc) {
    if (ext == ".pcd")
      rc = pcl::io::savePCDFileBinary(tmp.string(), pc);
    else
      rc = pcl::io::savePLYFileBinary(tmp.string(), pc);
  };
  try {
    if (cloud.hasNormals()) {
      pcl::PointCloud<pcl::PointXYZLNormal> pc;
      pc.resize(cloud.size());
      for (std::size_t k = 0; k < cloud.size(); ++k) {
        auto& q = pc[k];
        q.x = cloud.points[k].x(), q.y = cloud.points[k].y(), q.z = cloud.points[k].z();
        q.normal_x = cloud.normals[k].x(), q.normal_y = cloud.normals[k].y(), q.normal_z = cloud.normals[k].z();
        q.curvature = 0;
        q.label = cloud.labels[k];
      }
      save(pc);
    } else {
      pcl::PointCloud<pcl::PointXYZL> pc;
      pc.resize(cloud.size());
      for (std::size_t k = 0; k < cloud.size(); ++k) {
        pc[k].x = cloud.points[k].x(), pc[k].y = cloud.points[k].y(), pc[k].z = cloud.points[k].z();
        pc[k].label = cloud.labels[k];
      }
      save(pc);
    }
  } catch (const std::exception& e) {
    rc = -1;
  }
  std::error_code ec;
  if (rc != 0) {
    fs::remove(tmp, ec);
    throw InputError(file.string(), "cannot write the point cloud (folder not writable or disk full)");
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(file.string(), "cannot move the written cloud into place: " + ec.message());
  }
}

}  // namespace climbcover
