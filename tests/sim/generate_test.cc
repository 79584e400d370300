#include "sim/truth/generate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "app/runner.h"
#include "sim/truth/ground_truth.h"
#include "sim/core/yaml_reader.h"

namespace hphs {
namespace {

TEST(Generate, MazesAreClosedReproducibleAndSeedDependent) {
  GenerateOptions o;
  o.width_m = 15;
  o.height_m = 12;
  World a = generate_world(o), b = generate_world(o);
  ASSERT_EQ(a.primitives.size(), b.primitives.size());
  for (size_t i = 0; i < a.primitives.size(); ++i) {
    EXPECT_EQ(a.primitives[i].center.x, b.primitives[i].center.x);
    EXPECT_EQ(a.primitives[i].size.x, b.primitives[i].size.x);
  }
  GroundTruth gt(a, 0.1, 0.1, 0.8);
  EXPECT_FALSE(gt.leaks());
  // A perfect maze connects every cell: the region is nearly the whole area.
  EXPECT_GT(gt.region_area_m2(), 0.8 * 15 * 12);
  o.seed = 2;
  World c = generate_world(o);
  bool differs = c.primitives.size() != a.primitives.size();
  for (size_t i = 0; !differs && i < a.primitives.size(); ++i) differs = c.primitives[i].center.x != a.primitives[i].center.x;
  EXPECT_TRUE(differs);
}

TEST(Generate, RoomsAreConnectedAndSavedWorldsLoad) {
  GenerateOptions o;
  o.kind = "rooms";
  o.width_m = 24;
  o.height_m = 18;
  World w = generate_world(o);
  GroundTruth gt(w, 0.1, 0.1, 0.8);
  EXPECT_FALSE(gt.leaks());
  EXPECT_GT(gt.region_area_m2(), 0.75 * 24 * 18);  // every room reachable through doors
  std::string path = (std::filesystem::temp_directory_path() / "hphs_generated_rooms.yaml").string();
  save_world(w, path, "test");
  World back = load_world(path);
  EXPECT_EQ(back.primitives.size(), w.primitives.size());
  EXPECT_EQ(back.name, w.name);
}

TEST(Generate, BadOptionsAreInputErrors) {
  GenerateOptions o;
  o.kind = "cave";
  EXPECT_THROW(generate_world(o), InputError);
  o.kind = "maze";
  o.width_m = 1.0;
  EXPECT_THROW(generate_world(o), InputError);
}

TEST(Generate, HphsExploresAGeneratedRoomsWorld) {
  GenerateOptions o;
  o.kind = "rooms";
  o.seed = 4;
  o.width_m = 18;
  o.height_m = 12;
  RunConfig c;
  c.sim.max_time_s = 600;
  RunResult r = run_exploration(generate_world(o), c, "hphs", 1);
  EXPECT_EQ(r.summary.status, RunStatus::kComplete);
  EXPECT_GE(r.summary.completion, 0.95);
}

TEST(Generate, HazardsHoldEveryCaseAndAreClosedAndReproducible) {
  GenerateOptions o;
  o.kind = "hazards";
  o.width_m = 24;
  o.height_m = 14;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    o.seed = seed;
    World w = generate_world(o), again = generate_world(o);
    ASSERT_EQ(w.primitives.size(), again.primitives.size());
    int low = 0, pillars = 0, blocks = 0, thin = 0;
    for (size_t i = 0; i < w.primitives.size(); ++i) {
      const Primitive& p = w.primitives[i];
      EXPECT_EQ(p.center.x, again.primitives[i].center.x);
      if (p.name.rfind("low_", 0) == 0) {
        ++low;
        EXPECT_GE(p.z_max, 0.1);
        EXPECT_LE(p.z_max, 0.3);
      }
      pillars += p.type == PrimitiveType::kCylinder;
      blocks += p.name.rfind("block_", 0) == 0;
      if (p.name.rfind("thin_", 0) == 0) {
        ++thin;
        EXPECT_LE(p.size.y, 0.1);
      }
    }
    EXPECT_GE(low, 2) << seed;
    EXPECT_GE(pillars, 2) << seed;
    EXPECT_GE(blocks, 1) << seed;
    EXPECT_GE(thin, 1) << seed;
    // Closed; the slit room is free space the 0.6 m robot never enters.
    GroundTruthOptions g;
    g.robot_radius_m = 0.35;
    GroundTruth gt(w, g);
    EXPECT_FALSE(gt.leaks()) << seed;
    EXPECT_LT(gt.region_area_m2(), gt.free_area_m2()) << seed;
    EXPECT_GT(gt.region_area_m2(), 0.4 * 24 * 14) << seed;
    const double xp = std::round(0.6 * 24 * 10.0) / 10.0;
    EXPECT_FALSE(gt.reachable({static_cast<int>(std::floor((xp + 3.0) / 0.1)), static_cast<int>(std::floor(11.0 / 0.1))}));
  }
  o.width_m = 10;
  EXPECT_THROW(generate_world(o), InputError);
}

// A hazards world is made for one robot: its corridor is 0.2 to 0.4 m
// wider than the body and its slit narrower, so the corridor's room is
// reachable and the slit's room is not, for a TurtleBot3 Burger as for a
// Jackal. The paper robot's worlds are those of the default options.
TEST(Generate, AHazardsWorldIsSizedForTheRobotItIsFor) {
  GenerateOptions o;
  o.kind = "hazards";
  o.width_m = 24;
  o.height_m = 14;
  auto named = [](const World& w, const std::string& name) {
    for (const Primitive& p : w.primitives) {
      if (p.name == name) return p;
    }
    ADD_FAILURE() << "no primitive " << name;
    return Primitive{};
  };
  for (double r : {0.105, 0.22, 0.3, 0.333}) {
    for (uint64_t seed = 1; seed <= 4; ++seed) {
      o.seed = seed;
      o.robot_radius_m = r;
      const World w = generate_world(o);
      const Primitive a = named(w, "corridor_8"), b = named(w, "corridor_9");
      const double corridor = std::abs(b.center.y - a.center.y) - o.wall_m;
      EXPECT_GE(corridor, 2 * r + 0.2 - 1e-9) << r << " " << seed;
      EXPECT_LE(corridor, 2 * r + 0.4 + 1e-9) << r << " " << seed;
      const Primitive below = named(w, "partition_5"), above = named(w, "partition_6");
      const double slit = (above.center.y - 0.5 * above.size.x) - (below.center.y + 0.5 * below.size.x);
      EXPECT_GT(slit, 0.0) << r << " " << seed;
      EXPECT_LT(slit, 2 * r) << r << " " << seed;
      GroundTruthOptions g;
      g.robot_radius_m = r;
      GroundTruth gt(w, g);
      const double xp = std::round(0.6 * 24 * 10.0) / 10.0;
      auto cell = [](double x, double y) {
        return CellIndex{static_cast<int>(std::floor(x / 0.1)), static_cast<int>(std::floor(y / 0.1))};
      };
      EXPECT_TRUE(gt.reachable(cell(xp + 4.5, 1.0))) << r << " " << seed;   // the corridor's room
      EXPECT_FALSE(gt.reachable(cell(xp + 3.0, 11.0))) << r << " " << seed;  // the slit's room
    }
  }
  o.robot_radius_m = 0.3;
  o.seed = 2;
  const World paper = generate_world(o);
  o.robot_radius_m = GenerateOptions{}.robot_radius_m;
  EXPECT_EQ(named(paper, "corridor_8").center.y, named(generate_world(o), "corridor_8").center.y);
  o.robot_radius_m = 0.0;
  EXPECT_THROW(generate_world(o), InputError);
}

}  // namespace
}  // namespace hphs
