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
  // Stall detection, for a robot without a bumper: when every command for
  // this long asked the robot forward and its odometry moved less than a
  // fifth of what was asked, the wheels pushed against something. The arc
  // just ahead of the body (+-60 deg about the heading) is marked occupied
  // in the robot's own map, at the bottom of the body, as the bumper marks a
  // contact (the drive sees the stall: encoders that stop while the motors
  // are driven). Without it a low box under a 2-D LiDAR's plane stops the
  // robot on every path through it, and a planner gives up on what lies
  // behind. 0 = off (s) [ours].
  double stall_window_s = 1.0;
};

}  // namespace hphs
