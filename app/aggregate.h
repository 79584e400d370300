// Tables and checks over run folders gathered from anywhere: every
// DIR/runs/<scene>/<planner>/seed-<k>/summary.json (+ timing.json), or
// DIR/runs/<robot>/<scene>/<planner>/seed-<k>/ from a batch with robots.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace hphs {

struct RunRecord {
  std::string dir;
  std::map<std::string, std::string> fields;  // every summary and timing field, as text
  std::string robot;  // summary.json's robot ("" for runs made before robots had names)
  std::string scene, planner, status;
  long seed = 0;
  double completion = 0, distance_m = 0, sim_time_s = 0, rate = 0;
  double d99_m = -1;  // -1: the run never reached 0.99, or was made before the field existed
};

// Sorted by scene (the paper's order first), planner (hphs first), seed.
// Every summary.json must hold its fields with the right types: anything
// else is an InputError naming the file and the key.
std::vector<RunRecord> collect_runs(const std::string& dir);

// One row per run, every summary and timing field.
std::string summary_csv(const std::vector<RunRecord>& runs);

// The paper's Table 1 (distance avg/std, exploration rate, time avg/std per
// scene and method) and Table 2 (average completion), the paper's figures
// beside ours, and each method's distance relative to HPHS.
// With runs of several robots: a table per robot, scene and method first
// (distance, time, completion, contacts, statuses), then each robot's tables.
std::string table_markdown(const std::vector<RunRecord>& runs);

// Checks the runs against results/regression.yaml: per scene and planner a
// completion floor (every run) and a mean-distance ceiling, over the seeds
// the limits list (`seeds:`; all runs when absent). Returns the
// violations, each naming scene, planner, seed and figure, and how many
// runs were compared; throws InputError for a bad file.
struct RegressionCheck {
  std::vector<std::string> problems;
  size_t checked = 0;
};
RegressionCheck check_regression(const std::vector<RunRecord>& runs, const std::string& regression_yaml);

// Writes summary.csv and table.md into dir (atomically); returns the
// table's path. Throws InputError (bad runs) or OutputError (writes).
std::string aggregate(const std::string& dir);

}  // namespace hphs
