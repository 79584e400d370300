// The HPHS planner (paper, Algorithm 1): hybrid frontier sampling, the
// filter, subregion segmentation and arrangement, frontier selection.
// Each cycle:
//   F_all  <- LiDAR and local image sampling          (sampling.h)
//   F_filt <- filter (validity, duplicates, visited, unreachable)
//   SR     <- subregions of the known map; G* <- arrangement (arrangement.h)
//   target <- argmax Gain over the frontiers of G*'s first subregion (Eq. 5-8)
//   done when no frontier is left after a global image search.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "planner/common/frontier_rules.h"
#include "planner/common/goal_tracker.h"
#include "planner/common/look_backlog.h"
#include "planner/hphs/path_field.h"
#include "planner/hphs/arrangement.h"
#include "planner/hphs/sampling.h"
#include "planner/common/known_bounds.h"
#include "planner/common/planner.h"

namespace hphs {

struct HphsOptions {
  bool lidar_sampling = true;   // ablation switches
  bool image_sampling = true;
  bool subregions = true;       // off: one global region
  LidarSamplingOptions lidar;
  ImageSamplingOptions image;
  // Filter (published code's windows, paper's field-of-view test).
  double window_half_m = 0.3;          // validity window around a new point
  double min_unknown_fraction = 0.2;   // unknown fraction must lie in (min, max)
  double max_unknown_fraction = 0.9;
  double max_occupied_fraction = 0.3;
  double obstacle_clearance_m = 0.1;   // no occupied cell within this
  std::array<double, 3> dedup_radius_m = {0.3, 2.0, 0.5};  // against its own kind: gap, open, image
  double dedup_any_m = 1.5;            // against every current frontier
  double fov_radius_m = 2.5;           // paper: dropped if a frontier lies in its field of view (line of sight within this)
  // The field-of-view test as the sensor sees: the sight line must pass
  // through free cells only (unknown hides as an obstacle does) and lie
  // within the LiDAR's vertical field of view's reach on the floor plan
  // (fov_min_range_m: nearer, the lowest beam passes over the point).
  // false: the old test, where only occupied cells block.
  bool fov_sensor_model = true;
  double fov_min_range_m = 0.0;
  double visited_radius_m = 1.5;       // every frontier this close to the robot is removed as visited (paper)
  double min_sample_distance_m = 2.0;  // new points closer than this to the robot are not added
  double visited_goal_radius_m = 1.5;  // ... or this close for the current goal
  // Ours: the termination searches (global and dense) take no point this
  // close to a goal already removed as visited; the robot stood by it and
  // what is left there could not be seen. 0 = off.
  double revisit_radius_m = 1.5;
  // Ours: a termination search's find (global or dense) that navigation
  // could not reach, or that the robot reached without clearing it, counts
  // as visited too: the searches then take no point within
  // revisit_radius_m of it. false (default): only its unreachable_radius_m
  // is closed. Measured in configs/hphs.yaml: shorter end games, but the
  // slit rooms of hazards worlds need the nearby finds it gives up.
  bool revisit_failed_searches = false;
  double recheck_half_m = 0.6;         // each cycle: removed if this window holds
  int recheck_max_occupied = 5;        //   at least this many occupied cells
  int recheck_min_unknown = 1;         //   or at most this many unknown cells
  double unreachable_radius_m = 0.5;   // nothing is sampled again this close to an unreachable goal
  // Paper: unreachable frontiers are deleted "in real time": each cycle,
  // a frontier the path field does not reach (while some frontier is
  // reachable) is removed. false (default, measured in configs/hphs.yaml):
  // it only sits the cycle out.
  bool drop_unreachable = false;
  PhantomOptions phantom;              // the shared rule: no frontier where repeated looks saw nothing
  ArrangementOptions arrangement;
  // Path distances (ours, as the published code's notes suggest): one
  // Dijkstra per cycle through the known free space gives the robot's
  // distance to every frontier; Eq. 4's first leg (to a subregion: to its
  // nearest frontier) and Eq. 5's travelling gain use it, and frontiers it
  // cannot reach are passed over for the cycle. Off: Euclidean, as the paper.
  bool path_distances = true;
  int path_cell_factor = 3;            // coarse cells of the path-distance field, in map cells
  double path_period_s = 0.5;          // the field is expanded from the robot this often
  // Selection, Eq. 5-8.
  double tau1 = 0.8;                   // travelling (published code's weight 0.8)
  double tau2 = 0.1;                   // orientation
  double tau3 = 0.1;                   // information
  double kernel_m = 4.0;               // k: side of the information kernel
  double s_occupied = 1.0;             // Eq. 7: 0 <= s_o <= s_f <= s_u
  double s_free = 3.0;
  double s_unknown = 5.0;
  // Ours: the current goal is kept while a new best beats its Gain by less
  // than this, so min-max normalisation noise does not flip the target
  // between two near-equal points every cycle. 0 = the paper's pure argmax.
  double switch_margin = 0.1;
  // Ours: a new target replaces a goal that still stands only after the
  // goal was held this long (s). 0 = the paper's choice every cycle.
  double min_commit_s = 1.0;
  // Ours: before declaring the exploration complete, a dense frontier
  // detection (the baseline's) over the map; a reachable group of at least
  // this many cells keeps it going, its nearest cell the next target. The
  // published filter drops doorway and corridor-turn frontiers (their
  // windows hold walls), which ended 18 % of 200 generated worlds below 95 %.
  // 0 = off (Algorithm 1 as published).
  int dense_check_min_cells = 10;
  // The dense check's grouping radius (cells, Chebyshev): 3 joins the
  // sparse cells of an edge seen only at the range cap, which the
  // baselines' 2 split into groups of 9 and 5 (a maze corridor left at 88 %).
  int dense_group_radius_cells = 3;
  // Ours: the check also counts a group of at least dense_check_min_cells
  // open edge cells (planner/common/frontier_cells.h). A 3.5 m sensor maps
  // a door's far side as a patch whose dense cells, a few per piece of an
  // edge the walls behind the door cut, fall short of any group minimum.
  bool dense_check_open_edges = true;
  // Ours: the check also counts a smaller group, of at least this many
  // cells, that closes a passage made for the robot: the mapped end of a
  // corridor (a TurtleBot3 Burger's 0.45 m corridor showed a frontier of
  // 4 cells, under the 7 a group needs). Beside it the robot can stand,
  // walled in on both sides for a body's length behind; past it lies
  // unknown space larger than a solid obstacle's inside (add_dense_frontier).
  // A hole in a wall seen at a grazing angle has no walls behind it. 0 =
  // off; 4 is the paper robot's (floor(0.35 m / 0.1 m) + 1).
  int dense_passage_min_cells = 4;
  // Ours: completion is declared only after this many cycles in a row
  // without a frontier (1 = Algorithm 1 at once). As the frontier baseline.
  int done_confirm_cycles = 10;
  // Done once every goal for this long was unreachable, none reached
  // between (planner/common/goal_tracker.h, UnreachableStreak); 0: never.
  double give_up_after_s = 60.0;
  // Ours: goals navigation could not reach are looked at once from a view
  // point before the exploration is declared done (what lies behind a slit
  // narrower than the robot is observable; planner/common/look_backlog.h).
  bool look_at_unreachable = true;
  LookBacklogOptions look;  // no distance limit (configs/hphs.yaml, look_max_distance_m)
};

struct Frontier {
  Vec2 p;
  FrontierKind kind;
  // Found by the termination test's global search: exempt from the
  // visited-radius rule (the robot was near but did not see it), dropped
  // instead when reached without clearing it.
  bool global = false;
  // Added by the dense check at termination: kept until reached or until
  // no unknown is left around it (the obstacle count does not drop it).
  bool dense = false;
  double added_s = 0.0;  // when it was sampled (the unreachable test waits for a newer path field)
};

class HphsPlanner : public Planner {
 public:
  explicit HphsPlanner(const HphsOptions& options) : options_(options) {}
  PlannerDecision plan(const PlannerInput& input) override;
  PlannerDebug debug() const override { return debug_; }

  const std::vector<Frontier>& frontiers() const { return frontiers_; }
  const std::vector<Subregion>& subregions() const { return subregions_; }
  int selected_subregion() const { return selected_; }

  // Filter test for a new point against the map (validity window and
  // obstacle clearance). Exposed for tests.
  bool valid_on_map(const OccupancyGrid& map, Vec2 p) const;
  // Eq. 8's Gain of each candidate (min-max normalised over them).
  // travel (optional): the travelling distance of each candidate (Eq. 5);
  // Euclidean when empty.
  std::vector<double> gains(const std::vector<Vec2>& candidates, const OccupancyGrid& map,
                            const Pose2& pose, const std::vector<double>& travel = {}) const;
  // Eq. 9: index of the best candidate, -1 if none.
  int select(const std::vector<Vec2>& candidates, const OccupancyGrid& map, const Pose2& pose) const;

 private:
  HphsOptions options_;
  std::vector<Frontier> frontiers_;
  std::array<std::vector<Vec2>, 3> memory_;  // every point ever added, per kind
  Blacklist unreachable_;
  // No frontier had a path this cycle (see plan(): with only the
  // termination search's find left, the goal is then looked at).
  bool none_reachable_ = false;
  LookBacklog looks_{options_.look};
  bool looking_ = false;     // the goal is the backlog's, handed over as a look
  bool goal_from_search_ = false;  // the goal is a termination search's find (Frontier::global)
  SwitchHistory switches_;  // the targets handed over, to tell an oscillation (select())
  int known_before_look_ = 0;
  int idle_cycles_ = 0;  // cycles in a row that found no frontier
  // Goals removed because the robot came within visited_goal_radius_m:
  // the termination searches do not send it back to them.
  std::vector<Vec2> visited_;
  std::vector<Vec2> previous_order_;
  std::vector<Subregion> subregions_;
  int n_w_ = 0, n_h_ = 0;
  int selected_ = -1;
  GoalTracker goal_;
  UnreachableStreak streak_;
  PlannerDebug debug_;
  PathField field_;
  double field_time_s_ = -1e9;
  double now_s_ = 0.0;  // the current cycle's time
  int field_generation_ = -1;
  KnownBounds known_;
  PhantomFrontiers phantom_{options_.phantom};
  // The termination's dense frontier cells, kept up to date every cycle
  // from the map's changes (a full detection at each check read the whole
  // window, mostly unknown margin, a twentieth of an indoor 2 run).
  std::vector<uint8_t> dense_flags_;
  int dense_generation_ = -1;
  std::vector<double> path_distances(const PlannerInput& in);
  void add_dense_frontier(const PlannerInput& in);
  // The stages of plan(), Algorithm 1's, in order.
  // Events: navigation's reports about the goal (a look's result, an unreachable or uncleared frontier).
  void take_events(const PlannerInput& in);
  // Hybrid sampling (LiDAR, image) and the filter.
  void sample(const PlannerInput& in);
  // No frontier left: the termination searches; a verdict (done, keep, a
  // look), or none if they found a frontier.
  std::optional<PlannerDecision> terminate(const PlannerInput& in);
  // Segmentation: the subregion grid over the known bounds, and each frontier's subregion.
  void segment_known(const PlannerInput& in, std::vector<int>* region_of);
  // Path distances (Eq. 4's first leg, Eq. 5); unreachable frontiers leave their subregion (-1).
  std::vector<double> reachable_travel(const PlannerInput& in, std::vector<int>* region_of);
  // Arrangement (Eq. 3): the visiting order of the subregions holding frontiers (indices into *active).
  std::vector<int> arrange_subregions(const Pose2& pose, const std::vector<int>& region_of,
                                      const std::vector<double>& travel, std::vector<int>* active);
  // Selection (Eq. 5-8) inside the first subregion, the debug view, hysteresis and commitment.
  PlannerDecision select(const PlannerInput& in, const std::vector<int>& region_of, const std::vector<double>& travel,
                         const std::vector<int>& order, const std::vector<int>& active);

  void add_samples(const std::vector<FrontierPoint>& samples, const OccupancyGrid& map, Vec2 robot,
                   bool global = false);
  void prune(const OccupancyGrid& map, const Pose2& pose);
  bool line_of_sight(const OccupancyGrid& map, Vec2 a, Vec2 b) const;
  // The per-cycle recheck: too many obstacles or too little unknown around p.
  bool settled(const OccupancyGrid& map, Vec2 p) const;
  bool near_visited(Vec2 p) const;
};

}  // namespace hphs
