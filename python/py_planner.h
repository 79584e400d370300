// Planners written in Python, in the planner registry (planner/common/registry.h)
// beside the C++ ones, and the numpy views of the map they and Simulation
// hand out.
//
// A Python planner is a class:
//   class MyPlanner:
//       options = {"min_cells": 8}              # optional: its config section's keys, with defaults
//       def __init__(self, options, context):   # options: dict; context: robot and sensor figures
//       def plan(self, obs):                    # -> (x, y) | {"goal": (x, y), "look": bool} | None | "done"
//       def debug(self):                        # optional -> {"frontiers": [(x, y), ...], "target": (x, y)}
// registered with hphs_sim.register_planner(name, MyPlanner), or named on
// the command line as --planner py:module:Class (app/python_planners.h).
// A plan() that raises ends the run with status "failed": Simulation
// re-raises the exception; the command line prints its traceback.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "planner/navigation/costmap.h"
#include "planner/common/planner.h"
#include "sim/core/occupancy_grid.h"

namespace hphs {

// An int8 copy of the occupancy map's classes (-1 unknown, 0 free, 100
// occupied, as ROS's nav_msgs/OccupancyGrid), rows of increasing y, row 0 at
// the window's origin. Kept up to date from the mapper's changes; a new
// buffer whenever the window grows, so a view handed out earlier stays
// valid (it then shows the map as it was at the growth).
class MapMirror {
 public:
  // `changes`: the cells the last insert changed, or null (rebuild);
  // `scans`: how many scans the map holds (to tell whether only one was
  // inserted since the last update).
  void update(const OccupancyGrid& map, const std::vector<CellChange>* changes, size_t scans);
  // A read-only (height, width) int8 view of the buffer.
  pybind11::array view() const;
  int generation() const { return generation_; }

 private:
  void rebuild(const OccupancyGrid& map);
  pybind11::array_t<int8_t> buffer_;
  int generation_ = -1;
  size_t scans_ = 0;
  int width_ = 0, height_ = 0;
};

// The costmap as float32 (height, width) over the map's window: the extra
// step-cost factor of each cell, +inf where lethal. A copy.
pybind11::array_t<float> costmap_copy(const Costmap& costmap, const OccupancyGrid& map);

// What plan(obs) receives. The arrays are the planner's own (copies, or the
// mirror's view); costmap is computed when asked, during plan() only.
struct Observation {
  pybind11::object map, origin, resolution, pose, scan, scan_2d, events;
  double time_s = 0;
  bool navigating = false;
  const Costmap* costmap = nullptr;  // null outside plan()
  const OccupancyGrid* grid = nullptr;
};

class PyPlanner : public Planner {
 public:
  PyPlanner(pybind11::object instance, std::string name);
  ~PyPlanner() override;
  PlannerDecision plan(const PlannerInput& input) override;
  PlannerDebug debug() const override;
  // Raises the exception plan() raised, if it did (once).
  void rethrow();
  // Set by the command line's bridge: print a failing plan()'s traceback
  // to stderr (Simulation re-raises it instead).
  static bool print_tracebacks;

 private:
  pybind11::object instance_;
  std::string name_;
  MapMirror mirror_;
  size_t cycles_ = 0;
  bool failed_ = false;
  std::optional<pybind11::error_already_set> error_;
};

// Adds the class `cls` to the registry as planner `name` (InputError if the
// name is taken by another planner; registering the same class under the
// same name again does nothing). `origin` names where it came from.
void register_python_planner(const std::string& name, pybind11::object cls, const std::string& summary,
                             const std::string& origin);

}  // namespace hphs
