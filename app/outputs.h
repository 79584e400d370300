// A run's files: summary.json (deterministic), timing.json (wall clock),
// trajectory.csv, coverage.csv, map.pgm + map.yaml (ROS map_server) and
// map.png. Written into DIR.partial and renamed to DIR when complete, so a
// crash or a kill never leaves a half-written run folder (app/output_dir.h).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "app/runner.h"
#include "sim/truth/world.h"

namespace hphs {

// Field names are part of the contract that scripts and CI read.
std::string summary_json(const RunSummary& s);
// summary.json's fields, in its order, as one JSON object: the one list of
// names every reader of a summary shares (the Python module's metrics
// among them). `rounded` false keeps every figure at full precision.
nlohmann::ordered_json summary_fields(const RunSummary& s, bool rounded = true);
std::string timing_json(const RunTiming& t);

// Writes the ROS map_server pair: PGM (254 free, 0 occupied, 205 unknown,
// top row first) cropped to the known cells plus a margin, and its YAML.
void write_map_server(const OccupancyGrid& map, const std::string& dir, const std::string& stem);

// Writes every output file of the run into the existing folder `dir`,
// each through write_file_atomic(); throws OutputError naming the file.
// Without `render`, map.png is left out (sweeps where nobody looks at maps).
void write_run_files(const RunResult& result, const World& world, const std::string& dir, bool render = true);

// The same into a new output folder (app/output_dir.h: DIR must not exist,
// or be an earlier run's folder and `overwrite` set). Throws InputError for
// the path, OutputError for a failing write; nothing is left half-written.
void write_run(const RunResult& result, const World& world, const std::string& dir, bool overwrite = false);

}  // namespace hphs
