// The omniscient oracle (the tables' reference distance) in the planner registry.
#include "planner/oracle/oracle_planner.h"
#include "planner/common/registry.h"

#include <algorithm>

namespace hphs {

namespace {

void read_oracle(MapReader& r, OracleOptions* o) {
  r.get("viewpoint_spacing_m", &o->viewpoint_spacing_m, Range::closed(0.1, 100.0));
  r.get("clearance_m", &o->clearance_m, Range::closed(0.0, 10.0));
  r.get("sensor_range_m", &o->sensor_range_m, kSensorRange);
  r.get("free_range_m", &o->free_range_m, kSensorRange);
  r.get("rays", &o->rays, Range::closed(8, 7200));
  r.get("target_stride_cells", &o->target_stride_cells, Range::closed(1, 100));
  r.get("cover_fraction", &o->cover_fraction, {0.0, 1.0, true});
  r.get("path_cell_m", &o->path_cell_m, Range::closed(0.05, 10.0));
  r.get("skip_unknown_fraction", &o->skip_unknown_fraction, Range::closed(0.0, 1.0));
  r.get("min_gain_cells", &o->min_gain_cells, Range::closed(1, 100000));
  r.get("finish_completion", &o->finish_completion, Range::closed(0.0, 1.0));
  r.get("max_unreachable", &o->max_unreachable, Range::closed(1, 100));
  r.get("max_close_looks", &o->max_close_looks, Range::closed(0, 100000));
  r.get("viewpoint_tolerance_m", &o->viewpoint_tolerance_m, Range{0.0, 10.0, true});
  r.finish();
}

}  // namespace

HPHS_REGISTER_PLANNER(planner_entry(PlannerDef<OracleOptions>{
    /*name=*/"oracle",
    /*summary=*/"knows the map: a short tour of viewpoints over the observable region (reference)",
    /*rank=*/90,
    /*variants=*/{},
    /*defaults_file=*/"configs/oracle.yaml",
    /*defaults=*/{},
    /*read=*/read_oracle,
    /*make=*/[](const OracleOptions& o, const PlannerContext& c) -> std::unique_ptr<Planner> {
      // The oracle plans with navigation's inflation; its ranges follow the
      // sensor unless set (app/derived_params.cc).
      OracleOptions options = o;
      options.lethal_radius_m = c.navigation->costmap.lethal_radius_m;
      return std::make_unique<OraclePlanner>(options, *c.truth);
    }}))

}  // namespace hphs
