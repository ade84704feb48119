// The normal field N (the paper's Figure 9), over the unfolded grid. On a
// cylinder the outward normal is the radial direction, so what a map can
// show is how far N leans away from it: the background is the tilt angle
// between N(i, j) and the radial direction at theta(i) (colour bar in
// degrees), and arrows on a subsample of cells draw N's tangential part,
// (N . ez) along the axis and (N . e_theta) around it, at full cell spacing
// for a normal lying flat in the skin's tangent plane; a dot where N is
// within 2 degrees of radial.
#pragma once
#include "climbcover/core/grid.hpp"
#include "climbcover/render/map_figure.hpp"

namespace climbcover::render {

// Tilt of N(i, j) from the radial direction, degrees; NaN without surface.
double normalTiltDeg(const GridAssets& assets, int i, int j);

// Cells that carry an arrow: every `step`-th row and column, offset by
// step / 2, where step keeps arrows about 22 pixels apart at `scale`.
int arrowStep(double scale);

Figure normalFigure(const GridAssets& assets);

}  // namespace climbcover::render
