// The obstacle and area decomposition (the paper's Figure 5): every free
// cell in the colour of the area a_m whose inspection segment sweeps it
// (the nearest segment in the same row i, reached without leaving the free
// cells, i.e. the cells the sensor covers from that segment), obstacles O in
// dark grey, the delta_j margin around them (traversable, not free) in light
// grey, and each area labelled with its index m and alpha_m = (n_ol, n_or,
// cpt) as Algorithm 1 records them (area.hpp).
#pragma once
#include <string>

#include "climbcover/plan/planner.hpp"
#include "climbcover/render/label_layout.hpp"
#include "climbcover/render/map_figure.hpp"

namespace climbcover::render {

inline const cv::Vec3b kObstacleGrey{70, 70, 70};
inline const cv::Vec3b kMarginGrey{190, 190, 190};

// Colour of area m: distinct for every m < 4096 (then the palette repeats),
// saturated (never grey).
cv::Vec3b areaColour(std::size_t m);

// Per cell, the index of the area that sweeps it, -1 where none does.
std::vector<int> areaOfCells(const Plan& plan);

// The figure's area labels, "m (n_ol,n_or,cpt)": each centred on a cell of
// its area, the one nearest the area's centre that no other label covers,
// or "m" alone where the full text fits nowhere on it, or else beside the
// area with a leader line (label_layout.hpp). Small
// areas choose first; their choices are fewest. `area_of_cells` is
// areaOfCells(plan), `font` the Hershey scale the text is drawn at.
struct AreaLabel {
  std::size_t area = 0;
  std::string text;
  PlacedLabel place;
};
std::vector<AreaLabel> areaLabels(const Plan& plan, const std::vector<int>& area_of_cells, const MapFigure& figure,
                                  double font);

Figure areaFigure(const GridAssets& assets, const Plan& plan);

}  // namespace climbcover::render
