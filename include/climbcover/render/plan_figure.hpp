// The plan over the label map (the paper's Figure 6): the label colours
// (paled, so the path stands out; the delta_j margin paler still),
// connecting segments d_k1,k2 as thin blue polylines, inspection segments
// p_k as thick red lines on top, unreachable segments in black, the start as
// a green disc and the end as a black square. With a track, the simulated
// trajectory is drawn over it in magenta (track.png), broken where it wraps
// across the seam.
#pragma once
#include "climbcover/plan/planner.hpp"
#include "climbcover/render/map_figure.hpp"
#include "climbcover/render/track_csv.hpp"

namespace climbcover::render {

inline const cv::Scalar kInspectBgr(20, 20, 220);    // path.ply's inspection red
inline const cv::Scalar kConnectBgr(200, 110, 20);   // blue: unlike any label colour
inline const cv::Scalar kBorderBgr(140, 0, 90);      // path.ply's border-pass violet
inline const cv::Scalar kStartBgr(0, 170, 0);
inline const cv::Scalar kTrackBgr(200, 0, 200);

// `title` names the plan (e.g. "plan" or "plan --order none").
Figure planFigure(const GridAssets& assets, const Plan& plan, const std::string& title);
Figure trackFigure(const GridAssets& assets, const Plan& plan, const Track& track);

}  // namespace climbcover::render
