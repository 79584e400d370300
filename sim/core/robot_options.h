// The robot's body and its motion limits: read by the physics, navigation
// and the planners' derived parameters alike.
#pragma once

namespace hphs {

struct RobotOptions {
  double radius_m = 0.3;             // body circle, also the navigation footprint
  double ground_clearance_m = 0.1;   // body spans [ground_clearance_m, height_m]
  double height_m = 0.75;
  double max_speed_mps = 2.0;        // the paper's local-planner limit
  double max_yaw_rate_dps = 90.0;
  double max_accel_mps2 = 2.5;
  double max_yaw_accel_dps2 = 360.0;
  // A front bumper (the Kobuki's three switches): a contact within +-90 deg
  // of the heading marks its cell occupied in the robot's own map, at the
  // bottom of the body, as kobuki_bumper2pc feeds a costmap. Off: the
  // robot learns of an obstacle only from its LiDAR.
  bool bumper = false;
};

}  // namespace hphs
