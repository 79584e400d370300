// The imperfect-robot layer in the closed loop (app/session.h): odometry
// drift, scan matching, sensor faults, and the metrics of what the map got
// wrong (summary.json's final_pose_error_m ... map_free_accuracy).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "app/config.h"
#include "app/outputs.h"
#include "app/runner.h"
#include "app/session.h"
#include "sim/truth/import/scene.h"
#include "sim/truth/sensor_faults.h"
#include "test_util.h"

namespace hphs {
namespace {

RunConfig short_run(double max_time_s) {
  RunConfig config;
  config.sim.max_time_s = max_time_s;
  return config;
}

RunConfig with_drift(double max_time_s, double alpha, bool matching) {
  RunConfig c = short_run(max_time_s);
  c.odometry.enabled = true;
  c.odometry.model = {alpha, alpha, alpha, alpha};
  c.scan_matching.enabled = matching;
  return c;
}

// Perfect localisation: no pose error, and the mapper's map lies on the
// true surfaces.
TEST(Localisation, NoiseFreeRunHasNoPoseErrorAndAnAccurateMap) {
  World world = load_scene("tests/data/two_rooms.yaml");
  RunConfig c = short_run(40);
  c.lidar.noise_sigma_m = 0.0;
  RunResult r = run_exploration(world, c, "frontier", 1);
  EXPECT_EQ(r.summary.final_pose_error_m, 0.0);
  EXPECT_EQ(r.summary.final_heading_error_deg, 0.0);
  EXPECT_EQ(r.summary.rms_position_error_m, 0.0);
  EXPECT_GE(r.summary.map_occupied_accuracy, 0.99);
  // Free cells a wall partly covers are free to the rays and occupied in
  // the raster: a few per cent on the boundary.
  EXPECT_GE(r.summary.map_free_accuracy, 0.95);
}

// Options of the layer given but the layer off: the run is the run
// without them (the default outputs do not depend on them).
TEST(Localisation, OffMeansTheDefaultRunWhateverTheAlphas) {
  World world = load_scene("tests/data/two_rooms.yaml");
  RunConfig plain = short_run(30);
  RunConfig off = with_drift(30, 0.3, false);
  off.odometry.enabled = false;
  RunResult a = run_exploration(world, plain, "frontier", 2);
  RunResult b = run_exploration(world, off, "frontier", 2);
  EXPECT_EQ(summary_json(a.summary), summary_json(b.summary));
  EXPECT_EQ(a.map.data_vector(), b.map.data_vector());
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].x, b.trajectory[i].x);
    EXPECT_EQ(a.trajectory[i].yaw, b.trajectory[i].yaw);
  }
}

TEST(Localisation, SameSeedSameDriftAnotherSeedAnother) {
  World world = load_scene("tests/data/two_rooms.yaml");
  RunConfig c = with_drift(20, 0.2, false);
  RunResult a = run_exploration(world, c, "frontier", 4);
  RunResult b = run_exploration(world, c, "frontier", 4);
  RunResult d = run_exploration(world, c, "frontier", 5);
  EXPECT_EQ(summary_json(a.summary), summary_json(b.summary));
  EXPECT_EQ(a.map.data_vector(), b.map.data_vector());
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (size_t i = 0; i < a.trajectory.size(); ++i) EXPECT_EQ(a.trajectory[i].x, b.trajectory[i].x);
  EXPECT_GT(a.summary.rms_position_error_m, 0.0);
  EXPECT_NE(a.summary.final_pose_error_m, d.summary.final_pose_error_m);
}

// The estimate is what the planner and the mapper see; the truth is the
// physics'. With drift they part.
TEST(Localisation, TheEstimateDriftsFromTheTruth) {
  World world = test::square_room(3.0);
  Session s(world, with_drift(10, 0.5, false), "", 1);
  while (!s.finished()) s.run_scan_cycle(DriveCommand{0.4, 0.6});
  EXPECT_GT(distance(s.pose().position(), s.estimate().position()), 1e-3);
  EXPECT_EQ(s.scan_pose().x, s.scan().pose.x);
}

// Drift grows without scan matching; with it the final pose error stays
// under 0.25 m on two_rooms (frontier, seed 1, 120 s, alphas 0.2). The
// bound is generous: measured 0.025 m with matching (81 matches, run
// complete after 8 s) and 5.8 m without (complete after 29 s, 44 deg of
// heading error).
TEST(Localisation, ScanMatchingKeepsThePoseErrorBounded) {
  World world = load_scene("tests/data/two_rooms.yaml");
  RunResult drift = run_exploration(world, with_drift(120, 0.2, false), "frontier", 1);
  RunResult matched = run_exploration(world, with_drift(120, 0.2, true), "frontier", 1);
  EXPECT_GT(matched.summary.scan_matches, 0);
  EXPECT_LT(matched.summary.final_pose_error_m, 0.25);
  EXPECT_LT(matched.summary.rms_position_error_m, drift.summary.rms_position_error_m);
  EXPECT_GT(drift.summary.final_pose_error_m, matched.summary.final_pose_error_m);
}

// The typical level with scan matching (configs/noise/typical.yaml, AMCL's
// default alphas at up to 2 m/s) on the maze: HPHS ends complete at 0.97 or
// more. Before the odometry took its increments from the wheels, before the
// window widened with the expected drift and before refused scans were
// left out of the map, the heading jumped by 11 to 23 deg within a second
// and the run ended stuck at 99.3 % after 361 s, one unreachable goal a
// cycle in a pocket its own map had closed (measured after: complete at
// 99.46 %, 120 s, final error 0.14 m; refined on the matcher's 0.05 m map
// as well: 99.45 %, 115 s, 0.008 m).
TEST(Localisation, TypicalNoiseWithScanMatchingEndsComplete) {
  World world = load_scene("worlds/maze.yaml");
  RunConfig c;
  apply_config_file("configs/noise/typical.yaml", &c);
  apply_config_file("configs/noise/scan_matching.yaml", &c);
  RunResult r = run_exploration(world, c, "hphs", 1);
  EXPECT_EQ(r.summary.status, RunStatus::kComplete);
  EXPECT_GE(r.summary.completion, 0.97);
  EXPECT_LT(r.summary.final_pose_error_m, 1.0);
}

// Map accuracy falls as noise rises.
TEST(Localisation, MapAccuracyFallsWithNoise) {
  World world = load_scene("tests/data/two_rooms.yaml");
  RunConfig clean = short_run(60);
  clean.lidar.noise_sigma_m = 0.0;
  RunConfig noisy = with_drift(60, 0.5, false);
  noisy.lidar.noise_sigma_m = 0.05;
  noisy.sensor_faults.spurious_fraction = 0.05;
  RunResult a = run_exploration(world, clean, "frontier", 1);
  RunResult b = run_exploration(world, noisy, "frontier", 1);
  EXPECT_LT(b.summary.map_occupied_accuracy, a.summary.map_occupied_accuracy);
  EXPECT_LT(b.summary.map_free_accuracy, a.summary.map_free_accuracy);
}

TEST(Localisation, NoiseConfigsLoadAndScanMatchingNeedsOdometry) {
  for (const char* level : {"mild", "typical", "harsh"}) {
    RunConfig c;
    apply_config_file(std::string("configs/noise/") + level + ".yaml", &c);
    EXPECT_TRUE(c.odometry.enabled) << level;
    apply_config_file("configs/noise/scan_matching.yaml", &c);
    EXPECT_TRUE(c.scan_matching.enabled);
  }
  RunConfig c;
  EXPECT_THROW(apply_config_file("configs/noise/scan_matching.yaml", &c), InputError);
}

// The matcher's refining map must be finer than the robot's; the error
// names the file and the key.
TEST(Localisation, ARefiningMapNoFinerThanTheRobotsIsRefused) {
  RunConfig c;
  apply_config_file("configs/noise/typical.yaml", &c);
  apply_config_file("configs/noise/scan_matching.yaml", &c);
  const std::string path = test::write_temp_file("coarse_refine.yaml", "scan_matching:\n  refine_resolution_m: 0.1\n");
  try {
    apply_config_file(path, &c);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("coarse_refine.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scan_matching.refine_resolution_m"), std::string::npos) << e.what();
  }
  RunConfig ok;
  apply_config_file("configs/noise/typical.yaml", &ok);
  apply_config_file("configs/noise/scan_matching.yaml", &ok);
  EXPECT_DOUBLE_EQ(ok.scan_matching.refine_resolution_m, 0.05);
}

}  // namespace
}  // namespace hphs
