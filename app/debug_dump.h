// --debug-dir DIR: what the planner thought, cycle by cycle.
//   DIR/cycles.jsonl   one JSON object per planner cycle: t, pose, the
//                      decision (go / keep / done), the frontiers with their
//                      kind, the subregions with their state, the arranged
//                      order and the target (PlannerDebug, as it stood);
//   DIR/frame-TTTTTT.png  the map with that overlay, drawn by the same
//                      renderer as map.png, every `frame_period_s` of
//                      simulated time (TTTTTT: tenths of a second) and at
//                      the last cycle.
// Written into DIR.partial and moved to DIR by finish(), with the rules of
// every output folder (app/output_dir.h: a new folder, or an earlier debug
// recording with --overwrite; one writer); an interrupted run leaves
// nothing behind (discard()).
#pragma once

#include <memory>
#include <string>

#include "app/output_dir.h"
#include "app/runner.h"
#include "sim/truth/world.h"

namespace hphs {

// One cycles.jsonl line (no newline). Field names are stable.
std::string cycle_json(const CycleView& view);

class DebugRecorder {
 public:
  // Throws InputError for a refused path (see app/output_dir.h).
  DebugRecorder(const std::string& dir, const World& world, const std::string& label, double frame_period_s = 5.0,
                bool overwrite = false);
  ~DebugRecorder();
  DebugRecorder(const DebugRecorder&) = delete;
  DebugRecorder& operator=(const DebugRecorder&) = delete;

  void on_cycle(const CycleView& view);
  // Draws the run's last state (its final map, trajectory and planner
  // overlay) and moves DIR.partial to DIR.
  void finish(const RunResult& result);
  void discard();
  int frames() const { return frames_; }

 private:
  void frame(const CycleView& view);

  std::unique_ptr<OutputDir> out_;
  const World& world_;
  std::string label_;
  double period_s_;
  double next_frame_s_ = 0.0;
  std::string cycles_;  // cycles.jsonl, written whole by finish()
  int frames_ = 0;
};

}  // namespace hphs
