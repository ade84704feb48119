// Benchmarks of `plan` (issue 6): every stage of the planner on the bundled
// example at the paper's resolution and at 4, 16 and 64 times the cells,
// and on two synthetic 10-million-cell grids, for --order areas, optimized
// (with the tour's connecting length and cost against Algorithm 1's, and
// its lower bound, as counters) and none;
// plus one OpenCV connected-components pass on the same free mask, the
// yardstick that the plan time is divided by (a ratio measured in the same
// run holds on a loaded machine where absolute times do not).
//
//   bench_plan --data DIR [--quick] [google benchmark flags]
//       DIR holds assets-x1, assets-x4, ... (what tools/bench/run prepares);
//       every one present is benchmarked, then wide10M and rect10M.
//   bench_plan --write-synthetic wide|rect DIR [--data DIR]
//       writes a synthetic grid as assets, for the end-to-end CLI runs.
//
// The per-stage times are counters (milliseconds per plan, from
// Plan::timings); the benchmark's own time is the whole plan() call.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "climbcover/io/assets_io.hpp"
#include "climbcover/plan/planner.hpp"
#include "synthetic_grid.hpp"

namespace fs = std::filesystem;
using namespace climbcover;

namespace {

struct Case {
  std::string name;
  std::shared_ptr<GridAssets> assets;
  int repetitions;
};

void planBench(benchmark::State& state, const Case* c, PlanOrder order, PlanSpacing spacing) {
  PlannerSettings s;
  s.order = order;
  s.spacing = spacing;
  PlanTimings sum;
  std::size_t waypoints = 0;
  int delta_j = 0;
  PlanStatistics stats;
  TourStatistics tour;
  double connecting_cost = 0;
  for (auto _ : state) {
    Plan p = plan(*c->assets, s);
    stats = p.stats;
    tour = p.tour;
    connecting_cost = 0;
    for (const ConnectingSegment& cs : p.connections) connecting_cost += cs.cost;
    benchmark::DoNotOptimize(p.waypoints.data());
    sum.grids += p.timings.grids;
    sum.sampling += p.timings.sampling;
    sum.ordering += p.timings.ordering;
    sum.connecting += p.timings.connecting;
    sum.projection += p.timings.projection;
    sum.borders += p.timings.borders;
    sum.polish += p.timings.polish;
    sum.seam_turns += p.timings.seam_turns;
    waypoints = p.waypoints.size();
    delta_j = p.delta_j;
  }
  using C = benchmark::Counter;
  state.counters["grids_ms"] = C(sum.grids, C::kAvgIterations);
  state.counters["sampling_ms"] = C(sum.sampling, C::kAvgIterations);
  state.counters["ordering_ms"] = C(sum.ordering, C::kAvgIterations);
  state.counters["connecting_ms"] = C(sum.connecting, C::kAvgIterations);
  state.counters["projection_ms"] = C(sum.projection, C::kAvgIterations);
  state.counters["borders_ms"] = C(sum.borders, C::kAvgIterations);
  state.counters["polish_ms"] = C(sum.polish, C::kAvgIterations);
  state.counters["seam_ms"] = C(sum.seam_turns, C::kAvgIterations);
  state.counters["cells"] = double(c->assets->geometry.cells());
  state.counters["waypoints"] = double(waypoints);
  state.counters["delta_j"] = delta_j;
  // The tour's quality (issue 14), the same every iteration: the three
  // orders side by side in one run.
  state.counters["connecting_m"] = stats.connecting_length_m;
  state.counters["path_m"] = stats.path_length_m;
  state.counters["connecting_cost"] = connecting_cost;
  if (order == PlanOrder::optimized) {
    state.counters["lower_bound"] = tour.lower_bound;
    state.counters["tour_clusters"] = double(tour.clusters);
    state.counters["tour_settled"] = double(tour.expanded);
    state.counters["tour_moves"] = double(tour.iterations);
  }
}

// The connections of one plan replayed on a fresh ConnectionPlanner, to
// count A* expansions: time per expansion against grid size separates more
// work (expansions growing faster than cells) from dearer work (cache
// misses on a state array that no longer fits the caches).
void expansionsBench(benchmark::State& state, const Case* c) {
  PlannerSettings areas;
  areas.order = PlanOrder::areas;  // the connections of Algorithm 1, as before optimized became the default
  const Plan p = plan(*c->assets, areas);
  std::size_t expanded = 0;
  std::vector<CellIndex> between;
  for (auto _ : state) {
    ConnectionPlanner astar(p.grids.geometry, p.grids.free);
    expanded = 0;
    for (const ConnectingSegment& s : p.connections) {
      double cost = 0;
      astar.connect(s.from, s.to, between, cost);
      expanded += astar.expanded();
    }
  }
  state.counters["expansions"] = double(expanded);
  state.counters["ns_per_expansion"] =
      benchmark::Counter(double(expanded) * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                      benchmark::Counter::kInvert);
  state.counters["cells"] = double(c->assets->geometry.cells());
}

// One 8-connected labelling of the free mask, as computeTraversability does
// it twice (obstacles and free-space regions).
void componentsBench(benchmark::State& state, const Case* c) {
  PlannerSettings s;
  const int dj = resolveDeltaJ(s, c->assets->geometry);
  const Traversability t = computeTraversability(*c->assets, dj);
  cv::Mat1b mask(t.geometry.i_max, t.geometry.j_max, const_cast<std::uint8_t*>(t.free.data()));
  cv::Mat1i labels(t.geometry.i_max, t.geometry.j_max);
  for (auto _ : state) {
    const int n = cv::connectedComponents(mask, labels, 8, CV_32S);
    benchmark::DoNotOptimize(n);
  }
  state.counters["cells"] = double(t.geometry.cells());
}

std::shared_ptr<GridAssets> load(const fs::path& dir) {
  return std::make_shared<GridAssets>(io::readAssets(dir).grid);
}

int writeSynthetic(const std::string& kind, const fs::path& out, const fs::path& data) {
  io::AssetsFile f;
  if (kind == "wide") {
    f.grid = bench::resampleWideBody(io::readAssets(data / "assets-x1").grid);
    f.source = {{"input", "synthetic: assets-x1 resampled to 1759 x 5700"}};
  } else if (kind == "rect") {
    f.grid = bench::randomRectangles();
    f.source = {{"input", "synthetic: 40 random hatches on 1759 x 5700"}};
  } else {
    std::fprintf(stderr, "bench_plan: --write-synthetic takes wide or rect, not '%s'\n", kind.c_str());
    return 2;
  }
  io::writeAssets(out, f);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path data;
  bool quick = false, no_10m = false;
  std::string synthetic_kind;
  fs::path synthetic_out;
  std::vector<char*> rest{argv[0]};
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--data" && k + 1 < argc) {
      data = argv[++k];
    } else if (a == "--quick") {
      quick = true;
    } else if (a == "--no-10m") {  // tools/bench/run --cli-only: the example sizes alone
      no_10m = true;
    } else if (a == "--write-synthetic" && k + 2 < argc) {
      synthetic_kind = argv[++k];
      synthetic_out = argv[++k];
    } else {
      rest.push_back(argv[k]);
    }
  }
  try {
    if (!synthetic_kind.empty()) return writeSynthetic(synthetic_kind, synthetic_out, data);
    std::vector<Case> cases;
    for (const char* size : {"x1", "x4", "x16", "x64"}) {
      const fs::path dir = data / (std::string("assets-") + size);
      if (fs::exists(dir / "grid.json")) cases.push_back({size, load(dir), quick ? 2 : 7});
    }
    if (cases.empty()) {
      std::fprintf(stderr, "bench_plan: no assets-x1 (or x4, x16, x64) in '%s' (give --data DIR)\n",
                   data.string().c_str());
      return 2;
    }
    if (cases.front().name == "x1" && !no_10m) {
      cases.push_back({"wide10M", std::make_shared<GridAssets>(bench::resampleWideBody(*cases.front().assets)),
                       quick ? 1 : 5});
    }
    if (!no_10m) cases.push_back({"rect10M", std::make_shared<GridAssets>(bench::randomRectangles()), quick ? 1 : 5});

    for (const Case& c : cases) {
      const bool big = c.assets->geometry.cells() > 1'000'000;
      const double min_time = quick ? 0.05 : (big ? 0.01 : 0.3);
      for (PlanOrder o : {PlanOrder::areas, PlanOrder::optimized, PlanOrder::none}) {
        // --order none on 10 M cells is the paper's baseline at a size where
        // one plan takes 15 s to 2 min: left out, the example sizes show the ratio.
        if (o == PlanOrder::none && big) continue;
        const int reps = c.repetitions;
        // plan_areas / plan_none: the default (--spacing sensor, issue 13);
        // plan_paper_*: --spacing paper, the paper's method as before.
        for (PlanSpacing sp : {PlanSpacing::sensor, PlanSpacing::paper}) {
          const std::string prefix = sp == PlanSpacing::paper ? "plan_paper_" : "plan_";
          benchmark::RegisterBenchmark((prefix + std::string(name(o)) + "/" + c.name).c_str(), planBench, &c, o, sp)
              ->Unit(benchmark::kMillisecond)
              ->UseRealTime()
              ->MinTime(min_time)
              ->Repetitions(reps);
        }
      }
      benchmark::RegisterBenchmark(("expansions/" + c.name).c_str(), expansionsBench, &c)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->MinTime(min_time)
          ->Repetitions(big ? std::min(c.repetitions, 3) : c.repetitions);
      benchmark::RegisterBenchmark(("components/" + c.name).c_str(), componentsBench, &c)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->MinTime(quick ? 0.05 : 0.3)
          ->Repetitions(c.repetitions);
    }
    int bargc = int(rest.size());
    benchmark::Initialize(&bargc, rest.data());
    if (benchmark::ReportUnrecognizedArguments(bargc, rest.data())) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_plan: %s\n", e.what());
    return 2;
  }
  return 0;
}
