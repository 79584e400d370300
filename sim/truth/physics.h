// The physical scene: Box2D static geometry for the primitives and a
// differential-drive robot as a dynamic circle. Box2D stays behind this
// header (pimpl): the rest of the project sees poses, hits and counts.
#pragma once

#include <memory>
#include <vector>

#include "sim/core/geometry.h"
#include "sim/core/robot_options.h"
#include "sim/truth/world.h"

namespace hphs {

// One surface interval of a primitive along a planar ray: the ray enters its
// footprint at d_in and leaves at d_out (planar metres from the origin).
struct RayHit {
  double d_in = 0.0;
  double d_out = 0.0;
  double z_min = 0.0;
  double z_max = 0.0;
};

class Physics {
 public:
  // dt_s: the fixed time step. Throws InputError for geometry Box2D rejects.
  Physics(const World& world, const RobotOptions& robot, double dt_s);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  // Advances one step with the commanded (v, w), after applying the speed,
  // yaw-rate and acceleration limits.
  void step(double v_cmd_mps, double w_cmd_radps);

  Pose2 pose() const;
  double speed_mps() const { return v_; }
  double yaw_rate_radps() const { return w_; }
  // Contact episodes between the robot and obstacles so far: a contact
  // that begins more than kContactGapS after the last one ended (with any
  // obstacle fixture); touching several fixtures at once, or brushing the
  // same wall again within the gap, is one episode.
  int collisions() const;
  static constexpr double kContactGapS = 0.5;
  // Where each episode that began during the last step() touched the
  // obstacle (world frame), so the caller can look at its map there.
  const std::vector<Vec2>& episodes_begun() const;

  // For each angle of a fan of planar rays from `origin`: every primitive
  // footprint the ray crosses within max_range_m, in no particular order.
  // A footprint that contains the origin is reported with d_in = 0.
  // (*hits)[i] belongs to angles[i]; its storage is reused between calls.
  // With `fan` given (the beams' origin height and slope range), a ray is
  // cut short at the first footprint that stops every beam of the column
  // (one whose height range covers all of them there): nothing behind it
  // can be seen, and the broadphase need not look.
  struct BeamFan {
    double height_m = 0.0;
    double tan_min = 0.0, tan_max = 0.0;
  };
  //
  // The rays walk a uniform grid of the static fixtures (built once; the
  // scene never moves) and test each fixture with Box2D's own shape ray
  // cast, so every hit is the one Box2D's broadphase would give. Not
  // thread-safe (per-fixture visit marks).
  void cast_fan(Vec2 origin, const std::vector<double>& angles, double max_range_m,
                std::vector<std::vector<RayHit>>* hits, const BeamFan* fan = nullptr) const;
  // The same through Box2D's broadphase (b2World::RayCast): the reference
  // cast_fan is tested against. The hits may come in another order.
  void cast_fan_broadphase(Vec2 origin, const std::vector<double>& angles, double max_range_m,
                           std::vector<std::vector<RayHit>>* hits, const BeamFan* fan = nullptr) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  RobotOptions robot_;
  double dt_;
  double v_ = 0.0;
  double w_ = 0.0;
};

}  // namespace hphs
