// TDLE (Zhao et al., CASE 2023) in the planner registry.
#include "planner/tdle/tdle_planner.h"
#include "planner/common/registry.h"

namespace hphs {

namespace {

void read_tdle(MapReader& r, TdleOptions* o) {
  r.get("stride_m", &o->stride_m, Range::closed(0.01, 100.0));
  r.get("iterations_per_s", &o->iterations_per_s, Range::closed(1, 100000));
  r.get("min_spacing_m", &o->min_spacing_m, Range::closed(0.0, 100.0));
  r.get("max_points", &o->max_points, Range::closed(1, 100000));
  r.get("max_extra_cost", &o->max_extra_cost, Range::closed(0.0, 1000.0));
  r.get("info_samples", &o->info_samples, Range::closed(1, 99));
  r.get("info_spacing_cells", &o->info_spacing_cells, Range::closed(1, 100));
  r.get("min_unknown_samples", &o->min_unknown_samples, Range::closed(0, 10000));
  r.get("region_cells", &o->region_cells, Range::closed(1, 10));
  r.get("region_min_points", &o->region_min_points, Range::closed(1, 10000));
  r.get("region_unknown_share", &o->region_unknown_share, Range::closed(0.0, 1.0));
  r.get("exact_below", &o->exact_below, Range::closed(1, 9));
  r.get("ig_radius_m", &o->ig_radius_m, Range{0.0, 100.0, true});
  r.get("resend_period_s", &o->resend_period_s, Range::closed(0.0, 3600.0));
  r.get("regrow_wait_s", &o->regrow_wait_s, Range::closed(0.0, 3600.0));
  r.get("blacklist_radius_m", &o->blacklist_radius_m, Range::closed(0.0, 100.0));
  r.get("idle_done_s", &o->idle_done_s, kDurationRange);
  r.get("give_up_after_s", &o->give_up_after_s, Range::closed(0.0, 86400.0));
  r.get("sweep_min_group_cells", &o->sweep_cells.min_group_cells, Range::closed(1, 1000));
  r.get("sweep_group_radius_cells", &o->sweep_cells.group_radius_cells, Range::closed(1, 10));
  r.get("sweep_min_gain_cells", &o->sweep_min_gain_cells, Range::closed(0, 1e9));
  r.get("max_sweep_strikes", &o->max_sweep_strikes, Range::closed(0, 1e6));
  int seed = static_cast<int>(o->seed);
  r.get("seed", &seed, Range::closed(0, 1e9));
  o->seed = static_cast<uint64_t>(seed);
  r.finish();
  if (o->min_unknown_samples > o->info_samples * o->info_samples) {
    r.fail("min_unknown_samples", "more than the info_samples^2 samples there are");
  }
}

}  // namespace

HPHS_REGISTER_PLANNER(planner_entry(PlannerDef<TdleOptions>{
    /*name=*/"tdle",
    /*summary=*/"TDLE: RRT frontier points, regions ordered by a tour (baseline)",
    /*rank=*/40,
    /*variants=*/{},
    /*defaults_file=*/"configs/tdle.yaml",
    /*defaults=*/{},
    /*read=*/read_tdle,
    /*make=*/[](const TdleOptions& o, const PlannerContext& c) -> std::unique_ptr<Planner> {
      TdleOptions options = o;
      options.phantom = c.phantom;
      take_view_points(c.navigation, &options.look);
      return std::make_unique<TdlePlanner>(options);
    }}))

}  // namespace hphs
