// Inputs and outputs of the landing state machine: a snapshot of everything the
// vehicle knows at one control tick, and the command the machine answers with.
// ROS-free: the ROS layer fills these from messages, the tests fill them by hand.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

namespace landing_fsm {

enum class State {
  kIdle,
  kUwbGuidance,
  kTracking,
  kDescending,
  kTouchdown,
  kDone,
  kHold,
  kFollow,  // retries spent: following the pad on UWB at the search height
};

// Upper-case names as published in landing_msgs/LandingStatus.state.
const char* stateName(State state);

// True for the states in which a landing is in progress (the autopilot is ours).
bool isActive(State state);

// The pad relative to the vehicle: pad_estimator's estimate (landing_msgs/LandingTarget),
// in the level frame (the vehicle's origin, ENU axes: those of map), predicted by the
// estimator to `stamp`. The machine uses it as it is: it neither predicts nor rotates it.
struct TargetInput {
  bool received = false;
  double stamp = 0.0;          // s, time the state is valid for
  bool valid = false;          // the estimator has an estimate (LandingTarget.position_valid)
  bool visible = false;        // a tag pose was fused within the estimator's visibility timeout
  double detection_age = 0.0;  // s since the last fused tag capture, at `stamp`
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // m, pad minus vehicle, ENU (z < 0)
  Eigen::Vector2d pad_velocity = Eigen::Vector2d::Zero();  // m/s, the pad's own, ENU
  // m/s^2, the pad's own acceleration, ENU, when the estimator estimates it (else zero)
  bool acceleration_estimated = false;
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();
  bool height_valid = false;
  double height = 0.0;        // m, the vehicle above the pad
  double position_std = 0.0;  // m, 1-sigma of the horizontal position (larger axis)
  // s since the estimator's last fused UWB relative fix (inf: none): UWB guidance needs it
  double uwb_age = std::numeric_limits<double>::infinity();
  // m, the surface under the rangefinder farther than the pad (NaN: no recent range)
  double surface_drop = std::numeric_limits<double>::quiet_NaN();
  // m, the vehicle above whatever surface is under the rangefinder (NaN: no recent range)
  double clearance = std::numeric_limits<double>::quiet_NaN();
};

// tag_servo/board_visibility: from which heights the camera sees the board.
struct BoardInput {
  bool received = false;
  double fit_height = 0.0;            // m: below it no tag is sure to fit the image
  double detect_height = 0.0;         // m: above it no tag is decodable
  double footprint_half_per_m = 0.0;  // half the narrower image side on the ground per m
};

// mavros/local_position/pose: position in map (ENU) and heading (yaw about +z).
struct PoseInput {
  bool received = false;
  double stamp = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m
  double yaw = 0.0;                                    // rad, ENU (0 = east)
};

// mavros/local_position/velocity_local: vehicle velocity in map (ENU).
struct VelocityInput {
  bool received = false;
  double stamp = 0.0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s
};

// mavros/imu/data: the accelerometer's specific force rotated into map (ENU) by the IMU's
// attitude, horizontal part (gravity is vertical): the vehicle's acceleration, its drag
// included, plus what the attitude error reads as (velocity_disturbance.h).
struct AccelerationInput {
  bool received = false;
  double stamp = 0.0;
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();  // m/s^2
};

// mavros/state.
struct AutopilotInput {
  bool received = false;
  double stamp = 0.0;
  bool connected = false;
  bool armed = false;
  std::string mode;
};

struct Inputs {
  double now = 0.0;    // s, clock of every stamp above
  TargetInput target;  // every estimate of the pad: pad_estimator's (UWB, tag, rangefinder)
  PoseInput pose;
  VelocityInput velocity;
  AccelerationInput acceleration;
  AutopilotInput autopilot;
  BoardInput board;
};

// The thresholds in force, derived from the board's visibility and the identified
// vehicle response (LandingStateMachine::derived()).
struct Derived {
  double search_height = 0.0;    // m, UWB_GUIDANCE / FOLLOW height above the pad
  double hover_height = 0.0;     // m, TRACKING height (h of eq. 20)
  double blind_height = 0.0;     // m, below it a lost tag is expected (descent on prediction)
  double align_tolerance = 0.0;  // m, |e_xy| to start descending
  double lead_s = 0.0;           // s, the pad's acceleration x this is fed forward
  bool response_identified = false;
  double vehicle_tau = 0.0;        // s, identified velocity lag (0 until identified)
  double vehicle_dead_time = 0.0;  // s
  // (m/s)/m (as kp_xy), the horizontal PID's proportional gain in force: kp_xy, raised
  // with the identified response to the stiffest gain tracking_damping allows
  double kp_xy = 0.0;
  // s (as kd_xy), the horizontal PID's derivative gain in force: kd_xy, raised to keep
  // tracking_damping with the identified response
  double kd_xy = 0.0;
};

struct Output {
  State state = State::kIdle;
  std::string reason = "init";                             // why the last transition happened
  bool transitioned = false;                               // this tick changed the state
  Eigen::Vector3d velocity_enu = Eigen::Vector3d::Zero();  // m/s, map frame setpoint
  // m/s ENU, velocity disturbance taken off the law's command (velocity_disturbance.h;
  // zero outside TRACKING / DESCENDING / TOUCHDOWN)
  Eigen::Vector2d velocity_disturbance = Eigen::Vector2d::Zero();
  // The observer used the IMU's acceleration on this tick (else the velocity alone), and
  // the accelerometer bias it removes (m/s^2, ENU).
  bool disturbance_from_acceleration = false;
  Eigen::Vector2d acceleration_bias = Eigen::Vector2d::Zero();
  double yaw_rate = 0.0;          // rad/s
  bool request_offboard = false;  // call mavros/set_mode now
  bool request_arm = false;       // call mavros/cmd/arming(true) now
  bool request_disarm = false;    // call mavros/cmd/arming(false) now
  bool request_land = false;      // call mavros/set_mode(land_mode) now (retries_spent_action land)
  double error_x = 0.0;           // m, horizontal error in base_stabilized (NaN when unknown)
  double error_y = 0.0;
  double height = 0.0;  // m above the pad (NaN when unknown)
  unsigned retries = 0;
  double time_in_state = 0.0;  // s
  Derived derived;
};

}  // namespace landing_fsm
