// Benchmarks of writing a plan folder (issue 15): each file's encoder, the
// expected skin coverage that plan.json carries (issue 13), and the whole
// writePlan() with AtomicDir's sync, on the paper-size example. What
// `climbcover plan` spends after planning; `tools/bench/run` runs it beside
// bench_plan and docs/performance.md ("Writes") quotes it.
//
//   bench_write --data DIR [--out DIR] [google benchmark flags]
//       DIR holds assets-x1 (what tools/bench/run prepares); the plan
//       folder is written to --out (default DIR/bench-write-plan).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "climbcover/coverage/skin_samples.hpp"
#include "climbcover/coverage/sweep.hpp"
#include "climbcover/export/expected_coverage.hpp"
#include "climbcover/export/path_csv.hpp"
#include "climbcover/export/path_ply.hpp"
#include "climbcover/export/plan_png.hpp"
#include "climbcover/export/poses_csv.hpp"
#include "climbcover/export/write_plan.hpp"
#include "climbcover/io/assets_io.hpp"
#include "climbcover/plan/planner.hpp"

namespace fs = std::filesystem;
using namespace climbcover;

namespace {

GridAssets* g_assets = nullptr;
Plan* g_plan = nullptr;
fs::path g_out;

template <class F>
void encoder(benchmark::State& state, F f) {
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string s = f();
    bytes = s.size();
    benchmark::DoNotOptimize(s.data());
  }
  state.counters["bytes"] = double(bytes);
}

}  // namespace

int main(int argc, char** argv) {
  fs::path data;
  std::vector<char*> rest{argv[0]};
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--data" && k + 1 < argc) data = argv[++k];
    else if (a == "--out" && k + 1 < argc) g_out = argv[++k];
    else rest.push_back(argv[k]);
  }
  if (data.empty() || !fs::exists(data / "assets-x1" / "grid.json")) {
    std::fprintf(stderr, "bench_write: no assets-x1 in '%s' (give --data DIR)\n", data.c_str());
    return 2;
  }
  if (g_out.empty()) g_out = data / "bench-write-plan";
  GridAssets assets = io::readAssets(data / "assets-x1").grid;
  Plan p = plan(assets, PlannerSettings{});
  g_assets = &assets;
  g_plan = &p;
  const GridAssets& a = assets;

  benchmark::RegisterBenchmark("write/path.csv", [&](benchmark::State& s) {
    encoder(s, [&] { return io::pathCsv(a.geometry, p); });
  });
  benchmark::RegisterBenchmark("write/poses.csv", [&](benchmark::State& s) {
    encoder(s, [&] { return io::posesCsv(a, p); });
  });
  benchmark::RegisterBenchmark("write/path.ply", [&](benchmark::State& s) {
    encoder(s, [&] { return io::pathPly(p); });
  });
  benchmark::RegisterBenchmark("write/plan.png", [&](benchmark::State& s) {
    encoder(s, [&] { return io::planPng(a, p); });
  });
  benchmark::RegisterBenchmark("write/expected_coverage", [&](benchmark::State& s) {
    for (auto _ : s) benchmark::DoNotOptimize(io::expectedSkinCoverage(a, p.waypoints, p.sensor_width).skin_area_m2);
  });
  // At the settings before issue 15's third session (0.05 m, turns in
  // 2-degree steps, a 5-point line), for a same-run ratio.
  benchmark::RegisterBenchmark("write/expected_coverage/previous_settings", [&](benchmark::State& s) {
    for (auto _ : s)
      benchmark::DoNotOptimize(io::expectedSkinCoverage(a, p.waypoints, p.sensor_width, 0.05, 2, 2).skin_area_m2);
  });
  // Its two parts: sampling the skin (passes and areas only) and the sweep.
  benchmark::RegisterBenchmark("write/expected_coverage/skin", [&](benchmark::State& s) {
    skin::SkinSamplingSettings ss;
    ss.spacing = io::ExpectedCoverage{}.sample_spacing_m;
    ss.surface_points = false;
    ss.parallel = false;
    for (auto _ : s) benchmark::DoNotOptimize(skin::skinFromGrid(a, ss).samples.data());
  });
  // The sweep over lean samples; in_strata off tests every sample of the
  // cells under each triangle (the form before issue 15's second session).
  const auto sweep = [&](bool in_strata) {
    return [&, in_strata](benchmark::State& s) {
      skin::SkinSamplingSettings ss;
      ss.spacing = io::ExpectedCoverage{}.sample_spacing_m;
      ss.surface_points = false;
      skin::SkinSamples skin = skin::skinFromGrid(a, ss);
      skin.in_strata = in_strata;
      const auto poses = skin::posesFromWaypoints(a, p.waypoints);
      skin::SweepSettings sw;
      sw.sensor_width = p.sensor_width;
      sw.max_turn_rad = io::ExpectedCoverage{}.turn_step_deg * M_PI / 180;
      sw.points_per_half = io::ExpectedCoverage::kPointsPerHalf;
      for (auto _ : s) benchmark::DoNotOptimize(skin::countPasses(skin, poses, sw).passes.data());
    };
  };
  benchmark::RegisterBenchmark("write/expected_coverage/sweep", sweep(true));
  // The same two parts as before issue 15's second session, for a same-run
  // ratio: samples with positions and normals, and the sweep testing every
  // sample of the cells under each triangle (in_strata off).
  benchmark::RegisterBenchmark("write/expected_coverage/skin_with_points", [&](benchmark::State& s) {
    skin::SkinSamplingSettings ss;
    ss.spacing = io::ExpectedCoverage{}.sample_spacing_m;
    ss.parallel = false;
    for (auto _ : s) benchmark::DoNotOptimize(skin::skinFromGrid(a, ss).samples.data());
  });
  benchmark::RegisterBenchmark("write/expected_coverage/sweep_every_sample", sweep(false));
  benchmark::RegisterBenchmark("write/writePlan", [&](benchmark::State& s) {
    io::PlanOutputOptions po;
    po.assets_dir = data / "assets-x1";
    for (auto _ : s) io::writePlan(g_out, a, p, po);
  });
  int n = int(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
