#include "app/session.h"

#include <gtest/gtest.h>

#include "app/outputs.h"
#include "app/runner.h"
#include "planner/common/registry.h"
#include "sim/truth/import/scene.h"
#include "test_util.h"

namespace hphs {
namespace {

RunConfig short_run(double max_time_s) {
  RunConfig config;
  config.sim.max_time_s = max_time_s;
  return config;
}

// Stepping a session by LiDAR periods, or by single ticks, is the run
// run_exploration makes: the same summary and files, byte for byte.
TEST(Session, SteppedByPeriodsIsTheSameRunAsTheLoop) {
  World world = load_scene("tests/data/two_rooms.yaml");
  RunConfig config = short_run(40);
  RunResult loop = run_exploration(world, config, "frontier", 3);
  Session s(world, config, "frontier", 3);
  int cycles = 0;
  while (!s.finished()) {
    s.run_scan_cycle();
    ++cycles;
    // Looking at the result mid-run changes nothing.
    if (cycles % 37 == 0) {
      EXPECT_EQ(s.result().summary.status, RunStatus::kRunning);
    }
  }
  RunResult stepped = s.finish();
  EXPECT_EQ(summary_json(loop.summary), summary_json(stepped.summary));
  EXPECT_EQ(loop.trajectory.size(), stepped.trajectory.size());
  EXPECT_EQ(loop.coverage.size(), stepped.coverage.size());
  EXPECT_EQ(loop.map.data_vector(), stepped.map.data_vector());
  EXPECT_GT(cycles, 10);
}

// Without a planner the caller drives: a LiDAR period is scan_ticks ticks,
// the command moves the robot, and the run ends at its time limit.
TEST(Session, ACallerDrivesWithoutAPlanner) {
  World world = test::square_room(3.0);
  Session s(world, short_run(3), "", 1);
  ASSERT_EQ(s.planner(), nullptr);
  s.sense();
  const Pose2 p0 = s.pose();
  const int64_t t0 = s.tick();
  s.run_scan_cycle(DriveCommand{0.5, 0.0});
  EXPECT_EQ(s.tick() - t0, s.scan_ticks());
  EXPECT_GT(s.pose().x, p0.x);
  EXPECT_EQ(s.trajectory().size(), 2u);
  while (!s.finished()) s.run_scan_cycle(DriveCommand{0.0, 0.5});
  EXPECT_EQ(s.status(), RunStatus::kTimeout);
  RunResult r = s.finish();
  EXPECT_EQ(r.summary.status, RunStatus::kTimeout);
  EXPECT_EQ(r.summary.planner_cycles, 0);
  EXPECT_DOUBLE_EQ(r.summary.sim_time_s, 3.0);
  EXPECT_GT(r.summary.completion, 0.3);
}

// A TurtleBot2-like robot (a 2-D LiDAR at 0.3 m) drives into a 0.1 m box
// its LiDAR passes over. With a bumper the contact marks the box's cell
// occupied in the robot's map, and the beams over it do not clear it;
// without one the map says free where the robot is pinned.
TEST(Session, ABumperMarksWhatTheLidarPassesOver) {
  World world = test::square_room(4.0);
  world.primitives.push_back(test::box(1.0, -0.6, 1.4, 0.6, 0.0, 0.1));
  for (bool bumper : {false, true}) {
    RunConfig config = short_run(8);
    config.robot.radius_m = 0.176;
    config.robot.ground_clearance_m = 0.015;
    config.robot.height_m = 0.42;
    config.robot.bumper = bumper;
    config.robot.stall_window_s = 0.0;  // the bumper alone
    config.lidar.channels = 1;
    config.lidar.min_elevation_deg = config.lidar.max_elevation_deg = 0.0;
    config.lidar.mount_height_m = 0.3;
    Session s(world, config, "", 1);
    while (!s.finished()) s.run_scan_cycle(DriveCommand{0.3, 0.0});
    EXPECT_LT(s.pose().x, 1.0 - 0.15) << bumper;  // pinned against the box
    const CellState at_box = s.map().state(s.map().cell_of({1.05, world.start.y}));
    if (bumper) {
      EXPECT_EQ(at_box, CellState::kOccupied);
    } else {
      EXPECT_EQ(at_box, CellState::kFree);
    }
    const RunResult r = s.finish();
    EXPECT_GT(r.summary.collisions_unmapped, 0) << bumper;
  }
}

// The same robot without a bumper: driven into the box, its wheels stall,
// and the arc ahead of its body is marked in its map (the beams over it
// do not clear it). Driven across the open room, or turned on the spot
// against the box, nothing is marked.
TEST(Session, AStallMarksWhatTheLidarPassesOver) {
  World world = test::square_room(4.0);
  world.primitives.push_back(test::box(1.0, -0.6, 1.4, 0.6, 0.0, 0.1));
  auto run = [&](const World& w, DriveCommand cmd, double stall_window_s) {
    RunConfig config = short_run(8);
    config.robot.radius_m = 0.176;
    config.robot.ground_clearance_m = 0.015;
    config.robot.height_m = 0.42;
    config.robot.stall_window_s = stall_window_s;
    config.lidar.channels = 1;
    config.lidar.min_elevation_deg = config.lidar.max_elevation_deg = 0.0;
    config.lidar.mount_height_m = 0.3;
    Session s(w, config, "", 1);
    while (!s.finished()) s.run_scan_cycle(cmd);
    struct Outcome {
      OccupancyGrid map;
      int stalls;
      // The box's face at lateral offset y from the heading.
      CellState at_box(double y) const { return map.state(map.cell_of({1.05, y})); }
    };
    OccupancyGrid map = s.map();
    return Outcome{std::move(map), s.finish().summary.stalls};
  };
  const auto pushed = run(world, DriveCommand{0.3, 0.0}, 1.0);
  EXPECT_EQ(pushed.at_box(world.start.y), CellState::kOccupied);
  // Not one point: where across the front the box pushes back is unknown,
  // and the robot touched a box again beside a single mark. The arc is
  // marked: 0.1 m either side of the heading too, not 0.3 m.
  for (double y : {-0.1, 0.1}) EXPECT_EQ(pushed.at_box(y), CellState::kOccupied) << y;
  for (double y : {-0.3, 0.3}) EXPECT_NE(pushed.at_box(y), CellState::kOccupied) << y;
  EXPECT_GE(pushed.stalls, 1);
  const auto off = run(world, DriveCommand{0.3, 0.0}, 0.0);
  EXPECT_EQ(off.at_box(world.start.y), CellState::kFree);
  EXPECT_EQ(off.stalls, 0);
  World open_room = test::square_room(4.0);
  open_room.start = {-3.0, 0.0, 0.0};  // 6 m of free floor ahead: 8 s at 0.3 m/s stops short of the wall
  EXPECT_EQ(run(open_room, DriveCommand{0.3, 0.0}, 1.0).stalls, 0);
  EXPECT_EQ(run(world, DriveCommand{0.0, 0.8}, 1.0).stalls, 0);
}

// A goal handed to navigation is driven to and reported reached.
TEST(Session, NavigationReportsAGoalSet) {
  World world = test::square_room(3.0);
  Session s(world, short_run(60), "", 1);
  for (int i = 0; i < 5; ++i) s.run_scan_cycle(DriveCommand{0.0, 0.0});
  s.set_goal({1.5, 0.0});
  bool reached = false;
  while (!s.finished() && !reached) {
    s.run_scan_cycle();
    for (const NavEvent& e : s.last_events()) reached |= e.kind == NavEvent::Kind::kReached;
  }
  EXPECT_TRUE(reached);
  EXPECT_NEAR(s.pose().x, 1.5, 0.5);
}

// A planner that fails ends the run "failed", at once.
class Failing : public Planner {
 public:
  PlannerDecision plan(const PlannerInput& in) override {
    return in.time_s >= 1.0 ? PlannerDecision::fail() : PlannerDecision::keep();
  }
};

struct NoOptions {};

TEST(Session, AFailingPlannerEndsTheRunFailed) {
  if (planner_registry().find("test_failing") == nullptr) {
    PlannerDef<NoOptions> def;
    def.name = "test_failing";
    def.summary = "fails after a second";
    def.read = [](MapReader& r, NoOptions*) { r.finish(); };
    def.make = [](const NoOptions&, const PlannerContext&) -> std::unique_ptr<Planner> {
      return std::make_unique<Failing>();
    };
    planner_registry().add(planner_entry(std::move(def)));
  }
  RunResult r = run_exploration(test::square_room(3.0), short_run(30), "test_failing", 1);
  EXPECT_EQ(r.summary.status, RunStatus::kFailed);
  EXPECT_NEAR(r.summary.sim_time_s, 1.0, 1e-9);
}

}  // namespace
}  // namespace hphs
