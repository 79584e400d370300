// Batches: every planner on every scene over many seeds, each run in its
// own process (hphs-sim run), a bounded number at a time. A run's folder is
// DIR/runs/<scene>/<planner>/seed-<k>/, or with a robots: axis
// DIR/runs/<robot>/<scene>/<planner>/seed-<k>/, written atomically by the run
// itself, so an interrupted batch leaves only complete runs and --resume
// does what is missing. Results do not depend on --jobs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hphs {

struct BatchPlanner {
  std::string name;                  // --planner (a Python planner's py:SPEC)
  std::string label;                 // the method's name in runs/ and the tables (default: name)
  std::vector<std::string> configs;  // --config files, absolute
};

struct BatchRobot {
  std::string name;  // the preset's name (its file's stem): runs/<name>/
  std::string file;  // --robot, absolute
};

struct BatchConfig {
  std::string name;
  std::vector<BatchRobot> robots;   // empty: the default robot, no robot level in runs/
  std::vector<std::string> worlds;  // absolute paths
  std::vector<std::string> scenes;  // their world names, same order
  std::vector<BatchPlanner> planners;
  std::vector<std::string> plugins;  // planner plugins (--plugin), absolute; given to every run
  std::vector<uint64_t> seeds;
  double max_time_s = -1;  // -1: the run's default
  bool render = true;      // false: the runs leave map.png out (--no-render)
};

// Loads a batch file. Paths inside are relative to the file's folder. The
// plugins it lists (`plugins:`) are loaded (app/plugins.h), so that their
// planners can be named. Throws InputError naming file, line and key.
BatchConfig load_batch(const std::string& path);

struct BatchJob {
  std::string robot;  // empty without a robots: axis
  std::string scene, planner;
  uint64_t seed = 0;
  std::vector<std::string> argv;  // the full command line of the run
  std::string out_dir;
};

// Every run of the batch, in a fixed order ([robot,] scene, planner, seed), with
// its self-contained command line for `exe` writing under `out_root`.
// With `overwrite`, each run replaces its earlier folder (--overwrite).
std::vector<BatchJob> batch_jobs(const BatchConfig& config, const std::string& exe,
                                 const std::string& out_root, bool overwrite = false);

// One command line per job, shell-quoted, for GNU parallel or a Slurm array.
std::string emit_jobs(const std::vector<BatchJob>& jobs);

struct BatchOptions {
  int jobs = 0;        // 0: the machine's cores
  bool resume = false; // skip runs whose summary.json exists
  bool progress_bar = false;
};

struct BatchOutcome {
  int finished = 0;  // ended complete, timeout or stuck, with their files
  int skipped = 0;   // already there (--resume)
  int held = 0;      // locked by another live process (never run twice at once)
  int failed = 0;    // a run that exited with an error
  int signal = 0;    // SIGINT / SIGTERM that stopped the batch, or 0
};

// Runs the jobs as child processes, which die with the batch
// (PR_SET_PDEATHSIG). On SIGINT / SIGTERM it stops the running ones (each
// removes its partial folder) and returns with `signal` set. A run whose
// folder another process holds locked is skipped, never started twice.
BatchOutcome run_batch(const std::vector<BatchJob>& jobs, const BatchOptions& options);

}  // namespace hphs
