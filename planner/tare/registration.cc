// TARE (Cao et al., RSS 2021) reduced to 2-D, in the planner registry.
#include "planner/tare/tare_planner.h"
#include "planner/common/registry.h"

namespace hphs {

namespace {

void read_tare(MapReader& r, TareOptions* o) {
  r.get("cell_m", &o->cell_m, Range::closed(0.5, 1000.0));
  r.get("covered_max_targets", &o->covered_max_targets, Range::closed(0, 100000));
  r.get("horizon_m", &o->horizon_m, Range::closed(0.5, 200.0));
  r.get("viewpoint_spacing_m", &o->viewpoint_spacing_m, Range::closed(0.1, 100.0));
  r.get("coverage_range_m", &o->coverage_range_m, kSensorRange);
  r.get("min_view_gain", &o->min_view_gain, Range::closed(1, 100000));
  r.get("top_k", &o->top_k, Range::closed(1, 100));
  r.get("cover_rounds", &o->cover_rounds, Range::closed(1, 1000));
  r.get("replan_period_s", &o->replan_period_s, Range::closed(0.0, 3600.0));
  r.get("blacklist_radius_m", &o->blacklist_radius_m, Range::closed(0.0, 100.0));
  r.get("look_at_unreachable", &o->look_at_unreachable);
  r.get("give_up_after_s", &o->give_up_after_s, Range::closed(0.0, 86400.0));
  r.get("look_min_gain_cells", &o->look.min_gain_cells, Range::closed(0, 1e9));
  r.get("look_max_strikes", &o->look.max_strikes, Range::closed(0, 1e6));
  r.get("look_max_distance_m", &o->look.max_distance_m, Range::closed(0.0, 1e9));
  int seed = static_cast<int>(o->seed);
  r.get("seed", &seed, Range::closed(0, 1e9));
  o->seed = static_cast<uint64_t>(seed);
  r.finish();
  const double per_side = o->horizon_m / o->viewpoint_spacing_m;
  if (per_side * per_side > 250000) r.fail("viewpoint_spacing_m", "the horizon holds more than 250000 viewpoints (horizon_m / viewpoint_spacing_m > 500)");
}

}  // namespace

HPHS_REGISTER_PLANNER(planner_entry(PlannerDef<TareOptions>{
    /*name=*/"tare",
    /*summary=*/"TARE in 2-D: global subspaces, a local viewpoint cover and tour (baseline)",
    /*rank=*/50,
    /*variants=*/{},
    /*defaults_file=*/"configs/tare.yaml",
    /*defaults=*/{},
    /*read=*/read_tare,
    /*make=*/[](const TareOptions& o, const PlannerContext& c) -> std::unique_ptr<Planner> {
      TareOptions options = o;
      options.phantom = c.phantom;
      take_view_points(c.navigation, &options.look);
      return std::make_unique<TarePlanner>(options);
    }}))

}  // namespace hphs
