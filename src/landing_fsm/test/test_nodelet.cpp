// Drives landing_fsm/LandingFsmNodelet in SIMULATED time: this test owns /clock (the
// .test files set /use_sim_time) and steps a scripted fake autopilot and world in 5 ms
// steps: a first-order vehicle that obeys cmd_vel only when armed and in OFFBOARD,
// serves mavros/set_mode and mavros/cmd/arming like PX4 (OFFBOARD refused without a
// setpoint stream), publishes mavros/state, local pose/velocity (yawed by 0.5 rad),
// UWB fixes and an ideal pad_estimator/target of a pad moving at 0.3 m/s (its UWB age
// is that of the fixes: landing_fsm reads UWB only through the estimate). It runs in
// lockstep with the nodelet: at every 30 Hz control tick it waits (bounded) for a
// setpoint stamped at or after the previous tick, so CPU load slows the test down but
// never changes what the nodelet sees (the wall-clock version of this test flaked
// under load: its setpoint-rate check measured the scheduler).
// ~scenario:
//   nominal            IDLE -> ... -> DONE on the moving pad, contact within 5 cm, a
//                      later start refused.
//   camera_cut         1.5 s without camera in DESCENDING: tag_lost_high, a retry, DONE.
//   uwb_cut            the vehicle's UWB cut in UWB guidance: HOLD uwb_stale, no motion.
//   offboard_lost      the pilot switches to POSCTL in TRACKING: HOLD, never taken back.
//   reconfigure_range  out-of-range dynamic_reconfigure requests (kp_xy 1e9,
//                      max_horizontal_speed inf, NaN, the old clamp values) are refused
//                      in IDLE and in TRACKING, the values in force stay, and every
//                      setpoint of the landing respects the limits in force.
//   reconfigure_lock   ~reconfigure_lock descent: a change is accepted in IDLE and
//                      refused in DESCENDING and TOUCHDOWN; start twice is refused;
//                      start after DONE is refused and nothing is requested again.
//   service_flood      200 start/abort calls in 1 s: a handful of log lines on
//                      /rosout, the first of each kind among them, all of them counted
//                      in the diagnostics.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <gtest/gtest.h>
#include <landing_msgs/LandingStatus.h>
#include <landing_msgs/LandingTarget.h>
#include <mavros_msgs/CommandBool.h>
#include <mavros_msgs/SetMode.h>
#include <mavros_msgs/State.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/Imu.h>
#include <std_srvs/Trigger.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace {

constexpr double kStep = 0.005;        // s of simulated time per physics step
constexpr double kTick = 1.0 / 30.0;   // s, the nodelet's rate_hz (fsm_test.yaml default)
constexpr double kClockStart = 100.0;  // s, simulated time at the first /clock
// Wall-clock bounds. Lockstep: a tick takes < 1 ms of CPU, 2 s covers a starved
// process on a loaded 2-core machine. Log delivery: the same.
constexpr double kLockstepTimeoutS = 2.0;
constexpr double kDeliveryTimeoutS = 5.0;
constexpr double kYaw = 0.5;
constexpr double kPadSpeed = 0.3;
constexpr double kTau = 0.15;
constexpr double kHalfFov = 40.0 * M_PI / 180.0;
constexpr double kMinVisibleHeight = 0.25;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct StatusSample {
  double t;
  std::string state, reason;
  unsigned retries;
};

struct LogLine {
  std::string node, text;
  int level;
};

class SimWorld {
 public:
  explicit SimWorld(ros::NodeHandle& nh) : nh_(nh) {
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    cmd_sub_ = nh.subscribe("mavros/setpoint_velocity/cmd_vel", 100, &SimWorld::onCmd, this);
    status_sub_ = nh.subscribe("landing_fsm/status", 100, &SimWorld::onStatus, this);
    rosout_sub_ = nh.subscribe("/rosout", 2000, &SimWorld::onLog, this);
    diag_sub_ = nh.subscribe("/diagnostics", 20, &SimWorld::onDiagnostics, this);
    state_pub_ = nh.advertise<mavros_msgs::State>("mavros/state", 5);
    pose_pub_ = nh.advertise<geometry_msgs::PoseStamped>("mavros/local_position/pose", 5);
    vel_pub_ = nh.advertise<geometry_msgs::TwistStamped>("mavros/local_position/velocity_local", 5);
    imu_pub_ = nh.advertise<sensor_msgs::Imu>("mavros/imu/data", 10);
    uwb_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("uwb/pose", 5);
    pad_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("pad/uwb/pose", 5);
    target_pub_ = nh.advertise<landing_msgs::LandingTarget>("pad_estimator/target", 5);
    mode_srv_ = nh.advertiseService("mavros/set_mode", &SimWorld::onSetMode, this);
    arm_srv_ = nh.advertiseService("mavros/cmd/arming", &SimWorld::onArming, this);
    ros::param::param("landing_fsm/max_horizontal_speed", max_h, 2.5);
    ros::param::param("landing_fsm/max_up_speed", max_up, 1.0);
    ros::param::param("landing_fsm/max_down_speed", max_down, 1.0);
    ros::param::param("landing_fsm/max_accel", max_accel, 3.0);
    // The nodelet runs in a manager: its log lines carry the manager's node name.
    std::string manager;
    ros::param::param<std::string>("~manager", manager, "manager");
    manager_ = ros::names::resolve(manager);
  }

  double now() const { return t_; }

  // Waits (wall-clock bounded) until the nodelet is up and connected both ways, then
  // starts the clock and proves the /rosout link with a probe log line.
  bool connect() {
    const bool up = waitWall(20.0, [&] {
      return ros::service::exists("landing_fsm/start", false) &&
             ros::service::exists("landing_fsm/set_parameters", false) &&
             cmd_sub_.getNumPublishers() > 0 && status_sub_.getNumPublishers() > 0 &&
             target_pub_.getNumSubscribers() > 0 && state_pub_.getNumSubscribers() > 0 &&
             pose_pub_.getNumSubscribers() > 0 && vel_pub_.getNumSubscribers() > 0 &&
             clock_pub_.getNumSubscribers() > 0;
    });
    if (!up) return false;
    // Persistent: one connection for all calls (a flood of 200 fresh connections
    // would test roscpp's connection set-up more than the nodelet).
    start_client_ = nh_.serviceClient<std_srvs::Trigger>("landing_fsm/start", true);
    abort_client_ = nh_.serviceClient<std_srvs::Trigger>("landing_fsm/abort", true);
    reconfigure_client_ =
        nh_.serviceClient<dynamic_reconfigure::Reconfigure>("landing_fsm/set_parameters", true);
    // The clock runs freely, at real time, until the nodelet's 30 Hz timer runs: the
    // nodelet may still be in onInit when its services appear, and a first setpoint
    // may come from a target before its timer exists; a lockstep begun then would
    // hold the clock before the timer's first expiry. The timer shows as more than
    // 6 setpoints in the last 0.3 s (targets alone trigger 15 Hz, 4-5). The vehicle
    // hangs disarmed meanwhile.
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
    auto timer_runs = [&] {
      int recent = 0;
      for (double stamp : cmd_stamps) recent += stamp > t_ - 0.3 ? 1 : 0;
      return recent > 6;
    };
    free_running_ = true;
    while (!timer_runs() && ros::WallTime::now() < deadline && ros::ok()) {
      step();
      ros::WallDuration(kStep).sleep();
    }
    free_running_ = false;
    if (!timer_runs()) return false;
    lockstep_since = t_;
    // Stream (IDLE) until the nodelet ticks steadily.
    run(1.5, [&] { return false; });
    if (cmd_stamps.size() < 30) return false;
    // A pad_estimator/target in a wrong frame is dropped with a WARN (a kind of its own,
    // not counted by any scenario); once one reaches /rosout the link is up. Lines logged
    // before our subscription connected are lost, hence the retry, 2.1 s of simulated
    // time apart (the log limiter's period).
    for (int attempt = 0; attempt < 10; ++attempt) {
      landing_msgs::LandingTarget probe;
      probe.header.stamp = ros::Time(t_);
      probe.header.frame_id = "rosout_probe";
      target_pub_.publish(probe);
      if (waitForLog("rosout_probe", 1.0)) return true;
      run(2.1, [] { return false; });
    }
    return false;
  }

  // Exactly `steps` physics steps (kStep each).
  void advance(int steps) {
    for (int k = 0; k < steps; ++k) step();
  }

  // Steps the world until `done` or `sim_budget_s` of simulated time; true if done.
  bool run(double sim_budget_s, const std::function<bool()>& done) {
    const double end = t_ + sim_budget_s;
    while (ros::ok() && t_ < end) {
      if (done()) return true;
      step();
    }
    return done();
  }
  bool runUntilState(const std::string& state, double sim_budget_s) {
    return run(sim_budget_s, [&] { return this->state() == state; });
  }

  bool call(ros::ServiceClient& client, std::string* message = nullptr) {
    std_srvs::Trigger srv;
    const bool ok = client.call(srv);
    EXPECT_TRUE(ok) << "service " << client.getService() << " failed";
    if (message) *message = srv.response.message;
    return ok && srv.response.success;
  }
  bool start(std::string* message = nullptr) {
    if (started_at < 0.0) started_at = t_;
    return call(start_client_, message);
  }
  bool abort(std::string* message = nullptr) { return call(abort_client_, message); }

  // dynamic_reconfigure set_parameters; returns the config the server answers with
  // (the values in force after the request).
  dynamic_reconfigure::Config reconfigure(const std::map<std::string, double>& doubles,
                                          const std::map<std::string, int>& ints = {}) {
    dynamic_reconfigure::Reconfigure srv;
    for (const auto& d : doubles) {
      dynamic_reconfigure::DoubleParameter p;
      p.name = d.first;
      p.value = d.second;
      srv.request.config.doubles.push_back(p);
    }
    for (const auto& i : ints) {
      dynamic_reconfigure::IntParameter p;
      p.name = i.first;
      p.value = i.second;
      srv.request.config.ints.push_back(p);
    }
    EXPECT_TRUE(reconfigure_client_.call(srv)) << "set_parameters failed";
    const dynamic_reconfigure::Config& c = srv.response.config;
    // The test's limits follow what is in force.
    max_h = value(c, "max_horizontal_speed");
    max_up = value(c, "max_up_speed");
    max_down = value(c, "max_down_speed");
    max_accel = value(c, "max_accel");
    return c;
  }
  static double value(const dynamic_reconfigure::Config& c, const std::string& name) {
    for (const auto& d : c.doubles) {
      if (d.name == name) return d.value;
    }
    for (const auto& i : c.ints) {
      if (i.name == name) return i.value;
    }
    ADD_FAILURE() << name << " missing from the returned config";
    return std::numeric_limits<double>::quiet_NaN();
  }

  // Waits (wall-clock bounded, without advancing the clock) for a line of the
  // nodelet's that contains `text`, logged at index `from` or later.
  bool waitForLog(const std::string& text, double wall_s = kDeliveryTimeoutS, size_t from = 0,
                  int level = 0) {
    return waitWall(wall_s, [&] { return findLog(text, from, level) >= 0; });
  }
  long findLog(const std::string& text, size_t from = 0, int level = 0) const {
    for (size_t i = from; i < logs.size(); ++i) {
      if (logs[i].text.find(text) != std::string::npos && (level == 0 || logs[i].level == level)) {
        return static_cast<long>(i);
      }
    }
    return -1;
  }

  std::string state() const { return statuses.empty() ? "" : statuses.back().state; }
  const StatusSample& status() const { return statuses.back(); }
  // States in order, consecutive duplicates collapsed.
  std::vector<std::string> sequence() const {
    std::vector<std::string> s;
    for (const auto& st : statuses) {
      if (s.empty() || s.back() != st.state) s.push_back(st.state);
    }
    return s;
  }
  double height() const { return position_.z() - pad_.z(); }
  bool armed() const { return armed_; }
  const Eigen::Vector3d& command() const { return cmd_; }

  // Scripted faults.
  bool camera_cut = false, uwb_cut = false;
  void pilotSwitchesMode(const std::string& mode) {
    mode_ = mode;
    pilot_switch_time = t_;
  }

  // Observations.
  std::vector<double> cmd_stamps;
  std::vector<StatusSample> statuses;
  double started_at = -1.0, pilot_switch_time = -1.0;  // simulated s
  bool commands_before_start_zero = true;
  std::vector<LogLine> logs;  // the nodelet's (the manager's) lines on /rosout
  std::vector<double> set_mode_times, arm_times, disarm_times;  // simulated s
  int out_of_limits = 0, slew_violations = 0, lockstep_timeouts = 0;
  double lockstep_since = 0.0;  // simulated s; before it the clock ran freely
  double max_horizontal_cmd = 0.0;
  bool contact = false;
  Eigen::Vector2d contact_error = Eigen::Vector2d::Zero();
  std::map<std::string, std::string> diagnostics;  // last landing_fsm status values
  int diagnostics_received = 0;
  bool saw_imu_disturbance = false;  // a diagnostics status named the IMU as the source
  // Limits in force (from the parameter server, then from every reconfigure answer).
  double max_h = 2.5, max_up = 1.0, max_down = 1.0, max_accel = 3.0;

 private:
  template <typename Pred>
  static bool waitWall(double wall_s, Pred pred) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_s);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      if (pred()) return true;
      ros::WallDuration(0.001).sleep();
    }
    ros::spinOnce();
    return pred();
  }

  void publishClock() {
    rosgraph_msgs::Clock clock;
    clock.clock = ros::Time(t_);
    clock_pub_.publish(clock);
  }

  void step() {
    const double previous_tick = std::floor(t_ / kTick) * kTick;
    t_ += kStep;
    publishClock();
    physics(kStep);
    publishSensors();
    ros::spinOnce();
    // Crossing a control tick: the setpoint of the previous one must be in.
    if (std::floor(t_ / kTick) * kTick > previous_tick && !free_running_) {
      const double wanted = previous_tick - 1e-9;
      if (!waitWall(kLockstepTimeoutS, [&] { return last_cmd_stamp_ >= wanted; })) {
        ++lockstep_timeouts;
        std::printf("lockstep timeout at %.3f s: last setpoint %.3f s\n", t_, last_cmd_stamp_);
      }
    }
  }

  // The vehicle hangs at its start position until first armed (the fake's
  // simplification), follows the setpoint while armed and in OFFBOARD, drops when
  // disarmed in the air, and rides the pad once it touches it.
  void physics(double dt) {
    pad_ += Eigen::Vector3d(kPadSpeed, 0.0, 0.0) * dt;
    const bool obeying = armed_ && mode_ == "OFFBOARD" && t_ - last_cmd_stamp_ < 0.5;
    if (!contact) {
      if (armed_) {
        const Eigen::Vector3d desired = obeying ? cmd_ : Eigen::Vector3d::Zero();
        const Eigen::Vector3d before = velocity_;
        velocity_ += (desired - velocity_) * std::min(1.0, dt / kTau);
        acceleration_ = (velocity_ - before) / dt;
      } else if (was_armed_) {
        velocity_.z() -= 9.81 * dt;  // motors off in the air: it drops
      }
      position_ += velocity_ * dt;
      if (position_.z() <= pad_.z()) {
        contact = true;
        contact_error = (position_ - pad_).head<2>();
      }
    }
    if (contact) {
      position_ = pad_;
      velocity_ = Eigen::Vector3d(kPadSpeed, 0.0, 0.0);
    }
  }

  void publishSensors() {
    const ros::Time stamp(t_);
    if (t_ - last_state_ >= 0.1) {
      last_state_ = t_;
      mavros_msgs::State s;
      s.header.stamp = stamp;
      s.connected = true;
      s.armed = armed_;
      s.mode = mode_;
      state_pub_.publish(s);
    }
    if (t_ - last_pose_ >= 0.02) {
      last_pose_ = t_;
      geometry_msgs::PoseStamped pose;
      pose.header.stamp = stamp;
      pose.header.frame_id = "map";
      pose.pose.position.x = position_.x();
      pose.pose.position.y = position_.y();
      pose.pose.position.z = position_.z();
      pose.pose.orientation.z = std::sin(kYaw / 2);
      pose.pose.orientation.w = std::cos(kYaw / 2);
      pose_pub_.publish(pose);
      geometry_msgs::TwistStamped vel;
      vel.header = pose.header;
      vel.twist.linear.x = velocity_.x();
      vel.twist.linear.y = velocity_.y();
      vel.twist.linear.z = velocity_.z();
      vel_pub_.publish(vel);
      // The accelerometer (specific force, body = ENU rotated by the yaw); one sample in
      // ten is broken (non-finite, or no orientation), which must only be rejected.
      sensor_msgs::Imu imu;
      imu.header.stamp = stamp;
      imu.header.frame_id = "base_link";
      imu.orientation = pose.pose.orientation;
      const Eigen::Vector3d body = Eigen::AngleAxisd(-kYaw, Eigen::Vector3d::UnitZ()) *
                                   (acceleration_ + Eigen::Vector3d(0.0, 0.0, 9.81));
      imu.linear_acceleration.x = body.x();
      imu.linear_acceleration.y = body.y();
      imu.linear_acceleration.z = body.z();
      if (++imu_count_ % 10 == 0) {
        if (imu_count_ % 20 == 0) {
          imu.linear_acceleration.x = std::nan("");
        } else {
          imu.orientation = geometry_msgs::Quaternion();  // all zero: none
        }
      }
      imu_pub_.publish(imu);
    }
    if (t_ - last_uwb_ >= 0.1) {
      last_uwb_ = t_;
      geometry_msgs::PoseWithCovarianceStamped fix;
      fix.header.stamp = stamp;
      fix.header.frame_id = "uwb";
      fix.pose.pose.orientation.w = 1.0;
      if (!uwb_cut) {
        last_fix_ = t_;
        fix.pose.pose.position.x = position_.x();
        fix.pose.pose.position.y = position_.y();
        fix.pose.pose.position.z = position_.z();
        uwb_pub_.publish(fix);
      }
      fix.pose.pose.position.x = pad_.x();
      fix.pose.pose.position.y = pad_.y();
      fix.pose.pose.position.z = pad_.z();
      pad_pub_.publish(fix);
    }
    if (t_ - last_target_ >= 1.0 / 15.0) {
      last_target_ = t_;
      // pad_estimator's level frame: ENU axes (the vehicle's heading, kYaw, does not enter).
      const Eigen::Vector2d rel = (pad_ - position_).head<2>();
      const Eigen::Vector2d rel_vel = Eigen::Vector2d(kPadSpeed, 0.0) - velocity_.head<2>();
      const double h = height();
      const bool in_view =
          !camera_cut && !contact && h > kMinVisibleHeight && rel.norm() < h * std::tan(kHalfFov);
      if (in_view) last_seen_ = t_;
      landing_msgs::LandingTarget target;
      target.header.stamp = stamp;
      target.header.frame_id = "map";
      target.source = landing_msgs::LandingTarget::SOURCE_TAG;
      // pad_estimator's estimate: from the UWB fixes (exact here) before the tag is seen,
      // predicted on (exactly) after it is lost.
      target.position_valid = last_fix_ >= 0.0 || last_seen_ >= 0.0;
      target.visible = in_view;
      target.age = last_seen_ < 0.0 ? 0.0 : t_ - last_seen_;
      target.height_valid = target.position_valid;
      target.height = h;
      target.uwb_age = last_fix_ < 0.0 ? std::numeric_limits<double>::infinity() : t_ - last_fix_;
      target.surface_drop = std::numeric_limits<double>::quiet_NaN();
      target.position.x = rel.x();
      target.position.y = rel.y();
      target.position.z = -h;
      target.velocity.x = rel_vel.x();
      target.velocity.y = rel_vel.y();
      const Eigen::Vector2d pad_vel(kPadSpeed, 0.0);
      target.pad_velocity.x = pad_vel.x();
      target.pad_velocity.y = pad_vel.y();
      target_pub_.publish(target);
    }
  }

  void onCmd(const geometry_msgs::TwistStamped::ConstPtr& msg) {
    const double stamp = msg->header.stamp.toSec();
    const Eigen::Vector3d cmd(msg->twist.linear.x, msg->twist.linear.y, msg->twist.linear.z);
    const double horizontal = cmd.head<2>().norm();
    const bool ok = cmd.allFinite() && horizontal <= max_h + 1e-6 && cmd.z() <= max_up + 1e-6 &&
                    cmd.z() >= -max_down - 1e-6 && msg->header.frame_id == "map" &&
                    !msg->header.stamp.isZero();
    if (!ok) {
      ++out_of_limits;
      ADD_FAILURE() << "setpoint " << cmd.transpose() << " at " << stamp
                    << " outside the limits in force (" << max_h << ", " << max_up << ", "
                    << max_down << ")";
    }
    if (!cmd_stamps.empty() && cmd.allFinite()) {
      const double dt = std::max(0.0, stamp - last_cmd_stamp_);
      if ((cmd - cmd_).norm() > max_accel * dt + 1e-6) ++slew_violations;
    }
    max_horizontal_cmd = std::max(max_horizontal_cmd, horizontal);
    if (started_at < 0.0 && !cmd.isZero()) commands_before_start_zero = false;
    cmd_stamps.push_back(stamp);
    last_cmd_stamp_ = stamp;
    cmd_ = cmd;
  }
  void onStatus(const landing_msgs::LandingStatus::ConstPtr& msg) {
    statuses.push_back({t_, msg->state, msg->reason, msg->retries});
  }
  void onLog(const rosgraph_msgs::Log::ConstPtr& msg) {
    if (msg->name == manager_) logs.push_back({msg->name, msg->msg, msg->level});
  }
  void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
    for (const auto& status : msg->status) {
      bool ours = false;
      for (const auto& kv : status.values) ours = ours || kv.key == "reconfigure_lock";
      if (!ours) continue;
      diagnostics.clear();
      for (const auto& kv : status.values) diagnostics[kv.key] = kv.value;
      ++diagnostics_received;
      saw_imu_disturbance =
          saw_imu_disturbance || diagnostics["velocity disturbance source"] == "IMU acceleration";
    }
  }
  bool onSetMode(mavros_msgs::SetMode::Request& req, mavros_msgs::SetMode::Response& res) {
    set_mode_times.push_back(t_);
    res.mode_sent = true;
    // PX4 accepts OFFBOARD only with a live setpoint stream.
    if (req.custom_mode == "OFFBOARD" && cmd_stamps.size() > 10 && t_ - last_cmd_stamp_ < 0.5) {
      mode_ = "OFFBOARD";
    }
    return true;
  }
  bool onArming(mavros_msgs::CommandBool::Request& req, mavros_msgs::CommandBool::Response& res) {
    (req.value ? arm_times : disarm_times).push_back(t_);
    armed_ = req.value;
    was_armed_ = was_armed_ || armed_;
    res.success = true;
    res.result = 0;
    return true;
  }

  ros::NodeHandle nh_;
  ros::Publisher clock_pub_, state_pub_, pose_pub_, vel_pub_, imu_pub_, uwb_pub_, pad_pub_,
      target_pub_;
  unsigned long imu_count_ = 0;
  Eigen::Vector3d acceleration_ = Eigen::Vector3d::Zero();  // m/s^2, ENU, over the last step
  ros::Subscriber cmd_sub_, status_sub_, rosout_sub_, diag_sub_;
  ros::ServiceServer mode_srv_, arm_srv_;
  ros::ServiceClient start_client_, abort_client_, reconfigure_client_;
  std::string manager_;
  double t_ = kClockStart;
  double last_cmd_stamp_ = -1.0, last_state_ = -1.0, last_pose_ = -1.0, last_uwb_ = -1.0,
         last_target_ = -1.0, last_seen_ = -1.0, last_fix_ = -1.0;
  Eigen::Vector3d position_{-3.0, 2.0, 3.0}, velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d pad_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d cmd_ = Eigen::Vector3d::Zero();
  bool armed_ = false, was_armed_ = false;
  bool free_running_ = true;  // no lockstep (start-up)
  std::string mode_ = "POSCTL";
};

bool contains(const std::vector<std::string>& seq, const std::vector<std::string>& wanted) {
  size_t i = 0;
  for (const auto& s : seq) {
    if (i < wanted.size() && s == wanted[i]) ++i;
  }
  return i == wanted.size();
}

std::string join(const std::vector<std::string>& seq) {
  std::string s;
  for (const auto& x : seq) s += x + " ";
  return s;
}

std::string scenario() {
  std::string s;
  ros::param::param<std::string>("~scenario", s, "");
  return s;
}

// Invariants of every scenario: lockstep held, setpoints streamed (once the lockstep
// began) at every tick, within the limits in force and the slew limit.
void expectCommonInvariants(const SimWorld& world) {
  EXPECT_EQ(world.out_of_limits, 0);
  EXPECT_EQ(world.slew_violations, 0);
  EXPECT_EQ(world.lockstep_timeouts, 0);
  double max_gap = 0.0, gap_at = 0.0;
  for (size_t i = 1; i < world.cmd_stamps.size(); ++i) {
    if (world.cmd_stamps[i] < world.lockstep_since) continue;
    const double gap =
        world.cmd_stamps[i] - std::max(world.cmd_stamps[i - 1], world.lockstep_since);
    if (gap > max_gap) {
      max_gap = gap;
      gap_at = world.cmd_stamps[i - 1];
    }
  }
  EXPECT_LT(max_gap, 2.5 * kTick) << "after the setpoint at " << gap_at << " s";
  // >= 20 Hz (mavros) in every second: 30 Hz in lockstep.
  const std::vector<double>& stamps = world.cmd_stamps;
  for (double from = world.lockstep_since; from + 1.0 < stamps.back(); from += 1.0) {
    int n = 0;
    for (double t : stamps) n += (t >= from && t < from + 1.0) ? 1 : 0;
    EXPECT_GE(n, 20) << "setpoints in [" << from << ", " << from + 1.0 << ") s";
  }
  // Nothing flies and nothing is requested before start; OFFBOARD and arming after.
  EXPECT_TRUE(world.commands_before_start_zero);
  ASSERT_GE(world.started_at, 0.0) << "never started";
  ASSERT_FALSE(world.set_mode_times.empty());
  EXPECT_GE(world.set_mode_times.front(), world.started_at);
  ASSERT_FALSE(world.arm_times.empty());
  EXPECT_GE(world.arm_times.front(), world.started_at);
}

void nominal(SimWorld& world) {
  ASSERT_TRUE(world.start());
  ASSERT_TRUE(world.runUntilState("DONE", 40.0)) << join(world.sequence());
  world.run(1.0, [&] { return world.contact; });  // disarmed just above the pad: drops
  const auto seq = world.sequence();
  EXPECT_TRUE(
      contains(seq, {"IDLE", "UWB_GUIDANCE", "TRACKING", "DESCENDING", "TOUCHDOWN", "DONE"}))
      << join(seq);
  EXPECT_FALSE(contains(seq, {"HOLD"})) << join(seq);
  ASSERT_TRUE(world.contact);
  EXPECT_LT(world.contact_error.norm(), 0.05) << world.contact_error.transpose();
  // The disturbance observer read the IMU while tracking, and its broken samples were
  // rejected and counted.
  EXPECT_TRUE(world.saw_imu_disturbance);
  EXPECT_NE(world.diagnostics["mavros/imu/data rejected"], "");
  EXPECT_FALSE(world.disarm_times.empty());
  EXPECT_FALSE(world.armed());
  std::printf("nominal landing: contact error %.4f m at %.2f s\n", world.contact_error.norm(),
              world.now() - world.started_at);
  // A stray start on the landed, disarmed vehicle: refused, nothing requested.
  const size_t set_modes = world.set_mode_times.size(), arms = world.arm_times.size();
  std::string message;
  EXPECT_FALSE(world.start(&message));
  EXPECT_NE(message.find("DONE"), std::string::npos) << message;
  world.run(1.5, [] { return false; });
  EXPECT_EQ(world.state(), "DONE");
  EXPECT_EQ(world.set_mode_times.size(), set_modes);
  EXPECT_EQ(world.arm_times.size(), arms);
  EXPECT_FALSE(world.armed());
}

void cameraCut(SimWorld& world) {
  ASSERT_TRUE(world.start());
  // Cut the camera for 1.5 s in the middle of the descent, well above h_touch.
  ASSERT_TRUE(world.run(30.0, [&] {
    return world.state() == "DESCENDING" && world.height() < 1.2;
  })) << join(world.sequence());
  world.camera_cut = true;
  world.run(1.5, [] { return false; });
  world.camera_cut = false;
  world.run(40.0, [&] { return world.state() == "DONE" || world.state() == "HOLD"; });
  world.run(1.0, [&] { return world.contact; });
  const auto seq = world.sequence();
  EXPECT_TRUE(
      contains(seq, {"DESCENDING", "UWB_GUIDANCE", "TRACKING", "DESCENDING", "TOUCHDOWN", "DONE"}))
      << join(seq);
  bool saw_tag_lost = false;
  for (const auto& s : world.statuses) {
    saw_tag_lost = saw_tag_lost ||
                   (s.state == "UWB_GUIDANCE" && s.reason == "tag_lost_high" && s.retries == 1);
  }
  EXPECT_TRUE(saw_tag_lost);
  EXPECT_TRUE(world.contact);
}

void uwbCut(SimWorld& world) {
  ASSERT_TRUE(world.start());
  // Cut the vehicle's UWB while it is guided by it: HOLD, zero horizontal speed.
  ASSERT_TRUE(world.runUntilState("UWB_GUIDANCE", 20.0));
  world.run(0.3, [] { return false; });
  ASSERT_EQ(world.state(), "UWB_GUIDANCE");
  world.uwb_cut = true;
  ASSERT_TRUE(world.runUntilState("HOLD", 5.0)) << join(world.sequence());
  EXPECT_EQ(world.status().reason, "uwb_stale");
  world.run(1.5, [] { return false; });
  EXPECT_LT(world.command().head<2>().norm(), 1e-9);
  EXPECT_EQ(world.state(), "HOLD");
}

void offboardLost(SimWorld& world) {
  ASSERT_TRUE(world.start());
  // The pilot takes over while the vehicle tracks the pad.
  ASSERT_TRUE(world.runUntilState("TRACKING", 30.0)) << join(world.sequence());
  world.run(0.5, [] { return false; });
  world.pilotSwitchesMode("POSCTL");
  ASSERT_TRUE(world.runUntilState("HOLD", 2.0)) << join(world.sequence());
  EXPECT_EQ(world.status().reason, "offboard_lost");
  world.run(3.0, [] { return false; });  // and it must not take the vehicle back
  for (double t : world.set_mode_times) EXPECT_LT(t, world.pilot_switch_time);
  EXPECT_EQ(world.state(), "HOLD");
  EXPECT_LT(world.command().head<2>().norm(), 1e-9);
}

// Out-of-range requests never reach the state machine, whatever the state.
void reconfigureRange(SimWorld& world) {
  const size_t logs_before = world.logs.size();
  dynamic_reconfigure::Config c =
      world.reconfigure({{"kp_xy", 1e9}, {"max_horizontal_speed", kInf}});
  EXPECT_DOUBLE_EQ(SimWorld::value(c, "kp_xy"), 1.2);
  EXPECT_DOUBLE_EQ(SimWorld::value(c, "max_horizontal_speed"), 2.5);
  // The reason, with the key, value, range and unit, is logged as an ERROR.
  EXPECT_TRUE(
      world.waitForLog("reconfigure rejected, the values in force are kept: kp_xy = "
                       "1e+09 (m/s)/m is outside [0, 4.2] (m/s)/m",
                       kDeliveryTimeoutS, logs_before, rosgraph_msgs::Log::ERROR));
  // NaN and a negative count, and the values the old cfg bounds clamped to (10, 20).
  c = world.reconfigure({{"max_accel", std::nan("")}});
  EXPECT_DOUBLE_EQ(SimWorld::value(c, "max_accel"), 3.0);
  c = world.reconfigure({}, {{"max_retries", -1}});
  EXPECT_DOUBLE_EQ(SimWorld::value(c, "max_retries"), 3);
  c = world.reconfigure({{"kp_xy", 10.0}, {"max_horizontal_speed", 20.0}});
  EXPECT_DOUBLE_EQ(SimWorld::value(c, "kp_xy"), 1.2);
  EXPECT_DOUBLE_EQ(SimWorld::value(c, "max_horizontal_speed"), 2.5);
  // A sane change is accepted in IDLE: a speed limit below the UWB guidance speed
  // (1.5 m/s + the pad's 0.3 m/s), so that the limit binds in flight.
  c = world.reconfigure({{"max_horizontal_speed", 1.0}});
  ASSERT_DOUBLE_EQ(SimWorld::value(c, "max_horizontal_speed"), 1.0);

  ASSERT_TRUE(world.start());
  ASSERT_TRUE(world.runUntilState("TRACKING", 30.0)) << join(world.sequence());
  // In TRACKING (reconfigure_lock descent lets it through): the range check alone.
  const size_t logs_tracking = world.logs.size();
  c = world.reconfigure({{"kp_xy", 1e9}, {"max_horizontal_speed", kInf}});
  EXPECT_DOUBLE_EQ(SimWorld::value(c, "kp_xy"), 1.2);
  EXPECT_DOUBLE_EQ(SimWorld::value(c, "max_horizontal_speed"), 1.0);
  EXPECT_TRUE(world.waitForLog("kp_xy = 1e+09", kDeliveryTimeoutS, logs_tracking,
                               rosgraph_msgs::Log::ERROR));
  c = world.reconfigure({{"max_accel", 50.0}});
  EXPECT_DOUBLE_EQ(SimWorld::value(c, "max_accel"), 3.0);

  ASSERT_TRUE(world.runUntilState("DONE", 40.0)) << join(world.sequence());
  world.run(1.0, [&] { return world.contact; });
  const auto seq = world.sequence();
  EXPECT_TRUE(
      contains(seq, {"IDLE", "UWB_GUIDANCE", "TRACKING", "DESCENDING", "TOUCHDOWN", "DONE"}))
      << join(seq);
  EXPECT_FALSE(contains(seq, {"HOLD"})) << join(seq);
  EXPECT_TRUE(world.contact);
  EXPECT_LT(world.contact_error.norm(), 0.05) << world.contact_error.transpose();
  // The 1.0 m/s limit bound (guidance wanted ~1.8 m/s) and held.
  EXPECT_GT(world.max_horizontal_cmd, 0.95);
  EXPECT_LE(world.max_horizontal_cmd, 1.0 + 1e-6);
}

void reconfigureLock(SimWorld& world) {
  dynamic_reconfigure::Config c = world.reconfigure({{"kp_xy", 1.0}});
  EXPECT_DOUBLE_EQ(SimWorld::value(c, "kp_xy"), 1.0) << "IDLE must accept a sane change";
  std::string message;
  ASSERT_TRUE(world.start(&message)) << message;
  EXPECT_FALSE(world.start(&message)) << "second start accepted";
  EXPECT_EQ(message, "already landing (UWB_GUIDANCE)");

  ASSERT_TRUE(world.runUntilState("DESCENDING", 30.0)) << join(world.sequence());
  size_t logs_before = world.logs.size();
  c = world.reconfigure({{"kp_xy", 0.8}, {"max_horizontal_speed", 0.5}});
  EXPECT_DOUBLE_EQ(SimWorld::value(c, "kp_xy"), 1.0);
  EXPECT_DOUBLE_EQ(SimWorld::value(c, "max_horizontal_speed"), 2.5);
  EXPECT_TRUE(
      world.waitForLog("reconfigure refused in DESCENDING (~reconfigure_lock descent), "
                       "the values in force are kept; requested: kp_xy 1 -> 0.8, "
                       "max_horizontal_speed 2.5 -> 0.5",
                       kDeliveryTimeoutS, logs_before, rosgraph_msgs::Log::ERROR));

  ASSERT_TRUE(world.runUntilState("TOUCHDOWN", 20.0)) << join(world.sequence());
  c = world.reconfigure({{"touchdown_rate", 1.0}});
  EXPECT_DOUBLE_EQ(SimWorld::value(c, "touchdown_rate"), 0.3);

  ASSERT_TRUE(world.runUntilState("DONE", 20.0)) << join(world.sequence());
  world.run(1.0, [&] { return world.contact; });
  EXPECT_TRUE(world.contact);
  EXPECT_FALSE(world.armed());
  const double done_at = world.now();
  const size_t set_modes = world.set_mode_times.size(), arms = world.arm_times.size();
  // A stray start after the landing: refused, nothing requested, still DONE.
  logs_before = world.logs.size();
  EXPECT_FALSE(world.start(&message)) << "start after DONE accepted";
  EXPECT_NE(message.find("DONE"), std::string::npos) << message;
  EXPECT_TRUE(world.waitForLog("start refused: landed and disarmed (DONE)", kDeliveryTimeoutS,
                               logs_before, rosgraph_msgs::Log::WARN));
  world.run(3.0, [] { return false; });
  EXPECT_EQ(world.state(), "DONE");
  EXPECT_EQ(world.set_mode_times.size(), set_modes);
  EXPECT_EQ(world.arm_times.size(), arms);
  EXPECT_FALSE(world.armed());
  EXPECT_GT(world.now(), done_at + 2.9);
  // DONE is outside the descent lock again.
  c = world.reconfigure({{"kp_xy", 0.9}});
  EXPECT_DOUBLE_EQ(SimWorld::value(c, "kp_xy"), 0.9);
}

void serviceFlood(SimWorld& world) {
  const size_t from = world.logs.size();
  // 200 calls in 1 s of simulated time (100 per second of start and of abort), the
  // world stepping 5 ms between calls so that the nodelet ticks (and logs its
  // transitions) through the burst. Pattern: start (accepted), start (refused:
  // already landing), abort (accepted), abort (refused: nothing to abort in HOLD).
  int unexpected = 0;
  for (int k = 0; k < 50; ++k) {
    unexpected += world.start() ? 0 : 1;
    world.advance(1);
    unexpected += world.start() ? 1 : 0;
    world.advance(1);
    unexpected += world.abort() ? 0 : 1;
    world.advance(1);
    unexpected += world.abort() ? 1 : 0;
    world.advance(1);
  }
  EXPECT_EQ(unexpected, 0) << "calls answered out of pattern";
  // Past the log period, one more start: logged again, with the count held back.
  // Its arrival also shows every earlier line of the nodelet has arrived (one
  // publisher, one ordered connection).
  world.advance(600);  // 3 s
  ASSERT_TRUE(world.start());
  ASSERT_TRUE(world.waitForLog("start: landing started (49 more 'start accepted' not logged)",
                               kDeliveryTimeoutS, from));
  const size_t marker = static_cast<size_t>(world.findLog("(49 more 'start accepted'", from));
  const size_t burst_lines = marker - from;
  std::printf("service flood: 200 calls -> %zu log lines\n", burst_lines);
  for (size_t i = from; i < marker; ++i) std::printf("  %s\n", world.logs[i].text.c_str());
  // Before: one line per call (200) plus the requests each start caused. Now one per
  // kind: the four kinds of answer and the OFFBOARD / arming requests (6 measured),
  // with room for a transition or two of the state machine's own.
  EXPECT_LE(burst_lines, 10u);
  // The first of each kind is visible.
  for (const char* first : {"start: landing started", "start refused: already landing",
                            "abort: landing aborted, holding", "abort refused: nothing to abort",
                            "requested mode OFFBOARD"}) {
    const long at = world.findLog(first, from);
    EXPECT_TRUE(at >= 0 && static_cast<size_t>(at) < marker) << "'" << first << "' not logged";
  }
  // And everything is counted in the diagnostics (published once per second).
  const int received = world.diagnostics_received;
  world.run(3.0, [&] { return world.diagnostics_received > received + 1; });
  ASSERT_GT(world.diagnostics_received, received + 1) << "no diagnostics";
  EXPECT_EQ(world.diagnostics["events: start accepted"], "51 (49 not logged)");
  EXPECT_EQ(world.diagnostics["events: start refused"], "50 (49 not logged)");
  EXPECT_EQ(world.diagnostics["events: abort accepted"], "50 (49 not logged)");
  EXPECT_EQ(world.diagnostics["events: abort refused"], "50 (49 not logged)");
}

TEST(LandingFsmNodelet, Scenario) {
  ros::NodeHandle nh;
  SimWorld world(nh);
  ASSERT_TRUE(world.connect()) << "nodelet not up, or no /rosout link";
  EXPECT_TRUE(world.set_mode_times.empty()) << "mode requested before start";
  const std::string which = scenario();
  if (which == "nominal") {
    nominal(world);
  } else if (which == "camera_cut") {
    cameraCut(world);
  } else if (which == "uwb_cut") {
    uwbCut(world);
  } else if (which == "offboard_lost") {
    offboardLost(world);
  } else if (which == "reconfigure_range") {
    reconfigureRange(world);
  } else if (which == "reconfigure_lock") {
    reconfigureLock(world);
  } else if (which == "service_flood") {
    serviceFlood(world);
  } else {
    FAIL() << "unknown ~scenario '" << which << "'";
  }
  expectCommonInvariants(world);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_landing_fsm");
  return RUN_ALL_TESTS();
}
