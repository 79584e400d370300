// hphs-sim: the command line.
//
//   hphs-sim run --world FILE [--plugin FILE.so]... [--planner NAME] [--robot NAME|FILE] [--config FILE]... [--seed N]
//                [--max-time S] [--out DIR] [--overwrite] [--video FILE.mp4]
//                [--debug-dir DIR [--debug-every S]] [--quiet]
//   hphs-sim batch CONFIG [--jobs N] [--out DIR] [--resume | --overwrite] [--emit-jobs FILE]
//   hphs-sim aggregate DIR
//   hphs-sim planners [--plugin FILE.so]... [--list | --options NAME]
//   hphs-sim check REGRESSION.yaml DIR
//   hphs-sim generate --kind maze|rooms [--seed N] [--size WxH] --out FILE [--overwrite]
//   hphs-sim convert IN OUT [--start x,y[,yaw]] [--overwrite]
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

void on_signal(int sig) { g_signal = sig; }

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
  hphs::RunConfig config = hphs::load_run_config(a.robot, a.configs, &sources);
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
  // The renderer gets ready on the other core while the run simulates.
  std::optional<hphs::RenderWarmUp> warm_up;
  if (out && !a.no_render) warm_up.emplace();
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
  if (warm_up) warm_up->wait();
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hphs-sim: headless 2.5-D exploration simulator for the HPHS paper's scenes"};
  app.require_subcommand(1);
  app.footer(hphs::kExitCodeHelp);
  app.option_defaults()->always_capture_default();
  RunArgs run;
  CLI::App* run_cmd = app.add_subcommand("run", "explore one world with one planner and seed");
  run_cmd->footer(hphs::kExitCodeHelp);
  run_cmd->add_option("--world", run.world, "scene: world YAML, map_server map.yaml or SDF .world")->required();
  run_cmd->add_option("--start", run.start, "start pose x,y[,yaw] (m, m, rad) instead of the scene's");
  run_cmd->add_option("--model-path", run.model_paths, kModelPathHelp)->allow_extra_args(false);
  run_cmd->add_option("--plugin", run.plugins,
                      "planner plugin (a shared library, planner/common/plugin.h) whose planners --planner may name (repeatable)")
      ->allow_extra_args(false);
  run_cmd->add_option("--planner", run.planner,
                      "planner: " + hphs::planner_registry().names_text() +
                          ", a --plugin's (hphs-sim planners), or a Python class: py:module:Class");
  std::string robots;
  for (const std::string& n : hphs::robot_names()) robots += (robots.empty() ? "" : ", ") + n;
  run_cmd->add_option("--robot", run.robot,
                      "robot preset (configs/robots/): " + robots +
                          ", or a preset file; applied before --config; robot-dependent values follow it unless set");
  run_cmd->add_option("--config", run.configs, "config file(s) applied in order over the defaults (and --robot)");
  run_cmd->add_option("--seed", run.seed, "seed of the sensor noise")->check(seed_text());
  run_cmd->add_option("--max-time", run.max_time_s, "simulated-time limit in seconds (default: sim.max_time_s, 1800)")
      ->check(number_in({0.0, 86400.0, true}))
      ->default_str("1800");
  run_cmd->add_option("--out", run.out, "output folder (must not exist, see --overwrite)");
  run_cmd->add_flag("--overwrite", run.overwrite,
                    "replace earlier hphs-sim outputs at --out, --debug-dir and --video (only ones hphs-sim wrote)");
  run_cmd->add_option("--video", run.video, "also write an MP4 of the exploration (a frame every 0.5 s)");
  CLI::Option* debug_dir = run_cmd->add_option("--debug-dir", run.debug_dir,
                      "write the planner's state per cycle (cycles.jsonl) and overlay frames (PNG) here");
  run_cmd->add_option("--debug-every", run.debug_every_s, "simulated seconds between --debug-dir frames")
      ->check(number_in({0.0, 86400.0, true}))
      ->needs(debug_dir);
  run_cmd->add_flag("--quiet", run.quiet, "no progress line and no result line");
  run_cmd->add_flag("--allow-open", run.allow_open,
                    "run a scene without enclosing walls (its completion is then against an open area)");
  run_cmd->add_flag("--no-render", run.no_render, "leave map.png out of --out (sweeps where nobody looks at the maps)");
  BatchArgs batch;
  CLI::App* batch_cmd = app.add_subcommand("batch", "run every scene x planner x seed of a batch file");
  batch_cmd->footer(hphs::kExitCodeHelp);
  batch_cmd->add_option("config", batch.config, "batch file (configs/paper.yaml)")->required();
  batch_cmd->add_option("--jobs", batch.jobs, "runs at a time (0: the machine's cores)")
      ->check(CLI::Range(0, 1024));
  batch_cmd->add_option("--out", batch.out, "output folder (default: results/<batch name>)");
  CLI::Option* resume = batch_cmd->add_flag("--resume", batch.resume, "only the runs whose folder is missing");
  batch_cmd->add_flag("--overwrite", batch.overwrite, "run every seed again, replacing earlier runs")->excludes(resume);
  batch_cmd->add_option("--emit-jobs", batch.emit, "write one command line per run instead of running");
  std::string agg_dir;
  CLI::App* agg_cmd = app.add_subcommand("aggregate", "summary.csv, table.md and figures of a batch folder");
  agg_cmd->add_option("dir", agg_dir, "a folder with runs/<scene>/<planner>/seed-<k>/")->required();
  std::vector<std::string> list_plugins;
  bool list_labels = false;
  std::string options_of;
  CLI::App* planners_cmd = app.add_subcommand("planners", "the planners this hphs-sim can run, with any plugins");
  planners_cmd->add_option("--plugin", list_plugins, "planner plugin to load first (repeatable)")->allow_extra_args(false);
  CLI::Option* list_opt =
      planners_cmd->add_flag("--list", list_labels, "only the names and variant labels, one a line, in the tables' order");
  planners_cmd->add_option("--options", options_of, "print a planner's options with their defaults (a config section)")
      ->excludes(list_opt);
  std::string check_file;
  std::vector<std::string> check_dirs;
  CLI::App* check_cmd = app.add_subcommand("check", "compare a batch folder with regression limits (exit 5 if broken)");
  check_cmd->add_option("limits", check_file, "results/regression.yaml")->required();
  check_cmd->add_option("dir", check_dirs, "folders with runs/ (results/paper results/python)")->required();
  hphs::GenerateOptions gen;
  std::string gen_size = "30x20", gen_out, gen_seed = "1";
  bool gen_overwrite = false;
  CLI::App* gen_cmd = app.add_subcommand("generate", "write a generated world (a maze, rooms joined by doors, or a hall of hazards)");
  gen_cmd->add_option("--kind", gen.kind, "maze, rooms or hazards")->required();
  gen_cmd->add_option("--seed", gen_seed, "the same seed gives the same world")->check(seed_text());
  gen_cmd->add_option("--size", gen_size, "width x height in metres, e.g. 30x20");
  gen_cmd->add_option("--out", gen_out, "world file to write")->required();
  gen_cmd->add_flag("--overwrite", gen_overwrite, "replace an existing file");
  std::string conv_in, conv_out, conv_start;
  std::vector<std::string> conv_model_paths;
  bool conv_overwrite = false;
  CLI::App* conv_cmd = app.add_subcommand("convert", "turn an SDF world or a map_server map into a world YAML");
  conv_cmd->add_option("in", conv_in, "SDF .world, map_server map.yaml or world YAML")->required();
  conv_cmd->add_option("out", conv_out, "world YAML to write")->required();
  conv_cmd->add_option("--start", conv_start, "start pose x,y[,yaw] (m, m, rad) instead of the scene's");
  conv_cmd->add_option("--model-path", conv_model_paths, kModelPathHelp)->allow_extra_args(false);
  conv_cmd->add_flag("--overwrite", conv_overwrite, "replace an existing file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return exit_code(ExitCode::kInput);
  }
  try {
    if (run_cmd->parsed()) return cmd_run(run);
    if (batch_cmd->parsed()) return cmd_batch(batch);
    if (planners_cmd->parsed()) {
      for (const std::string& p : list_plugins) hphs::load_plugin(p, "--plugin");
      const hphs::PlannerRegistry& registry = hphs::planner_registry();
      if (!options_of.empty()) {
        const hphs::PlannerEntry& e = registry.require(options_of, "--options");
        std::printf("%s", registry.options_yaml(e.name, e.defaults).c_str());
      } else if (list_labels) {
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
    if (agg_cmd->parsed()) {
      std::printf("table: %s\n", hphs::aggregate(agg_dir).c_str());
      return plot(agg_dir) ? exit_code(ExitCode::kComplete) : exit_code(ExitCode::kError);
    }
    if (gen_cmd->parsed()) {
      gen.seed = hphs::parse_seed(gen_seed, "--seed");
      double w = 0, h = 0;
      char x = 0, extra = 0;
      if (std::sscanf(gen_size.c_str(), "%lf%c%lf%c", &w, &x, &h, &extra) != 3 || x != 'x' || !(w > 0) || !(h > 0) ||
          !std::isfinite(w) || !std::isfinite(h) || w > hphs::kMaxSceneExtentM || h > hphs::kMaxSceneExtentM) {
        throw hphs::InputError("--size: expected WxH in metres, each in (0, 1000], e.g. 30x20, got '" + gen_size + "'");
      }
      gen.width_m = w;
      gen.height_m = h;
      hphs::check_output_file("--out", gen_out, gen_overwrite);
      hphs::World world = hphs::generate_world(gen);
      hphs::save_world(world, gen_out,
                       "generated by: hphs-sim generate --kind " + gen.kind + " --seed " + std::to_string(gen.seed) +
                           " --size " + gen_size);
      std::printf("%s: %s, %zu primitives\n", gen_out.c_str(), world.name.c_str(), world.primitives.size());
      return exit_code(ExitCode::kComplete);
    }
    if (conv_cmd->parsed()) {
      hphs::SceneOptions scene;
      if (!conv_start.empty()) scene.start = hphs::parse_start(conv_start, "--start");
      scene.model_paths = conv_model_paths;
      hphs::check_output_file("out", conv_out, conv_overwrite);
      std::vector<std::string> notes;
      hphs::World world = hphs::load_scene(conv_in, scene, &notes);
      std::string header = "converted by: hphs-sim convert " + conv_in;
      for (const std::string& n : notes) {
        std::fprintf(stderr, "hphs-sim: note: %s\n", n.c_str());
        header += "\n# skipped: " + n;
      }
      hphs::save_world(world, conv_out, header);  // atomic
      std::printf("%s: %s, %zu primitives, start (%.3f, %.3f, %.3f)\n", conv_out.c_str(), world.name.c_str(),
                  world.primitives.size(), world.start.x, world.start.y, world.start.yaw);
      return exit_code(ExitCode::kComplete);
    }
    if (check_cmd->parsed()) {
      // Several folders check as one: the committed reproduction is
      // results/paper plus results/python (the Python example planner). A
      // run that two folders hold (results/python's C++ frontier beside the
      // example) counts once, from the first folder named.
      std::vector<hphs::RunRecord> runs;
      std::set<std::tuple<std::string, std::string, std::string, long>> seen;
      for (const std::string& dir : check_dirs) {
        for (hphs::RunRecord& run : hphs::collect_runs(dir)) {
          if (seen.emplace(run.robot, run.scene, run.planner, run.seed).second) runs.push_back(std::move(run));
        }
      }
      hphs::RegressionCheck result = hphs::check_regression(runs, check_file);
      for (const std::string& p : result.problems) std::fprintf(stderr, "REGRESSION %s\n", p.c_str());
      std::printf("%zu runs checked against %s: %zu problem(s)\n", result.checked, check_file.c_str(),
                  result.problems.size());
      return result.problems.empty() ? exit_code(ExitCode::kComplete) : exit_code(ExitCode::kRegression);
    }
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
  return exit_code(ExitCode::kError);
}
