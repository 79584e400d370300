// hphs-sim: the command line.
//
//   hphs-sim run --world FILE [--plugin FILE.so]... [--planner NAME] [--robot NAME|FILE] [--config FILE]... [--seed N]
//                [--max-time S] [--out DIR] [--overwrite] [--video FILE.mp4]
//                [--debug-dir DIR [--debug-every S]] [--quiet]
//   hphs-sim batch CONFIG [--jobs N] [--out DIR] [--resume | --overwrite] [--emit-jobs FILE]
//   hphs-sim aggregate DIR
//   hphs-sim planners [--plugin FILE.so]... [--list | --options NAME]
//   hphs-sim check REGRESSION.yaml DIR...
//   hphs-sim generate --kind maze|rooms|hazards [--seed N] [--size WxH] [--robot NAME|FILE] --out FILE [--overwrite]
//   hphs-sim convert IN OUT [--start x,y[,yaw]] [--model-path DIR]... [--overwrite]
//
// Each subcommand is an Args struct, an add_<name>() that binds its options,
// and a cmd_<name>() that runs it; main() only wires them.
//
// --world and convert's IN take a world YAML, a ROS map_server map.yaml or
// a Gazebo SDF .world (sim/truth/import/scene.h). Outputs follow
// app/output_dir.h: nothing a user had is replaced unless --overwrite
// says so, and then only what hphs-sim wrote itself. Exit codes:
// app/exit_codes.h.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <tuple>

#include "app/aggregate.h"
#include "app/batch.h"
#include "app/config.h"
#include "app/debug_dump.h"
#include "app/exit_codes.h"
#include "app/output_dir.h"
#include "app/robot_profile.h"
#include "app/outputs.h"
#include "app/plugins.h"
#include "app/python_planners.h"
#include "app/render/map_render.h"
#include "app/runner.h"
#include "app/video.h"
#include "planner/common/registry.h"
#include "sim/core/file_io.h"
#include "sim/truth/generate.h"
#include "sim/truth/import/scene.h"
#include "sim/truth/world.h"
#include "sim/core/yaml_reader.h"

namespace {

using hphs::ExitCode;
using hphs::exit_code;

std::atomic<int> g_signal{0};

// The first signal asks the run to stop at its next tick and clean up; a
// second one, when the first was not heeded (a planner that never returns),
// ends the process at once with the signal's default action.
void on_signal(int sig) {
  if (g_signal.exchange(sig) != 0) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

// Installed before main() (and before any other static initialiser of this
// program), so that a signal during start-up still ends in 130 / 143.
__attribute__((constructor(101))) void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

constexpr const char* kModelPathHelp =
    "folder of Gazebo models for model:// URIs (repeatable; searched before GZ_SIM_RESOURCE_PATH, "
    "IGN_GAZEBO_RESOURCE_PATH, GAZEBO_MODEL_PATH)";

int interrupted_code() { return g_signal == SIGINT ? exit_code(ExitCode::kSigint) : exit_code(ExitCode::kSigterm); }

int exit_code_for(hphs::RunStatus status) {
  switch (status) {
    case hphs::RunStatus::kComplete: return exit_code(ExitCode::kComplete);
    case hphs::RunStatus::kTimeout: return exit_code(ExitCode::kTimeout);
    case hphs::RunStatus::kStuck: return exit_code(ExitCode::kStuck);
    default: return exit_code(ExitCode::kError);
  }
}

// A CLI11 validator from one of the strict parsers of sim/core/yaml_reader.h:
// the parser's own message, without its "what: " prefix.
CLI::Validator parsed_by(const std::function<void(const std::string&)>& parse, const std::string& description) {
  return CLI::Validator(
      [parse](std::string& text) -> std::string {
        try {
          parse(text);
        } catch (const hphs::InputError& e) {
          std::string m = e.what();
          return m.substr(m.find(": ") + 2);
        }
        return {};
      },
      description);
}

CLI::Validator number_in(hphs::Range range) {
  return parsed_by([range](const std::string& t) { hphs::parse_number(t, "value", range); },
                   "NUMBER " + hphs::describe(range));
}

CLI::Validator seed_text() {
  return parsed_by([](const std::string& t) { hphs::parse_seed(t, "seed"); }, "SEED in [0, 4294967295]");
}

struct RunArgs {
  std::string world;
  std::string start;
  std::vector<std::string> model_paths;
  std::vector<std::string> plugins;
  std::string planner = "frontier";
  std::vector<std::string> configs;
  std::string robot;
  std::string seed = "1";
  double max_time_s = -1;
  std::string out;
  bool overwrite = false;
  std::string video;
  std::string debug_dir;
  double debug_every_s = 5.0;
  bool quiet = false;
  bool no_render = false;
  bool allow_open = false;
};

int cmd_run(const RunArgs& a) {
  // Plugins before anything else: a bad one is refused before any output.
  for (const std::string& p : a.plugins) hphs::load_plugin(p, "--plugin");
  // A Python planner (py:module:Class) brings the interpreter in now, and
  // runs under the name its class registered.
  const std::string planner =
      hphs::is_python_planner(a.planner) ? hphs::load_python_planner(a.planner, "--planner") : a.planner;
  const uint64_t seed = hphs::parse_seed(a.seed, "--seed");
  hphs::SceneOptions scene;
  if (!a.start.empty()) scene.start = hphs::parse_start(a.start, "--start");
  scene.model_paths = a.model_paths;
  hphs::World world = hphs::load_scene(a.world, scene);
  // The preset, the files, and what follows from the robot (app/robot_profile.h).
  hphs::ConfigSources sources;
  hphs::RunConfig config = hphs::load_run_config(a.robot, a.configs, &sources, world.bounds().area());
  if (a.max_time_s > 0) {
    config.sim.max_time_s = a.max_time_s;
    sources.set_by_flag("sim.max_time_s");
  }
  if (a.allow_open) {
    config.sim.allow_open = true;
    sources.set_by_flag("sim.allow_open");
  }
  hphs::validate_config(config, "command line");
  hphs::validate_scene(world, config, a.world);
  hphs::check_planner_name(planner);  // before the run

  // Every output is checked, locked and opened before the simulation, so
  // a refused path costs nothing and a second writer is turned away.
  std::unique_ptr<hphs::OutputDir> out;
  if (!a.out.empty()) out = std::make_unique<hphs::OutputDir>("--out", a.out, hphs::OutputKind::kRun, a.overwrite);
  const std::string label = world.name + " | " + planner + " | seed " + std::to_string(seed);
  std::unique_ptr<hphs::VideoRecorder> video;
  if (!a.video.empty()) {
    video = std::make_unique<hphs::VideoRecorder>(a.video, world, label, 5, 20.0, a.overwrite);
  }
  std::unique_ptr<hphs::DebugRecorder> debug;
  if (!a.debug_dir.empty()) {
    debug = std::make_unique<hphs::DebugRecorder>(a.debug_dir, world, label, a.debug_every_s, a.overwrite);
  }

  const bool tty = !a.quiet && isatty(STDERR_FILENO);
  auto progress = [&](const hphs::Progress& p) {
    if (!tty) return;
    std::fprintf(stderr, "\r%s/%s seed %llu  t %7.1f s  completion %5.1f %%  distance %7.1f m ",
                 world.name.c_str(), planner.c_str(), static_cast<unsigned long long>(seed), p.t,
                 100.0 * p.completion, p.distance_m);
    std::fflush(stderr);
  };
  std::function<void(const hphs::CycleView&)> on_cycle;
  if (video || debug) {
    on_cycle = [&](const hphs::CycleView& v) {
      if (video) video->on_cycle(v);
      if (debug) debug->on_cycle(v);
    };
  }
  hphs::RunResult r = hphs::run_exploration(world, config, planner, seed, progress,
                                            [] { return g_signal.load() != 0; }, on_cycle);
  r.summary.robot = sources.robot;
  if (tty) std::fprintf(stderr, "\n");
  if (g_signal) {
    // The recorders' destructors remove what they started.
    std::fprintf(stderr, "hphs-sim: interrupted; nothing written\n");
    return interrupted_code();
  }
  if (r.summary.status == hphs::RunStatus::kFailed) {
    // The planner said why (a Python planner's traceback); the recorders'
    // and the output folder's destructors remove what they started.
    std::fprintf(stderr, "hphs-sim: error: planner '%s' failed at t=%.1f s; nothing written\n", planner.c_str(),
                 r.summary.sim_time_s);
    return exit_code(ExitCode::kError);
  }
  if (video) video->finish();
  if (out) {
    hphs::write_run_files(r, world, out->partial(), !a.no_render);
    // The values used, so any figure can be traced to its parameters.
    hphs::write_file_atomic(out->partial() + "/config_used.yaml", hphs::config_used_yaml(config, sources));
    out->commit();
  }
  if (debug) debug->finish(r);
  const hphs::RunSummary& s = r.summary;
  if (!a.quiet) {
    std::printf("%s %s seed %llu: %s, completion %.2f %%, distance %.1f m, time %.1f s, RTF %.0f\n",
                s.scene.c_str(), s.planner.c_str(), static_cast<unsigned long long>(s.seed),
                hphs::status_name(s.status), 100.0 * s.completion, s.distance_m, s.sim_time_s,
                r.timing.real_time_factor);
  }
  return exit_code_for(s.status);
}

std::string self_exe() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("hphs-sim") : p.string();
}

// Figures through Debian's matplotlib, when it is there. Returns false
// (with a message) when the script ran and failed.
bool plot(const std::string& dir) {
  std::filesystem::path script =
      std::filesystem::path(self_exe()).parent_path().parent_path() / "scripts" / "plot_runs.py";
  if (!std::filesystem::exists(script) || !std::filesystem::exists("/usr/bin/python3")) return true;
  // The planners' order (and so their colours) comes from the registry.
  std::string order;
  for (const std::string& n : hphs::planner_registry().table_order()) order += (order.empty() ? "" : ",") + n;
  std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + dir + "' --order '" + order + "'";
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "hphs-sim: error: the figures were not made (%s)\n", cmd.c_str());
    return false;
  }
  return true;
}

struct BatchArgs {
  std::string config;
  int jobs = 0;
  std::string out;
  bool resume = false;
  bool overwrite = false;
  std::string emit;
};

int cmd_batch(const BatchArgs& a) {
  hphs::BatchConfig c = hphs::load_batch(a.config);
  std::string out = a.out.empty() ? "results/" + c.name : a.out;
  if (!a.emit.empty()) {
    // The command lines only; the runs themselves check their folders.
    hphs::check_output_file("--emit-jobs", a.emit, a.overwrite);
    std::vector<hphs::BatchJob> jobs =
        hphs::batch_jobs(c, self_exe(), hphs::checked_output_path("--out", out), a.overwrite);
    hphs::write_file_atomic(a.emit, hphs::emit_jobs(jobs));
    std::printf("%zu commands written to %s\n", jobs.size(), a.emit.c_str());
    return exit_code(ExitCode::kComplete);
  }
  hphs::BatchDir dir("--out", out, a.resume, a.overwrite);
  std::vector<hphs::BatchJob> jobs = hphs::batch_jobs(c, self_exe(), dir.path(), a.overwrite);
  hphs::BatchOptions o;
  o.jobs = a.jobs;
  o.resume = a.resume;
  o.progress_bar = isatty(STDERR_FILENO);
  hphs::BatchOutcome r = hphs::run_batch(jobs, o);
  if (r.signal) return r.signal == SIGINT ? exit_code(ExitCode::kSigint) : exit_code(ExitCode::kSigterm);
  std::string table = hphs::aggregate(dir.path());
  const bool plotted = plot(dir.path());
  std::printf("table: %s\n", table.c_str());
  return r.failed || r.held || !plotted ? exit_code(ExitCode::kError) : exit_code(ExitCode::kComplete);
}

// One line for the user, whatever went wrong.
std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

struct PlannersArgs {
  std::vector<std::string> plugins;
  bool list = false;
  std::string options_of;
};

int cmd_planners(const PlannersArgs& a) {
  for (const std::string& p : a.plugins) hphs::load_plugin(p, "--plugin");
  const hphs::PlannerRegistry& registry = hphs::planner_registry();
  if (!a.options_of.empty()) {
    const hphs::PlannerEntry& e = registry.require(a.options_of, "--options");
    std::printf("%s", registry.options_yaml(e.name, e.defaults).c_str());
  } else if (a.list) {
    for (const std::string& n : registry.table_order()) std::printf("%s\n", n.c_str());
  } else {
    for (const hphs::PlannerEntry* e : registry.entries()) {
      std::printf("%-12s %s%s\n", e->name.c_str(), e->summary.c_str(),
                  e->origin == "built-in" ? "" : (" [" + e->origin + "]").c_str());
      for (const hphs::PlannerVariant& v : e->variants) {
        std::printf("  %-10s %s (a label in batch files)\n", v.label.c_str(), v.summary.c_str());
      }
    }
    // Python planners are not registered until a run names one, so the
    // form that names them is listed instead (README "Python").
    std::printf("%-12s %s\n", "py:M:Class", "a planner written in Python: class Class of module M (or file M.py)");
  }
  return exit_code(ExitCode::kComplete);
}

int cmd_aggregate(const std::string& dir) {
  std::printf("table: %s\n", hphs::aggregate(dir).c_str());
  return plot(dir) ? exit_code(ExitCode::kComplete) : exit_code(ExitCode::kError);
}

struct CheckArgs {
  std::string limits;
  std::vector<std::string> dirs;
};

int cmd_check(const CheckArgs& a) {
  // Several folders check as one: the committed reproduction is
  // results/paper plus results/python (the Python example planner). A run
  // that two folders hold (results/python's C++ frontier beside the
  // example) counts once, from the first folder named.
  std::vector<hphs::RunRecord> runs;
  std::set<std::tuple<std::string, std::string, std::string, long>> seen;
  for (const std::string& dir : a.dirs) {
    for (hphs::RunRecord& run : hphs::collect_runs(dir)) {
      if (seen.emplace(run.robot, run.scene, run.planner, run.seed).second) runs.push_back(std::move(run));
    }
  }
  hphs::RegressionCheck result = hphs::check_regression(runs, a.limits);
  for (const std::string& p : result.problems) std::fprintf(stderr, "REGRESSION %s\n", p.c_str());
  std::printf("%zu runs checked against %s: %zu problem(s)\n", result.checked, a.limits.c_str(),
              result.problems.size());
  return result.problems.empty() ? exit_code(ExitCode::kComplete) : exit_code(ExitCode::kRegression);
}

struct GenerateArgs {
  hphs::GenerateOptions world;
  std::string size = "30x20";
  std::string seed = "1";
  std::string robot;  // a preset name or file: the hazards' corridor and slit are sized for it
  std::string out;
  bool overwrite = false;
};

int cmd_generate(GenerateArgs a) {
  a.world.seed = hphs::parse_seed(a.seed, "--seed");
  double w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(a.size.c_str(), "%lf%c%lf%c", &w, &x, &h, &extra) != 3 || x != 'x' || !(w > 0) || !(h > 0) ||
      !std::isfinite(w) || !std::isfinite(h) || w > hphs::kMaxSceneExtentM || h > hphs::kMaxSceneExtentM) {
    throw hphs::InputError("--size: expected WxH in metres, each in (0, 1000], e.g. 30x20, got '" + a.size + "'");
  }
  a.world.width_m = w;
  a.world.height_m = h;
  if (!a.robot.empty()) {
    hphs::ConfigSources sources;
    a.world.robot_radius_m = hphs::load_run_config(a.robot, {}, &sources).robot.radius_m;
  }
  hphs::check_output_file("--out", a.out, a.overwrite);
  hphs::World world = hphs::generate_world(a.world);
  hphs::save_world(world, a.out,
                   "generated by: hphs-sim generate --kind " + a.world.kind + " --seed " +
                       std::to_string(a.world.seed) + " --size " + a.size +
                       (a.robot.empty() ? "" : " --robot " + a.robot));
  std::printf("%s: %s, %zu primitives\n", a.out.c_str(), world.name.c_str(), world.primitives.size());
  return exit_code(ExitCode::kComplete);
}

struct ConvertArgs {
  std::string in, out, start;
  std::vector<std::string> model_paths;
  bool overwrite = false;
};

int cmd_convert(const ConvertArgs& a) {
  hphs::SceneOptions scene;
  if (!a.start.empty()) scene.start = hphs::parse_start(a.start, "--start");
  scene.model_paths = a.model_paths;
  hphs::check_output_file("out", a.out, a.overwrite);
  std::vector<std::string> notes;
  hphs::World world = hphs::load_scene(a.in, scene, &notes);
  std::string header = "converted by: hphs-sim convert " + a.in;
  for (const std::string& n : notes) {
    std::fprintf(stderr, "hphs-sim: note: %s\n", n.c_str());
    header += "\n# skipped: " + n;
  }
  hphs::save_world(world, a.out, header);  // atomic
  std::printf("%s: %s, %zu primitives, start (%.3f, %.3f, %.3f)\n", a.out.c_str(), world.name.c_str(),
              world.primitives.size(), world.start.x, world.start.y, world.start.yaw);
  return exit_code(ExitCode::kComplete);
}

// The options of each subcommand, bound to its arguments.

CLI::App* add_run(CLI::App& app, RunArgs* a) {
  CLI::App* c = app.add_subcommand("run", "explore one world with one planner and seed");
  c->footer(hphs::kExitCodeHelp);
  c->add_option("--world", a->world, "scene: world YAML, map_server map.yaml or SDF .world")->required();
  c->add_option("--start", a->start, "start pose x,y[,yaw] (m, m, rad) instead of the scene's");
  c->add_option("--model-path", a->model_paths, kModelPathHelp)->allow_extra_args(false);
  c->add_option("--plugin", a->plugins,
                "planner plugin (a shared library, planner/common/plugin.h) whose planners --planner may name (repeatable)")
      ->allow_extra_args(false);
  c->add_option("--planner", a->planner,
                "planner: " + hphs::planner_registry().names_text() +
                    ", a --plugin's (hphs-sim planners), or a Python class: py:module:Class");
  std::string robots;
  for (const std::string& n : hphs::robot_names()) robots += (robots.empty() ? "" : ", ") + n;
  c->add_option("--robot", a->robot,
                "robot preset (configs/robots/): " + robots +
                    ", or a preset file; applied before --config; robot-dependent values follow it unless set");
  c->add_option("--config", a->configs, "config file(s) applied in order over the defaults (and --robot)");
  c->add_option("--seed", a->seed, "seed of the sensor noise")->check(seed_text());
  c->add_option("--max-time", a->max_time_s, "simulated-time limit in seconds (default: sim.max_time_s, derived: max(3600 m, the scene's box area / 1 m) at the robot's top speed; 1800 for the paper's robot on the paper's scenes)")
      ->check(number_in({0.0, 86400.0, true}))
      ->default_str("1800");
  c->add_option("--out", a->out, "output folder (must not exist, see --overwrite)");
  c->add_flag("--overwrite", a->overwrite,
              "replace earlier hphs-sim outputs at --out, --debug-dir and --video (only ones hphs-sim wrote)");
  c->add_option("--video", a->video, "also write an MP4 of the exploration (a frame every 0.5 s)");
  CLI::Option* debug_dir = c->add_option("--debug-dir", a->debug_dir,
                                         "write the planner's state per cycle (cycles.jsonl) and overlay frames (PNG) here");
  c->add_option("--debug-every", a->debug_every_s, "simulated seconds between --debug-dir frames")
      ->check(number_in({0.0, 86400.0, true}))
      ->needs(debug_dir);
  c->add_flag("--quiet", a->quiet, "no progress line and no result line");
  c->add_flag("--allow-open", a->allow_open,
              "run a scene without enclosing walls (its completion is then against an open area)");
  c->add_flag("--no-render", a->no_render, "leave map.png out of --out (sweeps where nobody looks at the maps)");
  return c;
}

CLI::App* add_batch(CLI::App& app, BatchArgs* a) {
  CLI::App* c = app.add_subcommand("batch", "run every scene x planner x seed of a batch file");
  c->footer(hphs::kExitCodeHelp);
  c->add_option("config", a->config, "batch file (configs/paper.yaml)")->required();
  c->add_option("--jobs", a->jobs, "runs at a time (0: the machine's cores)")->check(CLI::Range(0, 1024));
  c->add_option("--out", a->out, "output folder (default: results/<batch name>)");
  CLI::Option* resume = c->add_flag("--resume", a->resume, "only the runs whose folder is missing");
  c->add_flag("--overwrite", a->overwrite, "run every seed again, replacing earlier runs")->excludes(resume);
  c->add_option("--emit-jobs", a->emit, "write one command line per run instead of running");
  return c;
}

CLI::App* add_aggregate(CLI::App& app, std::string* dir) {
  CLI::App* c = app.add_subcommand("aggregate", "summary.csv, table.md and figures of a batch folder");
  c->add_option("dir", *dir, "a folder with runs/<scene>/<planner>/seed-<k>/")->required();
  return c;
}

CLI::App* add_planners(CLI::App& app, PlannersArgs* a) {
  CLI::App* c = app.add_subcommand("planners", "the planners this hphs-sim can run, with any plugins");
  c->add_option("--plugin", a->plugins, "planner plugin to load first (repeatable)")->allow_extra_args(false);
  CLI::Option* list =
      c->add_flag("--list", a->list, "only the names and variant labels, one a line, in the tables' order");
  c->add_option("--options", a->options_of, "print a planner's options with their defaults (a config section)")
      ->excludes(list);
  return c;
}

CLI::App* add_check(CLI::App& app, CheckArgs* a) {
  CLI::App* c = app.add_subcommand("check", "compare a batch folder with regression limits (exit 5 if broken)");
  c->add_option("limits", a->limits, "results/regression.yaml")->required();
  c->add_option("dir", a->dirs, "folders with runs/ (results/paper results/python)")->required();
  return c;
}

CLI::App* add_generate(CLI::App& app, GenerateArgs* a) {
  CLI::App* c =
      app.add_subcommand("generate", "write a generated world (a maze, rooms joined by doors, or a hall of hazards)");
  c->add_option("--kind", a->world.kind, "maze, rooms or hazards")->required();
  c->add_option("--seed", a->seed, "the same seed gives the same world")->check(seed_text());
  c->add_option("--size", a->size, "width x height in metres, e.g. 30x20");
  c->add_option("--robot", a->robot,
                "NAME|FILE: a robot preset; a hazards world's corridor (0.2 to 0.4 m wider) and slit (narrower) "
                "are sized for its body (default: the paper's robot)");
  c->add_option("--out", a->out, "world file to write")->required();
  c->add_flag("--overwrite", a->overwrite, "replace an existing file");
  return c;
}

CLI::App* add_convert(CLI::App& app, ConvertArgs* a) {
  CLI::App* c = app.add_subcommand("convert", "turn an SDF world or a map_server map into a world YAML");
  c->add_option("in", a->in, "SDF .world, map_server map.yaml or world YAML")->required();
  c->add_option("out", a->out, "world YAML to write")->required();
  c->add_option("--start", a->start, "start pose x,y[,yaw] (m, m, rad) instead of the scene's");
  c->add_option("--model-path", a->model_paths, kModelPathHelp)->allow_extra_args(false);
  c->add_flag("--overwrite", a->overwrite, "replace an existing file");
  return c;
}

// Runs a command; every error it throws becomes one line on stderr and the
// exit code app/exit_codes.h gives it.
int guarded(const std::function<int()>& command) {
  try {
    return command();
  } catch (const hphs::InputError& e) {
    std::fprintf(stderr, "hphs-sim: %s\n", one_line(e.what()).c_str());
    return g_signal ? interrupted_code() : exit_code(ExitCode::kInput);
  } catch (const hphs::OutputError& e) {
    std::fprintf(stderr, "hphs-sim: error: %s\n", one_line(e.what()).c_str());
    return exit_code(ExitCode::kError);
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "hphs-sim: error: %s\n", one_line(e.what()).c_str());
    return exit_code(ExitCode::kError);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "hphs-sim: error: out of memory\n");
    return exit_code(ExitCode::kError);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hphs-sim: internal error: %s\n", one_line(e.what()).c_str());
    return exit_code(ExitCode::kError);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hphs-sim: headless 2.5-D exploration simulator for the HPHS paper's scenes"};
  app.require_subcommand(1);
  app.footer(hphs::kExitCodeHelp);
  app.option_defaults()->always_capture_default();
  RunArgs run;
  BatchArgs batch;
  std::string aggregate_dir;
  PlannersArgs planners;
  CheckArgs check;
  GenerateArgs generate;
  ConvertArgs convert;
  // Each subcommand with the command it runs once parsed.
  const std::vector<std::pair<CLI::App*, std::function<int()>>> commands = {
      {add_run(app, &run), [&] { return cmd_run(run); }},
      {add_batch(app, &batch), [&] { return cmd_batch(batch); }},
      {add_aggregate(app, &aggregate_dir), [&] { return cmd_aggregate(aggregate_dir); }},
      {add_planners(app, &planners), [&] { return cmd_planners(planners); }},
      {add_check(app, &check), [&] { return cmd_check(check); }},
      {add_generate(app, &generate), [&] { return cmd_generate(generate); }},
      {add_convert(app, &convert), [&] { return cmd_convert(convert); }},
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return exit_code(ExitCode::kInput);
  }
  for (const auto& [subcommand, command] : commands) {
    if (subcommand->parsed()) return guarded(command);
  }
  return exit_code(ExitCode::kError);
}
