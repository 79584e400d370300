#include "app/runner.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "app/session.h"
#include "planner/navigation/navigation.h"
#include "planner/common/registry.h"
#include "sim/truth/ground_truth.h"
#include "sim/truth/lidar.h"
#include "sim/mapping/mapper.h"
#include "sim/truth/physics.h"
#include "sim/core/yaml_reader.h"

namespace hphs {

std::vector<std::string> planner_names() { return planner_registry().names(); }

void check_planner_name(const std::string& name) { planner_registry().require(name, "--planner"); }

std::unique_ptr<Planner> make_planner(const std::string& name, const RunConfig& config, const GroundTruth& truth) {
  const PlannerEntry& entry = planner_registry().require(name, "--planner");
  PlannerContext context;
  context.robot = &config.robot;
  context.lidar = &config.lidar;
  context.mapper = &config.mapper;
  context.navigation = &config.navigation;
  context.phantom = config.phantom;
  context.truth = &truth;
  std::unique_ptr<Planner> planner = entry.make(config.planners.get(name), context);
  if (!planner) throw InputError(entry.origin + ": planner '" + name + "': its factory made no planner");
  return planner;
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux reports kilobytes
}

RunResult run_exploration(const World& world, const RunConfig& config, const std::string& planner_name,
                          uint64_t seed, const std::function<void(const Progress&)>& progress,
                          const std::function<bool()>& should_stop,
                          const std::function<void(const CycleView&)>& on_cycle) {
  Session session(world, config, planner_name, seed, SessionHooks{progress, should_stop, on_cycle});
  while (!session.finished()) session.advance_tick();
  return session.finish();
}

}  // namespace hphs
