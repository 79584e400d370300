// The frontier baseline (Orsulic et al. detection, Yamauchi goal choice) in the planner registry.
#include "planner/frontier/frontier_planner.h"
#include "planner/common/registry.h"

namespace hphs {

namespace {

void read_frontier(MapReader& r, FrontierOptions* o) {
  r.get("min_unknown_neighbours", &o->min_unknown_neighbours, Range::closed(0, 8));
  r.get("min_free_neighbours", &o->min_free_neighbours, Range::closed(0, 8));
  r.get("min_group_cells", &o->min_group_cells, Range::closed(1, 100000));
  r.get("group_radius_cells", &o->group_radius_cells, Range::closed(1, 10));
  r.get("blacklist_radius_m", &o->blacklist_radius_m, Range::closed(0.0, 100.0));
  r.get("progress_timeout_s", &o->progress_timeout_s, kDurationRange);
  r.get("goal_check_radius_m", &o->goal_check_radius_m, Range::closed(0.0, 100.0));
  r.get("done_confirm_cycles", &o->done_confirm_cycles, Range::closed(1, 100000));
  r.get("give_up_after_s", &o->give_up_after_s, Range::closed(0.0, 86400.0));
  r.get("look_min_gain_cells", &o->look_min_gain_cells, Range::closed(0, 1e9));
  r.get("open_edge_min_cells", &o->open_edge_min_cells, Range::closed(0, 100000));
  r.finish();
}

}  // namespace

HPHS_REGISTER_PLANNER(planner_entry(PlannerDef<FrontierOptions>{
    /*name=*/"frontier",
    /*summary=*/"nearest frontier group by path distance (the paper's frontier baseline)",
    /*rank=*/30,
    /*variants=*/{},
    /*defaults_file=*/"configs/default.yaml",
    /*defaults=*/{},
    /*read=*/read_frontier,
    /*make=*/[](const FrontierOptions& o, const PlannerContext& c) -> std::unique_ptr<Planner> {
      FrontierOptions options = o;
      options.phantom = c.phantom;  // every planner applies the same phantom-frontier rule
      return std::make_unique<FrontierPlanner>(options);
    }}))

}  // namespace hphs
