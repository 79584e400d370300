// A plugin whose second planner takes a built-in planner's name: refused,
// and its first planner is not registered either (all or none).
#include "planner/common/plugin.h"

namespace {

struct NoOptions {};

class Idle : public hphs::Planner {
 public:
  hphs::PlannerDecision plan(const hphs::PlannerInput&) override { return hphs::PlannerDecision::done(); }
};

void register_planners(hphs::PluginRegistrar& r) {
  for (const char* name : {"clash_first", "frontier"}) {
    hphs::PlannerDef<NoOptions> def;
    def.name = name;
    def.summary = "stops at once";
    def.read = [](hphs::MapReader& m, NoOptions*) { m.finish(); };
    def.make = [](const NoOptions&, const hphs::PlannerContext&) -> std::unique_ptr<hphs::Planner> {
      return std::make_unique<Idle>();
    };
    r.add(std::move(def));
  }
}

}  // namespace

HPHS_PLUGIN(register_planners)
