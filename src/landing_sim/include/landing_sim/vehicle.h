// Multirotor translational dynamics as seen by a velocity-controlled autopilot.
//
// The autopilot's velocity loop is a first-order lag with time constant tau_s on
// the velocity error it measures (true velocity plus its estimate's bias), with the
// thrust acceleration (specific force minus gravity) limited to max_accel. It feeds
// forward its drag model against its own estimate of the wind, which follows the
// true wind with time constant wind_reject_tau_s: steady wind is rejected, gusts are
// not. The horizontal thrust the vehicle delivers follows the commanded one with the
// attitude loop's time constant attitude_tau_s (a real vehicle cannot tilt in one step, and a
// camera between two IMU samples must see an attitude that interpolates). Roll and
// pitch point the body z axis along the delivered specific force, so in still air at
// low speed tilt = atan(a / g) of the horizontal acceleration. Disarmed, the vehicle
// falls under gravity and drag.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "landing_sim/scenario.h"

namespace landing_sim {

constexpr double kGravity = 9.80665;

struct VehicleCommand {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s, world ENU
  double yaw_rate = 0.0;                               // rad/s
  bool motors_on = true;
};

struct VehicleState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();          // m, world, vehicle centre
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // m/s, world
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();      // m/s^2, world, kinematic
  Eigen::Vector3d thrust_accel = Eigen::Vector3d::Zero();      // m/s^2, thrust / mass - g (world)
  double roll = 0.0, pitch = 0.0, yaw = 0.0;                   // rad, FLU body in ENU (ZYX)
  double yaw_rate = 0.0;                                       // rad/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, body
  Eigen::Quaterniond orientation() const;                      // world <- base_link
  // m/s^2, body (FLU): what an accelerometer reads, every non-gravitational force per
  // unit mass (thrust and drag, so a gust's push too), acceleration - gravity.
  Eigen::Vector3d specificForce() const;
};

// Roll and pitch that align body z with the thrust direction for a given thrust
// acceleration (world) at heading yaw.
void tiltForThrust(const Eigen::Vector3d& thrust_accel, double yaw, double* roll, double* pitch);

class Vehicle {
 public:
  Vehicle(const VehicleConfig& config, const Eigen::Vector3d& start, double yaw);

  // velocity_bias: error of the autopilot's velocity estimate (estimate - truth).
  void step(double dt, const VehicleCommand& command, const Eigen::Vector3d& wind,
            const Eigen::Vector3d& velocity_bias);

  // Holds the vehicle resting on a surface moving at surface_velocity.
  void rest(const Eigen::Vector3d& position, const Eigen::Vector3d& surface_velocity);

  const VehicleState& state() const { return state_; }

  static constexpr double kMaxYawRate = 1.0;  // rad/s

 private:
  VehicleConfig config_;
  VehicleState state_;
  Eigen::Vector3d wind_estimate_ = Eigen::Vector3d::Zero();
};

}  // namespace landing_sim
