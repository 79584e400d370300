// The paper-style pictures of a run (Fig. 1, 4, 5): the occupancy map (free
// white, occupied black, unknown grey), the scene's true obstacles as a faint
// outline, the trajectory from red (start) to purple (end), the frontiers
// (yellow), the target (purple), the subregions (remaining green, the one
// being visited dark blue), a scale bar, a legend and a title line. The same
// function draws the final map.png and every video frame.
#pragma once

#include <string>
#include <vector>

#include "app/render/canvas.h"
#include "app/runner.h"
#include "planner/common/planner.h"
#include "sim/core/occupancy_grid.h"
#include "sim/truth/world.h"

namespace hphs {

struct FrameContent {
  const World* world = nullptr;
  const OccupancyGrid* map = nullptr;
  const std::vector<TrajectoryRow>* trajectory = nullptr;
  const PlannerDebug* debug = nullptr;
  // Free cells no pose can map, drawn in their own shade while unknown.
  const std::vector<CellIndex>* never_observable = nullptr;
  std::string title;
  // Video frames: the robot and its LiDAR slice (world points).
  bool has_robot = false;
  Pose2 robot;
  double robot_radius_m = 0.3;
  std::vector<Vec2> lidar_points;
};

// Caps of a rendered map (output pixels, before supersampling): about
// 4 megapixels and 4096 pixels on a side, whatever the scene's size.
constexpr double kMaxImagePixels = 4.0e6;
constexpr double kMaxImageSide = 4096.0;

struct RenderOptions {
  double pixels_per_m = 20.0;
  int supersample = 2;
};

Image render_frame(const FrameContent& content, const RenderOptions& options = {});

// Writes an image as PNG, atomically (sim/core/file_io.h). Throws OutputError.
void write_png(const Image& image, const std::string& path);

// The frame of one planner cycle (videos, --debug-dir): the map so far, the
// trajectory, the planner's overlay, the robot and its LiDAR slice. The
// pointers in `view` must outlive the frame.
FrameContent cycle_frame(const World& world, const CycleView& view, const std::string& title);

// The final map of a run as PNG (title: scene, planner, seed, distance,
// time, completion). Throws std::runtime_error if it cannot be written.
void render_map_png(const RunResult& result, const World& world, const std::string& path,
                    const RenderOptions& options = {});

// The title line for a run's summary.
std::string run_title(const RunSummary& s);

}  // namespace hphs
