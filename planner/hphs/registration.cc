// HPHS (the paper's method) and its tour variant in the planner registry.
#include "planner/hphs/hphs_planner.h"
#include "planner/common/registry.h"

namespace hphs {

namespace {

// The `lidar:` section: LiDAR sampling (Sec. III-A).
void read_lidar(MapReader& l, HphsOptions* o) {
  l.get("slice_half_height_m", &o->lidar.slice_half_height_m, Range{0.0, 5.0, true});
  l.get("min_range_m", &o->lidar.min_range_m, Range::closed(0.0, 10.0));
  l.get("max_range_m", &o->lidar.max_range_m, kSensorRange);
  l.get("bins", &o->lidar.bins, Range::closed(8, 7200));
  l.get("r_gap_m", &o->lidar.r_gap_m, Range{0.0, 100.0, true});
  l.get("theta_inf_bins", &o->lidar.theta_inf_bins, Range::closed(1, 7200));
  l.get("open_sector_half_fov_deg", &o->lidar.open_sector_half_fov_deg, Range::closed(0, 180));
  l.get("surface_tolerance_m", &o->lidar.surface_tolerance_m, Range::closed(0.0, 10.0));
  l.finish();
}

// The `image:` section: image sampling (Sec. III-A).
void read_image(MapReader& m, HphsOptions* o) {
  m.get("window_half_m", &o->image.window_half_m, Range{0.0, 200.0, true});
  m.get("global_window_half_m", &o->image.global_window_half_m, Range{0.0, 1000.0, true});
  m.get("obstacle_grow_px", &o->image.obstacle_grow_px, Range::closed(1, 100));
  m.finish();
}

// The `filter:` section: the filter module (Sec. III-B) and the bookkeeping
// of visited, unreachable and duplicate points.
void read_filter(MapReader& f, HphsOptions* o) {
  const Range frac = Range::closed(0.0, 1.0);
  f.get("window_half_m", &o->window_half_m, Range{0.0, 10.0, true});
  f.get("min_unknown_fraction", &o->min_unknown_fraction, frac);
  f.get("max_unknown_fraction", &o->max_unknown_fraction, frac);
  f.get("max_occupied_fraction", &o->max_occupied_fraction, frac);
  f.get("obstacle_clearance_m", &o->obstacle_clearance_m, Range::closed(0.0, 10.0));
  f.get("dedup_gap_m", &o->dedup_radius_m[0], Range::closed(0.0, 100.0));
  f.get("dedup_open_sector_m", &o->dedup_radius_m[1], Range::closed(0.0, 100.0));
  f.get("dedup_image_m", &o->dedup_radius_m[2], Range::closed(0.0, 100.0));
  f.get("dedup_any_m", &o->dedup_any_m, Range::closed(0.0, 100.0));
  f.get("fov_radius_m", &o->fov_radius_m, Range::closed(0.0, 100.0));
  f.get("visited_radius_m", &o->visited_radius_m, Range::closed(0.0, 100.0));
  f.get("visited_goal_radius_m", &o->visited_goal_radius_m, Range::closed(0.0, 100.0));
  f.get("min_sample_distance_m", &o->min_sample_distance_m, Range::closed(0.0, 100.0));
  f.get("recheck_half_m", &o->recheck_half_m, Range{0.0, 10.0, true});
  f.get("recheck_max_occupied", &o->recheck_max_occupied, Range::closed(0, 100000));
  f.get("recheck_min_unknown", &o->recheck_min_unknown, Range::closed(0, 100000));
  f.get("unreachable_radius_m", &o->unreachable_radius_m, Range::closed(0.0, 100.0));
  f.get("revisit_radius_m", &o->revisit_radius_m, Range::closed(0.0, 100.0));
  f.get("revisit_failed_searches", &o->revisit_failed_searches);
  f.get("fov_sensor_model", &o->fov_sensor_model);
  f.get("fov_min_range_m", &o->fov_min_range_m, Range::closed(0.0, 100.0));
  f.get("drop_unreachable", &o->drop_unreachable);
  f.finish();
  if (o->min_unknown_fraction >= o->max_unknown_fraction) {
    f.fail("max_unknown_fraction", "must exceed min_unknown_fraction");
  }
}

// The `subregion:` section: the subregion arrangement (Sec. III-C, Eq. 4).
void read_subregion(MapReader& a, HphsOptions* o) {
  a.get("initial_cells", &o->arrangement.initial_cells, Range::closed(1, 100));
  a.get("max_cell_size_m", &o->arrangement.max_cell_size_m, Range::closed(0.5, 1000.0));
  a.get("lambda1", &o->arrangement.lambda1, Range::closed(0.0, 1000.0));
  a.get("lambda2", &o->arrangement.lambda2, Range::closed(0.0, 1000.0));
  a.get("lambda3", &o->arrangement.lambda3, Range::closed(0.0, 1000.0));
  a.get("exact_count", &o->arrangement.exact_count, Range::closed(1, 8));
  a.get("tour", &o->arrangement.tour);
  std::string distance = "euclidean";
  a.get("distance", &distance);
  if (distance != "euclidean") a.fail("distance", "only 'euclidean' centre-to-centre distances are implemented");
  a.finish();
}

// The `selection:` section: frontier selection (Sec. III-D, Eqs. 5 to 7)
// and termination.
void read_selection(MapReader& g, HphsOptions* o) {
  g.get("tau1", &o->tau1, Range::closed(0.0, 1000.0));
  g.get("tau2", &o->tau2, Range::closed(0.0, 1000.0));
  g.get("tau3", &o->tau3, Range::closed(0.0, 1000.0));
  g.get("kernel_m", &o->kernel_m, Range{0.0, 50.0, true});
  g.get("s_occupied", &o->s_occupied, Range::closed(0.0, 100.0));
  g.get("s_free", &o->s_free, Range::closed(0.0, 100.0));
  g.get("s_unknown", &o->s_unknown, Range::closed(0.0, 100.0));
  g.get("switch_margin", &o->switch_margin, Range::closed(0.0, 1000.0));
  g.get("min_commit_s", &o->min_commit_s, Range::closed(0.0, 3600.0));
  g.get("dense_check_min_cells", &o->dense_check_min_cells, Range::closed(0, 1e6));
  g.get("dense_group_radius_cells", &o->dense_group_radius_cells, Range::closed(1, 100));
  g.get("dense_check_open_edges", &o->dense_check_open_edges);
  g.get("dense_passage_min_cells", &o->dense_passage_min_cells, Range::closed(0, 1e6));
  g.get("done_confirm_cycles", &o->done_confirm_cycles, Range::closed(1, 1e6));
  g.get("give_up_after_s", &o->give_up_after_s, Range::closed(0.0, 86400.0));
  g.get("look_at_unreachable", &o->look_at_unreachable);
  g.get("look_min_gain_cells", &o->look.min_gain_cells, Range::closed(0, 1e9));
  g.get("look_max_strikes", &o->look.max_strikes, Range::closed(0, 1e6));
  g.get("look_max_distance_m", &o->look.max_distance_m, Range::closed(0.0, 1e9));
  g.finish();
  if (!(o->s_occupied <= o->s_free && o->s_free <= o->s_unknown)) {
    g.fail("s_free", "Eq. 7 needs 0 <= s_occupied <= s_free <= s_unknown");
  }
}

void read_hphs(MapReader& r, HphsOptions* o) {
  r.get("lidar_sampling", &o->lidar_sampling);
  r.get("image_sampling", &o->image_sampling);
  r.get("subregions", &o->subregions);
  r.get("path_distances", &o->path_distances);
  r.get("path_cell_factor", &o->path_cell_factor, Range::closed(1, 10));
  r.get("path_period_s", &o->path_period_s, Range::closed(0.0, 3600.0));
  using SectionReader = void (*)(MapReader&, HphsOptions*);
  const std::pair<const char*, SectionReader> sections[] = {
      {"lidar", read_lidar}, {"image", read_image}, {"filter", read_filter},
      {"subregion", read_subregion}, {"selection", read_selection}};
  for (const auto& [key, read] : sections) {
    if (!r.has(key)) continue;
    MapReader section = r.child_map(key);
    read(section, o);
  }
  r.finish();
}

}  // namespace

HPHS_REGISTER_PLANNER(planner_entry(PlannerDef<HphsOptions>{
    /*name=*/"hphs",
    /*summary=*/"HPHS: hybrid frontier sampling, subregions, Eq. 3-7 (the paper's method)",
    /*rank=*/10,
    /*variants=*/{{"hphs_tour", "HPHS with the subregions ordered by a shortest tour (configs/hphs_tour.yaml)"}},
    /*defaults_file=*/"configs/hphs.yaml",
    /*defaults=*/{},
    /*read=*/read_hphs,
    /*make=*/[](const HphsOptions& o, const PlannerContext& c) -> std::unique_ptr<Planner> {
      HphsOptions options = o;
      options.phantom = c.phantom;
      take_view_points(c.navigation, &options.look);
      return std::make_unique<HphsPlanner>(options);
    }}))

}  // namespace hphs
