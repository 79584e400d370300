#include "sim/truth/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/truth/generate.h"
#include "sim/truth/physics.h"
#include "sim/truth/ground_truth.h"
#include "sim/core/yaml_reader.h"
#include "test_util.h"

namespace hphs {
namespace {

namespace fs = std::filesystem;

std::string write_temp(const std::string& name, const std::string& text) {
  fs::path p = fs::temp_directory_path() / ("hphs_world_test_" + name + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

// The error message of loading `text`, or "" if it loads.
std::string load_error(const std::string& name, const std::string& text) {
  std::string path = write_temp(name, text);
  try {
    load_world(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kGood =
    "name: t\n"
    "start: {x_m: 0, y_m: 0}\n"
    "primitives:\n"
    "  - {type: box, center_m: [3, 0], size_m: [0.2, 4], z_min_m: 0, z_max_m: 2}\n"
    "  - {type: cylinder, center_m: [-3, 0], radius_m: 0.5, z_min_m: 0, z_max_m: 1}\n"
    "  - {type: polygon, vertices_m: [[0, 2], [2, 2], [2, 3], [1, 2.5], [0, 3]], z_min_m: 0, z_max_m: 1}\n";

TEST(Physics, ContactsCountAsEpisodesWithTheirPoint) {
  // Two boxes side by side make one wall of two fixtures at x = 2.
  World w;
  w.name = "episodes";
  w.primitives = {test::box(2.0, -1.0, 3.0, 0.0), test::box(2.0, 0.0, 3.0, 1.0)};
  Physics physics(w, RobotOptions{}, 0.02);
  std::vector<Vec2> points;
  auto run = [&](int steps, double v) {
    for (int i = 0; i < steps; ++i) {
      physics.step(v, 0.0);
      for (const Vec2& p : physics.episodes_begun()) points.push_back(p);
    }
  };
  run(200, 1.0);  // into the wall where the boxes meet, and pressing on
  EXPECT_EQ(physics.collisions(), 1);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].x, 2.0, 0.05);
  EXPECT_NEAR(points[0].y, 0.0, 0.35);
  run(5, -1.0);  // a short step back (0.1 s) and in again: the same episode
  run(50, 1.0);
  EXPECT_EQ(physics.collisions(), 1);
  run(50, -1.0);  // away for a second, then back: a new one
  run(100, 1.0);
  EXPECT_EQ(physics.collisions(), 2);
  EXPECT_EQ(points.size(), 2u);
}

TEST(World, LoadsAllThreePrimitiveKinds) {
  World w = load_world(write_temp("good", kGood));
  ASSERT_EQ(w.primitives.size(), 3u);
  EXPECT_EQ(w.primitives[2].type, PrimitiveType::kPolygon);
  EXPECT_GT(polygon_area(w.primitives[2].vertices), 0.0);  // stored counter-clockwise
  EXPECT_DOUBLE_EQ(w.primitives[0].distance_to({3, 0}), 0.0);
  EXPECT_NEAR(w.primitives[1].distance_to({-1, 0}), 1.5, 1e-12);
}

TEST(World, ErrorsNameFileLineAndKey) {
  std::string e = load_error("unknown", std::string(kGood) + "colour: red\n");
  EXPECT_NE(e.find(":7: unknown key 'colour'"), std::string::npos) << e;

  e = load_error("type", "name: t\nstart: {x_m: zero, y_m: 0}\nprimitives: []\n");
  EXPECT_NE(e.find(":2: key 'start.x_m': expected a number"), std::string::npos) << e;

  e = load_error("radius",
                 "name: t\nstart: {x_m: 0, y_m: 0}\nprimitives:\n"
                 "  - {type: cylinder, center_m: [1, 1], radius_m: -1, z_min_m: 0, z_max_m: 1}\n");
  EXPECT_NE(e.find(":4: key 'primitives[0].radius_m'"), std::string::npos) << e;

  e = load_error("nan",
                 "name: t\nstart: {x_m: 0, y_m: 0}\nprimitives:\n"
                 "  - {type: box, center_m: [.nan, 1], size_m: [1, 1], z_min_m: 0, z_max_m: 1}\n");
  EXPECT_NE(e.find("finite"), std::string::npos) << e;

  e = load_error("empty", "name: t\nstart: {x_m: 0, y_m: 0}\nprimitives: []\n");
  EXPECT_NE(e.find("no primitives"), std::string::npos) << e;

  e = load_error("inside",
                 "name: t\nstart: {x_m: 0, y_m: 0}\nprimitives:\n"
                 "  - {type: box, center_m: [0, 0], size_m: [1, 1], z_min_m: 0, z_max_m: 1}\n"
                 "  - {type: box, center_m: [5, 5], size_m: [1, 1], z_min_m: 0, z_max_m: 1}\n");
  EXPECT_NE(e.find("start lies inside"), std::string::npos) << e;

  e = load_error("outside",
                 "name: t\nstart: {x_m: 50, y_m: 0}\nprimitives:\n"
                 "  - {type: box, center_m: [0, 0], size_m: [1, 1], z_min_m: 0, z_max_m: 1}\n");
  EXPECT_NE(e.find("outside the scene"), std::string::npos) << e;

  e = load_error("degenerate",
                 "name: t\nstart: {x_m: 0, y_m: 0}\nprimitives:\n"
                 "  - {type: polygon, vertices_m: [[1, 1], [2, 2], [3, 3]], z_min_m: 0, z_max_m: 1}\n");
  EXPECT_NE(e.find("zero area"), std::string::npos) << e;

  e = load_error("malformed", "name: t\nstart: {x_m: 0, y_m: 0\nprimitives: []\n");
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;

  e = load_error("heights",
                 "name: t\nstart: {x_m: 0, y_m: 0}\nprimitives:\n"
                 "  - {type: box, center_m: [3, 0], size_m: [1, 1], z_min_m: 1, z_max_m: 0.5}\n");
  EXPECT_NE(e.find("z_max_m"), std::string::npos) << e;
}

TEST(World, ChainLoopsLoadAndRoundTripThroughSaveWorld) {
  const char* text =
      "name: c\n"
      "start: {x_m: 0, y_m: 0}\n"
      "primitives:\n"
      "  - {type: chain, vertices_m: [[-2, -2], [2, -2], [2, 2], [-2, 2]], z_min_m: 0, z_max_m: 2}\n";
  World w = load_world(write_temp("chain", text));
  ASSERT_EQ(w.primitives.size(), 1u);
  EXPECT_EQ(w.primitives[0].type, PrimitiveType::kChain);
  // A loop has no inside: the start within it is 2 m from its segments.
  EXPECT_NEAR(w.primitives[0].distance_to({0, 0}), 2.0, 1e-12);
  GroundTruth gt(w, 0.1, 0.1, 0.8);
  EXPECT_FALSE(gt.leaks());
  EXPECT_GT(gt.region_area_m2(), 15.0);  // 4 x 4 m and the bordering wall cells
  EXPECT_LT(gt.region_area_m2(), 4.2 * 4.2);
  fs::path out = fs::temp_directory_path() / "hphs_world_test_chain_saved.yaml";
  save_world(w, out.string(), "test");
  World back = load_world(out.string());
  ASSERT_EQ(back.primitives.size(), 1u);
  EXPECT_EQ(back.primitives[0].type, PrimitiveType::kChain);
  EXPECT_EQ(back.primitives[0].vertices.size(), 4u);
  EXPECT_NE(load_error("chain_short", "name: c\nstart: {x_m: 0, y_m: 0}\nprimitives:\n"
                                      "  - {type: chain, vertices_m: [[0, 0], [1, 0]], z_min_m: 0, z_max_m: 2}\n")
                .find(":4: key 'primitives[0].vertices_m'"),
            std::string::npos);
  EXPECT_NE(load_error("chain_close", "name: c\nstart: {x_m: 5, y_m: 5}\nprimitives:\n"
                                      "  - {type: chain, vertices_m: [[0, 0], [0.001, 0], [1, 1]], z_min_m: 0,"
                                      " z_max_m: 2}\n")
                .find("closer than 0.01 m"),
            std::string::npos);
}

// Rows of a scene CSV (worlds/source/NAME.csv) that lie above the floor.
struct CsvScene {
  int rows = 0;
  double min_x = 1e9, min_y = 1e9, max_x = -1e9, max_y = -1e9;
};

CsvScene read_csv(const std::string& path) {
  CsvScene s;
  for (const std::vector<std::string>& f : test::read_csv_rows(path, 12)) {
    if (f[2] != "mesh" && std::stod(f[9]) <= 0.0) continue;  // wholly below the floor
    ++s.rows;
    // Box centres (the extent check below allows for their size).
    double cx = std::stod(f[3]), cy = std::stod(f[4]);
    s.min_x = std::min(s.min_x, cx);
    s.max_x = std::max(s.max_x, cx);
    s.min_y = std::min(s.min_y, cy);
    s.max_y = std::max(s.max_y, cy);
  }
  return s;
}

class PaperScene : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperScene, ConvertedWorldMatchesItsCsv) {
  const std::string name = GetParam();
  World w = load_world("worlds/" + name + ".yaml");
  CsvScene csv = read_csv("worlds/source/" + name + ".csv");
  EXPECT_EQ(w.name, name);
  EXPECT_EQ(static_cast<int>(w.primitives.size()), csv.rows);
  double min_x = 1e9, min_y = 1e9, max_x = -1e9, max_y = -1e9;
  for (const Primitive& p : w.primitives) {
    Vec2 c = p.type == PrimitiveType::kPolygon ? p.vertices[0] : p.center;
    min_x = std::min(min_x, c.x);
    max_x = std::max(max_x, c.x);
    min_y = std::min(min_y, c.y);
    max_y = std::max(max_y, c.y);
  }
  EXPECT_NEAR(min_x, csv.min_x, 1e-4);
  EXPECT_NEAR(max_x, csv.max_x, 1e-4);
  EXPECT_NEAR(min_y, csv.min_y, 1e-4);
  EXPECT_NEAR(max_y, csv.max_y, 1e-4);
  // Start at the origin, free, and the scene closed around it.
  EXPECT_DOUBLE_EQ(w.start.x, 0.0);
  EXPECT_DOUBLE_EQ(w.start.y, 0.0);
  for (const Primitive& p : w.primitives) {
    if (p.overlaps_height(0.1, 0.8)) {
      EXPECT_GT(p.distance_to({0, 0}), 0.3) << p.name;
    }
  }
  GroundTruth gt(w, 0.1, 0.1, 0.8);
  EXPECT_FALSE(gt.leaks());
}

TEST_P(PaperScene, ExplorableAreaIsNearThePapersFigure) {
  // The paper quotes 700, 650, 850 and 800 m^2; our region also counts the
  // wall cells bordering the free space.
  const std::map<std::string, double> paper = {
      {"maze", 700}, {"office", 650}, {"indoor_1", 850}, {"indoor_2", 800}};
  World w = load_world("worlds/" + GetParam() + ".yaml");
  GroundTruth gt(w, 0.1, 0.1, 0.8);
  double quoted = paper.at(GetParam());
  EXPECT_GT(gt.region_area_m2(), 0.8 * quoted);
  EXPECT_LT(gt.region_area_m2(), 1.25 * quoted);
}

INSTANTIATE_TEST_SUITE_P(Scenes, PaperScene,
                         ::testing::Values("maze", "office", "indoor_1", "indoor_2"));

}  // namespace
}  // namespace hphs
