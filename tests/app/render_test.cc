#include "app/render/map_render.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "sim/core/yaml_reader.h"
#include "test_util.h"

namespace hphs {
namespace {

// A 4 x 2 m scene: the left half of the map free, a wall column at
// x = 1.5 m, the right half unknown; a trajectory from (0.8, 0.5) to
// (1.3, 1.5).
struct Scene {
  Scene() {
    world.name = "tiny";
    world.primitives = {test::box(1.5, 0.0, 1.6, 2.0)};
    std::vector<std::string> rows(20, std::string(40, '?'));
    for (auto& r : rows) {
      for (int x = 0; x < 15; ++x) r[x] = '.';
      r[15] = '#';
    }
    map = test::grid_from_ascii(rows);
    for (int i = 0; i <= 10; ++i) trajectory.push_back({i * 1.0, 0.8 + 0.05 * i, 0.5 + 0.1 * i, 0.0});
  }
  World world;
  OccupancyGrid map;
  std::vector<TrajectoryRow> trajectory;
};

int brightness(Rgb c) { return (c.r + c.g + c.b) / 3; }

TEST(Render, MapCellsAndTrajectoryEndsHaveThePapersColours) {
  unsetenv("DISPLAY");  // off-screen: no display is needed
  Scene s;
  FrameContent f;
  f.world = &s.world;
  f.map = &s.map;
  f.trajectory = &s.trajectory;
  f.title = "tiny";
  RenderOptions o;
  o.pixels_per_m = 40.0;
  Image img = render_frame(f, o);
  // The view is the world's bounds plus 1 m; 28 px of title above.
  auto px = [&](double x, double y) {
    const double min_x = 1.5 - 1.0, max_y = 2.0 + 1.0;
    return img.at(static_cast<int>((x - min_x) * o.pixels_per_m), 28 + static_cast<int>((max_y - y) * o.pixels_per_m));
  };
  EXPECT_GT(brightness(px(1.2, 0.1)), 245);  // free: white
  Rgb wall = px(1.55, 1.0);
  EXPECT_LT(brightness(wall), 60);  // occupied: black
  Rgb unknown = px(2.3, 1.0);
  EXPECT_NEAR(unknown.r, 190, 6);  // unknown: grey
  EXPECT_NEAR(unknown.g, 190, 6);
  Rgb start = px(0.8, 0.5);
  EXPECT_GT(start.r, 180);  // red start dot
  EXPECT_LT(start.g, 80);
  EXPECT_LT(start.b, 80);
  Rgb end = px(1.3, 1.5);
  EXPECT_GT(end.r, 80);  // purple end dot: red and blue, little green
  EXPECT_GT(end.b, 150);
  EXPECT_LT(end.g, 60);
}

TEST(Render, SubregionsAndFrontiersAreDrawn) {
  Scene s;
  PlannerDebug d;
  d.frontiers = {{1.3, 1.0}};
  d.regions = {{0.0, 0.0, 0.75, 2.0}, {0.75, 0.0, 1.5, 2.0}};
  d.region_states = {RegionState::kRemaining, RegionState::kVisiting};
  FrameContent f;
  f.world = &s.world;
  f.map = &s.map;
  f.debug = &d;
  RenderOptions o;
  o.pixels_per_m = 40.0;
  Image img = render_frame(f, o);
  auto px = [&](double x, double y) {
    return img.at(static_cast<int>((x - 0.5) * 40.0), 28 + static_cast<int>((3.0 - y) * 40.0));
  };
  Rgb frontier = px(1.3, 1.0);
  EXPECT_GT(frontier.r, 200);  // yellow
  EXPECT_GT(frontier.g, 150);
  EXPECT_LT(frontier.b, 80);
  Rgb remaining = px(0.6, 0.3);
  EXPECT_GT(remaining.g, remaining.r);  // tinted green
  EXPECT_GT(remaining.g, remaining.b);
  Rgb current = px(1.0, 0.3);
  EXPECT_GT(current.b, current.r + 20);  // tinted dark blue
}

}  // namespace
}  // namespace hphs

#include <cstdio>
#include <filesystem>
#include <opencv2/videoio.hpp>

#include "app/video.h"

namespace hphs {
namespace {

TEST(Video, WritesAPlayableMp4WithOneFrameEveryFewCycles) {
  World world = load_world("worlds/maze.yaml");
  std::string path = ::testing::TempDir() + "hphs_video_test.mp4";
  std::remove(path.c_str());
  RunConfig config;
  config.sim.max_time_s = 4.0;  // planner cycles at t = 0, 0.1, ..., 4.0: 41
  {
    VideoRecorder video(path, world, "maze", /*every_cycles=*/5);
    run_exploration(world, config, "frontier", 1, {}, {}, [&](const CycleView& v) { video.on_cycle(v); });
    EXPECT_EQ(video.frames(), 9);  // cycles 0, 5, ..., 40
    EXPECT_FALSE(std::filesystem::exists(path));  // encoded under a temporary name until finish()
    video.finish();
  }
  cv::VideoCapture cap(path, cv::CAP_FFMPEG);
  ASSERT_TRUE(cap.isOpened());
  int frames = 0, width = 0;
  cv::Mat frame;
  while (cap.read(frame)) {
    ++frames;
    width = frame.cols;
  }
  EXPECT_EQ(frames, 9);
  EXPECT_GT(width, 300);
}

TEST(Video, BadPathIsAnInputError) {
  World world = test::square_room(3.0);
  EXPECT_THROW(VideoRecorder("/nonexistent-dir/x.mp4", world, "room"), InputError);
}

}  // namespace
}  // namespace hphs
