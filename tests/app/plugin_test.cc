// Planner plugins (planner/common/plugin.h, app/plugins.h): the example's planner
// loads and runs; every kind of bad plugin is refused with one line naming
// the file, exit code 2, nothing run and no output folder made.
#include "app/plugins.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "app/batch.h"
#include "app/config.h"
#include "planner/common/plugin.h"
#include "planner/common/registry.h"
#include "sim/core/yaml_reader.h"
#include "test_util.h"

namespace hphs {
namespace {

namespace fs = std::filesystem;

const std::string kPlugins = HPHS_TEST_PLUGIN_DIR;
const std::string kNearest = kPlugins + "/libnearest_planner.so";

fs::path scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / "hphs_plugin_test" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

struct Refusal {
  const char* what;
  std::string file;
  std::string expect;
};

// `run --plugin FILE` refuses before anything runs or is written.
void expect_run_refused(const Refusal& c) {
  SCOPED_TRACE(c.what);
  const fs::path d = scratch(std::string("run_") + c.what);
  const fs::path out = d / "out";
  test::CliResult r = test::run_cli({"run", "--world", "worlds/maze.yaml", "--plugin", c.file, "--planner", "nearest",
                                     "--out", out.string(), "--quiet"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("hphs-sim: --plugin: " + c.file + ": ", 0), 0u) << r.err;  // names the file first
  EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  EXPECT_FALSE(fs::exists(out.string() + ".lock"));
}

TEST(Plugin, AMissingFileIsRefused) { expect_run_refused({"missing", "/nonexistent/libnone.so", "no such file"}); }

TEST(Plugin, AFileThatIsNotASharedLibraryIsRefused) {
  const fs::path text = scratch("text") / "notes.so";
  std::ofstream(text) << "not an ELF file\n";
  expect_run_refused({"text", text.string(), "not a loadable shared library"});
  expect_run_refused({"folder", scratch("folder").string(), "is a folder, not a shared library"});
}

TEST(Plugin, ASharedLibraryWithoutAnApiVersionIsRefused) {
  // The video module is a shared library, but no plugin.
  expect_run_refused({"no_version", HPHS_VIDEO_MODULE_FILE,
                      "not an hphs-sim plugin: it exports no hphs_plugin_api_version()"});
}

TEST(Plugin, APluginBuiltAgainstAnotherApiVersionIsRefused) {
  expect_run_refused({"bad_version", kPlugins + "/libbad_version.so",
                      "built against plugin API version " + std::to_string(HPHS_PLUGIN_API_VERSION + 41) +
                          ", but this hphs-sim loads version " + std::to_string(HPHS_PLUGIN_API_VERSION)});
}

TEST(Plugin, APluginWithoutItsEntryPointIsRefused) {
  expect_run_refused({"no_entry", kPlugins + "/libno_entry.so", "exports no registration entry point hphs_plugin_register()"});
}

TEST(Plugin, APlannerNamedLikeABuiltInOneIsRefused) {
  expect_run_refused({"clash", kPlugins + "/libclash.so",
                      "planner 'frontier': the name 'frontier' is taken by a built-in planner"});
}

TEST(Plugin, AClashRegistersNoneOfThePluginsPlanners) {
  const std::string clash = kPlugins + "/libclash.so";
  EXPECT_THROW(load_plugin(clash, "--plugin"), InputError);
  EXPECT_EQ(planner_registry().find("clash_first"), nullptr);  // all or none
  EXPECT_EQ(planner_registry().find("frontier")->origin, "built-in");
}

TEST(Plugin, ThePluginsPlannerIsRegisteredWithItsOptions) {
  load_plugin(kNearest, "--plugin");
  load_plugin(kNearest, "--plugin");  // again: nothing happens
  const PlannerEntry* e = planner_registry().find("nearest");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->origin, fs::canonical(kNearest).string());
  const std::vector<std::string> order = planner_registry().table_order();
  EXPECT_EQ(order.back(), "nearest");  // after the built-in planners
  EXPECT_EQ(order.front(), "hphs");
  // Its section of a config file is read strictly, by its own reader.
  const fs::path d = scratch("options");
  std::ofstream(d / "ok.yaml") << "nearest:\n  tie_margin_m: 2.5\n";
  std::ofstream(d / "bad.yaml") << "nearest:\n  tie_margin_m: 2.5\n  tie_margn_m: 1\n";
  RunConfig c;
  apply_config_file((d / "ok.yaml").string(), &c);
  EXPECT_NE(planner_registry().options_yaml("nearest", c.planners.get("nearest")).find("tie_margin_m: 2.5"),
            std::string::npos);
  try {
    apply_config_file((d / "bad.yaml").string(), &c);
    ADD_FAILURE() << "accepted an unknown key";
  } catch (const InputError& ex) {
    EXPECT_NE(std::string(ex.what()).find("bad.yaml:3: unknown key 'nearest.tie_margn_m'"), std::string::npos) << ex.what();
  }
  // The options file shipped with the example holds the defaults in code.
  RunConfig f;
  apply_config_file("examples/cpp_planner/nearest.yaml", &f);
  EXPECT_EQ(planner_registry().options_yaml("nearest", f.planners.get("nearest")),
            planner_registry().options_yaml("nearest", e->defaults));
}

TEST(Plugin, APluginsPlannerNeedsItsPlugin) {
  const fs::path out = scratch("needs") / "out";
  test::CliResult r = test::run_cli({"run", "--world", "worlds/maze.yaml", "--planner", "nearest", "--out", out.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--planner: unknown planner 'nearest' (known: hphs, frontier, tdle, tare, oracle"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a plugin's planner needs --plugin FILE.so"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = test::run_cli({"planners", "--plugin", kNearest});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("nearest "), std::string::npos) << r.out;
  r = test::run_cli({"planners", "--plugin", kNearest, "--options", "nearest"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("nearest:\n  min_unknown_neighbours: 3\n", 0), 0u) << r.out;
}

TEST(Plugin, ThePluginsPlannerExploresARoomThroughTheCommandLine) {
  const fs::path out = scratch("explore") / "out";
  test::CliResult r = test::run_cli({"run", "--world", "tests/data/two_rooms.yaml", "--plugin", kNearest, "--planner",
                                     "nearest", "--config", "examples/cpp_planner/nearest.yaml", "--out", out.string(),
                                     "--no-render"});
  EXPECT_EQ(r.code, 0) << r.err;
  std::ifstream in(out / "summary.json");
  std::string summary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("\"planner\": \"nearest\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"status\": \"complete\""), std::string::npos) << summary;
}

// A batch file's plugins: loaded when the file is, handed to every run and
// every --emit-jobs line; a bad one refuses the batch, naming its line.
TEST(Plugin, ABatchFilesPluginsReachEveryRun) {
  const fs::path d = scratch("batch");
  std::ofstream(d / "b.yaml") << "name: b\nplugins: [" << kNearest << "]\nscenes: [" << fs::absolute("tests/data/two_rooms.yaml").string()
                              << "]\nplanners: [{name: nearest}, {name: frontier}]\nseeds: [1, 2]\n";
  BatchConfig c = load_batch((d / "b.yaml").string());
  ASSERT_EQ(c.plugins.size(), 1u);
  std::vector<BatchJob> jobs = batch_jobs(c, "hphs-sim", (d / "out").string());
  ASSERT_EQ(jobs.size(), 4u);
  for (const BatchJob& j : jobs) {
    auto it = std::find(j.argv.begin(), j.argv.end(), "--plugin");
    ASSERT_NE(it, j.argv.end());
    EXPECT_EQ(*(it + 1), kNearest);
  }
  test::CliResult r = test::run_cli({"batch", (d / "b.yaml").string(), "--out", (d / "out").string(), "--emit-jobs",
                                     (d / "jobs.txt").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(d / "jobs.txt");
  int lines = 0;
  for (std::string line; std::getline(in, line); ++lines) {
    EXPECT_NE(line.find(" --plugin " + kNearest + " --planner "), std::string::npos) << line;
  }
  EXPECT_EQ(lines, 4);
}

TEST(Plugin, ABatchWithABadPluginRunsNothing) {
  const fs::path d = scratch("bad_batch");
  std::ofstream(d / "b.yaml") << "name: b\nscenes: [" << fs::absolute("tests/data/two_rooms.yaml").string()
                              << "]\nplugins:\n  - " << kPlugins << "/libno_entry.so\nplanners: [{name: frontier}]\nseeds: [1]\n";
  test::CliResult r = test::run_cli({"batch", (d / "b.yaml").string(), "--out", (d / "out").string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find((d / "b.yaml").string() + ":4: key 'plugins': " + kPlugins + "/libno_entry.so: not an hphs-sim plugin"),
            std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "out"));
  std::ofstream(d / "m.yaml") << "name: m\nscenes: [" << fs::absolute("tests/data/two_rooms.yaml").string()
                              << "]\nplugins: [nowhere.so]\nplanners: [{name: frontier}]\nseeds: [1]\n";
  r = test::run_cli({"batch", (d / "m.yaml").string(), "--out", (d / "out").string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(":3: key 'plugins': " + (d / "nowhere.so").string() + ": no such file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "out"));
}

}  // namespace
}  // namespace hphs
