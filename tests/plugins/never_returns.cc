// A planner whose plan() never returns (a planner stuck in a loop): the
// run cannot stop at its next tick, so only a second signal ends it.
#include <chrono>
#include <thread>

#include "planner/common/plugin.h"

namespace {

struct NoOptions {};

class NeverReturns : public hphs::Planner {
 public:
  hphs::PlannerDecision plan(const hphs::PlannerInput&) override {
    for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
};

void register_planners(hphs::PluginRegistrar& r) {
  hphs::PlannerDef<NoOptions> def;
  def.name = "never_returns";
  def.summary = "plans for ever";
  def.read = [](hphs::MapReader& m, NoOptions*) { m.finish(); };
  def.make = [](const NoOptions&, const hphs::PlannerContext&) -> std::unique_ptr<hphs::Planner> {
    return std::make_unique<NeverReturns>();
  };
  r.add(std::move(def));
}

}  // namespace

HPHS_PLUGIN(register_planners)
