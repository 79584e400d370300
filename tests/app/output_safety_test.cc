// Nothing a user had is ever lost, and every accepted value is safe to
// run: one test per case found by trying hphs-sim as a new user would
// (output paths that destroyed folders, writes that failed silently, two
// writers in one folder, values that crashed or lied). Each runs the real
// binary and checks the exit code, the one-line message and that what was
// there before is still there.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <unistd.h>

#include <filesystem>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "app/aggregate.h"
#include "app/batch.h"
#include "app/config.h"
#include "app/output_dir.h"
#include "app/render/map_render.h"
#include "sim/truth/import/scene.h"
#include "sim/core/yaml_reader.h"
#include "test_util.h"

namespace hphs {
namespace {

namespace fs = std::filesystem;
using test::run_cli;

// A scratch folder of its own for each test, with a tiny closed room.
fs::path scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / "hphs_safety" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  std::ofstream(p / "room.yaml") << "name: room\nstart: {x_m: 0, y_m: 0}\nprimitives:\n"
                                    "  - {type: box, center_m: [2, 0], size_m: [0.2, 4.2], z_min_m: 0, z_max_m: 2}\n"
                                    "  - {type: box, center_m: [-2, 0], size_m: [0.2, 4.2], z_min_m: 0, z_max_m: 2}\n"
                                    "  - {type: box, center_m: [0, 2], size_m: [4.2, 0.2], z_min_m: 0, z_max_m: 2}\n"
                                    "  - {type: box, center_m: [0, -2], size_m: [4.2, 0.2], z_min_m: 0, z_max_m: 2}\n";
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void put(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::vector<std::string> run_args(const fs::path& dir, const std::vector<std::string>& extra) {
  std::vector<std::string> a = {"run", "--world", (dir / "room.yaml").string(), "--max-time", "2", "--quiet"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// The message is one line and starts with the program's name.
void expect_one_line_error(const test::CliResult& r, int code, const std::string& needle) {
  EXPECT_EQ(r.code, code) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind("hphs-sim: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(OutputPaths, AnExistingFolderIsRefusedAndLeftAlone) {
  fs::path d = scratch("existing");
  fs::create_directories(d / "results");
  put(d / "results" / "keep.txt", "mine");
  expect_one_line_error(run_cli(run_args(d, {"--out", (d / "results").string()})), 2, "already exists");
  EXPECT_EQ(slurp(d / "results" / "keep.txt"), "mine");
  // --overwrite does not make it ours: no marker, no replacement.
  expect_one_line_error(run_cli(run_args(d, {"--out", (d / "results").string(), "--overwrite"})), 2,
                        "was not written by hphs-sim");
  EXPECT_EQ(slurp(d / "results" / "keep.txt"), "mine");
}

TEST(OutputPaths, TheCurrentFolderItsParentsAndTheRootAreRefused) {
  fs::path d = scratch("dot");
  put(d / "keep.txt", "mine");
  fs::create_directories(d / "sub");
  for (const char* out : {".", "./", "..", "sub/..", "/"}) {
    SCOPED_TRACE(out);
    test::CliResult r = run_cli(run_args(d, {"--out", out, "--overwrite"}), d.string());
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(r.err.find("current folder") != std::string::npos || r.err.find("root") != std::string::npos)
        << r.err;
  }
  EXPECT_EQ(slurp(d / "keep.txt"), "mine");
  EXPECT_TRUE(fs::exists(d / "room.yaml"));
}

TEST(OutputPaths, AnExistingFileIsRefused) {
  fs::path d = scratch("file");
  put(d / "notes.txt", "mine");
  expect_one_line_error(run_cli(run_args(d, {"--out", (d / "notes.txt").string()})), 2, "is an existing file");
  EXPECT_EQ(slurp(d / "notes.txt"), "mine");
}

TEST(OutputPaths, ATrailingSlashNamesTheSameFolder) {
  fs::path d = scratch("slash");
  test::CliResult r = run_cli(run_args(d, {"--out", (d / "run").string() + "/"}));
  EXPECT_EQ(r.code, 0) << r.err;  // the room is explored within 2 s
  EXPECT_TRUE(fs::exists(d / "run" / "summary.json"));
  EXPECT_FALSE(fs::exists(d / "run.partial"));
  EXPECT_FALSE(fs::exists(d / "run.lock"));
  // Again, into the now existing folder: refused before any simulation.
  const std::string before = slurp(d / "run" / "summary.json");
  expect_one_line_error(run_cli(run_args(d, {"--out", (d / "run").string() + "/"})), 2, "already exists");
  EXPECT_EQ(slurp(d / "run" / "summary.json"), before);
}

TEST(OutputPaths, OverwriteReplacesOnlyAnEarlierRunAndOnlyOnceTheNewOneLanded) {
  fs::path d = scratch("overwrite");
  ASSERT_EQ(run_cli(run_args(d, {"--out", (d / "run").string(), "--seed", "1"})).code, 0);
  EXPECT_TRUE(has_marker((d / "run").string(), OutputKind::kRun));
  test::CliResult r = run_cli(run_args(d, {"--out", (d / "run").string(), "--seed", "2", "--overwrite"}));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(d / "run" / "summary.json").find("\"seed\": 2"), std::string::npos);
  for (const auto& e : fs::directory_iterator(d)) {
    EXPECT_EQ(e.path().filename().string().find(".run.old"), std::string::npos) << e.path();
  }
  // A batch folder is not a run folder, even with --overwrite.
  fs::create_directories(d / "batch");
  put(d / "batch" / kMarkerName, marker_text(OutputKind::kBatch));
  expect_one_line_error(run_cli(run_args(d, {"--out", (d / "batch").string(), "--overwrite"})), 2,
                        "was not written by hphs-sim as a run output");
}

TEST(OutputPaths, DebugDirFollowsTheSameRules) {
  fs::path d = scratch("debug");
  fs::create_directories(d / "dbg");
  put(d / "dbg" / "keep.txt", "mine");
  expect_one_line_error(run_cli(run_args(d, {"--debug-dir", (d / "dbg").string()})), 2, "already exists");
  EXPECT_EQ(slurp(d / "dbg" / "keep.txt"), "mine");
  test::CliResult r = run_cli(run_args(d, {"--debug-dir", (d / "dbg2").string() + "/"}));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "dbg2" / "cycles.jsonl"));
  EXPECT_FALSE(fs::exists(d / "dbg2.partial"));
}

TEST(OutputPaths, APartialFolderLeftByAKilledRunIsReplacedOnlyIfItIsOurs) {
  fs::path d = scratch("stale");
  fs::create_directories(d / "run.partial");
  put(d / "run.partial" / kMarkerName, marker_text(OutputKind::kRun));
  EXPECT_EQ(run_cli(run_args(d, {"--out", (d / "run").string()})).code, 0);
  EXPECT_FALSE(fs::exists(d / "run.partial"));
  fs::create_directories(d / "two.partial");
  put(d / "two.partial" / "keep.txt", "mine");
  expect_one_line_error(run_cli(run_args(d, {"--out", (d / "two").string()})), 2, "not written by hphs-sim");
  EXPECT_EQ(slurp(d / "two.partial" / "keep.txt"), "mine");
}

TEST(OutputPaths, BatchSceneNamesAndLabelsAreSingleFolderNames) {
  fs::path d = scratch("names");
  for (const char* name : {"'../../../x'", "''", "'a/b'", "'.hidden'"}) {
    SCOPED_TRACE(name);
    std::string room = slurp(d / "room.yaml");
    put(d / "w.yaml", std::string("name: ") + name + room.substr(room.find('\n')));
    put(d / "b.yaml", "name: b\nscenes: [w.yaml]\nplanners: [{name: frontier}]\nseeds: [1]\n");
    std::string msg;
    try {
      load_batch((d / "b.yaml").string());
    } catch (const InputError& e) {
      msg = e.what();
    }
    EXPECT_NE(msg.find("cannot be a folder under runs/"), std::string::npos) << msg;
  }
  EXPECT_FALSE(fs::exists(d.parent_path().parent_path().parent_path() / "x"));
}

TEST(Writers, TwoRunsOnOneFolderOneIsRefused) {
  fs::path d = scratch("two_writers");
  const std::string out = (d / "run").string();
  // The first run is long enough (a 60 s simulated exploration of the
  // maze) that the second starts while it holds the folder.
  int first = test::spawn_cli({"run", "--world", fs::absolute("worlds/maze.yaml").string(), "--planner", "frontier",
                               "--max-time", "60", "--quiet", "--out", out});
  ASSERT_TRUE(test::wait_until([&] { return fs::exists(out + ".lock"); }));
  test::CliResult second = run_cli(run_args(d, {"--out", out}));
  expect_one_line_error(second, 2, "is being written by another hphs-sim process");
  EXPECT_EQ(test::wait_cli(first), 3);  // the first one is undisturbed (timeout at 60 s)
  EXPECT_NE(slurp(d / "run" / "summary.json").find("\"scene\": \"maze\""), std::string::npos);
  EXPECT_FALSE(OutputLock::held(out));
}

TEST(Writers, AKilledBatchTakesItsRunsWithItAndResumeFinishes) {
  fs::path d = scratch("killed_batch");
  put(d / "b.yaml", "name: b\nscenes: [" + fs::absolute("worlds/maze.yaml").string() +
                        "]\nplanners: [{name: frontier}]\nseeds: [1, 2]\nmax_time_s: 40\n");
  const fs::path out = d / "out";
  int batch = test::spawn_cli({"batch", (d / "b.yaml").string(), "--out", out.string(), "--jobs", "1"});
  const std::string child = (out / "runs" / "maze" / "frontier" / "seed-1").string();
  ASSERT_TRUE(test::wait_until([&] { return OutputLock::held(child); }));
  kill(batch, SIGKILL);
  EXPECT_EQ(test::wait_cli(batch), 128 + SIGKILL);
  // The run dies with its batch (PR_SET_PDEATHSIG) and removes its partial folder.
  EXPECT_TRUE(test::wait_until([&] { return !OutputLock::held(child); }));
  EXPECT_TRUE(test::wait_until([&] { return !fs::exists(child + ".partial"); }));
  test::CliResult again = run_cli({"batch", (d / "b.yaml").string(), "--out", out.string()});
  expect_one_line_error(again, 2, "holds an earlier batch; --resume");
  test::CliResult resumed = run_cli({"batch", (d / "b.yaml").string(), "--out", out.string(), "--resume"});
  EXPECT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(collect_runs(out.string()).size(), 2u);
}

TEST(Writers, ResumeNeverRunsASeedAnotherProcessHolds) {
  fs::path d = scratch("held_seed");
  put(d / "b.yaml", "name: b\nscenes: [room.yaml]\nplanners: [{name: frontier}]\nseeds: [1, 2]\nmax_time_s: 2\n");
  const fs::path out = d / "out";
  ASSERT_EQ(run_cli({"batch", (d / "b.yaml").string(), "--out", out.string()}).code, 0);
  const std::string seed2 = (out / "runs" / "room" / "frontier" / "seed-2").string();
  fs::remove_all(seed2);  // as if it had not run yet ...
  test::CliResult r;
  {
    OutputLock other("--out", seed2);  // ... and another process were writing it
    r = run_cli({"batch", (d / "b.yaml").string(), "--out", out.string(), "--resume"});
  }
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("room/frontier/seed-2 is being written by another process; skipped"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(seed2));
  EXPECT_EQ(run_cli({"batch", (d / "b.yaml").string(), "--out", out.string(), "--resume"}).code, 0);
  EXPECT_TRUE(fs::exists(fs::path(seed2) / "summary.json"));
}

TEST(Writers, AKilledVideoLeavesNoFileUnderItsName) {
  fs::path d = scratch("killed_video");
  const std::string video = (d / "film.mp4").string();
  int pid = test::spawn_cli({"run", "--world", fs::absolute("worlds/maze.yaml").string(), "--max-time", "60",
                             "--quiet", "--out", (d / "run").string(), "--video", video});
  ASSERT_TRUE(test::wait_until([&] { return fs::exists((d / "run").string() + ".lock"); }));
  kill(pid, SIGKILL);
  test::wait_cli(pid);
  EXPECT_FALSE(fs::exists(video));
  EXPECT_FALSE(fs::exists(d / "run"));
  // An existing film is not replaced without --overwrite.
  put(video, "mine");
  expect_one_line_error(run_cli(run_args(d, {"--video", video})), 2, "already exists");
  EXPECT_EQ(slurp(video), "mine");
}

// A tmpfs of 192 KiB filled up, so that every write after the good files
// fails with ENOSPC: each command must fail (non-zero, naming the file),
// leave no half-written file and keep what was there.
TEST(FullDisk, NothingGoodIsReplacedAndTheExitIsNonZero) {
  fs::path d = scratch("full_disk");
  fs::path mnt = d / "mnt";
  fs::create_directories(mnt);
  if (mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=192k") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << "; needs root): fault injection skipped";
  }
  struct Unmount {
    fs::path p;
    ~Unmount() { umount2(p.c_str(), MNT_DETACH); }
  } unmount{mnt};
  // The good files first: a world, and a batch folder with one run.
  const std::string good_world = slurp(d / "room.yaml");
  put(mnt / "keep.yaml", good_world);
  put(mnt / "keep2.yaml", good_world);
  ASSERT_EQ(run_cli(run_args(d, {"--out", (mnt / "agg" / "runs" / "room" / "frontier" / "seed-1").string()})).code, 0);
  for (const char* f : {"map.png", "map.pgm", "trajectory.csv", "coverage.csv"}) {
    fs::remove(mnt / "agg" / "runs" / "room" / "frontier" / "seed-1" / f);  // room for the table
  }
  ASSERT_EQ(run_cli({"aggregate", (mnt / "agg").string()}).code, 0);
  const std::string table = slurp(mnt / "agg" / "table.md"), csv = slurp(mnt / "agg" / "summary.csv");
  ASSERT_FALSE(table.empty());
  // Fill the rest.
  {
    std::ofstream fill(mnt / "filler", std::ios::binary);
    std::string block(4096, 'x');
    for (int i = 0; i < 1000 && fill; ++i) fill.write(block.data(), static_cast<std::streamsize>(block.size()));
  }
  struct Case {
    const char* what;
    std::vector<std::string> args;
  };
  put(d / "b.yaml", "name: b\nscenes: [room.yaml]\nplanners: [{name: frontier}]\nseeds: [1]\nmax_time_s: 2\n");
  const std::vector<Case> cases = {
      {"run", run_args(d, {"--out", (mnt / "run").string()})},
      {"batch", {"batch", (d / "b.yaml").string(), "--out", (mnt / "batch").string()}},
      {"aggregate", {"aggregate", (mnt / "agg").string()}},
      {"convert", {"convert", (d / "room.yaml").string(), (mnt / "keep.yaml").string(), "--overwrite"}},
      {"generate", {"generate", "--kind", "maze", "--out", (mnt / "keep2.yaml").string(), "--overwrite"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    test::CliResult r = run_cli(c.args);
    EXPECT_NE(r.code, 0) << r.out;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  }
  EXPECT_EQ(slurp(mnt / "keep.yaml"), good_world);
  EXPECT_EQ(slurp(mnt / "keep2.yaml"), good_world);
  EXPECT_EQ(slurp(mnt / "agg" / "table.md"), table);
  EXPECT_EQ(slurp(mnt / "agg" / "summary.csv"), csv);
  EXPECT_FALSE(fs::exists(mnt / "run"));
  EXPECT_FALSE(fs::exists(mnt / "run.partial"));
  for (const auto& e : fs::recursive_directory_iterator(mnt)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name.find(".tmp-") == std::string::npos && name.find(".partial") == std::string::npos) << e.path();
  }
}

TEST(Values, FlagsOutOfRangeNaNAndBadSeedsAreRefusedReadably) {
  fs::path d = scratch("flags");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {run_args(d, {"--max-time", "nan"}), "--max-time"},
      {run_args(d, {"--max-time", "1e300"}), "(0, 86400]"},
      {run_args(d, {"--max-time", "0"}), "(0, 86400]"},
      {run_args(d, {"--seed", "-1"}), "[0, 4294967295]"},
      {run_args(d, {"--seed", "1.5"}), "[0, 4294967295]"},
      {{"generate", "--kind", "maze", "--seed", "-3", "--out", (d / "m.yaml").string()}, "[0, 4294967295]"},
      {{"batch", (d / "room.yaml").string(), "--jobs", "-1"}, "--jobs"},
  };
  for (const auto& [args, needle] : cases) {
    SCOPED_TRACE(args.back());
    test::CliResult r = run_cli(args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 300u) << r.err;  // no 300-digit numbers
  }
  EXPECT_FALSE(fs::exists(d / "m.yaml"));
}

TEST(Values, ConfigValuesThatCrashedOrLiedAreRefusedNamingTheKey) {
  fs::path d = scratch("config_values");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"robot: {max_yaw_rate_dps: 1e300, max_yaw_accel_dps2: 1e300}\n", "key 'robot.max_yaw_rate_dps'"},
      {"sim: {max_time_s: 1e300}\n", "key 'sim.max_time_s'"},
      {"sim: {stuck_timeout_s: 1e300}\n", "key 'sim.stuck_timeout_s'"},
      {"mapper: {mapping_range_m: 1e6}\n", "key 'mapper.mapping_range_m'"},
      {"lidar: {max_range_m: 1e300}\n", "key 'lidar.max_range_m'"},
      {"robot: {max_speed_mps: 9}\nsim: {step_hz: 5, coverage_period_s: 1}\nlidar: {rate_hz: 5}\n",
       "key 'robot.max_speed_mps'"},
      {"sim: {max_time_s: 10}\nsim: {max_time_s: 20}\n", "given twice"},
  };
  for (const auto& [text, needle] : cases) {
    SCOPED_TRACE(text);
    put(d / "c.yaml", text);
    test::CliResult r = run_cli(run_args(d, {"--config", (d / "c.yaml").string()}));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("c.yaml"), std::string::npos) << r.err;
  }
  // A folder as --config, and one as --world.
  expect_one_line_error(run_cli(run_args(d, {"--config", d.string()})), 2, "is a folder");
}

TEST(Values, DuplicateKeysAreAnErrorInEveryYamlFile) {
  fs::path d = scratch("duplicates");
  put(d / "w.yaml", "name: a\nname: b\nstart: {x_m: 0, y_m: 0}\nprimitives: []\n");
  put(d / "b.yaml", "name: b\nscenes: [room.yaml]\nplanners: [{name: frontier}]\nseeds: [1]\nseeds: [2]\n");
  put(d / "l.yaml", "limits:\n  room:\n    frontier: {completion_floor: 0.99, distance_ceiling_m: 10}\n"
                    "    frontier: {completion_floor: 0.5, distance_ceiling_m: 100}\n");
  auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message([&] { load_scene((d / "w.yaml").string()); }).find(":2: key 'name' is given twice"),
            std::string::npos);
  EXPECT_NE(message([&] { load_batch((d / "b.yaml").string()); }).find(":5: key 'seeds' is given twice"),
            std::string::npos);
  EXPECT_NE(message([&] { check_regression({}, (d / "l.yaml").string()); })
                .find(":4: key 'limits.room.frontier' is given twice"),
            std::string::npos);
}

TEST(Values, ScenesTooLargeForMemoryOrWithAWedgedStartAreRefused) {
  fs::path d = scratch("scene_values");
  put(d / "huge.yaml", "name: huge\nstart: {x_m: 1, y_m: 1}\nprimitives:\n"
                       "  - {type: box, center_m: [0, 0], size_m: [0.2, 0.2], z_min_m: 0, z_max_m: 2}\n"
                       "  - {type: box, center_m: [998, 998], size_m: [0.2, 0.2], z_min_m: 0, z_max_m: 2}\n");
  expect_one_line_error(run_cli({"run", "--world", (d / "huge.yaml").string(), "--quiet"}), 2, "GB for its grids");
  expect_one_line_error(run_cli(run_args(d, {"--start", "1.75,0"})), 2, "overlaps primitive");
}

TEST(Values, AnOpenSceneIsRefusedNamingItsGapUnlessAllowed) {
  fs::path d = scratch("open_scene");
  // The room without its top wall: the free space runs out of the scene.
  std::string room = slurp(d / "room.yaml");
  room.erase(room.find("  - {type: box, center_m: [0, 2]"), std::string("  - {type: box, center_m: [0, 2], size_m: [4.2, 0.2], z_min_m: 0, z_max_m: 2}\n").size());
  put(d / "open.yaml", room);
  test::CliResult r = run_cli({"run", "--world", (d / "open.yaml").string(), "--max-time", "2", "--quiet"});
  expect_one_line_error(r, 2, "the scene is open: its free space reaches its edge near (");
  EXPECT_NE(r.err.find("--allow-open"), std::string::npos) << r.err;
  r = run_cli({"run", "--world", (d / "open.yaml").string(), "--max-time", "2", "--quiet", "--allow-open"});
  EXPECT_TRUE(r.code == 0 || r.code == 3 || r.code == 4) << r.err;
}

TEST(Values, AnOversizedMapImageIsRefusedBeforeItIsDecoded) {
  fs::path d = scratch("big_png");
  // A PNG header claiming 20000 x 20000 pixels and nothing after it: only
  // the header check can tell its size (a decoder would fail otherwise).
  std::string png = "\x89PNG\r\n\x1a\n";
  png += std::string("\0\0\0\x0dIHDR", 8);
  png += std::string("\0\0\x4e\x20\0\0\x4e\x20\x08\x00\x00\x00\x00", 13);
  put(d / "big.png", png);
  put(d / "big.yaml", "image: big.png\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  std::string msg;
  try {
    load_scene((d / "big.yaml").string());
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("20000 x 20000 pixels, more than 64 megapixels"), std::string::npos) << msg;
}

TEST(Values, AggregateReadsEveryFieldStrictlyAndNamesTheFile) {
  fs::path d = scratch("aggregate");
  const fs::path run = d / "runs" / "room" / "frontier" / "seed-1";
  fs::create_directories(run);
  const std::string good = "{\"scene\": \"room\", \"planner\": \"frontier\", \"seed\": 1, \"status\": \"complete\", "
                           "\"sim_time_s\": 1, \"distance_m\": 16.0, \"completion\": 0.99, "
                           "\"exploration_rate_m2_per_m\": 1}";
  auto message = [&]() {
    try {
      collect_runs(d.string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  put(run / "summary.json", good);
  EXPECT_EQ(message(), "");
  std::string far = good;
  far.replace(far.find("16.0"), 4, "\"far\"");
  put(run / "summary.json", far);
  EXPECT_NE(message().find("summary.json: key 'distance_m': expected a number, got \"far\""), std::string::npos)
      << message();
  put(run / "summary.json", "[1, 2]");
  EXPECT_NE(message().find("summary.json: expected a JSON object"), std::string::npos) << message();
  put(run / "summary.json", good);
  put(run / "timing.json", "{\"wall_s\": ");
  EXPECT_NE(message().find("timing.json: not valid JSON"), std::string::npos) << message();
}

TEST(Values, ALargeSceneRendersInBoundedPixels) {
  World w;
  w.name = "large";
  w.primitives.push_back(test::box(0, 0, 0.2, 0.2));
  w.primitives.push_back(test::box(419.8, 299.8, 420, 300));
  FrameContent f;
  f.world = &w;
  Image img = render_frame(f);
  EXPECT_LE(img.width, kMaxImageSide + 400);  // the legend strip may add a little
  EXPECT_LE(static_cast<double>(img.width) * img.height, 1.3 * kMaxImagePixels);
}

TEST(Cli, HelpShowsDefaultsAndTheExitCodes) {
  test::CliResult r = run_cli({"run", "--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--planner TEXT=frontier"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Exit codes: 0 complete"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("5 regression"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace hphs
