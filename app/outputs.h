// A run's files: summary.json (deterministic), timing.json (wall clock),
// trajectory.csv, coverage.csv, map.pgm + map.yaml (ROS map_server) and
// map.png. Written into DIR.partial and renamed to DIR when complete, so a
// crash or a kill never leaves a half-written run folder.
#pragma once

#include <string>

#include "app/runner.h"
#include "sim/world.h"

namespace hphs {

// Field names are part of the contract that scripts and CI read.
std::string summary_json(const RunSummary& s);
std::string timing_json(const RunTiming& t);

// Writes the ROS map_server pair: PGM (254 free, 0 occupied, 205 unknown,
// top row first) cropped to the known cells plus a margin, and its YAML.
void write_map_server(const OccupancyGrid& map, const std::string& dir, const std::string& stem);

// Writes every output of the run into `dir` atomically (see above).
// Throws std::runtime_error when the folder cannot be written.
void write_run(const RunResult& result, const World& world, const std::string& dir);

}  // namespace hphs
