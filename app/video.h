// --video: an MP4 of the exploration, one frame every few planner cycles,
// drawn by the same renderer as map.png (the map growing, the robot, its
// LiDAR slice, the frontiers and subregions), encoded by OpenCV.
#pragma once

#include <memory>
#include <string>

#include "app/runner.h"
#include "sim/truth/world.h"

namespace hphs {

class VideoRecorder {
 public:
  // Writes to `path` at `fps` frames per second, one frame every
  // `every_cycles` planner cycles. An existing `path` is refused unless
  // `overwrite`. Throws InputError if the file cannot be opened for writing.
  VideoRecorder(const std::string& path, const World& world, const std::string& label, int every_cycles = 5,
                double fps = 20.0, bool overwrite = false);
  // Removes the unfinished film (a run that was interrupted or failed).
  ~VideoRecorder();
  // Checks the film and moves it into place; throws OutputError.
  void finish();
  void on_cycle(const CycleView& view);
  int frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const World& world_;
  std::string label_;
  int every_;
  int cycle_ = 0;
  int frames_ = 0;
};

}  // namespace hphs
