#include "test_util.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "sim/truth/generate.h"

namespace hphs::test {

namespace {

// Every test process gets a temporary folder of its own (TMPDIR, which
// std::filesystem::temp_directory_path() and the programs the tests start
// read), so two suites on one machine, or ctest -j, never write the same
// file name: tests name fixed files such as hphs_config_test.yaml, and two
// runs of the suite at once overwrote each other's. Removed at exit; it
// holds only what the tests wrote.
struct PrivateTempDir {
  PrivateTempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "hphs_tests_XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) {
      dir = pattern;
      setenv("TMPDIR", dir.c_str(), 1);
    }
  }
  ~PrivateTempDir() {
    std::error_code ec;
    if (!dir.empty()) std::filesystem::remove_all(dir, ec);
  }
  std::string dir;
};
const PrivateTempDir private_temp_dir;

}  // namespace

PlannerInput whole_map_input(const OccupancyGrid& g, const Costmap& cm, Pose2 pose, double t) {
  PlannerInput in;
  in.map = &g;
  in.costmap = &cm;
  in.pose = pose;
  in.time_s = t;
  in.dirty_lo = {0, 0};
  in.dirty_hi = {g.width() - 1, g.height() - 1};
  return in;
}

OccupancyGrid grid_from_ascii(const std::vector<std::string>& rows, double res) {
  OccupancyGrid g(res);
  const int h = static_cast<int>(rows.size());
  const int w = static_cast<int>(rows[0].size());
  g.ensure_contains({0, 0}, {w - 1, h - 1}, 0);
  for (int r = 0; r < h; ++r) {
    for (int x = 0; x < w; ++x) {
      char c = rows[r][x];
      float v = c == '#' ? 3.0f : (c == '.' ? -3.0f : 0.0f);
      g.data()[g.index({x, h - 1 - r})] = v;
    }
  }
  return g;
}

Primitive box(double x0, double y0, double x1, double y1, double z0, double z1) {
  Primitive p;
  p.type = PrimitiveType::kBox;
  p.center = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
  p.size = {x1 - x0, y1 - y0};
  p.z_min = z0;
  p.z_max = z1;
  p.name = "box";
  return p;
}

Costmap costmap(const OccupancyGrid& g, double lethal_radius_m, double soft_radius_m) {
  CostmapOptions o;
  o.lethal_radius_m = lethal_radius_m;
  o.soft_radius_m = soft_radius_m;
  o.unknown_cost = 0.0;
  Costmap cm(o);
  cm.update(g, {0, 0}, {0, 0});
  return cm;
}

Costmap bare_costmap(const OccupancyGrid& g) { return costmap(g, 0.01, 0.01); }

World soak_world(int i) {
  GenerateOptions o;
  o.kind = i % 3 == 0 ? "hazards" : i % 3 == 1 ? "maze" : "rooms";
  o.seed = static_cast<uint64_t>(i);
  o.width_m = 15 + (i * 7) % 26;
  o.height_m = 12 + (i * 5) % 19;
  return generate_world(o);
}

std::vector<std::vector<std::string>> read_csv_rows(const std::string& path, size_t columns) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    f.resize(columns);
    rows.push_back(std::move(f));
  }
  return rows;
}

World square_room(double half) {
  World w;
  w.name = "room";
  const double t = 0.2;
  w.primitives = {box(-half - t, -half - t, half + t, -half), box(-half - t, half, half + t, half + t),
                  box(-half - t, -half, -half, half), box(half, -half, half + t, half)};
  return w;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string write_temp_file(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

namespace {

int exec_cli(const std::vector<std::string>& args, const std::string& out, const std::string& err,
             const std::string& cwd = "") {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(HPHS_SIM_BINARY));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = fork();
  if (pid == 0) {
    int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int in = ::open("/dev/null", O_RDONLY);
    if (o < 0 || e < 0 || in < 0) _exit(126);
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
    dup2(in, 0);
    dup2(o, 1);
    dup2(e, 2);
    execv(HPHS_SIM_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace

int wait_cli(int pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

CliResult run_cli(const std::vector<std::string>& args, const std::string& cwd) {
  static int n = 0;
  const std::string base = "/tmp/hphs_cli_" + std::to_string(getpid()) + "_" + std::to_string(n++);
  CliResult r;
  r.code = wait_cli(exec_cli(args, base + ".out", base + ".err", cwd));
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

int spawn_cli(const std::vector<std::string>& args) { return exec_cli(args, "/dev/null", "/dev/null"); }

bool wait_until(const std::function<bool()>& pred, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace hphs::test
