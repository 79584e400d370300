#include "app/batch.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sys/prctl.h>

#include <algorithm>
#include <cassert>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "app/output_dir.h"
#include "app/plugins.h"
#include "app/python_planners.h"
#include "app/robot_profile.h"
#include "app/runner.h"
#include "planner/common/registry.h"
#include "sim/truth/import/scene.h"
#include "sim/truth/world.h"
#include "sim/core/yaml_reader.h"

extern char** environ;

namespace hphs {

namespace fs = std::filesystem;

namespace {

std::string resolve(const fs::path& base, const std::string& p) {
  fs::path q(p);
  return (q.is_absolute() ? q : base / q).lexically_normal().string();
}

std::string quote(const std::string& s) {
  if (s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:,+") ==
      std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::atomic<int> g_batch_signal{0};
void on_batch_signal(int sig) { g_batch_signal = sig; }

}  // namespace

BatchConfig load_batch(const std::string& path) {
  YAML::Node root = load_yaml_file(path);
  MapReader r(root, path, "");
  const fs::path base = fs::absolute(fs::path(path)).parent_path();
  BatchConfig c;
  c.name = r.require_string("name");
  // robots: preset names (configs/robots/) or preset files relative to
  // this file; each becomes a level of runs/.
  YAML::Node robots = r.child("robots");
  if (robots) {
    if (!robots.IsSequence() || robots.size() == 0) r.fail("robots", "expected a list of robot presets (names or files)");
    for (const auto& item : robots) {
      if (!item.IsScalar()) r.fail_at(item, "robots", "each robot is a preset name or a preset file");
      const std::string text = item.Scalar();
      const bool is_path = text.find('/') != std::string::npos ||
                           (text.size() > 5 && text.substr(text.size() - 5) == ".yaml");
      BatchRobot br;
      try {
        br.file = fs::absolute(resolve_robot(is_path ? resolve(base, text) : text, "robots")).lexically_normal().string();
      } catch (const InputError& e) {
        std::string m = e.what();
        r.fail_at(item, "robots", m.substr(m.find(": ") + 2));
      }
      br.name = fs::path(br.file).stem().string();
      if (!is_folder_name(br.name)) r.fail_at(item, "robots", "the preset's name '" + br.name + "' cannot be a folder under runs/");
      for (const BatchRobot& other : c.robots) {
        if (other.name == br.name) r.fail_at(item, "robots", "robot '" + br.name + "' is listed twice");
      }
      c.robots.push_back(br);
    }
  }
  YAML::Node scenes = r.child("scenes");
  if (!scenes || !scenes.IsSequence() || scenes.size() == 0) {
    r.fail("scenes", "expected a list of world files");
  }
  for (const auto& s : scenes) {
    if (!s.IsScalar()) r.fail_at(s, "scenes", "each scene is a world file path");
    std::string world = resolve(base, s.Scalar());
    if (!fs::exists(world)) r.fail_at(s, "scenes", "no such world file: " + world);
    std::string name = load_scene(world).name;
    if (!is_folder_name(name)) {
      r.fail_at(s, "scenes", world + ": the scene's name '" + name +
                                 "' cannot be a folder under runs/ (letters, digits, '_', '-' or '.', not starting "
                                 "with '.'); rename it in the world file");
    }
    // Runs are filed under runs/<scene>/<planner>/seed-<k>: two scenes of
    // one name would write into each other's folders.
    if (std::find(c.scenes.begin(), c.scenes.end(), name) != c.scenes.end()) {
      r.fail_at(s, "scenes", "a second scene named '" + name + "' (" + world + ")");
    }
    c.worlds.push_back(world);
    c.scenes.push_back(name);
  }
  // Plugins first: the planners below may be theirs.
  YAML::Node plugins = r.child("plugins");
  if (plugins) {
    if (!plugins.IsSequence()) r.fail("plugins", "expected a list of plugin files (.so)");
    for (const auto& f : plugins) {
      if (!f.IsScalar()) r.fail_at(f, "plugins", "each plugin is a file path");
      const std::string file = resolve(base, f.Scalar());
      load_plugin(file, where(path, f) + ": key 'plugins'");
      if (std::find(c.plugins.begin(), c.plugins.end(), file) == c.plugins.end()) c.plugins.push_back(file);
    }
  }
  YAML::Node planners = r.child("planners");
  if (!planners || !planners.IsSequence() || planners.size() == 0) {
    r.fail("planners", "expected a list of {name, configs}");
  }
  for (size_t i = 0; i < planners.size(); ++i) {
    MapReader p(planners[i], path, "planners[" + std::to_string(i) + "]");
    BatchPlanner bp;
    bp.name = p.require_string("name");
    // A Python planner (py:module:Class, py:file.py:Class) is loaded here
    // too, so the tables know it; the runs get the spec, a file's path
    // made absolute, and are filed under the name its class registers.
    std::string registered = bp.name;
    if (is_python_planner(bp.name)) {
      std::string spec = bp.name.substr(std::string(kPythonPlannerPrefix).size());
      const size_t colon = spec.rfind(':');
      if (colon != std::string::npos && fs::path(spec.substr(0, colon)).extension() == ".py") {
        spec = resolve(base, spec.substr(0, colon)) + spec.substr(colon);
      }
      bp.name = kPythonPlannerPrefix + spec;
      registered = load_python_planner(bp.name, path + ": key 'planners[" + std::to_string(i) + "].name'");
    }
    if (planner_registry().find(registered) == nullptr) {
      p.fail("name", "unknown planner '" + bp.name + "' (known: " + planner_registry().names_text() +
                         (c.plugins.empty() ? "; a plugin's planner needs its file under plugins:)" : ")"));
    }
    // One planner may run under several configurations (ablations), each
    // with its own label; runs are filed, and tabled, by label.
    bp.label = registered;
    p.get("label", &bp.label);
    if (!is_folder_name(bp.label)) {
      p.fail(p.has("label") ? "label" : "name",
             "a label is 1 to 100 letters, digits, '_', '-' or '.', not starting with '.'");
    }
    for (const BatchPlanner& other : c.planners) {
      if (other.label == bp.label) {
        p.fail(p.has("label") ? "label" : "name", "method '" + bp.label + "' is listed twice (give each a label)");
      }
    }
    YAML::Node cfgs = p.child("configs");
    if (cfgs) {
      if (!cfgs.IsSequence()) p.fail("configs", "expected a list of config files");
      for (const auto& f : cfgs) {
        if (!f.IsScalar()) p.fail_at(f, "configs", "each config is a file path");
        std::string file = resolve(base, f.Scalar());
        if (!fs::exists(file)) p.fail_at(f, "configs", "no such config file: " + file);
        bp.configs.push_back(file);
      }
    }
    p.finish();
    c.planners.push_back(bp);
  }
  YAML::Node seeds = r.child("seeds");
  if (!seeds) r.fail("seeds", "missing required key");
  if (seeds.IsSequence()) {
    for (const auto& s : seeds) {
      if (!s.IsScalar()) r.fail_at(s, "seeds", "seeds are whole numbers");
      uint64_t v = 0;
      try {
        v = parse_seed(s.Scalar(), "seeds");
      } catch (const InputError&) {
        r.fail_at(s, "seeds", "seeds are whole numbers in [0, " + std::to_string(kMaxSeed) + "], got '" +
                                  s.Scalar() + "'");
      }
      if (std::find(c.seeds.begin(), c.seeds.end(), static_cast<uint64_t>(v)) != c.seeds.end()) {
        r.fail_at(s, "seeds", "seed " + std::to_string(v) + " is listed twice");
      }
      c.seeds.push_back(static_cast<uint64_t>(v));
    }
  } else {
    MapReader s(seeds, path, "seeds");
    int first = 1, count = 1;
    s.get("first", &first, Range::closed(0, 2e9));
    s.get("count", &count, Range::closed(1, 100000));
    s.finish();
    for (int k = 0; k < count; ++k) c.seeds.push_back(static_cast<uint64_t>(first + k));
  }
  if (c.seeds.empty()) r.fail("seeds", "no seeds");
  r.get("max_time_s", &c.max_time_s, Range{0.0, 86400.0, true});
  r.get("render", &c.render);
  r.finish();
  return c;
}

std::vector<BatchJob> batch_jobs(const BatchConfig& c, const std::string& exe, const std::string& out_root,
                                 bool overwrite) {
  std::vector<BatchJob> jobs;
  const fs::path root = fs::absolute(out_root).lexically_normal();
  // Without a robots: axis, one pass with the default robot and no robot level.
  std::vector<BatchRobot> robots = c.robots;
  if (robots.empty()) robots.push_back({});
  for (const BatchRobot& robot : robots) {
    for (size_t w = 0; w < c.worlds.size(); ++w) {
      for (const BatchPlanner& p : c.planners) {
        for (uint64_t seed : c.seeds) {
          BatchJob j;
          j.robot = robot.name;
          j.scene = c.scenes[w];
          j.planner = p.label;
          j.seed = seed;
          const fs::path runs = robot.name.empty() ? root / "runs" : root / "runs" / robot.name;
          j.out_dir = (runs / j.scene / p.label / ("seed-" + std::to_string(seed))).string();
          j.argv = {exe, "run", "--world", c.worlds[w]};
          for (const std::string& f : c.plugins) j.argv.insert(j.argv.end(), {"--plugin", f});
          j.argv.insert(j.argv.end(), {"--planner", p.name});
          if (!robot.file.empty()) j.argv.insert(j.argv.end(), {"--robot", robot.file});
          for (const std::string& f : p.configs) {
            j.argv.push_back("--config");
            j.argv.push_back(f);
          }
          // Scene names and labels are single folder names (load_batch), so
          // every run lands under out_root/runs/.
          assert(is_folder_name(j.scene) && is_folder_name(j.planner));
          j.argv.insert(j.argv.end(), {"--seed", std::to_string(seed), "--quiet", "--out", j.out_dir});
          if (overwrite) j.argv.push_back("--overwrite");
          if (!c.render) j.argv.push_back("--no-render");
          if (c.max_time_s > 0) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%g", c.max_time_s);
            j.argv.insert(j.argv.end(), {"--max-time", buf});
          }
          jobs.push_back(j);
        }
      }
    }
  }
  return jobs;
}

std::string emit_jobs(const std::vector<BatchJob>& jobs) {
  std::string out;
  for (const BatchJob& j : jobs) {
    for (size_t i = 0; i < j.argv.size(); ++i) out += (i ? " " : "") + quote(j.argv[i]);
    out += "\n";
  }
  return out;
}

namespace {

struct Running {
  pid_t pid;
  size_t job;
  std::chrono::steady_clock::time_point start;
};

// fork + exec rather than posix_spawn: the child asks the kernel for a
// SIGTERM when the batch dies (PR_SET_PDEATHSIG), so a killed batch leaves
// no orphaned runs writing into its folder.
pid_t spawn(const BatchJob& j, const std::string& log) {
  int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  int out = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  int err = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  std::vector<char*> argv;
  for (const std::string& a : j.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  pid_t pid = -1;
  if (in >= 0 && out >= 0 && err >= 0) pid = ::fork();
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(143);  // the batch died before prctl
    ::dup2(in, STDIN_FILENO);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    ::execve(argv[0], argv.data(), environ);
    ::_exit(127);
  }
  for (int fd : {in, out, err}) {
    if (fd >= 0) ::close(fd);
  }
  return pid;
}

}  // namespace

namespace {

std::string eta(double seconds) {
  char buf[32];
  int s = static_cast<int>(seconds + 0.5);
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%dh%02dm", s / 3600, s / 60 % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%dm%02ds", s / 60, s % 60);
  }
  return buf;
}

}  // namespace

BatchOutcome run_batch(const std::vector<BatchJob>& jobs, const BatchOptions& o) {
  BatchOutcome out;
  const int slots = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::vector<size_t> todo;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (o.resume && fs::exists(fs::path(jobs[i].out_dir) / "summary.json")) {
      ++out.skipped;
    } else if (OutputLock::held(jobs[i].out_dir)) {
      // Another process (a run of an earlier, killed batch, or a second
      // batch) is writing this seed: never run it twice at once.
      ++out.held;
      std::fprintf(stderr, "batch: %s/%s/seed-%llu is being written by another process; skipped\n",
                   jobs[i].scene.c_str(), jobs[i].planner.c_str(), static_cast<unsigned long long>(jobs[i].seed));
    } else {
      todo.push_back(i);
    }
  }
  g_batch_signal = 0;
  // No SA_RESTART: a signal must wake the waitpid() below.
  struct sigaction sa {}, old_int {}, old_term {};
  sa.sa_handler = on_batch_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  std::vector<Running> running;
  size_t next = 0;
  double wall_sum = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  const size_t total = todo.size();
  auto report = [&](const std::string& line) {
    size_t done = out.finished + out.failed;
    if (o.progress_bar) {
      const int width = 30;
      int fill = total ? static_cast<int>(width * done / total) : width;
      double per = done ? wall_sum / done : 0.0;
      double left = done ? per * (total - done) / slots : 0.0;
      std::fprintf(stderr, "\r[%s%s] %zu/%zu done, %zu running%s%s   ", std::string(fill, '#').c_str(),
                   std::string(width - fill, '.').c_str(), done, total, running.size(),
                   done ? ", ETA " : "", done ? eta(left).c_str() : "");
      if (!line.empty() && line.find("FAILED") != std::string::npos) std::fprintf(stderr, "\n%s\n", line.c_str());
    } else if (!line.empty()) {
      std::fprintf(stderr, "[%zu/%zu] %s\n", done, total, line.c_str());
    }
    std::fflush(stderr);
  };
  report("");
  while ((next < todo.size() || !running.empty()) && g_batch_signal == 0) {
    while (running.size() < static_cast<size_t>(slots) && next < todo.size() && g_batch_signal == 0) {
      const BatchJob& j = jobs[todo[next]];
      fs::create_directories(fs::path(j.out_dir).parent_path());
      std::string log = j.out_dir + ".log";
      pid_t pid = spawn(j, log);
      if (pid < 0) {
        ++out.failed;
        report((j.robot.empty() ? "" : j.robot + "/") + j.scene + "/" + j.planner + "/seed-" + std::to_string(j.seed) + " FAILED to start");
      } else {
        running.push_back({pid, todo[next], std::chrono::steady_clock::now()});
      }
      ++next;
    }
    int status = 0;
    pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) continue;  // EINTR from a signal: the loop condition sees it
    auto it = std::find_if(running.begin(), running.end(), [&](const Running& r) { return r.pid == pid; });
    if (it == running.end()) continue;
    const BatchJob& j = jobs[it->job];
    wall_sum += std::chrono::duration<double>(std::chrono::steady_clock::now() - it->start).count();
    int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::string name = (j.robot.empty() ? "" : j.robot + "/") + j.scene + "/" + j.planner + "/seed-" + std::to_string(j.seed);
    if ((code == 0 || code == 3 || code == 4) && fs::exists(fs::path(j.out_dir) / "summary.json")) {
      ++out.finished;
      std::error_code ec;
      fs::remove(j.out_dir + ".log", ec);  // nothing to keep from a good run
      report(name + (code == 0 ? " complete" : code == 3 ? " timeout" : " stuck"));
    } else if (g_batch_signal == 0) {
      ++out.failed;
      report(name + " FAILED (exit " + std::to_string(code) + ", see " + j.out_dir + ".log)");
    }
    running.erase(it);
  }
  if (g_batch_signal != 0) {
    out.signal = g_batch_signal;
    for (const Running& r : running) kill(r.pid, SIGTERM);
    for (const Running& r : running) {
      int status = 0;
      waitpid(r.pid, &status, 0);
      // A run removes its own partial folder when stopped; one it could
      // not (killed) is removed here, if it is one of ours.
      std::error_code ec;
      const std::string partial = partial_path(jobs[r.job].out_dir);
      if (has_marker(partial, OutputKind::kRun)) fs::remove_all(partial, ec);
      fs::remove(jobs[r.job].out_dir + ".log", ec);
    }
  }
  if (o.progress_bar) std::fprintf(stderr, "\n");
  std::fprintf(stderr, "batch: %d finished, %d skipped, %d held by another process, %d failed in %.1f s%s\n",
               out.finished, out.skipped, out.held, out.failed, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
               out.signal ? " (interrupted)" : "");
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  return out;
}

}  // namespace hphs
