// The plugin's one entry point: registers the planner "nearest" with its
// options (defaults in NearestOptions, the reader below) and its factory.
#include "nearest_planner.h"
#include "planner/common/plugin.h"

namespace nearest {
namespace {

// Strict: a key outside this list, a wrong type or a value out of range is
// an error naming file, line and key (r.finish() and the ranges do it).
void read_options(hphs::MapReader& r, NearestOptions* o) {
  using hphs::Range;
  r.get("min_unknown_neighbours", &o->min_unknown_neighbours, Range::closed(0, 8));
  r.get("min_free_neighbours", &o->min_free_neighbours, Range::closed(0, 8));
  r.get("min_group_cells", &o->min_group_cells, Range::closed(1, 100000));
  r.get("tie_margin_m", &o->tie_margin_m, Range::closed(0.0, 100.0));
  r.get("goal_check_radius_m", &o->goal_check_radius_m, Range::closed(0.0, 10.0));
  r.get("blacklist_radius_m", &o->blacklist_radius_m, Range::closed(0.0, 100.0));
  r.get("progress_timeout_s", &o->progress_timeout_s, hphs::kDurationRange);
  r.get("done_confirm_cycles", &o->done_confirm_cycles, Range::closed(1, 100000));
  r.finish();
  if (o->min_unknown_neighbours + o->min_free_neighbours > 8) {
    r.fail("min_free_neighbours", "min_unknown_neighbours + min_free_neighbours must be at most 8");
  }
}

void register_planners(hphs::PluginRegistrar& registrar) {
  hphs::PlannerDef<NearestOptions> def;
  def.name = "nearest";
  def.summary = "nearest frontier by straight-line distance, information-gain tie-break (example plugin)";
  def.read = read_options;
  def.make = [](const NearestOptions& o, const hphs::PlannerContext& context) -> std::unique_ptr<hphs::Planner> {
    NearestOptions options = o;
    options.phantom = context.phantom;  // the rule every planner applies
    return std::make_unique<NearestPlanner>(options);
  };
  registrar.add(std::move(def));
}

}  // namespace
}  // namespace nearest

HPHS_PLUGIN(nearest::register_planners)
