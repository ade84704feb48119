// The unfolded theta x z grid and its layers (paper section 3.2).
//
// Rows i are theta (i_max rows spanning exactly 2 pi), columns j are the
// axis (j_max columns). Cell (i, j) has its centre at
//   theta = theta_min + (i + 0.5) dtheta,   axial = z_min + (j + 0.5) dz.
// Row 0 and row i_max-1 touch on the aircraft: that edge is the theta seam.
// Theta periodicity lives here and only here (wrapRow / seamStep); every
// stage that needs to know whether two rows touch asks this class.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "climbcover/core/frame.hpp"
#include "climbcover/core/labels.hpp"

namespace climbcover {

struct CellIndex {
  int i = 0, j = 0;
  bool operator==(const CellIndex& o) const { return i == o.i && j == o.j; }
  bool operator!=(const CellIndex& o) const { return !(*this == o); }
};

struct GridGeometry {
  int i_max = 0;           // rows (theta)
  int j_max = 0;           // columns (axis)
  double dtheta = 0;       // rad; i_max * dtheta == 2 pi
  double dz = 0;           // metres
  double theta_min = 0;    // rad; the seam is at theta_min (== theta_min + 2 pi)
  double z_min = 0;        // metres

  std::size_t cells() const { return std::size_t(i_max) * std::size_t(j_max); }
  std::size_t index(int i, int j) const { return std::size_t(i) * std::size_t(j_max) + std::size_t(j); }
  std::size_t index(CellIndex c) const { return index(c.i, c.j); }
  CellIndex cell(std::size_t idx) const { return {int(idx / std::size_t(j_max)), int(idx % std::size_t(j_max))}; }
  bool inside(int i, int j) const { return i >= 0 && i < i_max && j >= 0 && j < j_max; }
  double theta(int i) const { return theta_min + (i + 0.5) * dtheta; }
  double axial(int j) const { return z_min + (j + 0.5) * dz; }

  // Row index of any integer row on the periodic circle, in [0, i_max).
  // Rows already on it (nearly every call: the sweep's and the skin
  // samples' neighbours) skip the two divisions.
  int wrapRow(int i) const {
    return unsigned(i) < unsigned(i_max) ? i : ((i % i_max) + i_max) % i_max;
  }
  // True when a step from row a to row b (|a-b| <= 1 after wrapping) crosses
  // the seam, i.e. goes between row 0 and row i_max-1 directly.
  bool crossesSeam(int a, int b) const {
    return (a == 0 && b == i_max - 1) || (a == i_max - 1 && b == 0);
  }
  // Row containing angle theta (any real theta; wrapped into the grid).
  int rowOf(double theta) const;
  // Column containing axial coordinate z, or -1 / j_max when outside.
  int colOf(double axial) const;

  bool operator==(const GridGeometry& o) const;

  // A grid that closes on itself: dtheta = 2 pi / i_max exactly, the seam at
  // theta_min (default -pi, the paper's).
  static GridGeometry ring(int i_max, int j_max, double dz, double z_min = 0, double theta_min = -M_PI);
};

// Layers that share one GridGeometry (the paper's R, G, N). Row-major,
// index(i, j). NaN in radius marks a cell with no surface.
struct GridAssets {
  GridGeometry geometry;
  CylFrame frame;
  LabelTable labels = LabelTable::paper();
  std::vector<LabelId> label;      // G(i, j)
  std::vector<float> radius;       // R(i, j), metres, NaN = no surface
  std::vector<float> normal;       // N(i, j), 3 floats per cell (nx, ny, nz), mesh coordinates

  // Allocates all layers for `g` (labels empty, radius NaN, normals 0).
  void resize(const GridGeometry& g);
  // 3D point of a cell's surface sample: origin + R (cos t ex + sin t ey) + z ez.
  Eigen::Vector3d point(int i, int j) const;
  Eigen::Vector3d normalAt(int i, int j) const;
};

}  // namespace climbcover
