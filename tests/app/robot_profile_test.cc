// Robot presets, the parameters derived from the robot and the sensor, and
// config_used.yaml (app/robot_profile.h, app/derived_params.h).
#include "app/robot_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/aggregate.h"
#include "app/batch.h"
#include "app/derived_params.h"
#include "app/outputs.h"
#include "app/runner.h"
#include "planner/frontier/frontier_planner.h"
#include "planner/hphs/hphs_planner.h"
#include "planner/oracle/oracle_planner.h"
#include "planner/tare/tare_planner.h"
#include "planner/tdle/tdle_planner.h"
#include "sim/truth/lidar.h"
#include "sim/truth/physics.h"
#include "sim/truth/world.h"
#include "sim/core/yaml_reader.h"
#include "test_util.h"

namespace hphs {
namespace {

namespace fs = std::filesystem;

// config_used.yaml without its comments: the values alone.
std::string values_only(const std::string& yaml) {
  std::istringstream in(yaml);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t hash = line.find("  #");
    if (hash != std::string::npos) line = line.substr(0, hash);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

// A robot unlike the paper's in every input the rules read.
RunConfig small_robot() {
  RunConfig c;
  c.robot.radius_m = 0.105;
  c.robot.max_speed_mps = 0.22;
  c.robot.max_yaw_rate_dps = 162.72;
  c.lidar.channels = 1;
  c.lidar.min_elevation_deg = c.lidar.max_elevation_deg = 0.0;
  c.lidar.columns = 180;
  c.lidar.min_range_m = 0.12;
  c.lidar.max_range_m = 3.5;
  return c;
}

// Each rule's expected value for small_robot(), worked out by hand (E is
// 3.5 m, min_speed 0.11 m/s, lethal 0.155 m), and how to read the value.
struct Expected {
  double value;
  std::function<double(const RunConfig&)> read;
};
const std::map<std::string, Expected>& expected_for_small_robot() {
  static const std::map<std::string, Expected> e = {
      {"mapper.mapping_range_m", {3.5, [](const RunConfig& c) { return c.mapper.mapping_range_m; }}},
      {"navigation.costmap.lethal_radius_m", {0.155, [](const RunConfig& c) { return c.navigation.costmap.lethal_radius_m; }}},
      {"navigation.costmap.soft_radius_m", {0.605, [](const RunConfig& c) { return c.navigation.costmap.soft_radius_m; }}},
      {"navigation.costmap.escape_radius_m", {0.61, [](const RunConfig& c) { return c.navigation.costmap.escape_radius_m; }}},
      {"navigation.goal_snap_radius_m", {0.61, [](const RunConfig& c) { return c.navigation.goal_snap_radius_m; }}},
      {"navigation.goal_tolerance_m", {0.305, [](const RunConfig& c) { return c.navigation.goal_tolerance_m; }}},
      {"navigation.slow_clearance_m", {0.305, [](const RunConfig& c) { return c.navigation.slow_clearance_m; }}},
      {"navigation.min_speed_mps", {0.11, [](const RunConfig& c) { return c.navigation.min_speed_mps; }}},
      {"navigation.recovery_speed_mps", {0.11, [](const RunConfig& c) { return c.navigation.recovery_speed_mps; }}},
      {"navigation.lookahead_m", {0.5, [](const RunConfig& c) { return c.navigation.lookahead_m; }}},
      {"navigation.regulated_radius_m", {0.0121, [](const RunConfig& c) { return c.navigation.regulated_radius_m; }}},
      {"navigation.recovery_backoff_s", {0.084 / 0.11, [](const RunConfig& c) { return c.navigation.recovery_backoff_s; }}},
      {"navigation.recovery_turn_s", {90.0 / 162.72, [](const RunConfig& c) { return c.navigation.recovery_turn_s; }}},
      {"navigation.stuck_window_s", {1.0 / 0.11, [](const RunConfig& c) { return c.navigation.stuck_window_s; }}},
      {"navigation.progress_timeout_s", {7.5 / 0.11, [](const RunConfig& c) { return c.navigation.progress_timeout_s; }}},
      // 2 x 0.155 / 0.1 = 3.1 cells, and one to spare.
      {"frontier.min_group_cells", {4, [](const RunConfig& c) { return c.options<FrontierOptions>("frontier").min_group_cells; }}},
      // round(0.15 m / 0.1 m) = 1, below the floor of 2 (DerivedCellCounts below: at 0.05 m).
      {"frontier.group_radius_cells", {2, [](const RunConfig& c) { return c.options<FrontierOptions>("frontier").group_radius_cells; }}},
      // TDLE's sweep: the frontier baseline's two rules.
      {"tdle.sweep_min_group_cells", {4, [](const RunConfig& c) { return c.options<TdleOptions>("tdle").sweep_cells.min_group_cells; }}},
      {"tdle.sweep_group_radius_cells", {2, [](const RunConfig& c) { return c.options<TdleOptions>("tdle").sweep_cells.group_radius_cells; }}},
      {"frontier.progress_timeout_s", {60.0 / 0.22, [](const RunConfig& c) { return c.options<FrontierOptions>("frontier").progress_timeout_s; }}},
      {"sim.max_time_s", {3600.0 / 0.22, [](const RunConfig& c) { return c.sim.max_time_s; }}},
      {"sim.stuck_timeout_s", {480.0 / 0.22, [](const RunConfig& c) { return c.sim.stuck_timeout_s; }}},
      {"navigation.view_point_range_m", {0.95 * 3.5, [](const RunConfig& c) { return c.navigation.view_point_range_m; }}},
      {"navigation.view_point_slack_m", {0.3 * 3.5, [](const RunConfig& c) { return c.navigation.view_point_slack_m; }}},
      {"hphs.lidar.max_range_m", {3.5, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").lidar.max_range_m; }}},
      {"hphs.lidar.min_range_m", {0.24, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").lidar.min_range_m; }}},
      {"hphs.lidar.r_gap_m", {0.42, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").lidar.r_gap_m; }}},
      {"hphs.lidar.bins", {180, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").lidar.bins; }}},
      {"hphs.lidar.theta_inf_bins", {8, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").lidar.theta_inf_bins; }}},  // 7.5
      {"hphs.image.window_half_m", {3.5, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").image.window_half_m; }}},
      {"hphs.filter.min_sample_distance_m", {0.7, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").min_sample_distance_m; }}},
      {"hphs.filter.fov_radius_m", {0.875, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").fov_radius_m; }}},
      {"hphs.filter.visited_radius_m", {0.525, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").visited_radius_m; }}},
      {"hphs.filter.visited_goal_radius_m", {0.525, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").visited_goal_radius_m; }}},
      {"hphs.filter.revisit_radius_m", {0.525, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").revisit_radius_m; }}},
      {"hphs.filter.recheck_half_m", {0.21, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").recheck_half_m; }}},
      // 5 x 0.21 / 0.6 = 1.75, rounded.
      {"hphs.filter.recheck_max_occupied", {2, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").recheck_max_occupied; }}},
      {"hphs.filter.dedup_open_sector_m", {0.7, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").dedup_radius_m[1]; }}},
      {"hphs.filter.dedup_any_m", {0.525, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").dedup_any_m; }}},
      {"hphs.selection.kernel_m", {3.5, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").kernel_m; }}},
      // 0.1 E = 0.35 m, below the floor of 0.7 m: 7 cells of 0.1 m.
      {"hphs.selection.dense_check_min_cells", {7, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").dense_check_min_cells; }}},
      // 0.3 m / 0.1 m (DerivedCellCounts below: at 0.05 m).
      {"hphs.selection.dense_group_radius_cells", {3, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").dense_group_radius_cells; }}},
      // floor(0.155 / 0.1) + 1.
      {"hphs.selection.dense_passage_min_cells", {2, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").dense_passage_min_cells; }}},
      {"hphs.selection.min_commit_s", {0.7 / 0.22, [](const RunConfig& c) { return c.options<HphsOptions>("hphs").min_commit_s; }}},
      // 0.7 x 0.1 x 180 / 2 pi = 2.005 m, above 0.4 E = 1.4 m.
      {"frontier_rules.view_range_m", {1.4, [](const RunConfig& c) { return c.phantom.view_range_m; }}},
      {"oracle.sensor_range_m", {3.5, [](const RunConfig& c) { return c.options<OracleOptions>("oracle").sensor_range_m; }}},
      {"oracle.free_range_m", {3.5, [](const RunConfig& c) { return c.options<OracleOptions>("oracle").free_range_m; }}},
      {"oracle.rays", {180, [](const RunConfig& c) { return c.options<OracleOptions>("oracle").rays; }}},
      {"tare.coverage_range_m", {3.5, [](const RunConfig& c) { return c.options<TareOptions>("tare").coverage_range_m; }}},
      {"tare.horizon_m", {7.0, [](const RunConfig& c) { return c.options<TareOptions>("tare").horizon_m; }}},
  };
  return e;
}

// The termination check's cell counts are lengths: on a map twice as fine
// they are twice as many cells, for the paper's robot as for a small one.
TEST(DerivedCellCounts, FollowTheMapsResolution) {
  for (double res : {0.1, 0.05}) {
    RunConfig small = small_robot();
    small.mapper.resolution_m = res;
    derive_parameters(&small, {});
    const HphsOptions& s = small.options<HphsOptions>("hphs");
    EXPECT_EQ(s.dense_check_min_cells, res == 0.1 ? 7 : 14);  // 0.7 m
    EXPECT_EQ(s.dense_group_radius_cells, res == 0.1 ? 3 : 6);  // 0.3 m
    EXPECT_EQ(small.options<FrontierOptions>("frontier").group_radius_cells, res == 0.1 ? 2 : 3);  // 0.15 m, 2 at least
    EXPECT_EQ(small.options<TdleOptions>("tdle").sweep_cells.group_radius_cells, res == 0.1 ? 2 : 3);  // the same
    RunConfig paper;
    paper.mapper.resolution_m = res;
    derive_parameters(&paper, {});
    EXPECT_EQ(paper.options<HphsOptions>("hphs").dense_check_min_cells, res == 0.1 ? 10 : 20);  // 0.1 E, E = 10 m
  }
}

// One test per derived rule: its value for a small 2-D-LiDAR robot, and a
// value the user sets is kept.
class DerivedRuleTest : public ::testing::TestWithParam<std::string> {};

TEST_P(DerivedRuleTest, FollowsTheRobotUnlessSetExplicitly) {
  const std::string key = GetParam();
  auto it = expected_for_small_robot().find(key);
  ASSERT_NE(it, expected_for_small_robot().end()) << "no expectation for rule " << key;
  RunConfig c = small_robot();
  derive_parameters(&c, {});
  EXPECT_NEAR(it->second.read(c), it->second.value, 1e-9) << key;
  // Set explicitly: the rule leaves it alone.
  RunConfig d = small_robot();
  const RunConfig before = d;
  std::vector<std::string> derived = derive_parameters(&d, {key});
  EXPECT_EQ(std::count(derived.begin(), derived.end(), key), 0);
  EXPECT_EQ(it->second.read(d), it->second.read(before)) << key;
}

std::vector<std::string> rule_keys() {
  std::vector<std::string> k;
  for (const DerivedRule& r : derived_rules()) k.push_back(r.key);
  return k;
}

INSTANTIATE_TEST_SUITE_P(EveryRule, DerivedRuleTest, ::testing::ValuesIn(rule_keys()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string n = i.param;
                           for (char& ch : n) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return n;
                         });

TEST(DerivedParams, EveryRuleHasAnExpectationAndNamesAKeyTheLoaderKnows) {
  EXPECT_EQ(expected_for_small_robot().size(), derived_rules().size());
  // config_used.yaml holds every key the loader reads; each rule's key must be one.
  const std::string yaml = config_used_yaml(RunConfig{}, ConfigSources{});
  const std::string file = test::write_temp_file("hphs_used_keys.yaml", yaml);
  const std::set<std::string> keys = yaml_key_paths(file);
  for (const DerivedRule& r : derived_rules()) EXPECT_TRUE(keys.count(r.key)) << r.key;
}

// A rule that reads another derived value reads the user's where the
// user set it: the re-check's count follows an explicit window.
TEST(DerivedParams, TheRecheckCountFollowsAWindowSetExplicitly) {
  RunConfig c = small_robot();
  c.options<HphsOptions>("hphs").recheck_half_m = 0.6;
  derive_parameters(&c, {"hphs.filter.recheck_half_m"});
  EXPECT_EQ(c.options<HphsOptions>("hphs").recheck_half_m, 0.6);
  EXPECT_EQ(c.options<HphsOptions>("hphs").recheck_max_occupied, 5);
  c.options<HphsOptions>("hphs").recheck_half_m = 1.2;
  derive_parameters(&c, {"hphs.filter.recheck_half_m"});
  EXPECT_EQ(c.options<HphsOptions>("hphs").recheck_max_occupied, 10);
}

TEST(DerivedParams, ThePaperRobotDerivesExactlyTheDefaults) {
  RunConfig derived;
  std::vector<std::string> set = derive_parameters(&derived, {});
  EXPECT_EQ(set.size(), derived_rules().size());
  EXPECT_EQ(values_only(config_used_yaml(derived, ConfigSources{})), values_only(config_used_yaml(RunConfig{}, ConfigSources{})));
  // The preset and the shipped planner files give the same.
  for (const std::vector<std::string>& files :
       {std::vector<std::string>{}, {"configs/hphs.yaml"}, {"configs/oracle.yaml"}, {"configs/tare.yaml"}}) {
    ConfigSources s;
    RunConfig with_preset = load_run_config("paper", files, &s);
    RunConfig plain;
    for (const std::string& f : files) apply_config_file(f, &plain);
    EXPECT_EQ(values_only(config_used_yaml(with_preset, s)), values_only(config_used_yaml(plain, s)))
        << (files.empty() ? "defaults" : files[0]);
    EXPECT_EQ(s.robot, "paper");
  }
}

// The run's time limits follow the scene's box beyond their floors: a
// paper-sized scene keeps the paper's 1800 s and 240 s, a 120 x 96 m one
// gets a sweep of its box in 1 m strips (a tenth of it for the stuck
// window), and a value the user sets is kept.
TEST(DerivedParams, TheTimeLimitsGrowWithTheScenesBox) {
  for (double area : {0.0, 2000.0, 3600.0}) {
    RunConfig c;
    derive_parameters(&c, {}, area);
    EXPECT_DOUBLE_EQ(c.sim.max_time_s, 1800.0) << area;
    EXPECT_DOUBLE_EQ(c.sim.stuck_timeout_s, 240.0) << area;
  }
  ConfigSources s;
  RunConfig big = load_run_config("paper", {}, &s, 120.0 * 96.0);
  EXPECT_DOUBLE_EQ(big.sim.max_time_s, 11520.0 / 2.0);
  EXPECT_DOUBLE_EQ(big.sim.stuck_timeout_s, 1152.0 / 2.0);
  // A slower robot gets the same distances at its own speed.
  ConfigSources b;
  RunConfig burger = load_run_config("turtlebot3_burger", {}, &b, 120.0 * 96.0);
  EXPECT_DOUBLE_EQ(burger.sim.max_time_s, 11520.0 / burger.robot.max_speed_mps);
  // Set in a file: kept whatever the scene.
  const std::string f = test::write_temp_file("hphs_time_limit.yaml", "sim:\n  max_time_s: 600\n");
  ConfigSources e;
  RunConfig set = load_run_config("paper", {f}, &e, 120.0 * 96.0);
  EXPECT_DOUBLE_EQ(set.sim.max_time_s, 600.0);
  EXPECT_DOUBLE_EQ(set.sim.stuck_timeout_s, 1152.0 / 2.0);
  EXPECT_DOUBLE_EQ((Box2{-1.0, 2.0, 3.0, 5.0}).area(), 12.0);
}

TEST(DerivedParams, IsIdempotentAndKeepsWhatAFileSets) {
  const std::string f = test::write_temp_file("hphs_explicit.yaml", "navigation:\n  costmap:\n    lethal_radius_m: 0.5\n");
  ConfigSources s;
  RunConfig c = load_run_config("turtlebot3_burger", {f}, &s);
  EXPECT_DOUBLE_EQ(c.navigation.costmap.lethal_radius_m, 0.5);
  // Rules that read it follow the explicit value.
  EXPECT_DOUBLE_EQ(c.navigation.costmap.escape_radius_m, 2 * 0.5 + 0.3);
  RunConfig again = c;
  derive_parameters(&again, s.explicit_keys);
  EXPECT_EQ(config_used_yaml(again, s), config_used_yaml(c, s));
}

// The committed paper figures: the paper's robot, through the preset and the
// derived values, gives the committed summaries of seed 1 bit for bit
// (every field but "robot", which the committed files carry as "paper").
TEST(DerivedParams, ThePaperRobotsCommittedFiguresDoNotMove) {
  World world = load_world("worlds/maze.yaml");
  for (const auto& [planner, files] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"hphs", {"configs/hphs.yaml"}}, {"frontier", {}}, {"oracle", {"configs/oracle.yaml"}}}) {
    ConfigSources s;
    RunConfig c = load_run_config("paper", files, &s);
    RunResult r = run_exploration(world, c, planner, 1);
    nlohmann::json got = nlohmann::json::parse(summary_json(r.summary));
    nlohmann::json committed =
        nlohmann::json::parse(test::slurp("results/paper/runs/maze/" + planner + "/seed-1/summary.json"));
    // The committed run was made by the command line, which names the
    // robot; run_exploration() alone leaves that to its caller.
    EXPECT_EQ(committed.value("robot", ""), "paper") << planner;
    got.erase("robot");
    committed.erase("robot");
    // Fields newer than the committed files (issue 19's pose-error and
    // map-accuracy figures) are not compared until results/ is remade.
    for (const char* k : {"final_pose_error_m", "final_heading_error_deg", "rms_position_error_m",
                          "map_occupied_accuracy", "map_free_accuracy", "scan_matches", "scans_refused", "stalls"}) {
      if (!committed.contains(k)) got.erase(k);
    }
    EXPECT_EQ(got.dump(), committed.dump()) << planner;
  }
}

TEST(RobotPresets, EveryShippedPresetLoadsWithItsName) {
  const std::vector<std::string> names = robot_names();
  EXPECT_EQ(names, (std::vector<std::string>{"jackal_vlp16", "paper", "turtlebot2_rplidar_a2", "turtlebot3_burger",
                                             "turtlebot3_waffle_pi"}));
  for (const std::string& n : names) {
    ConfigSources s;
    RunConfig c;
    EXPECT_NO_THROW(c = load_run_config(n, {"configs/hphs.yaml"}, &s)) << n;
    EXPECT_EQ(s.robot, n);
    EXPECT_LE(c.mapper.mapping_range_m, c.lidar.max_range_m) << n;
    EXPECT_GE(c.navigation.costmap.lethal_radius_m, c.robot.radius_m) << n;
  }
  ConfigSources b;
  RunConfig burger = load_run_config("turtlebot3_burger", {}, &b);
  EXPECT_TRUE(burger.lidar.planar());
  EXPECT_DOUBLE_EQ(burger.lidar.max_range_m, 3.5);
  EXPECT_DOUBLE_EQ(burger.lidar.rate_hz, 5.0);
  EXPECT_DOUBLE_EQ(burger.options<HphsOptions>("hphs").lidar.max_range_m, 3.5);
  EXPECT_DOUBLE_EQ(burger.options<OracleOptions>("oracle").sensor_range_m, 3.5);
  // A path works as well as a name, and names the robot by its file.
  ConfigSources p;
  load_run_config(fs::absolute("configs/robots/turtlebot3_burger.yaml").string(), {}, &p);
  EXPECT_EQ(p.robot, "turtlebot3_burger");
}

TEST(RobotPresets, WithoutAPresetARobotChangedByAFileIsCustom) {
  ConfigSources s;
  load_run_config("", {test::write_temp_file("hphs_custom_robot.yaml", "robot: {radius_m: 0.2}\n")}, &s);
  EXPECT_EQ(s.robot, "custom");
}

TEST(RobotPresets, AnUnknownNameListsTheAvailableOnes) {
  test::CliResult r = test::run_cli({"run", "--world", "worlds/maze.yaml", "--robot", "turtlebot9"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--robot: unknown robot 'turtlebot9'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("available: jackal_vlp16, paper, turtlebot2_rplidar_a2, turtlebot3_burger, turtlebot3_waffle_pi"),
            std::string::npos)
      << r.err;
  test::CliResult missing = test::run_cli({"run", "--world", "worlds/maze.yaml", "--robot", "/nonexistent/r.yaml"});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("no such robot preset file: /nonexistent/r.yaml"), std::string::npos) << missing.err;
}

TEST(RobotPresets, ABadPresetFileNamesItsFileLineAndKey) {
  const std::string f = test::write_temp_file("hphs_bad_robot.yaml", "robot:\n  radius_m: 0.2\n  max_sped_mps: 1.0\n");
  test::CliResult r = test::run_cli({"run", "--world", "worlds/maze.yaml", "--robot", f});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(f + ":3: unknown key 'robot.max_sped_mps'"), std::string::npos) << r.err;
  const std::string g = test::write_temp_file("hphs_bad_robot2.yaml", "lidar:\n  channels: 1\n  max_elevation_deg: 5\n");
  r = test::run_cli({"run", "--world", "worlds/maze.yaml", "--robot", g});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(g + ":3: key 'lidar.max_elevation_deg': a 1-channel (2-D) LiDAR"), std::string::npos) << r.err;
}

TEST(RobotPresets, ARunWritesTheValuesItUsedBesideItsSummary) {
  const fs::path out = fs::temp_directory_path() / "hphs_config_used";
  fs::remove_all(out);
  test::CliResult r = test::run_cli({"run", "--world", "worlds/maze.yaml", "--planner", "frontier", "--robot",
                                     "turtlebot3_burger", "--max-time", "5", "--no-render", "--quiet", "--out",
                                     out.string()});
  ASSERT_EQ(r.code, 3) << r.err;  // timeout
  const std::string used = test::slurp(out / "config_used.yaml");
  EXPECT_NE(used.find("# robot: turtlebot3_burger"), std::string::npos);
  EXPECT_NE(used.find("  max_time_s: 5\n"), std::string::npos);  // the flag's, not derived
  EXPECT_NE(used.find("lethal_radius_m: 0.155"), std::string::npos);
  EXPECT_NE(used.find("# derived = robot.radius_m + navigation.safety_margin_m"), std::string::npos);
  nlohmann::json summary = nlohmann::json::parse(test::slurp(out / "summary.json"));
  EXPECT_EQ(summary["robot"], "turtlebot3_burger");
  // It loads back as a config file, to the same values (byte for byte).
  RunConfig back;
  apply_config_file((out / "config_used.yaml").string(), &back);
  ConfigSources s;
  RunConfig c = load_run_config("turtlebot3_burger", {}, &s);
  c.sim.max_time_s = 5;
  EXPECT_EQ(values_only(config_used_yaml(back, s)), values_only(config_used_yaml(c, s)));
  fs::remove_all(out);
}

TEST(TwoDLidar, AnObstacleBelowItsPlaneIsInvisible) {
  World w = test::square_room(3.0);
  w.primitives.push_back(test::box(1.0, -0.5, 1.5, 0.5, 0.0, 0.1));  // a low box ahead, below the plane
  RobotOptions robot;
  robot.radius_m = 0.105;
  robot.ground_clearance_m = 0.01;
  robot.height_m = 0.19;
  Physics physics(w, robot, 0.02);
  LidarOptions o;
  o.channels = 1;
  o.min_elevation_deg = o.max_elevation_deg = 0.0;
  o.mount_height_m = 0.18;
  o.noise_sigma_m = 0.0;
  Lidar lidar(o, 1);
  Scan scan;
  lidar.scan(physics, w.start, &scan);
  ASSERT_EQ(scan.channels(), 1);
  const int ahead = scan.columns() / 2;  // azimuth 0
  // The beam passes over the box and meets the wall beyond it.
  EXPECT_GT(scan.band_range_m[ahead], 2.5f);
  // A box that reaches the plane is seen.
  w.primitives.back().z_max = 0.25;
  Physics physics2(w, robot, 0.02);
  lidar.scan(physics2, w.start, &scan);
  EXPECT_NEAR(scan.band_range_m[ahead], 1.0f, 0.05f);
}

TEST(TwoDLidar, ABodyBelowThePlaneIsAllowedButThePlaneMustLieInTheBand) {
  RunConfig c;
  c.lidar.channels = 1;
  c.lidar.min_elevation_deg = c.lidar.max_elevation_deg = 0.0;
  c.lidar.mount_height_m = 0.18;
  c.robot.ground_clearance_m = 0.01;  // below the band: fine for a 2-D LiDAR
  c.robot.height_m = 0.19;
  EXPECT_NO_THROW(validate_config(c, "test"));
  c.lidar.mount_height_m = 0.05;  // below the band
  try {
    validate_config(c, "test");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'lidar.mount_height_m'"), std::string::npos) << e.what();
  }
}

TEST(RobotBatch, ARobotsAxisFilesRunsUnderEachRobot) {
  const std::string root = fs::current_path().string();
  const std::string f = test::write_temp_file("hphs_robots_batch.yaml", "name: r\nrobots: [paper, turtlebot3_burger]\nscenes: [" +
                                                                 root + "/worlds/maze.yaml]\nplanners: [{name: frontier}]\n"
                                                                        "seeds: [1]\n");
  BatchConfig c = load_batch(f);
  ASSERT_EQ(c.robots.size(), 2u);
  EXPECT_EQ(c.robots[1].name, "turtlebot3_burger");
  std::vector<BatchJob> jobs = batch_jobs(c, "/bin/hphs-sim", "/tmp/out");
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[1].out_dir, "/tmp/out/runs/turtlebot3_burger/maze/frontier/seed-1");
  EXPECT_NE(emit_jobs(jobs).find("--robot " + root + "/configs/robots/turtlebot3_burger.yaml"), std::string::npos);
  // Unknown robots and repeats are refused, naming the line.
  try {
    load_batch(test::write_temp_file("hphs_robots_bad.yaml", "name: r\nrobots: [paper,\n  nobody]\nscenes: [" + root +
                                                      "/worlds/maze.yaml]\nplanners: [{name: frontier}]\nseeds: [1]\n"));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":3: key 'robots': unknown robot 'nobody' (available: "), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(load_batch(test::write_temp_file("hphs_robots_twice.yaml", "name: r\nrobots: [paper, paper]\nscenes: [" + root +
                                                                   "/worlds/maze.yaml]\nplanners: [{name: frontier}]\n"
                                                                   "seeds: [1]\n")),
               InputError);
}

TEST(RobotBatch, TablesOfSeveralRobotsNameTheRobot) {
  const fs::path dir = fs::temp_directory_path() / "hphs_robot_tables";
  fs::remove_all(dir);
  auto put = [&](const std::string& robot, double distance) {
    fs::path run = dir / "runs" / robot / "maze" / "hphs" / "seed-1";
    fs::create_directories(run);
    std::ofstream(run / "summary.json") << "{\"scene\": \"maze\", \"planner\": \"hphs\", \"robot\": \"" << robot
                                        << "\", \"seed\": 1, \"status\": \"complete\", \"sim_time_s\": 10, "
                                           "\"distance_m\": "
                                        << distance
                                        << ", \"completion\": 0.995, \"exploration_rate_m2_per_m\": 1, "
                                           "\"collisions\": 1, \"collisions_mapped\": 0, \"collisions_unmapped\": 1}";
  };
  put("paper", 100.0);
  put("turtlebot3_burger", 200.0);
  std::vector<RunRecord> runs = collect_runs(dir.string());
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].robot, "turtlebot3_burger");
  const std::string md = table_markdown(runs);
  EXPECT_NE(md.find("| turtlebot3_burger | maze | hphs | 1 | 200.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 99.50 % | 99.50 % | 1.0 (0.0 / 1.0) | 1 | 0 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("# Robot: paper"), std::string::npos);
  // One robot: the tables as before, no robot level.
  fs::remove_all(dir / "runs" / "turtlebot3_burger");
  EXPECT_EQ(table_markdown(collect_runs(dir.string())).find("Robot"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hphs
