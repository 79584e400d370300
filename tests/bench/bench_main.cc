// Benchmarks of the hot paths (Google Benchmark). Built by default, not run
// by ctest; scripts/bench.sh runs them and writes results/bench.md.
// Run from the repository root (worlds/ are found by relative path).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>

#include "app/config.h"
#include "app/runner.h"
#include "planner/navigation/costmap.h"
#include "planner/frontier/frontier_planner.h"
#include "planner/navigation/grid_search.h"
#include "planner/hphs/hphs_planner.h"
#include "planner/hphs/sampling.h"
#include "sim/truth/ground_truth.h"
#include "sim/truth/lidar.h"
#include "sim/mapping/mapper.h"
#include "sim/truth/physics.h"
#include "sim/mapping/scan_matcher.h"

namespace hphs {
namespace {

const char* kScenes[] = {"maze", "office", "indoor_1", "indoor_2"};

World scene(int i) { return load_world(std::string("worlds/") + kScenes[i] + ".yaml"); }

// The maze tiled n x n (the scaling experiment): copies side by side.
World tiled_maze(int n) {
  World base = scene(0);
  Box2 b = base.bounds();
  const double w = b.max_x - b.min_x + 0.5, h = b.max_y - b.min_y + 0.5;
  World out;
  out.name = "maze_" + std::to_string(n) + "x" + std::to_string(n);
  out.start = base.start;
  for (int ty = 0; ty < n; ++ty) {
    for (int tx = 0; tx < n; ++tx) {
      for (Primitive p : base.primitives) {
        p.center = {p.center.x + tx * w, p.center.y + ty * h};
        for (Vec2& v : p.vertices) v = {v.x + tx * w, v.y + ty * h};
        out.primitives.push_back(p);
      }
    }
  }
  return out;
}

// A map known as ground truth says on a checkerboard of 2n x 2n blocks
// (n tiles a side) and unknown on the other half, so frontiers run along
// block borders all over the map, however large. blocks = 0: all known.
OccupancyGrid known_map(const World& w, int blocks) {
  GroundTruth gt(w, 0.1, 0.1, 0.8);
  OccupancyGrid g(0.1);
  g.ensure_contains(gt.lo(), {gt.lo().x + gt.width() - 1, gt.lo().y + gt.height() - 1}, 0);
  const int tw = std::max(1, blocks ? gt.width() / blocks : 1), th = std::max(1, blocks ? gt.height() / blocks : 1);
  // The block holding the robot's start is a known one.
  CellIndex s = g.cell_of(w.start.position());
  const int parity = ((s.x - gt.lo().x) / tw + (s.y - gt.lo().y) / th) % 2;
  for (int y = 0; y < gt.height(); ++y) {
    for (int x = 0; x < gt.width(); ++x) {
      CellIndex c{gt.lo().x + x, gt.lo().y + y};
      bool hidden = blocks > 0 && (x / tw + y / th) % 2 != parity;
      if (hidden) continue;
      g.data()[g.index(c)] = gt.occupied(c) ? 3.0f : -3.0f;
    }
  }
  return g;
}

void BM_LidarScan(benchmark::State& st) {
  World w = scene(static_cast<int>(st.range(0)));
  Physics physics(w, RobotOptions{}, 0.02);
  LidarOptions o;
  o.columns = static_cast<int>(st.range(1));
  Lidar lidar(o, 1);
  Scan scan;
  for (auto _ : st) {
    lidar.scan(physics, w.start, &scan);
    benchmark::DoNotOptimize(scan.band_range_m.data());
  }
  st.SetLabel(std::string(kScenes[st.range(0)]) + " 16x" + std::to_string(st.range(1)));
}
BENCHMARK(BM_LidarScan)->ArgsProduct({{0, 1, 2, 3}, {360, 1800}})->Unit(benchmark::kMillisecond);

void BM_MapperInsert(benchmark::State& st) {
  World w = scene(static_cast<int>(st.range(0)));
  Physics physics(w, RobotOptions{}, 0.02);
  Lidar lidar(LidarOptions{}, 1);
  Scan scan;
  lidar.scan(physics, w.start, &scan);
  Mapper mapper(MapperOptions{});
  mapper.insert(scan);  // the window exists: this measures insertion, not growth
  for (auto _ : st) mapper.insert(scan);
  st.SetLabel(kScenes[st.range(0)]);
}
BENCHMARK(BM_MapperInsert)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// The scan matcher (issue 19's front end) on a scene's start: the map of
// ten scans, then one scan matched from a prediction 0.15 m and 3 deg off;
// range(1) = 1: refined on the matcher's own 0.05 m map, as a run does by
// default (scan_matching.refine_resolution_m).
void BM_ScanMatch(benchmark::State& st) {
  World w = scene(static_cast<int>(st.range(0)));
  const bool refine = st.range(1) != 0;
  Physics physics(w, RobotOptions{}, 0.02);
  Lidar lidar(LidarOptions{}, 1);
  Scan scan;
  Mapper mapper(MapperOptions{});
  MapperOptions fine_options;
  fine_options.resolution_m = 0.05;
  Mapper fine(fine_options);
  for (int i = 0; i < 10; ++i) {
    lidar.scan(physics, w.start, &scan);
    mapper.insert(scan);
    fine.insert(scan);
  }
  const Pose2 prediction{w.start.x + 0.15, w.start.y - 0.1, w.start.yaw + deg_to_rad(3.0)};
  for (auto _ : st) {
    benchmark::DoNotOptimize(
        match_scan(mapper.grid(), scan, prediction, ScanMatcherOptions{}, refine ? &fine.grid() : nullptr));
  }
  st.SetLabel(std::string(kScenes[st.range(0)]) + (refine ? ", refined on 0.05 m" : ""));
}
BENCHMARK(BM_ScanMatch)->ArgsProduct({{0, 1, 2, 3}, {0, 1}})->Unit(benchmark::kMillisecond);

// The observable-area reference, once per run (sim/truth/ground_truth.h).
void BM_GroundTruthObservable(benchmark::State& st) {
  World w = scene(static_cast<int>(st.range(0)));
  GroundTruthOptions o;
  o.robot_radius_m = 0.3;
  for (auto _ : st) {
    GroundTruth gt(w, o);
    benchmark::DoNotOptimize(gt.region_area_m2());
  }
  st.SetLabel(kScenes[st.range(0)]);
}
BENCHMARK(BM_GroundTruthObservable)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_GridGrowth(benchmark::State& st) {
  for (auto _ : st) {
    OccupancyGrid g(0.1);
    for (int k = 0; k < 10; ++k) g.ensure_contains({-100 * k, -100 * k}, {100 * k, 100 * k});
    benchmark::DoNotOptimize(g.data());
  }
  st.SetLabel("10 growth steps to 200 x 200 m");
}
BENCHMARK(BM_GridGrowth)->Unit(benchmark::kMillisecond);

void BM_AStarIndoor2(benchmark::State& st) {
  World w = scene(3);
  OccupancyGrid g = known_map(w, 0);
  Costmap cm(CostmapOptions{});
  cm.update(g, {0, 0}, {0, 0});
  GridSearch search;
  std::vector<CellIndex> path;
  // Across the scene: from the start (south-east) to the far north-west corridor.
  CellIndex from = g.cell_of({0.0, 0.0}), to = g.cell_of({-27.0, 42.0});
  GridSearch::nearest_traversable(cm, to, 2.0, &to);
  for (auto _ : st) {
    bool ok = search.astar(cm, from, to, &path);
    benchmark::DoNotOptimize(ok);
  }
  st.counters["path_cells"] = static_cast<double>(path.size());
}
BENCHMARK(BM_AStarIndoor2)->Unit(benchmark::kMillisecond);

// A planner cycle on a fixed map and scan (the robot at the start).
struct CycleFixture {
  explicit CycleFixture(const World& world, int tiles)
      : w(world), physics(w, RobotOptions{}, 0.02), map(known_map(w, 2 * tiles)), cm(CostmapOptions{}) {
    Lidar lidar(LidarOptions{}, 1);
    lidar.scan(physics, w.start, &scan);
    cm.update(map, {0, 0}, {0, 0});
    in.map = &map;
    in.costmap = &cm;
    in.pose = w.start;
    in.scan = &scan;
    in.dirty_lo = {map.origin_x(), map.origin_y()};
    in.dirty_hi = {map.origin_x() + map.width() - 1, map.origin_y() + map.height() - 1};
    in.changes = &no_changes;
  }
  World w;
  Physics physics;
  OccupancyGrid map;
  Costmap cm;
  Scan scan;
  PlannerInput in;
  std::vector<CellChange> no_changes;
};

void BM_HphsCycle(benchmark::State& st) {
  const int tiles = static_cast<int>(st.range(1));
  World w = st.range(0) < 4 ? scene(static_cast<int>(st.range(0))) : tiled_maze(tiles);
  CycleFixture f(w, st.range(0) < 4 ? 1 : tiles);
  HphsOptions o;
  o.path_distances = st.range(2) != 0;
  HphsPlanner planner(o);
  double t = 0.0;
  for (auto _ : st) {
    f.in.time_s = (t += 0.1);
    benchmark::DoNotOptimize(planner.plan(f.in));
  }
  st.SetLabel(w.name + (o.path_distances ? " path distances" : " euclidean"));
  st.counters["frontiers"] = static_cast<double>(planner.frontiers().size());
}
// Paper scenes; then the tiled maze 1x1, 2x2, 4x4 (scene index 4).
BENCHMARK(BM_HphsCycle)
    ->Args({0, 1, 1})->Args({1, 1, 1})->Args({2, 1, 1})->Args({3, 1, 1})
    ->Args({4, 1, 1})->Args({4, 2, 1})->Args({4, 4, 1})
    ->Args({4, 1, 0})->Args({4, 2, 0})->Args({4, 4, 0})
    ->Unit(benchmark::kMillisecond);

void BM_HphsLidarSampling(benchmark::State& st) {
  const int tiles = static_cast<int>(st.range(0));
  CycleFixture f(tiled_maze(tiles), tiles);
  LidarSamplingOptions o;
  for (auto _ : st) benchmark::DoNotOptimize(sample_lidar_frontiers(f.scan, o));
  st.SetLabel(f.w.name);
}
BENCHMARK(BM_HphsLidarSampling)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);

void BM_HphsImageSampling(benchmark::State& st) {
  CycleFixture f(tiled_maze(static_cast<int>(st.range(0))), static_cast<int>(st.range(0)));
  ImageSamplingOptions o;
  for (auto _ : st) benchmark::DoNotOptimize(sample_image_frontiers(f.map, f.w.start.position(), o.window_half_m, o));
  st.SetLabel(f.w.name + " local window");
}
BENCHMARK(BM_HphsImageSampling)->Arg(1)->Arg(4)->Unit(benchmark::kMicrosecond);

// HPHS's termination search (HphsPlanner::terminate): the global window
// over a scene's whole map, known as ground truth says, as at the end of a
// run, when the search runs every cycle of the last looks.
void BM_HphsGlobalImageSearch(benchmark::State& st) {
  const World w = scene(static_cast<int>(st.range(0)));
  const OccupancyGrid map = known_map(w, 0);
  CellBox known;
  map.known_bounds(&known.lo, &known.hi);
  ImageSamplingOptions o;
  for (auto _ : st) {
    benchmark::DoNotOptimize(sample_image_frontiers(map, w.start.position(), o.global_window_half_m, o, &known));
  }
  st.SetLabel(std::string(kScenes[st.range(0)]) + " global window");
}
BENCHMARK(BM_HphsGlobalImageSearch)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_HphsArrangement(benchmark::State& st) {
  std::vector<Vec2> centres;
  for (int i = 0; i < st.range(0); ++i) centres.push_back({std::cos(i * 1.3) * 20, std::sin(i * 0.7) * 15});
  ArrangementOptions o;
  for (auto _ : st) benchmark::DoNotOptimize(arrange(centres, {0, 0}, centres, o));
  st.SetLabel(std::to_string(st.range(0)) + " subregions (K = 5 exact)");
}
BENCHMARK(BM_HphsArrangement)->Arg(5)->Arg(25)->Unit(benchmark::kMicrosecond);

void BM_FullMapFrontierDetection(benchmark::State& st) {
  const int tiles = static_cast<int>(st.range(0));
  CycleFixture f(tiled_maze(tiles), tiles);
  std::vector<uint8_t> flags(static_cast<size_t>(f.map.width()) * f.map.height());
  for (auto _ : st) {
    detect_frontier_cells(f.map, {f.map.origin_x(), f.map.origin_y()},
                          {f.map.origin_x() + f.map.width() - 1, f.map.origin_y() + f.map.height() - 1},
                          FrontierOptions{}, &flags);
    benchmark::DoNotOptimize(flags.data());
  }
  st.SetLabel(f.w.name);
}
BENCHMARK(BM_FullMapFrontierDetection)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_FrontierCycle(benchmark::State& st) {
  CycleFixture f(scene(static_cast<int>(st.range(0))), 1);
  FrontierPlanner planner{FrontierOptions{}};
  for (auto _ : st) benchmark::DoNotOptimize(planner.plan(f.in));
  st.SetLabel(kScenes[st.range(0)]);
}
BENCHMARK(BM_FrontierCycle)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// The whole closed loop, one full exploration per iteration.
void BM_ClosedLoop(benchmark::State& st) {
  World w = scene(static_cast<int>(st.range(0)));
  const char* planner = st.range(1) ? "hphs" : "frontier";
  RunResult r;
  for (auto _ : st) r = run_exploration(w, RunConfig{}, planner, 1);
  st.counters["real_time_factor"] = r.timing.real_time_factor;
  st.counters["sim_time_s"] = r.summary.sim_time_s;
  st.counters["planner_ms_p99"] = r.timing.planner_ms_p99;
  st.SetLabel(std::string(kScenes[st.range(0)]) + " " + planner);
}
BENCHMARK(BM_ClosedLoop)->ArgsProduct({{0, 1, 2, 3}, {1, 0}})->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace hphs

BENCHMARK_MAIN();
