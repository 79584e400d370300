// hphs-sim: the command line.
//
//   hphs-sim run --world FILE [--planner NAME] [--config FILE]... [--seed N]
//                [--max-time S] [--out DIR] [--video FILE.mp4]
//                [--debug-dir DIR [--debug-every S]] [--quiet]
//   hphs-sim batch CONFIG [--jobs N] [--out DIR] [--resume] [--emit-jobs FILE]
//   hphs-sim aggregate DIR
//   hphs-sim check REGRESSION.yaml DIR
//   hphs-sim generate --kind maze|rooms [--seed N] [--size WxH] --out FILE
//   hphs-sim convert IN OUT [--start x,y[,yaw]]
//
// --world and convert's IN take a world YAML, a ROS map_server map.yaml or
// a Gazebo SDF .world (sim/import/scene.h).
//
// Exit codes: 0 complete, 3 timeout, 4 stuck, 2 bad input or usage,
// 1 internal error, 130 / 143 interrupted by SIGINT / SIGTERM.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "app/aggregate.h"
#include "app/batch.h"
#include "app/config.h"
#include "app/debug_dump.h"
#include "app/outputs.h"
#include "app/render/map_render.h"
#include "app/runner.h"
#include "app/video.h"
#include "sim/generate.h"
#include "sim/import/scene.h"
#include "sim/world.h"
#include "sim/yaml_reader.h"

namespace {

constexpr int kExitComplete = 0;
constexpr int kExitInternal = 1;
constexpr int kExitInput = 2;
constexpr int kExitTimeout = 3;
constexpr int kExitStuck = 4;

constexpr const char* kModelPathHelp =
    "folder of Gazebo models for model:// URIs (repeatable; searched before GZ_SIM_RESOURCE_PATH, "
    "IGN_GAZEBO_RESOURCE_PATH, GAZEBO_MODEL_PATH)";

std::atomic<int> g_signal{0};

void on_signal(int sig) { g_signal = sig; }

int exit_code_for(const std::string& status) {
  if (status == "complete") return kExitComplete;
  if (status == "timeout") return kExitTimeout;
  if (status == "stuck") return kExitStuck;
  return kExitInternal;
}

struct RunArgs {
  std::string world;
  std::string start;
  std::vector<std::string> model_paths;
  std::string planner = "frontier";
  std::vector<std::string> configs;
  uint64_t seed = 1;
  double max_time_s = -1;
  std::string out;
  std::string video;
  std::string debug_dir;
  double debug_every_s = 5.0;
  bool quiet = false;
};

int cmd_run(const RunArgs& a) {
  hphs::SceneOptions scene;
  if (!a.start.empty()) scene.start = hphs::parse_start(a.start, "--start");
  scene.model_paths = a.model_paths;
  hphs::World world = hphs::load_scene(a.world, scene);
  hphs::RunConfig config;
  for (const std::string& c : a.configs) hphs::apply_config_file(c, &config);
  if (a.max_time_s > 0) config.sim.max_time_s = a.max_time_s;
  hphs::validate_config(config, "command line");
  hphs::check_planner_name(a.planner);  // before the run

  const bool tty = !a.quiet && isatty(STDERR_FILENO);
  auto progress = [&](const hphs::Progress& p) {
    if (!tty) return;
    std::fprintf(stderr, "\r%s/%s seed %llu  t %7.1f s  completion %5.1f %%  distance %7.1f m ",
                 world.name.c_str(), a.planner.c_str(), static_cast<unsigned long long>(a.seed), p.t,
                 100.0 * p.completion, p.distance_m);
    std::fflush(stderr);
  };
  const std::string label = world.name + " | " + a.planner + " | seed " + std::to_string(a.seed);
  std::unique_ptr<hphs::VideoRecorder> video;
  if (!a.video.empty()) video = std::make_unique<hphs::VideoRecorder>(a.video, world, label);
  std::unique_ptr<hphs::DebugRecorder> debug;
  if (!a.debug_dir.empty()) debug = std::make_unique<hphs::DebugRecorder>(a.debug_dir, world, label, a.debug_every_s);
  std::function<void(const hphs::CycleView&)> on_cycle;
  if (video || debug) {
    on_cycle = [&](const hphs::CycleView& v) {
      if (video) video->on_cycle(v);
      if (debug) debug->on_cycle(v);
    };
  }
  // The renderer gets ready on the other core while the run simulates.
  std::optional<hphs::RenderWarmUp> warm_up;
  if (!a.out.empty()) warm_up.emplace();
  hphs::RunResult r = hphs::run_exploration(world, config, a.planner, a.seed, progress,
                                            [] { return g_signal.load() != 0; }, on_cycle);
  video.reset();  // closes the file
  if (tty) std::fprintf(stderr, "\n");
  if (g_signal) {
    if (!a.video.empty()) std::remove(a.video.c_str());  // a cut video is half-written
    if (debug) debug->discard();
    std::fprintf(stderr, "hphs-sim: interrupted; nothing written\n");
    return g_signal == SIGINT ? 130 : 143;
  }
  if (warm_up) warm_up->wait();
  if (!a.out.empty()) hphs::write_run(r, world, a.out);
  if (debug) debug->finish(r);
  const hphs::RunSummary& s = r.summary;
  if (!a.quiet) {
    std::printf("%s %s seed %llu: %s, completion %.2f %%, distance %.1f m, time %.1f s, RTF %.0f\n",
                s.scene.c_str(), s.planner.c_str(), static_cast<unsigned long long>(s.seed),
                s.status.c_str(), 100.0 * s.completion, s.distance_m, s.sim_time_s,
                r.timing.real_time_factor);
  }
  return exit_code_for(s.status);
}

std::string self_exe() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("hphs-sim") : p.string();
}

// Figures through Debian's matplotlib, when it is there.
void plot(const std::string& dir) {
  std::filesystem::path script =
      std::filesystem::path(self_exe()).parent_path().parent_path() / "scripts" / "plot_runs.py";
  if (!std::filesystem::exists(script) || !std::filesystem::exists("/usr/bin/python3")) return;
  std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + dir + "'";
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "hphs-sim: the figures were not made (%s)\n", cmd.c_str());
}

struct BatchArgs {
  std::string config;
  int jobs = 0;
  std::string out;
  bool resume = false;
  std::string emit;
};

int cmd_batch(const BatchArgs& a) {
  hphs::BatchConfig c = hphs::load_batch(a.config);
  std::string out = a.out.empty() ? "results/" + c.name : a.out;
  std::vector<hphs::BatchJob> jobs = hphs::batch_jobs(c, self_exe(), out);
  if (!a.emit.empty()) {
    std::ofstream f(a.emit);
    f << hphs::emit_jobs(jobs);
    if (!f) throw std::runtime_error(a.emit + ": cannot write");
    std::printf("%zu commands written to %s\n", jobs.size(), a.emit.c_str());
    return 0;
  }
  hphs::BatchOptions o;
  o.jobs = a.jobs;
  o.resume = a.resume;
  o.progress_bar = isatty(STDERR_FILENO);
  hphs::BatchOutcome r = hphs::run_batch(jobs, o);
  if (r.signal) return r.signal == SIGINT ? 130 : 143;
  std::string table = hphs::aggregate(out);
  plot(out);
  std::printf("table: %s\n", table.c_str());
  return r.failed ? kExitInternal : 0;
}

}  // namespace

int main(int argc, char** argv) {
  // From the start, so a signal during loading still ends the run cleanly.
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  CLI::App app{"hphs-sim: headless 2.5-D exploration simulator for the HPHS paper's scenes"};
  app.require_subcommand(1);
  RunArgs run;
  CLI::App* run_cmd = app.add_subcommand("run", "explore one world with one planner and seed");
  run_cmd->add_option("--world", run.world, "scene: world YAML, map_server map.yaml or SDF .world")->required();
  run_cmd->add_option("--start", run.start, "start pose x,y[,yaw] (m, m, rad) instead of the scene's");
  run_cmd->add_option("--model-path", run.model_paths, kModelPathHelp)->allow_extra_args(false);
  run_cmd->add_option("--planner", run.planner, "planner: hphs, frontier, tdle, tare or oracle (default frontier)");
  run_cmd->add_option("--config", run.configs, "config file(s) applied in order over the defaults");
  run_cmd->add_option("--seed", run.seed, "seed of the sensor noise");
  run_cmd->add_option("--max-time", run.max_time_s, "simulated-time limit in seconds")
      ->check(CLI::PositiveNumber);
  run_cmd->add_option("--out", run.out, "output folder");
  run_cmd->add_option("--video", run.video, "also write an MP4 of the exploration (a frame every 0.5 s)");
  CLI::Option* debug_dir = run_cmd->add_option("--debug-dir", run.debug_dir,
                      "write the planner's state per cycle (cycles.jsonl) and overlay frames (PNG) here");
  run_cmd->add_option("--debug-every", run.debug_every_s, "simulated seconds between --debug-dir frames (default 5)")
      ->check(CLI::PositiveNumber)
      ->needs(debug_dir);
  run_cmd->add_flag("--quiet", run.quiet, "no progress line and no result line");
  BatchArgs batch;
  CLI::App* batch_cmd = app.add_subcommand("batch", "run every scene x planner x seed of a batch file");
  batch_cmd->add_option("config", batch.config, "batch file (configs/paper.yaml)")->required();
  batch_cmd->add_option("--jobs", batch.jobs, "runs at a time (default: the machine's cores)")
      ->check(CLI::PositiveNumber);
  batch_cmd->add_option("--out", batch.out, "output folder (default: results/<batch name>)");
  batch_cmd->add_flag("--resume", batch.resume, "only the runs whose folder is missing");
  batch_cmd->add_option("--emit-jobs", batch.emit, "write one command line per run instead of running");
  std::string agg_dir;
  CLI::App* agg_cmd = app.add_subcommand("aggregate", "summary.csv, table.md and figures of a batch folder");
  agg_cmd->add_option("dir", agg_dir, "a folder with runs/<scene>/<planner>/seed-<k>/")->required();
  std::string check_file, check_dir;
  CLI::App* check_cmd = app.add_subcommand("check", "compare a batch folder with regression limits");
  check_cmd->add_option("limits", check_file, "results/regression.yaml")->required();
  check_cmd->add_option("dir", check_dir, "a folder with runs/")->required();
  hphs::GenerateOptions gen;
  std::string gen_size = "30x20", gen_out;
  CLI::App* gen_cmd = app.add_subcommand("generate", "write a generated world (a maze, or rooms joined by doors)");
  gen_cmd->add_option("--kind", gen.kind, "maze or rooms")->required();
  gen_cmd->add_option("--seed", gen.seed, "the same seed gives the same world");
  gen_cmd->add_option("--size", gen_size, "width x height in metres, e.g. 30x20");
  gen_cmd->add_option("--out", gen_out, "world file to write")->required();
  std::string conv_in, conv_out, conv_start;
  std::vector<std::string> conv_model_paths;
  CLI::App* conv_cmd = app.add_subcommand("convert", "turn an SDF world or a map_server map into a world YAML");
  conv_cmd->add_option("in", conv_in, "SDF .world, map_server map.yaml or world YAML")->required();
  conv_cmd->add_option("out", conv_out, "world YAML to write")->required();
  conv_cmd->add_option("--start", conv_start, "start pose x,y[,yaw] (m, m, rad) instead of the scene's");
  conv_cmd->add_option("--model-path", conv_model_paths, kModelPathHelp)->allow_extra_args(false);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitInput;
  }
  try {
    if (run_cmd->parsed()) return cmd_run(run);
    if (batch_cmd->parsed()) return cmd_batch(batch);
    if (agg_cmd->parsed()) {
      std::printf("table: %s\n", hphs::aggregate(agg_dir).c_str());
      plot(agg_dir);
      return 0;
    }
    if (gen_cmd->parsed()) {
      double w = 0, h = 0;
      char x = 0, extra = 0;
      if (std::sscanf(gen_size.c_str(), "%lf%c%lf%c", &w, &x, &h, &extra) != 3 || x != 'x' || !(w > 0) || !(h > 0) ||
          !std::isfinite(w) || !std::isfinite(h)) {
        throw hphs::InputError("--size: expected WxH in metres, e.g. 30x20, got '" + gen_size + "'");
      }
      gen.width_m = w;
      gen.height_m = h;
      hphs::World world = hphs::generate_world(gen);
      hphs::save_world(world, gen_out,
                       "generated by: hphs-sim generate --kind " + gen.kind + " --seed " + std::to_string(gen.seed) +
                           " --size " + gen_size);
      std::printf("%s: %s, %zu primitives\n", gen_out.c_str(), world.name.c_str(), world.primitives.size());
      return 0;
    }
    if (conv_cmd->parsed()) {
      hphs::SceneOptions scene;
      if (!conv_start.empty()) scene.start = hphs::parse_start(conv_start, "--start");
      scene.model_paths = conv_model_paths;
      std::vector<std::string> notes;
      hphs::World world = hphs::load_scene(conv_in, scene, &notes);
      std::string header = "converted by: hphs-sim convert " + conv_in;
      for (const std::string& n : notes) {
        std::fprintf(stderr, "hphs-sim: note: %s\n", n.c_str());
        header += "\n# skipped: " + n;
      }
      // Written beside the target and renamed, so OUT is whole or absent.
      std::string tmp = conv_out + ".partial";
      hphs::save_world(world, tmp, header);
      std::filesystem::rename(tmp, conv_out);
      std::printf("%s: %s, %zu primitives, start (%.3f, %.3f, %.3f)\n", conv_out.c_str(), world.name.c_str(),
                  world.primitives.size(), world.start.x, world.start.y, world.start.yaw);
      return 0;
    }
    if (check_cmd->parsed()) {
      std::vector<hphs::RunRecord> runs = hphs::collect_runs(check_dir);
      std::vector<std::string> problems = hphs::check_regression(runs, check_file);
      for (const std::string& p : problems) std::fprintf(stderr, "REGRESSION %s\n", p.c_str());
      std::printf("%zu runs checked against %s: %zu problem(s)\n", runs.size(), check_file.c_str(), problems.size());
      return problems.empty() ? 0 : 5;
    }
  } catch (const hphs::InputError& e) {
    std::fprintf(stderr, "hphs-sim: %s\n", e.what());
    return kExitInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hphs-sim: error: %s\n", e.what());
    return kExitInternal;
  }
  return kExitInternal;
}
