// TARE (Cao et al., RSS 2021) reduced to 2-D: a hierarchy of a coarse
// global plan over subspaces and a detailed local plan over viewpoints
// (facts in ../shared/paper/baselines.md).
//
// Targets: "surface" cells (occupied cells bordering known free space) not
// yet observed from within coverage_range_m, and dense frontier cells
// (planner/frontier_planner's predicate), one per 2 x 2 block.
// Global: a grid of cell_m subspaces, each UNSEEN (nothing known), EXPLORING
// (more than covered_max_targets targets) or COVERED. An open tour from the
// robot over the EXPLORING subspaces' targets outside the local horizon, by nearest
// neighbour, 2-opt and Or-opt (planner/common/tour.h); the robot's leg by
// path distance, the others Euclidean.
// Local: in the square horizon of horizon_m around the robot, viewpoints on
// a viewpoint_spacing_m lattice of reachable known-free cells cover the
// targets they see in line of sight (no occupied cell between; unknown
// cells do not occlude) within coverage_range_m, if at least
// min_view_gain; targets no such viewpoint sees are given up. Randomised
// greedy set cover (one of the top_k by gain), then an open tour from the
// robot that ends at the first global subspace (the stitch); repeated
// cover_rounds times, the shortest kept. The robot goes to the first
// viewpoint of the local tour, or to the first global subspace when the
// horizon holds nothing to cover. Replans every replan_period_s and when a
// goal is reached or unreachable. Done when no target is left to cover;
// targets no viewpoint covers (behind a slit, seen at a grazing angle) are
// first looked at once each from a view point, as every planner here does
// (the frontier cells in groups of FrontierCellOptions::min_group_cells).
#pragma once

#include <cstdint>
#include <random>
#include <unordered_set>
#include <vector>

#include "planner/common/frontier_rules.h"
#include "planner/common/goal_tracker.h"
#include "planner/common/look_backlog.h"
#include "planner/navigation/grid_search.h"
#include "planner/common/planner.h"

namespace hphs {

struct TareOptions {
  double cell_m = 6.0;
  int covered_max_targets = 3;
  double horizon_m = 20.0;
  double viewpoint_spacing_m = 0.6;
  double coverage_range_m = 10.0;   // the mapper's free-space trace range
  int min_view_gain = 3;            // a viewpoint must cover this many targets ("enough new surface")
  int top_k = 3;
  int cover_rounds = 10;
  double replan_period_s = 1.0;
  double blacklist_radius_m = 0.5;  // targets this close to an unreachable goal are dropped
  // Done once every goal for this long was unreachable, none reached
  // between (planner/common/goal_tracker.h, UnreachableStreak); 0: never.
  double give_up_after_s = 60.0;
  uint64_t seed = 1;
  PhantomOptions phantom;  // the shared rule (set from frontier_rules)
  // Ours: before "done" while targets are left that no viewpoint covers,
  // each is looked at once from a view point (planner/common/look_backlog.h).
  bool look_at_unreachable = true;
  LookBacklogOptions look;  // no distance limit (configs/tare.yaml, look_max_distance_m)
};

enum class SubspaceState : uint8_t { kUnseen, kExploring, kCovered };

class TarePlanner : public Planner {
 public:
  explicit TarePlanner(const TareOptions& options) : options_(options), rng_(options.seed) {}
  PlannerDecision plan(const PlannerInput& input) override;
  PlannerDebug debug() const override { return debug_; }

 private:
  TareOptions options_;
  std::mt19937_64 rng_;
  int generation_ = -1;
  std::vector<uint8_t> frontier_;           // per map cell: the dense frontier predicate
  std::vector<int> group_of_, group_sizes_;  // done_or_look's grouping of frontier_
  PhantomFrontiers phantom_{options_.phantom};  // the shared rule: no frontier where repeated looks saw nothing
  bool live_frontier(int i) const { return frontier_[i] && !phantom_.phantom_at(i); }
  std::unordered_set<uint64_t> covered_;      // global cells of surface observed from close by
  std::unordered_set<uint64_t> abandoned_;    // targets no reachable viewpoint covers
  std::vector<CellIndex> goal_targets_;      // what the pursued viewpoint should cover
  Blacklist blacklist_;
  LookBacklog looks_{options_.look};
  bool looking_ = false;  // the goal is the backlog's, handed over as a look
  int known_before_look_ = 0;
  GoalTracker goal_;
  UnreachableStreak streak_;
  double last_plan_s_ = -1e9;
  GridSearch search_;
  PlannerDebug debug_;

  // The stages of plan(), in order.
  // Events: navigation's reports about the goal; true if the tour must be re-planned.
  bool take_events(const PlannerInput& in);
  // The viewpoint pursued still has something to cover (or the re-plan period has not passed).
  bool keep_viewpoint(const PlannerInput& in) const;
  // Targets: surface cells not yet covered, and frontier cells.
  void observe(const PlannerInput& in);
  std::vector<CellIndex> targets(const OccupancyGrid& map) const;
  // A target's path distance: that of a settled free cell next to it (after search_'s Dijkstra).
  double reach(const Costmap& cm, CellIndex c) const;
  // Global level: subspaces outside the horizon, their tour, and its first stop (the exit).
  bool global_exit(const Costmap& cm, const std::vector<CellIndex>& T, const Box2& horizon, Vec2 robot, Vec2* exit);
  // Local level: the viewpoint lattice in the horizon and the local targets each sees.
  struct LocalViews {
    std::vector<int> local;             // indices into the targets: those in the horizon
    std::vector<Vec2> views;            // viewpoints
    std::vector<double> view_path;      // their path distance from the robot
    std::vector<std::vector<int>> sets; // per viewpoint, the local targets (indices into local) it sees
  };
  LocalViews local_views(const Costmap& cm, const std::vector<CellIndex>& T, const Box2& horizon);
  // The shortest local tour of cover_rounds randomised set covers.
  void local_tour(const LocalViews& lv, Vec2 robot, bool has_exit, Vec2 exit, std::vector<int>* best_tour,
                  std::vector<int>* best_chosen);
  // Done, unless a target still borders unknown space and gets a look.
  PlannerDecision done_or_look(const OccupancyGrid& map, const Costmap* costmap, Vec2 robot, double t);
};

}  // namespace hphs
