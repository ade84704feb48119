// Benchmarks of `prepare` (issue 6): import, densify, axis frame, normals,
// unfold and write, on the bundled example at the paper's resolution
// (3.6 deg x 0.24 m) and at 4 and 16 times the cells (both steps halved each
// time; the 64x size is measured end to end only, by tools/bench/run).
//
//   bench_prepare --mesh OBJ --rules YAML --out TMPDIR [--sizes x1,x4,x16] [--quick]
//                 [google benchmark flags]
//
// Each stage is timed alone on the inputs the previous stages produce (built
// once per size by importAndDensify, as prepare does), so the stage table
// adds up to less than `prepare` itself, which densifies twice by default
// (at dz/2 to find rho_max, then at the final edge length).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "climbcover/cloud/cloud_io.hpp"
#include "climbcover/cloud/clusters.hpp"
#include "climbcover/cloud/normals.hpp"
#include "climbcover/mesh/densify.hpp"
#include "climbcover/mesh/mesh_import.hpp"
#include "climbcover/mesh/rules.hpp"
#include "climbcover/prepare/prepare.hpp"
#include "climbcover/segment/grid_clusters.hpp"
#include "climbcover/segment/segment_cloud.hpp"

namespace fs = std::filesystem;
using namespace climbcover;

namespace {

struct Inputs {
  fs::path mesh, rules, out;
};

struct Size {
  std::string name;
  int factor = 1;  // cells = factor x the paper's
  PrepareSettings settings;
  std::unique_ptr<DenseMesh> dense;  // built on first use
  int repetitions = 1;
};

Inputs g_in;

DenseMesh& dense(Size& s) {
  if (!s.dense) s.dense = std::make_unique<DenseMesh>(importAndDensify(g_in.mesh, s.settings, {}, nullptr));
  return *s.dense;
}

void setCells(benchmark::State& state, Size& s) {
  state.counters["factor"] = s.factor;
  state.counters["points"] = double(dense(s).cloud.size());
}

// import: as prepare reads, assimp in a child process; import_in_process:
// the same without the child, so that the difference is the isolation's cost.
void importWith(benchmark::State& state, Size* s, bool isolate) {
  const Rules rules = Rules::load(g_in.rules);
  ImportSettings settings;
  settings.isolate = isolate;
  for (auto _ : state) {
    LabelledMesh m = importMesh(g_in.mesh, rules, settings);
    benchmark::DoNotOptimize(m.faces.data());
  }
  setCells(state, *s);
}
void importBench(benchmark::State& state, Size* s) { importWith(state, s, true); }
void importInProcessBench(benchmark::State& state, Size* s) { importWith(state, s, false); }

void densifyBench(benchmark::State& state, Size* s) {
  DenseMesh& d = dense(*s);
  for (auto _ : state) {
    LabelledCloud c = densify(d.mesh, d.max_edge);
    benchmark::DoNotOptimize(c.points.data());
  }
  setCells(state, *s);
}

void frameBench(benchmark::State& state, Size* s) {
  DenseMesh& d = dense(*s);
  for (auto _ : state) {
    CylFrame f = chooseFrame(d.cloud, d.labels, s->settings.frame);
    benchmark::DoNotOptimize(f);
  }
  setCells(state, *s);
}

// import + densify + frame, as prepare runs them, under each --segment mode:
// auto minus rules is what segmentation adds to prepare (issue 17: <= 2 s at
// the paper's resolution on the example; geometry also re-densifies).
void segmentWith(benchmark::State& state, Size* s, SegmentMode mode) {
  PrepareSettings ps = s->settings;
  ps.segment.mode = mode;
  for (auto _ : state) {
    DenseMesh d = importAndDensify(g_in.mesh, ps, {}, nullptr);
    benchmark::DoNotOptimize(d.cloud.points.data());
  }
  setCells(state, *s);
}
void segmentRulesBench(benchmark::State& state, Size* s) { segmentWith(state, s, SegmentMode::kRules); }
void segmentAutoBench(benchmark::State& state, Size* s) { segmentWith(state, s, SegmentMode::kAuto); }
void segmentGeometryBench(benchmark::State& state, Size* s) { segmentWith(state, s, SegmentMode::kGeometry); }

// What prepare does for a mesh: the face normals turned outward.
void orientBench(benchmark::State& state, Size* s) {
  DenseMesh& d = dense(*s);
  for (auto _ : state) {
    orientOutward(d.cloud, d.frame);  // idempotent: the same work every time
    benchmark::ClobberMemory();
  }
  setCells(state, *s);
}

// What prepare does for a cloud without normals: PCA over 16 neighbours (PCL).
void pcaNormalsBench(benchmark::State& state, Size* s) {
  DenseMesh& d = dense(*s);
  LabelledCloud c;
  c.points = d.cloud.points;
  c.labels = d.cloud.labels;
  NormalSettings ns;
  ns.k_neighbours = s->settings.normal_neighbours;
  for (auto _ : state) {
    c.normals.clear();
    estimateNormals(c, d.frame, ns);
    benchmark::DoNotOptimize(c.normals.data());
  }
  setCells(state, *s);
}

// What prepare adds for a scan without labels (segment_cloud.hpp): the
// skin model, the hysteresis, the Euclidean clustering (prepare's grid one,
// or PCL's) and the frame fitted again to the skin, on the dense cloud with
// its labels taken away (the first frame fitted to all of it).
void scanSegmentWith(benchmark::State& state, Size* s, const Clusterer& cluster) {
  DenseMesh& d = dense(*s);
  LabelledCloud scan;
  scan.points = d.cloud.points;
  scan.labels.assign(scan.size(), label::kFuselage);
  LabelTable labels = d.labels;
  const CylFrame frame = chooseFrame(scan, labels, s->settings.frame);
  SegmentSettings ss = s->settings.segment;
  ss.skin.min_filled = ss.skin.bins / 3;  // as prepare sets it for scans
  for (auto _ : state) {
    LabelledCloud c = scan;
    SegmentReport r = segmentCloud(c, labels, frame, ss, cluster);
    // and the frame fitted again to the skin alone, as prepare's segment step does
    CylFrame refit = chooseFrame(c, labels, s->settings.frame);
    benchmark::DoNotOptimize(r.pieces.data());
    benchmark::DoNotOptimize(refit);
  }
  setCells(state, *s);
}

// prepare's clustering (grid_clusters.hpp) and PCL's, the same partition.
void scanSegmentBench(benchmark::State& state, Size* s) { scanSegmentWith(state, s, gridClusters); }
void scanSegmentPclBench(benchmark::State& state, Size* s) {
  scanSegmentWith(state, s, [](const std::vector<Eigen::Vector3f>& p, double tol, std::size_t min_points) {
    return euclideanClusters(p, ClusterSettings{tol, min_points});
  });
}

void unfoldBench(benchmark::State& state, Size* s) {
  DenseMesh& d = dense(*s);
  for (auto _ : state) {
    UnfoldResult u = unfold(d.cloud, d.frame, d.labels, s->settings.unfold);
    benchmark::DoNotOptimize(u.grid.label.data());
  }
  setCells(state, *s);
}

// The assets and cloud.pcd through AtomicDir, as the CLI writes them.
void writeBench(benchmark::State& state, Size* s) {
  DenseMesh& d = dense(*s);
  io::AssetsFile f;
  f.grid = unfold(d.cloud, d.frame, d.labels, s->settings.unfold).grid;
  const fs::path dir = g_in.out / ("write-" + s->name);
  for (auto _ : state) {
    io::writeAssets(dir, f, [&](const fs::path& tmp) { writeLabelledCloud(tmp / "cloud.pcd", d.cloud); });
  }
  fs::remove_all(dir);
  setCells(state, *s);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string sizes = "x1,x4,x16";
  std::vector<char*> rest{argv[0]};
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--mesh" && k + 1 < argc) g_in.mesh = argv[++k];
    else if (a == "--rules" && k + 1 < argc) g_in.rules = argv[++k];
    else if (a == "--out" && k + 1 < argc) g_in.out = argv[++k];
    else if (a == "--sizes" && k + 1 < argc) sizes = argv[++k];
    else if (a == "--quick") quick = true;
    else rest.push_back(argv[k]);
  }
  if (g_in.mesh.empty() || g_in.rules.empty() || g_in.out.empty()) {
    std::fprintf(stderr, "bench_prepare: give --mesh OBJ --rules YAML --out TMPDIR\n");
    return 2;
  }
  try {
    fs::create_directories(g_in.out);
    std::vector<std::unique_ptr<Size>> list;
    std::stringstream ss(sizes);
    for (std::string n; std::getline(ss, n, ',');) {
      const int factor = n == "x1" ? 1 : n == "x4" ? 4 : n == "x16" ? 16 : n == "x64" ? 64 : 0;
      if (factor == 0) {
        std::fprintf(stderr, "bench_prepare: --sizes takes x1, x4, x16, x64, not '%s'\n", n.c_str());
        return 2;
      }
      auto s = std::make_unique<Size>();
      s->name = n;
      s->factor = factor;
      s->settings.rules = g_in.rules.string();
      const double halvings = std::log2(double(factor)) / 2;  // both steps halved per 4x cells
      s->settings.unfold.dtheta_deg = 3.6 / std::exp2(halvings);
      s->settings.unfold.dz = 0.24 / std::exp2(halvings);
      s->repetitions = quick ? 1 : factor <= 1 ? 5 : factor <= 4 ? 3 : 2;
      list.push_back(std::move(s));
    }
    const auto add = [&](const std::string& stage, Size* s, auto fn) {
      benchmark::RegisterBenchmark((stage + "/" + s->name).c_str(), fn, s)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->MinTime(quick ? 0.01 : 0.2)
          ->Repetitions(s->repetitions);
    };
    for (auto& s : list) {
      Size* p = s.get();
      if (p->factor == 1) add("import", p, importBench);
      if (p->factor == 1) add("import_in_process", p, importInProcessBench);
      if (p->factor == 1) add("mesh_segment_rules", p, segmentRulesBench);
      if (p->factor == 1) add("mesh_segment_auto", p, segmentAutoBench);
      if (p->factor == 1) add("mesh_segment_geometry", p, segmentGeometryBench);
      add("densify", p, densifyBench);
      add("frame", p, frameBench);
      add("normals", p, orientBench);
      // PCL's PCA costs about 10 s per run already at 1x on this machine:
      // the cloud-input path is measured there only, three times.
      if (p->factor == 1) {
        benchmark::RegisterBenchmark(("normals_pca/" + p->name).c_str(), pcaNormalsBench, p)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->MinTime(0.01)
            ->Repetitions(quick ? 1 : 3);
        benchmark::RegisterBenchmark(("scan_segment/" + p->name).c_str(), scanSegmentBench, p)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->MinTime(0.01)
            ->Repetitions(quick ? 1 : 5);
        benchmark::RegisterBenchmark(("scan_segment_pcl/" + p->name).c_str(), scanSegmentPclBench, p)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->MinTime(0.01)
            ->Repetitions(quick ? 1 : 3);
      }
      add("unfold", p, unfoldBench);
      add("write", p, writeBench);
    }
    int bargc = int(rest.size());
    benchmark::Initialize(&bargc, rest.data());
    if (benchmark::ReportUnrecognizedArguments(bargc, rest.data())) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_prepare: %s\n", e.what());
    return 2;
  }
  return 0;
}
