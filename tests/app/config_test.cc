#include "app/batch.h"
#include "app/config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/world.h"
#include "sim/yaml_reader.h"

namespace hphs {
namespace {

namespace fs = std::filesystem;

std::string config_error(const std::string& text) {
  fs::path p = fs::temp_directory_path() / "hphs_config_test.yaml";
  std::ofstream(p) << text;
  RunConfig c;
  try {
    apply_config_file(p.string(), &c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, EveryShippedConfigAndWorldLoads) {
  int configs = 0, worlds = 0;
  for (const auto& e : fs::directory_iterator("configs")) {
    if (e.path().extension() != ".yaml") continue;
    // Batch files list scenes; the rest are run configs.
    if (load_yaml_file(e.path().string())["scenes"]) {
      EXPECT_NO_THROW(load_batch(e.path().string())) << e.path();
    } else {
      RunConfig c;
      EXPECT_NO_THROW(apply_config_file(e.path().string(), &c)) << e.path();
    }
    ++configs;
  }
  for (const auto& e : fs::directory_iterator("worlds")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_world(e.path().string())) << e.path();
    ++worlds;
  }
  EXPECT_GE(configs, 1);
  EXPECT_GE(worlds, 4);
}

TEST(Config, DefaultFileHoldsTheDefaultsInCode) {
  RunConfig from_file;
  apply_config_file("configs/default.yaml", &from_file);
  RunConfig code;
  EXPECT_EQ(from_file.sim.step_hz, code.sim.step_hz);
  EXPECT_EQ(from_file.lidar.channels, code.lidar.channels);
  EXPECT_EQ(from_file.lidar.columns, code.lidar.columns);
  EXPECT_DOUBLE_EQ(from_file.lidar.noise_sigma_m, code.lidar.noise_sigma_m);
  EXPECT_DOUBLE_EQ(from_file.robot.max_speed_mps, code.robot.max_speed_mps);
  EXPECT_DOUBLE_EQ(from_file.mapper.hit_prob, code.mapper.hit_prob);
  EXPECT_DOUBLE_EQ(from_file.mapper.miss_prob, code.mapper.miss_prob);
  EXPECT_DOUBLE_EQ(from_file.navigation.costmap.lethal_radius_m, code.navigation.costmap.lethal_radius_m);
  EXPECT_EQ(from_file.frontier.min_group_cells, code.frontier.min_group_cells);
}

TEST(Config, HphsFileHoldsTheHphsDefaultsInCode) {
  RunConfig f;
  apply_config_file("configs/hphs.yaml", &f);
  const HphsOptions code;
  EXPECT_DOUBLE_EQ(f.hphs.lidar.r_gap_m, code.lidar.r_gap_m);
  EXPECT_EQ(f.hphs.lidar.theta_inf_bins, code.lidar.theta_inf_bins);
  EXPECT_DOUBLE_EQ(f.hphs.image.window_half_m, code.image.window_half_m);
  EXPECT_DOUBLE_EQ(f.hphs.visited_radius_m, code.visited_radius_m);
  EXPECT_DOUBLE_EQ(f.hphs.min_sample_distance_m, code.min_sample_distance_m);
  EXPECT_DOUBLE_EQ(f.hphs.arrangement.lambda2, code.arrangement.lambda2);
  EXPECT_DOUBLE_EQ(f.hphs.tau1, code.tau1);
  EXPECT_DOUBLE_EQ(f.hphs.min_commit_s, code.min_commit_s);
  EXPECT_DOUBLE_EQ(f.hphs.path_period_s, code.path_period_s);
  EXPECT_EQ(f.hphs.path_distances, code.path_distances);
  EXPECT_DOUBLE_EQ(f.hphs.lidar.surface_tolerance_m, code.lidar.surface_tolerance_m);
  EXPECT_DOUBLE_EQ(f.hphs.revisit_radius_m, code.revisit_radius_m);
  EXPECT_EQ(f.hphs.arrangement.tour, code.arrangement.tour);
  EXPECT_EQ(f.hphs.dense_check_min_cells, code.dense_check_min_cells);
  EXPECT_EQ(f.hphs.done_confirm_cycles, code.done_confirm_cycles);
  // The tour variant's file switches the tour on and nothing else.
  RunConfig t = f;
  apply_config_file("configs/hphs_tour.yaml", &t);
  EXPECT_TRUE(t.hphs.arrangement.tour);
  EXPECT_DOUBLE_EQ(t.hphs.arrangement.lambda1, f.hphs.arrangement.lambda1);
}

TEST(Config, BaselineFilesHoldTheirDefaultsInCode) {
  RunConfig f;
  for (const char* file : {"configs/tdle.yaml", "configs/tare.yaml", "configs/oracle.yaml"}) {
    apply_config_file(file, &f);
  }
  const RunConfig code;
  EXPECT_DOUBLE_EQ(f.tdle.stride_m, code.tdle.stride_m);
  EXPECT_EQ(f.tdle.iterations_per_s, code.tdle.iterations_per_s);
  EXPECT_EQ(f.tdle.max_points, code.tdle.max_points);
  EXPECT_DOUBLE_EQ(f.tdle.resend_period_s, code.tdle.resend_period_s);
  EXPECT_EQ(f.tdle.exact_below, code.tdle.exact_below);
  EXPECT_DOUBLE_EQ(f.tare.cell_m, code.tare.cell_m);
  EXPECT_DOUBLE_EQ(f.tare.horizon_m, code.tare.horizon_m);
  EXPECT_DOUBLE_EQ(f.tare.viewpoint_spacing_m, code.tare.viewpoint_spacing_m);
  EXPECT_EQ(f.tare.top_k, code.tare.top_k);
  EXPECT_EQ(f.tare.cover_rounds, code.tare.cover_rounds);
  EXPECT_EQ(f.tare.min_view_gain, code.tare.min_view_gain);
  EXPECT_DOUBLE_EQ(f.oracle.cover_fraction, code.oracle.cover_fraction);
  EXPECT_DOUBLE_EQ(f.oracle.free_range_m, code.oracle.free_range_m);
  EXPECT_DOUBLE_EQ(f.oracle.skip_unknown_fraction, code.oracle.skip_unknown_fraction);
}

TEST(Config, BadValuesAreRejectedWithFileLineAndKey) {
  std::string e = config_error("lidar:\n  channels: 16\n  colums: 360\n");
  EXPECT_NE(e.find(":3: unknown key 'lidar.colums'"), std::string::npos) << e;
  e = config_error("robot:\n  radius_m: -0.3\n");
  EXPECT_NE(e.find(":2: key 'robot.radius_m'"), std::string::npos) << e;
  e = config_error("lidar:\n  columns: 3.5\n");
  EXPECT_NE(e.find("whole number"), std::string::npos) << e;
  e = config_error("mapper:\n  hit_prob: .inf\n");
  EXPECT_NE(e.find("finite"), std::string::npos) << e;
  e = config_error("lidar:\n  rate_hz: 7\n");
  EXPECT_NE(e.find("must divide sim.step_hz"), std::string::npos) << e;
  e = config_error("sim: 5\n");
  EXPECT_NE(e.find("key 'sim': must be a mapping"), std::string::npos) << e;
  e = config_error("robot:\n  height_m: 1.5\n");
  EXPECT_NE(e.find("mapping band"), std::string::npos) << e;
}

}  // namespace
}  // namespace hphs
