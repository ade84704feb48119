#include "climbcover/grid/axis_frame.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "climbcover/core/error.hpp"
#include "climbcover/grid/axis_fit.hpp"

namespace climbcover {
namespace {

const char* kAxisOption = "--axis";

std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Strict number parse: the whole token must be a finite number.
bool parseNumber(const std::string& token, double& out) {
  if (token.empty()) return false;
  std::size_t used = 0;
  try {
    out = std::stod(token, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == token.size() && std::isfinite(out);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

struct BodyMoments {
  std::size_t count = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

// Two passes (mean, then centred second moments) so that a cloud far from
// the coordinate origin keeps its covariance accurate in double.
BodyMoments bodyMoments(const LabelledCloud& cloud, const std::array<bool, 256>& body) {
  BodyMoments m;
  for (std::size_t k = 0; k < cloud.size(); ++k)
    if (body[cloud.labels[k]]) {
      m.centroid += cloud.points[k].cast<double>();
      ++m.count;
    }
  if (m.count == 0) return m;
  m.centroid /= double(m.count);
  for (std::size_t k = 0; k < cloud.size(); ++k)
    if (body[cloud.labels[k]]) {
      const Eigen::Vector3d d = cloud.points[k].cast<double>() - m.centroid;
      m.covariance.noalias() += d * d.transpose();
    }
  m.covariance /= double(m.count);
  return m;
}

// The body points, every k-th one so that at most kMaxFitPoints remain:
// the axis fit needs the shape, not every point, and taking them by index
// keeps the choice independent of where the cloud lies.
constexpr std::size_t kMaxFitPoints = 200'000;
std::vector<Eigen::Vector3d> bodyPoints(const LabelledCloud& cloud, const std::array<bool, 256>& body,
                                        std::size_t count) {
  const std::size_t stride = std::max<std::size_t>(1, (count + kMaxFitPoints - 1) / kMaxFitPoints);
  std::vector<Eigen::Vector3d> out;
  out.reserve(count / stride + 1);
  std::size_t seen = 0;
  for (std::size_t k = 0; k < cloud.size(); ++k)
    if (body[cloud.labels[k]] && seen++ % stride == 0) out.push_back(cloud.points[k].cast<double>());
  return out;
}

// Nose to tail: the nose-labelled points at the low axial end. Without a nose,
// fall back to a fixed convention (largest-magnitude component positive),
// which is deterministic but, unlike the nose rule, not invariant under a
// rotation of the cloud.
Eigen::Vector3d orientAxis(Eigen::Vector3d axis, const LabelledCloud& cloud, const LabelTable& labels,
                           const Eigen::Vector3d& centroid) {
  const LabelInfo* nose = labels.find("nose");
  if (nose) {
    double along = 0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < cloud.size(); ++k)
      if (cloud.labels[k] == nose->id) {
        along += axis.dot(cloud.points[k].cast<double>() - centroid);
        ++n;
      }
    if (n > 0 && along != 0) return along > 0 ? Eigen::Vector3d(-axis) : axis;
  }
  Eigen::Index largest = 0;
  axis.cwiseAbs().maxCoeff(&largest);
  return axis[largest] < 0 ? Eigen::Vector3d(-axis) : axis;
}

Eigen::Vector3d defaultUp(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d a = axis.cwiseAbs();
  const bool along_y = a.y() > a.x() && a.y() > a.z();
  return along_y ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
}

}  // namespace

AxisSpec AxisSpec::fromVector(const Eigen::Vector3d& v) {
  if (!v.allFinite() || !(v.norm() > 0))
    throw InputError(kAxisOption, "the axis vector must be finite and non-zero");
  AxisSpec s;
  s.choice = AxisChoice::kVector;
  s.vector = v.normalized();
  return s;
}

AxisSpec AxisSpec::parse(const std::string& raw) {
  const std::string text = lower(trim(raw));
  struct Named {
    const char* name;
    AxisChoice choice;
    Eigen::Vector3d v;
  };
  const Named named[] = {
      {"x", AxisChoice::kPlusX, Eigen::Vector3d::UnitX()},  {"+x", AxisChoice::kPlusX, Eigen::Vector3d::UnitX()},
      {"-x", AxisChoice::kMinusX, -Eigen::Vector3d::UnitX()}, {"y", AxisChoice::kPlusY, Eigen::Vector3d::UnitY()},
      {"+y", AxisChoice::kPlusY, Eigen::Vector3d::UnitY()},  {"-y", AxisChoice::kMinusY, -Eigen::Vector3d::UnitY()},
      {"z", AxisChoice::kPlusZ, Eigen::Vector3d::UnitZ()},  {"+z", AxisChoice::kPlusZ, Eigen::Vector3d::UnitZ()},
      {"-z", AxisChoice::kMinusZ, -Eigen::Vector3d::UnitZ()},
  };
  if (text == "auto") return AxisSpec{};
  for (const auto& n : named)
    if (text == n.name) return AxisSpec{n.choice, n.v};

  // "ax,ay,az"
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string part; std::getline(ss, part, ',');) parts.push_back(trim(part));
  Eigen::Vector3d v;
  if (parts.size() == 3 && parseNumber(parts[0], v.x()) && parseNumber(parts[1], v.y()) &&
      parseNumber(parts[2], v.z()))
    return fromVector(v);
  throw InputError(kAxisOption, "'" + raw + "' is not auto, x, +x, -x, y, +y, -y, z, +z, -z or a vector ax,ay,az");
}

std::string AxisSpec::name() const {
  switch (choice) {
    case AxisChoice::kAuto: return "auto";
    case AxisChoice::kPlusX: return "+x";
    case AxisChoice::kMinusX: return "-x";
    case AxisChoice::kPlusY: return "+y";
    case AxisChoice::kMinusY: return "-y";
    case AxisChoice::kPlusZ: return "+z";
    case AxisChoice::kMinusZ: return "-z";
    case AxisChoice::kVector: break;
  }
  std::ostringstream os;
  os.precision(17);
  os << vector.x() << ',' << vector.y() << ',' << vector.z();
  return os.str();
}

std::array<bool, 256> bodyLabels(const LabelledCloud& cloud, const LabelTable& labels) {
  std::array<bool, 256> present{};
  for (LabelId l : cloud.labels) present[l] = true;
  std::array<bool, 256> body{};
  const LabelInfo* fuselage = labels.find("fuselage");
  if (fuselage && present[fuselage->id]) {
    body[fuselage->id] = true;
    return body;
  }
  for (const auto& info : labels.all())
    if (info.traversable && present[info.id]) body[info.id] = true;
  return body;
}

CylFrame chooseFrame(const LabelledCloud& cloud, const LabelTable& labels, const FrameSettings& settings) {
  const bool need_body = settings.axis.choice == AxisChoice::kAuto || !settings.origin;
  BodyMoments m;
  if (need_body) {
    m = bodyMoments(cloud, bodyLabels(cloud, labels));
    if (m.count == 0) throw InputError("no fuselage-labelled points (nor any traversable-labelled point) in the cloud");
  }

  const bool auto_axis = settings.axis.choice == AxisChoice::kAuto;
  Eigen::Vector3d axis = settings.axis.vector;
  Eigen::Vector3d origin = settings.origin ? *settings.origin : m.centroid;
  if (need_body) {
    // The fuselage is long and thin, so its largest variance is along its
    // axis: a first guess, which the barrel's cross-sections then correct
    // (axis_fit.hpp). Without a barrel to fit (too few points, no circular
    // section), the principal axis and the centroid stay.
    if (auto_axis) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m.covariance);
      axis = eig.eigenvectors().col(2).normalized();
    }
    const AxisFit fit = fitBarrelAxis(bodyPoints(cloud, bodyLabels(cloud, labels), m.count), m.centroid, axis,
                                      auto_axis);
    if (fit.ok) {
      if (auto_axis) axis = fit.direction;
      if (!settings.origin) origin = fit.point;
    }
    if (auto_axis) axis = orientAxis(axis, cloud, labels, origin);
  }
  const Eigen::Vector3d up = settings.up ? *settings.up : defaultUp(axis);
  if (!origin.allFinite()) throw InputError("--origin", "must be a finite point");
  if (!up.allFinite()) throw InputError("--up", "must be a finite vector");
  // An up within a few degrees of the fitted axis (--up x on an aircraft
  // along x, whose fitted axis is 1e-7 off +x) passes CylFrame's exact test
  // and gives an arbitrary up: refused like an exactly parallel one.
  constexpr double kMinUpAngleDeg = 10;
  if (up.norm() > 0 && std::abs(up.normalized().dot(axis.normalized())) > std::cos(kMinUpAngleDeg * M_PI / 180)) {
    char dir[96];
    std::snprintf(dir, sizeof dir, "%.3f,%.3f,%.3f", axis.x() + 0.0, axis.y() + 0.0, axis.z() + 0.0);
    throw InputError("--up", "is within " + std::to_string(int(kMinUpAngleDeg)) + " deg of the axis (" + dir +
                                 "): give a direction across it, such as y or z");
  }
  try {
    return CylFrame(origin, axis, up);
  } catch (const std::invalid_argument&) {
    throw InputError("--up", "is zero or parallel to the axis (" + AxisSpec::fromVector(axis).name() + ")");
  }
}

}  // namespace climbcover
