// The omniscient reference: a planner that knows the ground truth and
// drives a short tour of viewpoints that together see the observable region
// (sim/truth/ground_truth.h). Its distance is the yardstick for how far each
// planner is from omniscience ("distance / oracle" in the tables).
//
// At the first cycle: candidate viewpoints among the cells where the robot
// fits (the ground truth's configuration space) and navigation's costmap,
// drawn on the true raster, is not lethal (the same inflation,
// lethal_radius_m): per block of viewpoint_spacing_m the cell nearest its
// centre, and per 0.3 m block of the clear region's boundary one more (the
// poses closest to gaps and corners). Each sees the observable cells in line
// of sight on the true band raster within the mapper's range. A greedy set
// cover (lazy, the same picks as greedy_cover) of the cells the map does not
// know, to cover_fraction of them, and an open tour from the robot by
// nearest neighbour, 2-opt and Or-opt (planner/common/tour.h) on path
// distances of a coarse grid.
//
// Then it drives the tour with the shared navigation, skipping a viewpoint
// once it would see fewer than min_gain_cells unknown cells, the cover's own
// bar (what it saw on the way counts).
// A viewpoint outside the map's window (navigation cannot plan there) is
// approached through intermediate goals: the farthest point of the true
// shortest path that lies inside the window and off the robot costmap's
// lethal cells. A viewpoint navigation reports unreachable (or whose
// intermediate goal is where the robot already is) counts a failure and is
// left; after max_unreachable failures it is never chosen again, nor is a
// viewpoint once reached (what it did not map from there it will not). When the
// tour is used up below finish_completion, the cover is re-planned from the
// robot's map. It is done once the map knows finish_completion of the
// observable region, never before: if it cannot get there it keeps
// re-trying and the run ends stuck or timed out, never "complete".
#pragma once

#include <cstdint>
#include <vector>

#include "planner/common/goal_tracker.h"
#include "planner/common/planner.h"
#include "planner/navigation/best_first.h"
#include "sim/truth/ground_truth.h"

namespace hphs {

struct OracleOptions {
  double viewpoint_spacing_m = 1.0;  // lattice of candidate viewpoints
  double clearance_m = 0.4;          // unused: candidates use lethal_radius_m (kept for old configs)
  // Ranges: derived from the sensor unless set (app/derived_params.h:
  // mapper.mapping_range_m capped by the LiDAR's): the mapper records nothing beyond.
  double sensor_range_m = 10.0;
  double free_range_m = 10.0;
  int rays = 360;                    // rays per viewpoint for line of sight
  int target_stride_cells = 2;       // unused since the cover re-plans on every unknown cell
  double cover_fraction = 0.95;      // each cover stops at this share of the coverable unknown cells
  double path_cell_m = 0.3;          // cell of the grid for tour distances
  double skip_unknown_fraction = 0.02;  // unused (kept for old configs): the skip rule is min_gain_cells
  int min_gain_cells = 20;           // a viewpoint must see this many unknown cells to be chosen
  double finish_completion = 0.99;   // done only at this completion of the observable region
  int max_unreachable = 2;           // unreachable reports before a viewpoint is dropped
  // The last resort once no viewpoint's predicted view adds a cell: looks
  // at the observable cells still unknown from view points navigation
  // picks on the robot's map, each place once, at most this many.
  int max_close_looks = 40;
  // A viewpoint counts as reached this close (m), not within navigation's
  // goal tolerance: its view was predicted from its own cell, and a view
  // through a slit changes within a few centimetres of the pose.
  double viewpoint_tolerance_m = 0.15;
  // Set by the runner: navigation's lethal inflation (m).
  double lethal_radius_m = 0.35;
};

class OraclePlanner : public Planner {
 public:
  OraclePlanner(const OracleOptions& options, const GroundTruth& truth) : options_(options), truth_(truth) {}
  PlannerDecision plan(const PlannerInput& input) override;
  PlannerDebug debug() const override { return debug_; }

  // The current tour (viewpoints in visiting order, the next first) and the
  // length of the first planned tour by the planner's own path distances.
  const std::vector<Vec2>& tour() const { return tour_; }
  double tour_length_m() const { return tour_length_m_; }
  int replans() const { return replans_; }

 private:
  OracleOptions options_;
  const GroundTruth& truth_;
  bool prepared_ = false;
  // What a viewpoint sees: raster indices of observable cells, sorted and
  // kept as runs of consecutive indices (start, length). A view's cells lie
  // in rows, so the runs take a fraction of the memory of the indices
  // themselves, which were the oracle's largest data (about 100 MB on
  // indoor 2). Every use counts or marks the cells, which no order changes.
  class CellRuns {
   public:
    // `cells`: distinct raster indices of a raster `width` cells wide;
    // `mark`: a zeroed scratch of the raster's size, left zeroed.
    CellRuns(const std::vector<int>& cells, int width, std::vector<uint8_t>* mark);
    template <class F>
    void for_each(F&& f) const {
      for (size_t r = 0; r + 1 < runs_.size(); r += 2) {
        for (uint32_t i = runs_[r], end = runs_[r] + runs_[r + 1]; i < end; ++i) f(static_cast<int>(i));
      }
    }

   private:
    std::vector<uint32_t> runs_;
  };
  // Candidates (raster cells), what each sees, and per candidate a cached
  // coarse distance field.
  std::vector<int> cand_;
  std::vector<CellRuns> sees_;
  KnownCount known_{truth_};  // the observable region's cells the map knows
  int known_generation_ = -1;
  std::vector<std::vector<float>> field_;
  std::vector<int> fails_;
  std::vector<uint8_t> pass_;  // coarse grid
  int factor_ = 1, cw_ = 0, ch_ = 0;

  std::vector<int> order_;  // candidate ids of the tour
  std::vector<Vec2> tour_;
  double tour_length_m_ = -1.0;
  int replans_ = 0;
  int idle_cycles_ = 0;
  int low_gain_replans_ = 0;
  static constexpr int kMaxLowGainReplans = 3;
  int min_gain_now_ = 1;  // the last cover's min_gain_cells (the skip rule uses the same)
  std::vector<Vec2> looked_;  // places of the close looks taken
  bool looking_ = false;
  bool need_plan_ = true;
  GoalTracker goal_;
  PlannerDebug debug_;
  BestFirst search_;

  void prepare();
  void pop_front();
  void replan(Vec2 robot, const OccupancyGrid& map);
  bool nothing_left(const OccupancyGrid& map, int cand) const;
  bool unknown(const OccupancyGrid& map, int raster_index) const;
  const std::vector<float>& field(int cand);
  std::vector<float> dijkstra(int coarse_source);
  int coarse_of(Vec2 p) const;
  Vec2 raster_center(int i) const;
  Vec2 goal_toward(int cand, const PlannerInput& in);
  PlannerDecision close_look(const PlannerInput& in);
};

}  // namespace hphs
