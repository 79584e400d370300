#include "app/runner.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/config.h"
#include "app/outputs.h"
#include "sim/truth/import/scene.h"
#include "sim/truth/world.h"
#include "sim/core/yaml_reader.h"
#include "test_util.h"

namespace hphs {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The end-to-end check of the simulator core: the frontier baseline
// explores the paper's maze to completion, and the same seed gives the
// same files byte for byte.
TEST(Run, FrontierExploresTheMazeDeterministically) {
  World world = load_world("worlds/maze.yaml");
  RunConfig config;
  fs::path a = fs::temp_directory_path() / "hphs_run_test_a";
  fs::path b = fs::temp_directory_path() / "hphs_run_test_b";
  fs::remove_all(a);
  fs::remove_all(b);
  RunResult r1 = run_exploration(world, config, "frontier", 1);
  write_run(r1, world, a.string());
  RunResult r2 = run_exploration(world, config, "frontier", 1);
  write_run(r2, world, b.string());

  EXPECT_EQ(r1.summary.status, RunStatus::kComplete);
  EXPECT_GE(r1.summary.completion, 0.98);
  EXPECT_GT(r1.summary.distance_m, 50.0);
  EXPECT_GT(r1.summary.t90_s, 0.0);
  EXPECT_LE(r1.summary.t90_s, r1.summary.sim_time_s);
  // d99_m is the distance column of the first coverage row at 0.99.
  ASSERT_GT(r1.summary.t99_s, 0.0);
  double d99 = -1.0;
  for (const auto& row : r1.coverage) {
    if (row.completion >= 0.99) {
      d99 = row.distance_m;
      break;
    }
  }
  EXPECT_EQ(r1.summary.d99_m, d99);
  EXPECT_LE(r1.summary.d99_m, r1.summary.distance_m);
  for (const char* f : {"summary.json", "trajectory.csv", "coverage.csv", "map.pgm"}) {
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  }
  for (const char* f : {"timing.json", "map.yaml", "map.png"}) EXPECT_TRUE(fs::exists(a / f)) << f;
  EXPECT_FALSE(fs::exists(a.string() + ".partial"));
  std::string yaml = slurp(a / "map.yaml");
  EXPECT_NE(yaml.find("image: map.pgm"), std::string::npos);
  EXPECT_EQ(slurp(a / "map.pgm").substr(0, 2), "P5");

  // A different seed changes the noise and so the trajectory.
  RunResult r3 = run_exploration(world, config, "frontier", 2);
  EXPECT_NE(r3.summary.distance_m, r1.summary.distance_m);
}

// Scenes that other tools wrote: a hand-drawn map_server map, a
// hand-written Gazebo world, and the map a run itself saved. HPHS
// explores each to the end.
TEST(Run, HphsExploresImportedScenes) {
  RunConfig config;
  for (const std::string path : {"tests/data/two_rooms.yaml", "tests/data/hall.world"}) {
    World world = load_scene(path);
    RunResult r = run_exploration(world, config, "hphs", 1);
    EXPECT_EQ(r.summary.status, RunStatus::kComplete) << path;
    EXPECT_GE(r.summary.completion, 0.97) << path;
  }
}

// Soak world w38 (rooms, seed 38, 21 x 12 m): the first two scans leave
// no frontier the filter keeps and none the dense check reaches, and HPHS
// used to declare completion at 18 % before the robot had moved. The
// verdict must now hold for a second (done_confirm_cycles).
TEST(Run, HphsDoesNotStopOnItsFirstScans) {
  World world = test::soak_world(38);
  RunConfig config;
  RunResult r = run_exploration(world, config, "hphs", 38);
  EXPECT_EQ(r.summary.status, RunStatus::kComplete);
  EXPECT_GE(r.summary.completion, 0.99);
  // With done_confirm_cycles = 1 this world used to end below 0.5; the
  // height-aware mapper no longer leaves the first scans without a
  // frontier here, so only the positive half stays a test.
}

TEST(Run, SavedMapLoadsAsAWorldAndIsExplored) {
  RunConfig config;
  World hall = load_scene("tests/data/hall.world");
  RunResult first = run_exploration(hall, config, "frontier", 1);
  fs::path out = fs::temp_directory_path() / "hphs_run_test_saved_map";
  fs::remove_all(out);
  write_run(first, hall, out.string());
  World again = load_scene((out / "map.yaml").string());
  EXPECT_EQ(again.name, "map");
  RunResult second = run_exploration(again, config, "hphs", 1);
  EXPECT_EQ(second.summary.status, RunStatus::kComplete);
  EXPECT_GE(second.summary.completion, 0.97);
  // The saved map's free space is the hall's: 10 x 8 m less its furniture.
  EXPECT_GT(second.summary.gt_area_m2, 0.85 * first.summary.gt_area_m2);
  EXPECT_LT(second.summary.gt_area_m2, 1.15 * first.summary.gt_area_m2);
}

TEST(Run, TimeLimitEndsWithTimeoutAndPartialFigures) {
  World world = load_world("worlds/office.yaml");
  RunConfig config;
  config.sim.max_time_s = 20.0;
  RunResult r = run_exploration(world, config, "frontier", 1);
  EXPECT_EQ(r.summary.status, RunStatus::kTimeout);
  EXPECT_NEAR(r.summary.sim_time_s, 20.0, 1e-9);
  EXPECT_GT(r.summary.completion, 0.05);
  EXPECT_LT(r.summary.completion, 0.9);
  // Never at 0.99: no distance to it, written as null.
  EXPECT_EQ(r.summary.d99_m, -1.0);
  EXPECT_TRUE(nlohmann::json::parse(summary_json(r.summary)).at("d99_m").is_null());
}

int run_cli(const std::string& args) {
  std::string cmd = std::string(HPHS_SIM_BINARY) + " " + args + " >/dev/null 2>&1";
  int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(Cli, BadInputExitsNonZeroAndWritesNothing) {
  fs::path out = fs::temp_directory_path() / "hphs_cli_bad";
  fs::remove_all(out);
  EXPECT_EQ(run_cli("run --world worlds/missing.yaml --out " + out.string()), 2);
  EXPECT_EQ(run_cli("run --world worlds/maze.yaml --planner nope --out " + out.string()), 2);
  EXPECT_EQ(run_cli("run --world worlds/maze.yaml --seed x"), 2);
  EXPECT_EQ(run_cli("run"), 2);
  EXPECT_FALSE(fs::exists(out));
  // A timeout is its own exit code, and its files are written.
  EXPECT_EQ(run_cli("run --world worlds/maze.yaml --max-time 5 --quiet --out " + out.string()), 3);
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

// --debug-dir: one JSON line per planner cycle with the planner's state,
// and overlay frames every --debug-every simulated seconds plus the last.
TEST(Cli, DebugDirHoldsEveryPlannerCycleAndItsFrames) {
  fs::path dbg = fs::temp_directory_path() / "hphs_cli_debug";
  fs::path out = fs::temp_directory_path() / "hphs_cli_debug_run";
  fs::remove_all(dbg);
  fs::remove_all(out);
  ASSERT_EQ(run_cli("run --world tests/data/two_rooms.yaml --planner hphs --config configs/hphs.yaml --quiet "
                    "--debug-every 2 --debug-dir " + dbg.string() + " --out " + out.string()),
            0);
  nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  std::ifstream in(dbg / "cycles.jsonl");
  std::string line;
  int lines = 0, goals = 0, regions = 0;
  nlohmann::json last;
  while (std::getline(in, line)) {
    nlohmann::json c = nlohmann::json::parse(line);
    ++lines;
    for (const char* key : {"t_s", "pose", "decision", "completion", "distance_m", "frontiers", "order", "target"}) {
      ASSERT_TRUE(c.contains(key)) << key << " missing in line " << lines;
    }
    for (const auto& f : c["frontiers"]) {
      ASSERT_EQ(f.size(), 3u);
      const std::string kind = f[2];
      EXPECT_TRUE(kind == "gap" || kind == "open sector" || kind == "image" || kind == "global search" ||
                  kind == "dense check")
          << kind;
    }
    if (c["decision"] == "go") {
      ++goals;
      // The target sent is one of the frontiers, inside the subregion being visited.
      bool listed = false;
      for (const auto& f : c["frontiers"]) listed = listed || (f[0] == c["target"][0] && f[1] == c["target"][1]);
      EXPECT_TRUE(listed) << "line " << lines;
      int now = 0;
      for (const auto& r : c["regions"]) now += r[4] == 2;
      EXPECT_EQ(now, 1) << "line " << lines;
      regions += !c["regions"].empty();
    }
    last = c;
  }
  EXPECT_EQ(lines, summary["planner_cycles"].get<int>());
  EXPECT_GT(goals, 3);
  EXPECT_EQ(regions, goals);
  EXPECT_EQ(last["decision"], "done");
  int frames = 0;
  for (const auto& e : fs::directory_iterator(dbg)) frames += e.path().extension() == ".png";
  const double t = summary["sim_time_s"].get<double>();
  EXPECT_GE(frames, static_cast<int>(t / 2.0));
  EXPECT_LE(frames, static_cast<int>(t / 2.0) + 2);
  EXPECT_TRUE(fs::exists(dbg / "frame-000000.png"));
  EXPECT_FALSE(fs::exists(dbg.string() + ".partial"));
  // --debug-every alone is a usage error.
  EXPECT_EQ(run_cli("run --world tests/data/two_rooms.yaml --debug-every 2"), 2);
  fs::remove_all(dbg);
  fs::remove_all(out);
}

TEST(Cli, ConvertWritesAWorldThatLoadsAndRefusesBadInput) {
  fs::path out = fs::temp_directory_path() / "hphs_cli_convert.yaml";
  fs::remove(out);
  ASSERT_EQ(run_cli("convert tests/data/hall.world " + out.string() + " --start=-3.5,2.5,0.5"), 0);
  World w = load_world(out.string());
  EXPECT_EQ(w.primitives.size(), load_scene("tests/data/hall.world").primitives.size());
  EXPECT_DOUBLE_EQ(w.start.x, -3.5);
  EXPECT_DOUBLE_EQ(w.start.yaw, 0.5);
  fs::remove(out);
  // A start inside the crate, and a map without its image: exit 2, no file.
  EXPECT_EQ(run_cli("convert tests/data/hall.world " + out.string() + " --start=-3,-2"), 2);
  EXPECT_EQ(run_cli("convert tests/data/missing.yaml " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
}

// A start where the robot has less than its own footprint to move in has
// nothing to measure against: a clear error, not a 0/0 completion.
TEST(Run, AWedgedStartIsAnErrorNotARatioOfNothing) {
  World w = test::square_room(2.0);
  w.name = "wedged";
  w.primitives.push_back(test::box(-2.0, -2.0, -0.25, 2.0));
  w.primitives.push_back(test::box(0.25, -2.0, 2.0, 2.0));
  RunConfig config;
  try {
    run_exploration(w, config, "frontier", 1);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wedged"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hphs
