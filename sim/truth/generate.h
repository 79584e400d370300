// Generated worlds: endless valid scenes for users and for the soak test.
//   maze:  a perfect maze of corridors (depth-first backtracker), every
//          cell reachable, walls 0.15 m x 2.5 m
//   rooms: a grid of rooms joined by doors (a spanning tree of doors plus
//          a few extra), with furniture of several heights (low boxes,
//          tables, pillars) so the 2.5-D LiDAR has something to tell apart
//   hazards: a hall with solid blocks, pillars, thin walls with shadow
//          pockets behind them and low obstacles (0.1-0.3 m); a corridor
//          0.2-0.4 m wider than the robot to one room and a slit narrower
//          than the robot into another (at least 12 x 8 m); the robot is
//          robot_radius_m's (the paper's by default)
// The same options give the same world, on every platform.
#pragma once

#include <cstdint>
#include <string>

#include "sim/truth/world.h"

namespace hphs {

struct GenerateOptions {
  std::string kind = "maze";  // maze | rooms | hazards
  uint64_t seed = 1;
  double width_m = 30.0;
  double height_m = 20.0;
  double cell_m = 3.0;        // maze corridor pitch / room size (rooms use 2 x this)
  double wall_m = 0.15;
  double wall_height_m = 2.5;
  double door_m = 1.2;        // rooms: door width
  // hazards: the robot the corridor and the slit are sized for (its body
  // radius). The paper's, 0.3 m, unless a preset says otherwise.
  double robot_radius_m = 0.3;
};

// Throws InputError for an unknown kind or a size too small for one cell.
World generate_world(const GenerateOptions& options);

// Writes a world in the worlds/*.yaml format (loadable by load_world).
// Written atomically (sim/core/file_io.h); throws OutputError when it cannot be.
void save_world(const World& world, const std::string& path, const std::string& header_comment = "");

}  // namespace hphs
