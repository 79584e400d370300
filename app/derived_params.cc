#include "app/derived_params.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "planner/frontier/frontier_planner.h"
#include "planner/hphs/hphs_planner.h"
#include "planner/oracle/oracle_planner.h"
#include "planner/tare/tare_planner.h"
#include "planner/tdle/tdle_planner.h"
#include "sim/core/yaml_reader.h"

namespace hphs {

namespace {

// The paper's robot, for the comments below: R = 0.3 m, V = 2 m/s,
// 90 deg/s, a 30 m LiDAR of 360 columns with 0.1 m minimum range, E = 10 m.
//
// Why each rule has the form it has (rejected alternatives in brackets):
// - Body clearances are the radius plus a fixed margin, not a multiple of
//   the radius: the margin is about the map's cell (0.1 m) and the arc
//   check, which do not shrink with the robot.
// - Speeds are capped, not scaled: 0.25 m/s is a sensible crawl for any
//   robot that can go faster, but a 0.22 m/s robot cannot crawl at it
//   (half its top speed instead). [Scaled 0.125 V: a TurtleBot3 would creep
//   at 2.7 cm/s near every wall.]
// - Patience windows are distances divided by a speed: the stuck window is
//   the time to crawl 4 x stuck_distance_m, the goal patience the time to
//   drive 60 m (the paper robot's 30 s).
// - HPHS's and the phantom rule's spatial windows scale with E, the range
//   the map is built to: they are about what the robot sees from where it
//   stands (the published values were set for a 10 m ray cap). The image
//   window d_s and the information kernel k are capped at E instead.
struct Rule {
  DerivedRule doc;
  std::function<void(RunConfig&)> apply;
  // A rule that also reads the scene: its bounding box's area in m^2, 0
  // when no scene is known.
  std::function<void(RunConfig&, double)> apply_with_scene = nullptr;
};

// The run's watchdogs are distances the robot may drive, divided by its top
// speed. Each has a floor, set for the paper's scenes (all under 2500 m^2),
// and grows with the scene's box beyond it: a maze of 120 x 96 m needed
// about 7000 m to see 99.8 % of itself, and its last legs ran longer than
// 480 m between two frontiers. The budget is a sweep of the box in 1 m
// strips; the stuck window a tenth of it.
double watchdog_distance_m(double floor_m, double scene_area_m2, double strip_m) {
  return std::max(floor_m, std::ceil(scene_area_m2 / strip_m));
}

// The frontier baseline's grouping of frontier cells, which TDLE's sweep
// shares (the rules' comments below).
int frontier_min_group_cells(const RunConfig& c) {
  const double cells = 2.0 * c.navigation.costmap.lethal_radius_m / c.mapper.resolution_m;
  return std::clamp(static_cast<int>(std::floor(cells + 1e-9)) + 1, 1, 5);
}
int frontier_group_radius_cells(const RunConfig& c) {
  return std::max(2, static_cast<int>(std::lround(0.15 / c.mapper.resolution_m)));
}

const std::vector<Rule>& rules() {
  static const std::vector<Rule> r = {
      {{"mapper.mapping_range_m", "= min(10 m, lidar.max_range_m) (the published 10 m ray cap, within the sensor)"},
       [](RunConfig& c) { c.mapper.mapping_range_m = std::min(10.0, c.lidar.max_range_m); }},
      // Body and clearances.
      {{"navigation.costmap.lethal_radius_m", "= robot.radius_m + navigation.safety_margin_m"},
       [](RunConfig& c) { c.navigation.costmap.lethal_radius_m = c.robot.radius_m + c.navigation.safety_margin_m; }},
      {{"navigation.costmap.soft_radius_m", "= max(robot.radius_m + 0.5 m, lethal_radius_m)"},
       [](RunConfig& c) {
         c.navigation.costmap.soft_radius_m =
             std::max(c.robot.radius_m + 0.5, c.navigation.costmap.lethal_radius_m);
       }},
      {{"navigation.costmap.escape_radius_m", "= 2 lethal_radius_m + 0.3 m (out of the lethal zone and a step)"},
       [](RunConfig& c) {
         c.navigation.costmap.escape_radius_m = 2.0 * c.navigation.costmap.lethal_radius_m + 0.3;
       }},
      {{"navigation.goal_snap_radius_m", "= 2 lethal_radius_m + 0.3 m"},
       [](RunConfig& c) { c.navigation.goal_snap_radius_m = 2.0 * c.navigation.costmap.lethal_radius_m + 0.3; }},
      {{"navigation.goal_tolerance_m", "= robot.radius_m + 0.2 m"},
       [](RunConfig& c) { c.navigation.goal_tolerance_m = c.robot.radius_m + 0.2; }},
      {{"navigation.slow_clearance_m", "= robot.radius_m + 0.2 m (the body 0.2 m from a mapped obstacle)"},
       [](RunConfig& c) { c.navigation.slow_clearance_m = c.robot.radius_m + 0.2; }},
      // Speeds.
      {{"navigation.min_speed_mps", "= min(0.25 m/s, 0.5 robot.max_speed_mps)"},
       [](RunConfig& c) { c.navigation.min_speed_mps = std::min(0.25, 0.5 * c.robot.max_speed_mps); }},
      {{"navigation.recovery_speed_mps", "= min(0.3 m/s, 0.5 robot.max_speed_mps)"},
       [](RunConfig& c) { c.navigation.recovery_speed_mps = std::min(0.3, 0.5 * c.robot.max_speed_mps); }},
      {{"navigation.lookahead_m", "= max(0.5 m, 0.75 s x robot.max_speed_mps)"},
       [](RunConfig& c) { c.navigation.lookahead_m = std::max(0.5, 0.75 * c.robot.max_speed_mps); }},
      {{"navigation.regulated_radius_m", "= robot.max_speed_mps^2 / 4 m/s^2 (the arc on which full speed pulls 4 m/s^2)"},
       [](RunConfig& c) { c.navigation.regulated_radius_m = c.robot.max_speed_mps * c.robot.max_speed_mps / 4.0; }},
      // A view point sees its goal, and the unknown cells just past it,
      // inside the range the mapper traces. The ground truth counts a cell
      // observable out to E, so a look must reach nearly as far: at 0.8 E
      // the far half of a room behind a slit had no view point.
      {{"navigation.view_point_range_m", "= 0.95 E"},
       [](RunConfig& c) { c.navigation.view_point_range_m = 0.95 * effective_range_m(c); }},
      // The detour a look may take for a view point that sees more.
      {{"navigation.view_point_slack_m", "= 0.3 E"},
       [](RunConfig& c) { c.navigation.view_point_slack_m = 0.3 * effective_range_m(c); }},
      // Patience windows: what the robot can drive (or turn) in them.
      {{"navigation.recovery_backoff_s", "= 0.8 robot.radius_m / recovery_speed_mps (back off 0.8 body radii)"},
       [](RunConfig& c) {
         c.navigation.recovery_backoff_s = 0.8 * c.robot.radius_m / c.navigation.recovery_speed_mps;
       }},
      {{"navigation.recovery_turn_s", "= 90 deg / robot.max_yaw_rate_dps (a quarter turn)"},
       [](RunConfig& c) { c.navigation.recovery_turn_s = 90.0 / c.robot.max_yaw_rate_dps; }},
      {{"navigation.stuck_window_s", "= 4 stuck_distance_m / min_speed_mps (crawling, it would move 4 x that)"},
       [](RunConfig& c) {
         c.navigation.stuck_window_s = 4.0 * c.navigation.stuck_distance_m / c.navigation.min_speed_mps;
       }},
      {{"navigation.progress_timeout_s", "= 15 progress_distance_m / min_speed_mps"},
       [](RunConfig& c) {
         c.navigation.progress_timeout_s = 15.0 * c.navigation.progress_distance_m / c.navigation.min_speed_mps;
       }},
      // A frontier across the narrowest passage navigation can pass (one
      // cell outside the lethal radius of both walls) is floor(2 lethal /
      // resolution) cells wide; one more leaves the robot a cell to spare.
      // That is 4 for a TurtleBot3 Burger, whose corridors the default of 5
      // hid (hazards world 33: done at 74 %). Capped at the default, so a
      // larger robot keeps it. [floor(2 lethal / resolution), 3 for the
      // Burger and 4 for the TurtleBot2: the TurtleBot2's frontier runs on
      // indoor 1 drove 427 -> 620 m, chasing small groups.]
      {{"frontier.min_group_cells", "= min(5, floor(2 lethal_radius_m / mapper.resolution_m) + 1)"},
       [](RunConfig& c) { c.options<FrontierOptions>("frontier").min_group_cells = frontier_min_group_cells(c); }},
      // Frontier cells this close join one group: 2 cells (the dense
      // predicate's one-cell gaps along a shallow diagonal) and 0.15 m.
      // Counted in cells only, a 0.05 m map grouped 0.1 m apart, and the
      // mouth of a corridor a TurtleBot3 Burger's LDS-01 saw at a slant
      // broke into crumbs below min_group_cells: generated hazards world 18
      // ended complete at 74.3 %; at 3 cells 99.9 %. [0.2 m, 4 cells at
      // 0.05 m: world 18 99.6 %, but the speckle along walls joined into
      // groups, and the TurtleBot2's runs on the paper scenes drove up to
      // 32 % farther after 99 % (maze 164.2 -> 217.3 m, indoor 2 371.4 ->
      // 478.6 m, means of seeds 1-3).]
      {{"frontier.group_radius_cells", "= max(2, round(0.15 m / mapper.resolution_m))"},
       [](RunConfig& c) { c.options<FrontierOptions>("frontier").group_radius_cells = frontier_group_radius_cells(c); }},
      // TDLE's sweep looks for the frontier baseline's groups: with the
      // defaults (2 cells, 5 cells) a TurtleBot3 Waffle Pi's 0.05 m maze
      // corridors showed none at their mouths, and TDLE declared generated
      // maze world 7 done at 11.8 %.
      {{"tdle.sweep_min_group_cells", "= frontier.min_group_cells's rule"},
       [](RunConfig& c) { c.options<TdleOptions>("tdle").sweep_cells.min_group_cells = frontier_min_group_cells(c); }},
      {{"tdle.sweep_group_radius_cells", "= frontier.group_radius_cells's rule"},
       [](RunConfig& c) {
         c.options<TdleOptions>("tdle").sweep_cells.group_radius_cells = frontier_group_radius_cells(c);
       }},
      {{"frontier.progress_timeout_s", "= 60 m / robot.max_speed_mps (a goal held as long as 60 m of driving)"},
       [](RunConfig& c) { c.options<FrontierOptions>("frontier").progress_timeout_s = 60.0 / c.robot.max_speed_mps; }},
      {{"sim.max_time_s", "= max(3600 m, scene box area / 1 m) / robot.max_speed_mps"},
       nullptr,
       [](RunConfig& c, double area) {
         c.sim.max_time_s = watchdog_distance_m(3600.0, area, 1.0) / c.robot.max_speed_mps;
       }},
      {{"sim.stuck_timeout_s", "= max(480 m, scene box area / 10 m) / robot.max_speed_mps"},
       nullptr,
       [](RunConfig& c, double area) {
         c.sim.stuck_timeout_s = watchdog_distance_m(480.0, area, 10.0) / c.robot.max_speed_mps;
       }},
      // HPHS from the sensor and the mapping range E.
      {{"hphs.lidar.max_range_m", "= E (range cap; open-sector points lie here)"},
       [](RunConfig& c) { c.options<HphsOptions>("hphs").lidar.max_range_m = effective_range_m(c); }},
      {{"hphs.lidar.min_range_m", "= 2 lidar.min_range_m"},
       [](RunConfig& c) { c.options<HphsOptions>("hphs").lidar.min_range_m = 2.0 * c.lidar.min_range_m; }},
      {{"hphs.lidar.r_gap_m", "= 0.12 E"}, [](RunConfig& c) { c.options<HphsOptions>("hphs").lidar.r_gap_m = 0.12 * effective_range_m(c); }},
      {{"hphs.lidar.bins", "= min(360, lidar.columns) (no bin without a column)"},
       [](RunConfig& c) { c.options<HphsOptions>("hphs").lidar.bins = std::min(360, c.lidar.columns); }},
      {{"hphs.lidar.theta_inf_bins", "= max(1, round(15 deg in bins))"},
       [](RunConfig& c) {
         c.options<HphsOptions>("hphs").lidar.theta_inf_bins = std::max(1, static_cast<int>(std::lround(15.0 * c.options<HphsOptions>("hphs").lidar.bins / 360.0)));
       }},
      // d_s and k are capped, not scaled: scaled (0.4 E) a 3.5 m LiDAR's 1.4 m
      // windows made HPHS 20 to 70 % longer on the paper scenes (TurtleBot3
      // Burger, seeds 1-2), its information gain too local to rank goals.
      {{"hphs.image.window_half_m", "= min(4 m, E) (d_s)"},
       [](RunConfig& c) { c.options<HphsOptions>("hphs").image.window_half_m = std::min(4.0, effective_range_m(c)); }},
      {{"hphs.filter.min_sample_distance_m", "= 0.2 E"},
       [](RunConfig& c) { c.options<HphsOptions>("hphs").min_sample_distance_m = 0.2 * effective_range_m(c); }},
      {{"hphs.filter.fov_radius_m", "= 0.25 E"},
       [](RunConfig& c) { c.options<HphsOptions>("hphs").fov_radius_m = 0.25 * effective_range_m(c); }},
      {{"hphs.filter.visited_radius_m", "= 0.15 E"},
       [](RunConfig& c) { c.options<HphsOptions>("hphs").visited_radius_m = 0.15 * effective_range_m(c); }},
      {{"hphs.filter.visited_goal_radius_m", "= 0.15 E"},
       [](RunConfig& c) { c.options<HphsOptions>("hphs").visited_goal_radius_m = 0.15 * effective_range_m(c); }},
      {{"hphs.filter.revisit_radius_m", "= 0.15 E"},
       [](RunConfig& c) { c.options<HphsOptions>("hphs").revisit_radius_m = 0.15 * effective_range_m(c); }},
      // The published re-check drops a frontier point whose +-0.6 m window
      // holds 5 occupied cells: a point in a tight place, 2 body radii of
      // the paper's robot. The window follows the body and the count a
      // wall's line across it (5 of its 13 cells). With 0.6 m and 5, a
      // TurtleBot3 Burger's frontier in a corridor 0.47 m wide, made for it,
      // was dropped for the corridor's walls, and HPHS declared hazards
      // worlds 33, 39 and 57 done at 74 % (99.8, 99.3, 99.5 % with these).
      {{"hphs.filter.recheck_half_m", "= 2 robot.radius_m"},
       [](RunConfig& c) { c.options<HphsOptions>("hphs").recheck_half_m = 2.0 * c.robot.radius_m; }},
      {{"hphs.filter.recheck_max_occupied", "= max(1, round(5 recheck_half_m / 0.6 m))"},
       [](RunConfig& c) {
         HphsOptions& o = c.options<HphsOptions>("hphs");
         o.recheck_max_occupied = std::max(1, static_cast<int>(std::lround(5.0 * o.recheck_half_m / 0.6)));
       }},
      {{"hphs.filter.dedup_open_sector_m", "= 0.2 E"},
       [](RunConfig& c) { c.options<HphsOptions>("hphs").dedup_radius_m[1] = 0.2 * effective_range_m(c); }},
      {{"hphs.filter.dedup_any_m", "= 0.15 E"},
       [](RunConfig& c) { c.options<HphsOptions>("hphs").dedup_any_m = 0.15 * effective_range_m(c); }},
      // Not derived: hphs.subregion.max_cell_size_m. The subregions order the
      // map, not what the sensor sees; 3.5 m cells (E) sent the robot back and
      // forth between many small regions.
      {{"hphs.selection.kernel_m", "= min(4 m, E) (k)"},
       [](RunConfig& c) { c.options<HphsOptions>("hphs").kernel_m = std::min(4.0, effective_range_m(c)); }},
      // The termination check's minimum group: one cell per metre of E
      // (10 for the paper's robot), and no fewer than 7. A sensor that sees
      // 10 m past a door maps its far side as a band; a 3.5 m one sees only
      // the edge at its range cap, sparse. TurtleBot3 Burger, generated
      // rooms world 5 / hazards world 3 / indoor 1 seed 1: at 10 (or 8)
      // HPHS declared rooms w5 done at 16.8 %; at 7, 99.7 % / 98.3 % /
      // 473 m; at 5, 99.7 % / 98.8 % / 576 m (379 m at 10). By the body
      // instead (round(2 R / 0.06 m)), the TurtleBot2 got 6 and drove
      // 530 -> 812 m on indoor 1, ending stuck.
      // A group is a length of frontier, so the rule is in metres: 0.1 m of
      // frontier per metre of E, no less than 0.7 m (7 cells at 0.1 m, the
      // figures above). At 0.05 m a TurtleBot3 Waffle Pi's 7 cells (0.35 m)
      // kept every crumb of a wall's outline: indoor 2 seeds 1-3 drove
      // 769.8 / 929.7 / 947.9 m, 618.7 / 530.3 / 673.7 m at 14 cells with
      // the grouping radius below also in metres.
      {{"hphs.selection.dense_check_min_cells", "= round(max(0.7 m, 0.1 E) / mapper.resolution_m)"},
       [](RunConfig& c) {
         c.options<HphsOptions>("hphs").dense_check_min_cells = static_cast<int>(
             std::lround(std::max(0.7, 0.1 * effective_range_m(c)) / c.mapper.resolution_m));
       }},
      // The same check's grouping radius: 0.3 m (3 cells at 0.1 m, which
      // joined the sparse cells of an edge seen at the range cap).
      {{"hphs.selection.dense_group_radius_cells", "= max(1, round(0.3 m / mapper.resolution_m))"},
       [](RunConfig& c) {
         c.options<HphsOptions>("hphs").dense_group_radius_cells =
             std::max(1, static_cast<int>(std::lround(0.3 / c.mapper.resolution_m)));
       }},
      // A corridor's mapped end shows a frontier about as wide as the
      // corridor, fewer cells where the mapped end is rounded: a Waffle
      // Pi's 0.675 m corridor showed 4. Half the narrowest passage
      // navigation passes, floor(lethal / resolution) + 1 cells. Such a group
      // counts only beside a standable free cell (hphs_planner.h).
      {{"hphs.selection.dense_passage_min_cells", "= floor(lethal_radius_m / mapper.resolution_m) + 1"},
       [](RunConfig& c) {
         const double cells = c.navigation.costmap.lethal_radius_m / c.mapper.resolution_m;
         c.options<HphsOptions>("hphs").dense_passage_min_cells = static_cast<int>(std::floor(cells + 1e-9)) + 1;
       }},
      {{"hphs.selection.min_commit_s", "= 0.2 E / robot.max_speed_mps"},
       [](RunConfig& c) { c.options<HphsOptions>("hphs").min_commit_s = 0.2 * effective_range_m(c) / c.robot.max_speed_mps; }},
      // Not derived: hphs.selection.look_max_distance_m (no limit). Bounded
      // at 0.5 E, the looks skipped a room behind a slit whenever the robot
      // happened to end farther away (generated hazards worlds, 86 %).
      // The phantom rule: looks count only where a column per cell reaches.
      {{"frontier_rules.view_range_m", "= min(0.4 E, 0.7 mapper.resolution_m x lidar.columns / 2 pi)"},
       [](RunConfig& c) {
         c.phantom.view_range_m = std::min(0.4 * effective_range_m(c),
                                           0.7 * c.mapper.resolution_m * c.lidar.columns / (2.0 * kPi));
       }},
      // The oracle sees as the sensor does.
      {{"oracle.sensor_range_m", "= E"}, [](RunConfig& c) { c.options<OracleOptions>("oracle").sensor_range_m = effective_range_m(c); }},
      {{"oracle.free_range_m", "= E"}, [](RunConfig& c) { c.options<OracleOptions>("oracle").free_range_m = effective_range_m(c); }},
      // Capped: with the VLP-16's 1800 columns the oracle stalled at 22 % of
      // indoor 2 (jackal_vlp16, seeds 1-2); with 360 it completes.
      {{"oracle.rays", "= min(360, lidar.columns)"},
       [](RunConfig& c) { c.options<OracleOptions>("oracle").rays = std::min(360, c.lidar.columns); }},
      // TARE's coverage follows the mapper.
      {{"tare.coverage_range_m", "= E"}, [](RunConfig& c) { c.options<TareOptions>("tare").coverage_range_m = effective_range_m(c); }},
      {{"tare.horizon_m", "= 2 E"}, [](RunConfig& c) { c.options<TareOptions>("tare").horizon_m = 2.0 * effective_range_m(c); }},
      // Not derived: tare.look_max_distance_m (no limit), as HPHS's. Bounded
      // at 0.5 E, TARE's looks skipped the room behind a hazards world's slit
      // whenever the robot ended farther away.
  };
  return r;
}

void collect(const YAML::Node& node, const std::string& prefix, std::set<std::string>* out) {
  for (const auto& kv : node) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    if (kv.second.IsMap()) {
      collect(kv.second, key, out);
    } else {
      out->insert(key);
    }
  }
}

}  // namespace

double effective_range_m(const RunConfig& c) { return std::min(c.mapper.mapping_range_m, c.lidar.max_range_m); }

const std::vector<DerivedRule>& derived_rules() {
  static const std::vector<DerivedRule> docs = [] {
    std::vector<DerivedRule> d;
    for (const Rule& r : rules()) d.push_back(r.doc);
    return d;
  }();
  return docs;
}

std::set<std::string> yaml_key_paths(const std::string& file) {
  YAML::Node root = load_yaml_file(file);
  std::set<std::string> out;
  if (!root || root.IsNull()) return out;
  if (!root.IsMap()) throw InputError(file + ": document must be a mapping of key: value");
  collect(root, "", &out);
  return out;
}

std::vector<std::string> derive_parameters(RunConfig* c, const std::set<std::string>& explicit_keys,
                                           double scene_area_m2) {
  std::vector<std::string> derived;
  for (const Rule& r : rules()) {
    if (explicit_keys.count(r.doc.key)) continue;
    if (r.apply) {
      r.apply(*c);
    } else {
      r.apply_with_scene(*c, scene_area_m2);
    }
    derived.push_back(r.doc.key);
  }
  return derived;
}

}  // namespace hphs
