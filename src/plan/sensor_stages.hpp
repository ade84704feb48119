// The stages of --spacing sensor (issue 13) that plan() runs in place of the
// paper's, kept apart from planner.cpp: the grids with the metric clearance,
// the sampling (lattice segments, border passes, extra segments) and the
// sensor model's statistics.
#pragma once
#include "climbcover/plan/planner.hpp"
#include "climbcover/plan/sensor_footprint.hpp"

namespace climbcover::detail {

// B, the metric clearance's free mask, O and the regions; p.lattice.
void sensorGrids(const GridAssets& assets, Plan& p);
// p.segments (sampling order: lattice runs and the extra segments) and
// p.borders (the border passes of p.start_region, not yet in the route).
// The sweep of the lattice segments of the start's region is modelled first;
// the border passes scan what it leaves, then an extra segment (the free run
// along i through it) goes through each free cell of the region that is
// still unscanned, taken in sampling order.
void sensorSampling(const GridAssets& assets, Plan& p, SensorFootprint& footprint);
// model_* of p.stats from the runs of p.route.
void sensorStatistics(const GridAssets& assets, Plan& p, SensorFootprint& footprint);

}  // namespace climbcover::detail
