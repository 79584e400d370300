#include "app/batch.h"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "app/aggregate.h"
#include "sim/core/yaml_reader.h"
#include "test_util.h"

extern char** environ;

namespace hphs {
namespace {

namespace fs = std::filesystem;

std::string batch_file(const std::string& name, const std::string& seeds, double max_time) {
  std::string root = fs::current_path().string();
  return test::write_temp_file(name, "name: " + name + "\nscenes: [" + root + "/worlds/maze.yaml, " + root +
                              "/worlds/office.yaml]\nplanners:\n  - {name: hphs, configs: [" + root +
                              "/configs/hphs.yaml]}\n  - {name: frontier}\nseeds: " + seeds +
                              "\nmax_time_s: " + std::to_string(max_time) + "\n");
}

TEST(Batch, JobsComeInAFixedOrderWithSelfContainedCommandLines) {
  BatchConfig c = load_batch(batch_file("order.yaml", "{first: 3, count: 2}", 10));
  EXPECT_EQ(c.scenes, (std::vector<std::string>{"maze", "office"}));
  EXPECT_EQ(c.seeds, (std::vector<uint64_t>{3, 4}));
  std::vector<BatchJob> jobs = batch_jobs(c, "/bin/hphs-sim", "/tmp/out");
  ASSERT_EQ(jobs.size(), 8u);
  EXPECT_EQ(jobs[0].scene, "maze");
  EXPECT_EQ(jobs[0].planner, "hphs");
  EXPECT_EQ(jobs[1].seed, 4u);
  EXPECT_EQ(jobs[2].planner, "frontier");
  EXPECT_EQ(jobs[7].out_dir, "/tmp/out/runs/office/frontier/seed-4");
  std::string lines = emit_jobs(jobs);
  EXPECT_EQ(std::count(lines.begin(), lines.end(), '\n'), 8);
  EXPECT_NE(lines.find("/bin/hphs-sim run --world "), std::string::npos);
  EXPECT_NE(lines.find("--seed 4 --quiet --out /tmp/out/runs/office/frontier/seed-4 --max-time 10"),
            std::string::npos);
}

TEST(Batch, RenderFalseLeavesTheMapsOut) {
  std::string root = fs::current_path().string();
  BatchConfig c = load_batch(test::write_temp_file("norender.yaml", "name: n\nscenes: [" + root +
                                                              "/worlds/maze.yaml]\nplanners: [{name: frontier}]\n"
                                                              "seeds: [1]\nmax_time_s: 3\nrender: false\n"));
  EXPECT_FALSE(c.render);
  std::vector<BatchJob> jobs = batch_jobs(c, HPHS_SIM_BINARY, (fs::temp_directory_path() / "hphs_norender").string());
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_NE(emit_jobs(jobs).find("--no-render"), std::string::npos);
  fs::path out = fs::temp_directory_path() / "hphs_norender_run";
  fs::remove_all(out);
  test::CliResult r = test::run_cli(
      {"run", "--world", root + "/worlds/maze.yaml", "--max-time", "3", "--quiet", "--no-render", "--out", out.string()});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(fs::exists(out / "map.pgm"));
  EXPECT_FALSE(fs::exists(out / "map.png"));
}

TEST(Batch, BadFilesNameTheKey) {
  std::string e;
  try {
    load_batch(test::write_temp_file("bad.yaml", "name: x\nscenes: [nowhere.yaml]\nplanners: [{name: hphs}]\nseeds: [1]\n"));
  } catch (const InputError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("no such world file"), std::string::npos) << e;
  try {
    e.clear();
    load_batch(test::write_temp_file("bad2.yaml", std::string("name: x\nscenes: [") + fs::current_path().string() +
                                           "/worlds/maze.yaml]\nplanners: [{name: hphs, colour: red}]\nseeds: [1]\n"));
  } catch (const InputError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("unknown key 'planners[0].colour'"), std::string::npos) << e;
}

// The deterministic columns of summary.csv (the summary fields, not timing).
std::string deterministic_csv(const std::string& dir) {
  std::vector<RunRecord> runs = collect_runs(dir);
  std::string out;
  for (const RunRecord& r : runs) {
    for (const char* k : {"scene", "planner", "seed", "status", "sim_time_s", "distance_m", "completion",
                          "collisions", "planner_cycles"}) {
      out += r.fields.at(k) + ",";
    }
    out += "\n";
  }
  return out;
}

int spawn_cli(const std::vector<std::string>& args, pid_t* pid) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(HPHS_SIM_BINARY));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  int rc = posix_spawn(pid, HPHS_SIM_BINARY, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool any_partial(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().string().find(".partial") != std::string::npos) return true;
  }
  return false;
}

TEST(Batch, OnePlannerUnderTwoLabelsRunsAndTablesAsTwoMethods) {
  std::string root = fs::current_path().string();
  std::string cfg = test::write_temp_file("labels.yaml", "name: labels\nscenes: [" + root +
                                                  "/worlds/maze.yaml]\nplanners:\n  - {name: hphs}\n"
                                                  "  - {name: hphs, label: hphs_tour, configs: [" + root +
                                                  "/configs/hphs_tour.yaml]}\nseeds: [1]\nmax_time_s: 8\n");
  BatchConfig c = load_batch(cfg);
  std::vector<BatchJob> jobs = batch_jobs(c, "/bin/hphs-sim", "/tmp/out");
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[1].planner, "hphs_tour");
  EXPECT_EQ(jobs[1].out_dir, "/tmp/out/runs/maze/hphs_tour/seed-1");
  EXPECT_NE(emit_jobs(jobs).find("--planner hphs --config " + root + "/configs/hphs_tour.yaml"), std::string::npos);
  fs::path out = fs::temp_directory_path() / "hphs_batch_labels";
  fs::remove_all(out);
  pid_t pid;
  ASSERT_EQ(spawn_cli({"batch", cfg, "--out", out.string(), "--jobs", "2"}, &pid), 0);
  ASSERT_EQ(wait_exit(pid), 0);
  std::vector<RunRecord> runs = collect_runs(out.string());
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].planner, "hphs");
  EXPECT_EQ(runs[1].planner, "hphs_tour");
  std::ifstream table(out / "table.md");
  std::string text((std::istreambuf_iterator<char>(table)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| maze | hphs_tour |"), std::string::npos);
  // Two entries under one label, or a label that is not a folder name: refused.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"[{name: hphs}, {name: frontier, label: hphs}]", "key 'planners[1].label': method 'hphs' is listed twice"},
      {"[{name: hphs, label: ../x}]", "key 'planners[0].label'"}};
  for (const auto& [planners, message] : bad) {
    std::string e;
    try {
      load_batch(test::write_temp_file("labels_bad.yaml", "name: b\nscenes: [" + root + "/worlds/maze.yaml]\nplanners: " +
                                                   planners + "\nseeds: [1]\n"));
    } catch (const InputError& err) {
      e = err.what();
    }
    EXPECT_NE(e.find(message), std::string::npos) << planners << ": " << e;
  }
}

TEST(Batch, InterruptedThenResumedEqualsUninterruptedAndJobsDoNotMatter) {
  std::string cfg = batch_file("resume.yaml", "[1, 2]", 25);
  fs::path whole = fs::temp_directory_path() / "hphs_batch_whole";
  fs::path cut = fs::temp_directory_path() / "hphs_batch_cut";
  fs::remove_all(whole);
  fs::remove_all(cut);
  pid_t pid;
  ASSERT_EQ(spawn_cli({"batch", cfg, "--out", whole.string(), "--jobs", "2"}, &pid), 0);
  ASSERT_EQ(wait_exit(pid), 0);

  ASSERT_EQ(spawn_cli({"batch", cfg, "--out", cut.string(), "--jobs", "1"}, &pid), 0);
  // Interrupt once the first run is in place.
  fs::path first = cut / "runs" / "maze" / "hphs" / "seed-1" / "summary.json";
  for (int i = 0; i < 600 && !fs::exists(first); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(first));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  EXPECT_FALSE(any_partial(cut));
  EXPECT_LT(collect_runs(cut.string()).size(), 8u);

  ASSERT_EQ(spawn_cli({"batch", cfg, "--out", cut.string(), "--jobs", "2", "--resume"}, &pid), 0);
  ASSERT_EQ(wait_exit(pid), 0);
  EXPECT_EQ(collect_runs(cut.string()).size(), 8u);
  EXPECT_EQ(deterministic_csv(cut.string()), deterministic_csv(whole.string()));
  EXPECT_TRUE(fs::exists(cut / "table.md"));
  EXPECT_TRUE(fs::exists(cut / "summary.csv"));
}

TEST(Run, SigintAndSigtermStopARunCleanly) {
  for (int sig : {SIGINT, SIGTERM}) {
    fs::path out = fs::temp_directory_path() / ("hphs_run_signal_" + std::to_string(sig));
    fs::path video = out.string() + ".mp4";
    fs::remove_all(out);
    fs::remove(video);
    pid_t pid;
    // With a video the run takes tens of seconds: the signal surely lands mid-run.
    ASSERT_EQ(spawn_cli({"run", "--world", "worlds/indoor_2.yaml", "--planner", "hphs", "--out", out.string(),
                         "--video", video.string()},
                        &pid),
              0);
    // The lock file appears once the run has validated its inputs and is
    // about to simulate: from then on the signal must end it cleanly,
    // however loaded the machine is.
    const fs::path lock = out.string() + ".lock";
    for (int i = 0; i < 1200 && !fs::exists(lock); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
    ASSERT_TRUE(fs::exists(lock));
    kill(pid, sig);
    EXPECT_EQ(wait_exit(pid), sig == SIGINT ? 130 : 143);
    EXPECT_FALSE(fs::exists(out));  // nothing half-written
    EXPECT_FALSE(fs::exists(out.string() + ".partial"));
    EXPECT_FALSE(fs::exists(video));
  }
}

// A planner that never returns cannot heed the first signal (the run
// stops between ticks); a second one ends the process at once, so a
// watchdog's SIGTERM, sent again, or a second Ctrl-C always works.
TEST(Run, ASecondSignalEndsARunWhosePlannerNeverReturns) {
  const fs::path out = fs::temp_directory_path() / "hphs_run_second_signal";
  fs::remove_all(out);
  pid_t pid;
  ASSERT_EQ(spawn_cli({"run", "--world", "worlds/maze.yaml", "--plugin",
                       std::string(HPHS_TEST_PLUGIN_DIR) + "/libnever_returns.so", "--planner", "never_returns",
                       "--no-render", "--out", out.string()},
                      &pid),
            0);
  const fs::path lock = out.string() + ".lock";
  for (int i = 0; i < 1200 && !fs::exists(lock); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  ASSERT_TRUE(fs::exists(lock));
  // Two signals sent before the first is handled arrive as one, so keep
  // sending until the process is gone (a minute at most, however loaded).
  int status = 0;
  pid_t done = 0;
  for (int i = 0; i < 600 && done == 0; ++i) {
    kill(pid, SIGTERM);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    done = waitpid(pid, &status, WNOHANG);
  }
  if (done == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
  }
  EXPECT_NE(done, 0) << "the run outlived a minute of SIGTERMs";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  EXPECT_FALSE(fs::exists(out));  // the output itself is never half there
  fs::remove_all(out.string() + ".partial");
  fs::remove(lock);
}

TEST(Regression, LimitsAreCheckedPerSceneAndPlanner) {
  std::vector<RunRecord> runs(2);
  runs[0].scene = runs[1].scene = "maze";
  runs[0].planner = runs[1].planner = "hphs";
  runs[0].status = runs[1].status = "complete";
  runs[0].seed = 1;
  runs[1].seed = 2;
  runs[0].completion = 0.995;
  runs[1].completion = 0.97;
  runs[0].distance_m = 120;
  runs[1].distance_m = 160;
  std::string limits = test::write_temp_file("limits.yaml",
                                  "limits:\n  maze:\n    hphs: {completion_floor: 0.98, distance_ceiling_m: 150}\n");
  std::vector<std::string> p = check_regression(runs, limits).problems;
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("maze/hphs seed 2: completion"), std::string::npos) << p[0];
  runs[1].completion = 0.99;
  runs[1].distance_m = 200;  // mean 160 > 150
  p = check_regression(runs, limits).problems;
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("mean distance 160.0 m above its ceiling 150.0 m"), std::string::npos) << p[0];
  // Like with like: limits made from seed 1 compare seed 1 only.
  std::string seed1 = test::write_temp_file("limits1.yaml",
                                 "seeds: [1]\nlimits:\n  maze:\n    hphs: {completion_floor: 0.98, distance_ceiling_m: 150}\n");
  RegressionCheck one = check_regression(runs, seed1);
  EXPECT_TRUE(one.problems.empty()) << one.problems[0];
  EXPECT_EQ(one.checked, 1u);
}

// The committed reproduction is two folders: results/paper (the paper's
// planners) and results/python (the Python example beside the C++ frontier,
// whose runs results/paper also holds and which count once).
TEST(Regression, TheCommittedReproductionMeetsItsLimitsAcrossFolders) {
  test::CliResult both = test::run_cli({"check", "results/regression.yaml", "results/paper", "results/python"});
  EXPECT_EQ(both.code, 0) << both.err;
  EXPECT_NE(both.out.find("56 runs checked"), std::string::npos) << both.out;
  test::CliResult paper_only = test::run_cli({"check", "results/regression.yaml", "results/paper"});
  EXPECT_EQ(paper_only.code, 5);
  EXPECT_NE(paper_only.err.find("maze/py_frontier: no runs to check"), std::string::npos) << paper_only.err;
}

}  // namespace
}  // namespace hphs

namespace hphs {
namespace {

TEST(Table, TheOracleRatioIsInvalidWhereTheOracleDidNotFinish) {
  std::vector<RunRecord> runs(2);
  runs[0].scene = runs[1].scene = "maze";
  runs[0].planner = "hphs";
  runs[1].planner = "oracle";
  runs[0].status = runs[1].status = "complete";
  runs[0].distance_m = 100;
  runs[1].distance_m = 80;
  EXPECT_NE(table_markdown(runs).find("| 1.25 |"), std::string::npos);
  runs[1].status = "timeout";
  const std::string t = table_markdown(runs);
  EXPECT_EQ(t.find("| 1.25 |"), std::string::npos);
  EXPECT_NE(t.find("invalid (oracle incomplete)"), std::string::npos);
}

}  // namespace
}  // namespace hphs
