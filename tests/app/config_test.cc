#include "app/batch.h"
#include "app/config.h"
#include "app/python_planners.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <utility>

#include "planner/frontier/frontier_planner.h"
#include "planner/hphs/hphs_planner.h"
#include "planner/common/registry.h"
#include "planner/tare/tare_planner.h"
#include "planner/tdle/tdle_planner.h"
#include "sim/truth/world.h"
#include "sim/core/yaml_reader.h"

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
    const YAML::Node doc = load_yaml_file(e.path().string());
    if (doc["scenes"]) {
      // A batch that runs a Python planner (configs/regression.yaml) needs
      // the Python bridge, which sanitizer builds leave out.
      bool names_python = false;
      for (const auto& p : doc["planners"]) names_python |= is_python_planner(p["name"].as<std::string>(""));
      if (names_python && !python_planners_built()) {
        EXPECT_THROW(load_batch(e.path().string()), InputError) << e.path();
        ++configs;
        continue;
      }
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
  EXPECT_EQ(from_file.options<FrontierOptions>("frontier").min_group_cells,
            code.options<FrontierOptions>("frontier").min_group_cells);
}

// Every registered planner that names a shipped file holding its defaults:
// the file's section, read over the defaults, changes nothing. Compared as
// the recorder prints them (every key with its value), so a new planner or
// a new key needs no line here.
TEST(Config, EachPlannersFileHoldsItsDefaultsInCode) {
  int checked = 0;
  for (const PlannerEntry* e : planner_registry().entries()) {
    if (e->defaults_file.empty()) continue;
    SCOPED_TRACE(e->name + " in " + e->defaults_file);
    RunConfig from_file;
    apply_config_file(e->defaults_file, &from_file);
    ASSERT_TRUE(load_yaml_file(e->defaults_file)[e->name]) << "the file has no '" << e->name << "' section";
    const std::string code = planner_registry().options_yaml(e->name, e->defaults);
    EXPECT_EQ(planner_registry().options_yaml(e->name, from_file.planners.get(e->name)), code);
    EXPECT_GT(std::count(code.begin(), code.end(), '\n'), 3) << code;  // the recorder saw the keys
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

TEST(Config, TheTourVariantsFileSwitchesTheTourOnAndNothingElse) {
  RunConfig f;
  apply_config_file("configs/hphs.yaml", &f);
  RunConfig t = f;
  apply_config_file("configs/hphs_tour.yaml", &t);
  EXPECT_TRUE(t.options<HphsOptions>("hphs").arrangement.tour);
  EXPECT_FALSE(f.options<HphsOptions>("hphs").arrangement.tour);
  t.options<HphsOptions>("hphs").arrangement.tour = false;
  EXPECT_EQ(planner_registry().options_yaml("hphs", t.planners.get("hphs")),
            planner_registry().options_yaml("hphs", f.planners.get("hphs")));
}

TEST(Config, APlannersSectionIsReadByItsRegistration) {
  std::string e = config_error("tdle:\n  stride_m: 0.5\n  strid_m: 1\n");
  EXPECT_NE(e.find(":3: unknown key 'tdle.strid_m'"), std::string::npos) << e;
  e = config_error("hphs:\n  selection:\n    s_free: 50\n    s_unknown: 10\n");
  EXPECT_NE(e.find("Eq. 7"), std::string::npos) << e;
  e = config_error("nearest:\n  k: 1\n");  // a plugin's section without its plugin
  EXPECT_NE(e.find(":1: unknown key 'nearest'"), std::string::npos) << e;
  // Typed access; copies are deep.
  RunConfig a;
  a.options<TareOptions>("tare").top_k = 7;
  RunConfig b = a;
  b.options<TareOptions>("tare").top_k = 2;
  EXPECT_EQ(a.options<TareOptions>("tare").top_k, 7);
  EXPECT_EQ(std::as_const(b).options<TareOptions>("tare").top_k, 2);
  EXPECT_THROW(a.options<TdleOptions>("tare"), std::logic_error);
  EXPECT_THROW(a.options<TdleOptions>("magic"), InputError);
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
