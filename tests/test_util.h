// Fixtures shared by the unit tests: ASCII grids and tiny worlds.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "planner/common/planner.h"
#include "planner/navigation/costmap.h"
#include "sim/core/occupancy_grid.h"
#include "sim/truth/world.h"

namespace hphs::test {

// Builds a grid from rows of text, row 0 at the top (largest y):
// '#' occupied, '.' free, '?' unknown. Cell (col, row_from_bottom) is the
// global cell index, so the bottom-left character is cell (0, 0).
OccupancyGrid grid_from_ascii(const std::vector<std::string>& rows, double resolution_m = 0.1);

// An axis-aligned box primitive spanning [x0, x1] x [y0, y1] over [z0, z1].
Primitive box(double x0, double y0, double x1, double y1, double z0 = 0.0, double z1 = 2.5);

// A planner's input over the whole of g (every cell dirty), at pose and
// time t, not navigating, with no scan.
PlannerInput whole_map_input(const OccupancyGrid& g, const Costmap& cm, Pose2 pose, double t = 0.0);

// Plans on the whole of g from pose, a cycle every 0.1 s, until the planner
// decides something other than keep, at most `cycles` times; the last
// decision.
PlannerDecision decide(Planner* planner, const OccupancyGrid& g, const Costmap& cm, Pose2 pose, int cycles);

// A costmap of g with these lethal and soft radii and no cost for unknown
// cells.
Costmap costmap(const OccupancyGrid& g, double lethal_radius_m, double soft_radius_m);
// A costmap of g whose lethal and soft radii are negligible, so searches
// see exactly the ASCII picture's obstacles.
Costmap bare_costmap(const OccupancyGrid& g);

// World i of scripts/soak.sh: its kind (i % 3: hazards, maze, rooms) and
// size follow the seed as the script's do.
World soak_world(int i);

// The rows of a CSV file after its header, each split at commas and
// padded to `columns` fields (the paper scenes' worlds/source/*.csv).
std::vector<std::vector<std::string>> read_csv_rows(const std::string& path, size_t columns);

// A room (0.1 m cells, 3.6 x 3 m) and the far side of its 1 m door as a
// TurtleBot3 Burger (3.5 m range) mapped it from inside, copied from the
// generated rooms world 110 or 146: a patch whose edge breaks into pieces
// of 3 to 6 dense frontier cells (in 110, the walls behind the door cut
// it). The unknown beyond reaches the picture's edge. Row 0 is the top.
std::vector<std::string> door_patch(int world);

// A closed square room [-half, half]^2 of 0.2 m walls, start at the origin.
World square_room(double half);

// The hphs-sim binary of this build, run with `args` from the repository
// root: its exit code and what it printed on stdout and stderr.
struct CliResult {
  int code = -1;  // the exit code, or 128 + signal
  std::string out, err;
};
// With `cwd` set, the program runs in that folder.
CliResult run_cli(const std::vector<std::string>& args, const std::string& cwd = "");

// Starts hphs-sim in the background (output discarded); wait_cli() reaps
// it and returns its exit code (128 + signal when killed).
int spawn_cli(const std::vector<std::string>& args);
int wait_cli(int pid);

// Polls until `pred` holds, for at most `seconds` (no fixed sleeps that
// assume a fast machine); returns whether it held.
bool wait_until(const std::function<bool()>& pred, double seconds = 60.0);

// A whole file as bytes ("" if it cannot be read).
std::string slurp(const std::string& path);
// Writes `text` to `name` in the temporary folder; returns its path.
std::string write_temp_file(const std::string& name, const std::string& text);

}  // namespace hphs::test
