// The grid's own layers as figures (the paper's Figure 3): the radius map R
// (Fig. 3a) on the viridis scale with a colour bar in metres, cells without
// surface (NaN) in a light grey listed as "no surface"; and the label map G,
// the paper's L (Fig. 3b), in the label table's colours with a legend of the
// labels present (colour, name, share of cells, obstacle or not).
#pragma once
#include "climbcover/core/grid.hpp"
#include "climbcover/render/map_figure.hpp"

namespace climbcover::render {

// Colour of "no surface" cells in the radius map (not on the viridis ramp).
inline const cv::Vec3b kNoSurface{215, 215, 215};

Figure radiusFigure(const GridAssets& assets);
Figure labelFigure(const GridAssets& assets);

// One BGR pixel per cell in the label colours (shared by the plan figures).
cv::Mat labelCells(const GridAssets& assets);

}  // namespace climbcover::render
