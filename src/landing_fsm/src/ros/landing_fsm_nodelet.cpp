#include "landing_fsm/ros/landing_fsm_nodelet.h"

#include <landing_msgs/LandingStatus.h>
#include <mavros_msgs/CommandBool.h>
#include <mavros_msgs/SetMode.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>
#include <pluginlib/class_list_macros.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "landing_geometry/frames.h"

namespace landing_fsm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// s (wall) a restart waits for the previous instance's destructor (which itself waits
// for an autopilot call in flight; mavros answers or times out within a few seconds).
constexpr double kPreviousInstanceTimeoutS = 10.0;

bool finite(const geometry_msgs::Point& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}
bool finite(const geometry_msgs::Vector3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

double age(bool received, double stamp, double now) { return received ? now - stamp : kNaN; }

// The unit quaternion of `q`; false for a non-finite or degenerate one (all zero is "no
// orientation" in sensor_msgs/Imu). Any other norm is normalised away.
bool unitQuaternion(const geometry_msgs::Quaternion& q, Eigen::Quaterniond* unit) {
  const Eigen::Quaterniond raw(q.w, q.x, q.y, q.z);
  const double norm = raw.norm();
  if (!std::isfinite(norm) || norm < 1e-6) return false;
  *unit = raw.normalized();
  return true;
}

}  // namespace

LandingFsmNodelet::~LandingFsmNodelet() {
  // Logged first, so that a crash during an unload is attributable in the logs (the
  // unload rostest also waits for this line).
  NODELET_INFO("landing_fsm: unloading");
  timer_.stop();
  worker_.reset();  // joins the service thread before the clients go away
}

void LandingFsmNodelet::onInit() {
  // A restart (unload_nodelet, load_nodelet) can come while the previous instance of
  // this name is still being destroyed on a manager worker thread; its services and
  // its service worker must be gone before this one advertises and requests anything
  // (instance_slot.h). Its destructor waits at most for one autopilot call.
  double waited = 0.0;
  if (!slot_.acquire(getName(), kPreviousInstanceTimeoutS, &waited)) {
    NODELET_ERROR("landing_fsm: the previous %s is still being destroyed after %.1f s; not loaded",
                  getName().c_str(), waited);
    throw std::runtime_error("previous instance of " + getName() + " still being destroyed");
  }
  // The counterpart of the destructor's "unloading": with it, the log shows that the
  // instances of one name never overlap (the unload rostest checks the order).
  if (waited > 0.0) {
    NODELET_INFO(
        "landing_fsm: loading, after waiting %.3f s for the previous instance to be "
        "destroyed",
        waited);
  } else {
    NODELET_INFO("landing_fsm: loading");
  }
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();

  if (!loadParams(pnh, &params_, &options_, &params_error_)) {
    NODELET_ERROR_STREAM("invalid parameters, the landing cannot be started: " << params_error_);
    // Stream zero setpoints with safe defaults; `start` is refused.
    params_ = Params();
    if (!checkRange("rate_hz", options_.rate_hz).empty()) options_.rate_hz = NodeOptions().rate_hz;
  }
  machine_.setParams(params_);
  auto_start_pending_ = options_.auto_start && params_error_.empty();

  worker_ = std::make_unique<ServiceWorker>();
  cmd_pub_ = nh.advertise<geometry_msgs::TwistStamped>("mavros/setpoint_velocity/cmd_vel", 10);
  status_pub_ = nh.advertise<landing_msgs::LandingStatus>("landing_fsm/status", 10);
  set_mode_client_ = nh.serviceClient<mavros_msgs::SetMode>("mavros/set_mode");
  arming_client_ = nh.serviceClient<mavros_msgs::CommandBool>("mavros/cmd/arming");

  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  target_sub_ = nh.subscribe("pad_estimator/target", 5, &LandingFsmNodelet::onTarget, this, hints);
  state_sub_ = nh.subscribe("mavros/state", 5, &LandingFsmNodelet::onState, this, hints);
  pose_sub_ =
      nh.subscribe("mavros/local_position/pose", 5, &LandingFsmNodelet::onPose, this, hints);
  velocity_sub_ = nh.subscribe("mavros/local_position/velocity_local", 5,
                               &LandingFsmNodelet::onVelocity, this, hints);
  // Only the disturbance observer reads it (velocity_disturbance.h).
  imu_sub_ = nh.subscribe("mavros/imu/data", 10, &LandingFsmNodelet::onImu, this, hints);
  board_sub_ = nh.subscribe("tag_servo/board_visibility", 1, &LandingFsmNodelet::onBoardVisibility,
                            this, hints);
  start_srv_ = nh.advertiseService("landing_fsm/start", &LandingFsmNodelet::onStart, this);
  abort_srv_ = nh.advertiseService("landing_fsm/abort", &LandingFsmNodelet::onAbort, this);

  reconfigure_ =
      std::make_unique<dynamic_reconfigure::Server<LandingFsmConfig>>(reconfigure_mutex_, pnh);
  reconfigure_->updateConfig(toConfig(params_));  // the validated values win
  reconfigure_->setCallback(
      [this](LandingFsmConfig& config, uint32_t level) { onReconfigure(config, level); });

  diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
  diagnostics_->setHardwareID("landing_fsm");
  diagnostics_->add("landing_fsm", this, &LandingFsmNodelet::diagnose);

  timer_ = nh.createTimer(ros::Duration(1.0 / options_.rate_hz), &LandingFsmNodelet::onTimer, this);
  NODELET_INFO_STREAM("landing_fsm: streaming setpoints at "
                      << options_.rate_hz << " Hz, "
                      << (params_.controller == ControllerType::kPid ? "pid" : "visp_pbvs")
                      << " controller" << (options_.auto_start ? ", auto start" : "")
                      << ", reconfigure_lock " << reconfigureLockName(options_.reconfigure_lock));
}

void LandingFsmNodelet::logLimited(ros::console::levels::Level level, const std::string& kind,
                                   const std::string& text) {
  unsigned long suppressed = 0;
  if (!logs_.allow(kind, ros::Time::now().toSec(), &suppressed)) return;
  std::string line = "landing_fsm: " + text;
  if (suppressed > 0) {
    line += " (" + std::to_string(suppressed) + " more '" + kind + "' not logged)";
  }
  switch (level) {
    case ros::console::levels::Debug:
      NODELET_DEBUG_STREAM(line);
      break;
    case ros::console::levels::Info:
      NODELET_INFO_STREAM(line);
      break;
    case ros::console::levels::Warn:
      NODELET_WARN_STREAM(line);
      break;
    default:
      NODELET_ERROR_STREAM(line);
      break;
  }
}

void LandingFsmNodelet::reject(const std::string& input, const std::string& kind,
                               const std::string& why) {
  ++rejected_[input];
  logLimited(ros::console::levels::Warn, "rejected " + input + " (" + kind + ")",
             "ignoring " + input + ": " + why);
}

bool LandingFsmNodelet::acceptStamp(const std::string& input, const ros::Time& stamp,
                                    double previous, bool received, double* seconds) {
  const ros::Time now = ros::Time::now();
  if (stamp.isZero()) {
    logLimited(ros::console::levels::Warn, "no stamp " + input,
               input + " has no stamp, using the receipt time");
    *seconds = now.toSec();
    return true;
  }
  *seconds = std::min(stamp.toSec(), now.toSec());  // a future stamp must not stay fresh
  if (received && *seconds < previous) {
    reject(input, "stamp", "out-of-order stamp");
    return false;
  }
  return true;
}

void LandingFsmNodelet::onTarget(const landing_msgs::LandingTarget::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  TargetInput& t = inputs_.target;
  if (msg->position_valid &&
      (!finite(msg->position) || !finite(msg->pad_velocity) || !finite(msg->acceleration) ||
       !std::isfinite(msg->height) || std::isnan(msg->age) || msg->age < 0.0)) {
    reject("pad_estimator/target", "non-finite",
           "non-finite position/pad_velocity/acceleration/height or bad age (NaN, < 0)");
    return;
  }
  // The estimate is a vector in the axes of map (ENU), which this machine flies in.
  if (!msg->header.frame_id.empty() && msg->header.frame_id != options_.frame_id) {
    reject("pad_estimator/target", "frame",
           "frame " + msg->header.frame_id + " is not ~frame_id " + options_.frame_id);
    return;
  }
  double stamp = 0.0;
  if (!acceptStamp("pad_estimator/target", msg->header.stamp, t.stamp, t.received, &stamp)) return;
  t.received = true;
  t.stamp = stamp;
  t.valid = msg->position_valid;
  t.visible = msg->position_valid && msg->visible;
  t.detection_age = msg->age;
  t.position = Eigen::Vector3d(msg->position.x, msg->position.y, msg->position.z);
  t.pad_velocity = Eigen::Vector2d(msg->pad_velocity.x, msg->pad_velocity.y);
  t.acceleration_estimated = msg->acceleration_valid;
  t.acceleration = t.acceleration_estimated
                       ? Eigen::Vector2d(msg->acceleration.x, msg->acceleration.y)
                       : Eigen::Vector2d(Eigen::Vector2d::Zero());
  t.height_valid = msg->height_valid;
  t.height = msg->height;
  t.uwb_age = std::isnan(msg->uwb_age) ? std::numeric_limits<double>::infinity() : msg->uwb_age;
  t.surface_drop = msg->surface_drop;
  t.clearance = msg->clearance;
  // The larger horizontal variance; NaN / negative (unknown) leaves the tolerance alone.
  const double variance = std::max(msg->covariance[0], msg->covariance[10]);
  t.position_std = std::isfinite(variance) && variance > 0.0 ? std::sqrt(variance) : 0.0;
  // A new target acts at once instead of waiting up to a timer period.
  if (options_.control_on_target) tick(ros::Time::now());
}

void LandingFsmNodelet::onState(const mavros_msgs::State::ConstPtr& msg) {
  // mavros stamps the state when it relays a heartbeat; receipt time is as good and
  // also covers publishers that do not stamp. Before simulated time starts there is
  // no receipt time: such a state would look stale at the first tick.
  const ros::Time received = ros::Time::now();
  if (received.isZero()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  AutopilotInput& ap = inputs_.autopilot;
  ap.received = true;
  ap.stamp = received.toSec();
  ap.connected = msg->connected;
  ap.armed = msg->armed;
  ap.mode = msg->mode;
}

void LandingFsmNodelet::onPose(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  PoseInput& pose = inputs_.pose;
  Eigen::Quaterniond q;
  if (!finite(msg->pose.position) || !unitQuaternion(msg->pose.orientation, &q)) {
    return reject("mavros/local_position/pose", "non-finite",
                  "non-finite position or degenerate quaternion");
  }
  double stamp = 0.0;
  if (!acceptStamp("mavros/local_position/pose", msg->header.stamp, pose.stamp, pose.received,
                   &stamp)) {
    return;
  }
  pose.received = true;
  pose.stamp = stamp;
  pose.position = Eigen::Vector3d(msg->pose.position.x, msg->pose.position.y, msg->pose.position.z);
  // Heading of the ENU body: the yaw that rotates base_stabilized into map.
  pose.yaw = landing_geometry::yawOf(q);
}

void LandingFsmNodelet::onVelocity(const geometry_msgs::TwistStamped::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  VelocityInput& v = inputs_.velocity;
  if (!finite(msg->twist.linear)) {
    return reject("mavros/local_position/velocity_local", "non-finite", "non-finite velocity");
  }
  double stamp = 0.0;
  if (!acceptStamp("mavros/local_position/velocity_local", msg->header.stamp, v.stamp, v.received,
                   &stamp)) {
    return;
  }
  v.received = true;
  v.stamp = stamp;
  v.velocity = Eigen::Vector3d(msg->twist.linear.x, msg->twist.linear.y, msg->twist.linear.z);
}

void LandingFsmNodelet::onImu(const sensor_msgs::Imu::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  AccelerationInput& a = inputs_.acceleration;
  Eigen::Quaterniond attitude;
  if (!finite(msg->linear_acceleration) || !unitQuaternion(msg->orientation, &attitude)) {
    return reject("mavros/imu/data", "non-finite",
                  "non-finite acceleration or degenerate quaternion");
  }
  double stamp = 0.0;
  if (!acceptStamp("mavros/imu/data", msg->header.stamp, a.stamp, a.received, &stamp)) return;
  const Eigen::Vector3d body(msg->linear_acceleration.x, msg->linear_acceleration.y,
                             msg->linear_acceleration.z);
  // base_link (FLU) to map (ENU); gravity is vertical, so the horizontal part of the
  // specific force is the vehicle's horizontal acceleration.
  a.received = true;
  a.stamp = stamp;
  a.acceleration = (attitude * body).head<2>();
}

void LandingFsmNodelet::onBoardVisibility(const landing_msgs::BoardVisibility::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const bool usable = std::isfinite(msg->fit_height) && msg->fit_height > 0.0 &&
                      std::isfinite(msg->detect_height) && msg->detect_height > 0.0 &&
                      std::isfinite(msg->footprint_half_per_m) && msg->footprint_half_per_m > 0.0;
  if (!usable) {
    // The configured heights stay in force.
    return reject("tag_servo/board_visibility", "unusable", "non-finite or non-positive heights");
  }
  BoardInput& b = inputs_.board;
  b.received = true;
  b.fit_height = msg->fit_height;
  b.detect_height = msg->detect_height;
  b.footprint_half_per_m = msg->footprint_half_per_m;
}

void LandingFsmNodelet::onTimer(const ros::TimerEvent& /*event*/) {
  std::lock_guard<std::mutex> lock(mutex_);
  tick(ros::Time::now());
  diagnostics_->update();
}

void LandingFsmNodelet::tick(const ros::Time& now) {
  if (now.isZero()) return;  // simulated time has not started
  inputs_.now = now.toSec();
  // Auto start waits for the autopilot: starting blind would go straight to HOLD.
  if (auto_start_pending_ && inputs_.autopilot.received && inputs_.autopilot.connected) {
    auto_start_pending_ = false;
    std::string why;
    machine_.start(inputs_.now, &why);
  }
  const Output out = machine_.update(inputs_);

  geometry_msgs::TwistStamped cmd;
  cmd.header.stamp = now;  // the simulator's lockstep waits for this stamp
  cmd.header.frame_id = options_.frame_id;
  cmd.twist.linear.x = out.velocity_enu.x();
  cmd.twist.linear.y = out.velocity_enu.y();
  cmd.twist.linear.z = out.velocity_enu.z();
  cmd.twist.angular.z = out.yaw_rate;
  cmd_pub_.publish(cmd);

  landing_msgs::LandingStatus status;
  status.header.stamp = now;
  status.header.frame_id = "base_stabilized";
  status.state = stateName(out.state);
  status.reason = out.reason;
  status.error_x = out.error_x;
  status.error_y = out.error_y;
  status.height = out.height;
  status.retries = out.retries;
  status.time_in_state = out.time_in_state;
  status.target_age = age(inputs_.target.received, inputs_.target.stamp, inputs_.now);
  // The estimator's last fused UWB fix, aged to now (NaN: none yet).
  status.uwb_age = inputs_.target.received && std::isfinite(inputs_.target.uwb_age)
                       ? inputs_.target.uwb_age + (inputs_.now - inputs_.target.stamp)
                       : std::numeric_limits<double>::quiet_NaN();
  status.command = cmd.twist.linear;
  status.search_height = out.derived.search_height;
  status.hover_height = out.derived.hover_height;
  status.blind_height = out.derived.blind_height;
  status.align_tolerance = out.derived.align_tolerance;
  status.lead = out.derived.lead_s;
  status.response_identified = out.derived.response_identified;
  status.vehicle_tau = out.derived.vehicle_tau;
  status.vehicle_dead_time = out.derived.vehicle_dead_time;
  status.kp_xy = out.derived.kp_xy;
  status.kd_xy = out.derived.kd_xy;
  status.velocity_disturbance.x = out.velocity_disturbance.x();
  status.velocity_disturbance.y = out.velocity_disturbance.y();
  status_pub_.publish(status);

  if (machine_.takeHeightsChanged()) {
    char text[256];
    std::snprintf(
        text, sizeof(text),
        "landing_fsm: derived heights: search %.2f m, tracking %.2f m, blind below %.2f m "
        "(board fits above %.2f m, decodable below %.2f m%s)",
        out.derived.search_height, out.derived.hover_height, out.derived.blind_height,
        inputs_.board.fit_height, inputs_.board.detect_height,
        inputs_.board.received ? "" : ": no tag_servo/board_visibility yet, configured");
    NODELET_INFO("%s", text);
  }
  if (out.derived.response_identified != last_output_.derived.response_identified ||
      std::abs(out.derived.lead_s - logged_lead_) > 0.1) {
    logged_lead_ = out.derived.lead_s;
    NODELET_INFO(
        "landing_fsm: lead %.2f s (%s: tau %.2f s, dead time %.2f s), horizontal kp %.2f "
        "(m/s)/m, kd %.2f s",
        out.derived.lead_s,
        out.derived.response_identified ? "identified" : "accel_feedforward_s, not yet identified",
        out.derived.vehicle_tau, out.derived.vehicle_dead_time, out.derived.kp_xy,
        out.derived.kd_xy);
  }

  if (out.transitioned) {
    // One kind per transition and reason: a chattering pair (DESCENDING <-> TRACKING on
    // a noisy estimate) is bounded, yet the first HOLD of every reason stays visible.
    // (start / abort are logged by their services; update() reports only its own.)
    const std::string transition = std::string(stateName(last_output_.state)) + " -> " +
                                   stateName(out.state) + " (" + out.reason + ")";
    logLimited(ros::console::levels::Info, "transition " + transition, transition);
  }
  if (out.request_offboard) requestMode(params_.offboard_mode);
  if (out.request_land) requestMode(params_.land_mode);
  if (out.request_arm) requestArming(true);
  if (out.request_disarm) requestArming(false);
  last_output_ = out;
}

void LandingFsmNodelet::requestMode(const std::string& mode) {
  worker_->post("set_mode", [this, mode] {
    mavros_msgs::SetMode srv;
    srv.request.base_mode = 0;
    srv.request.custom_mode = mode;
    if (!set_mode_client_.call(srv)) {
      logLimited(ros::console::levels::Warn, "set_mode unavailable", "mavros/set_mode unavailable");
    } else if (!srv.response.mode_sent) {
      logLimited(ros::console::levels::Warn, "set_mode refused", "autopilot refused mode " + mode);
    } else {
      logLimited(ros::console::levels::Info, "set_mode sent", "requested mode " + mode);
    }
  });
}

void LandingFsmNodelet::requestArming(bool arm) {
  worker_->post(arm ? "arm" : "disarm", [this, arm] {
    mavros_msgs::CommandBool srv;
    srv.request.value = arm;
    const std::string what = arm ? "arming" : "disarming";
    if (!arming_client_.call(srv)) {
      logLimited(ros::console::levels::Warn, "arming unavailable", "mavros/cmd/arming unavailable");
    } else if (!srv.response.success) {
      logLimited(ros::console::levels::Warn, what + " refused",
                 "autopilot refused " + what + " (result " +
                     std::to_string(int(srv.response.result)) + ")");
    } else {
      logLimited(ros::console::levels::Info, what + " accepted", what + " accepted");
    }
  });
}

bool LandingFsmNodelet::onStart(std_srvs::Trigger::Request& /*req*/,
                                std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time now = ros::Time::now();
  if (!params_error_.empty()) {
    res.success = false;
    res.message = "invalid parameters: " + params_error_;
  } else if (now.isZero()) {
    res.success = false;
    res.message = "no clock yet";
  } else {
    res.success = machine_.start(now.toSec(), &res.message);
    if (res.success) auto_start_pending_ = false;
  }
  if (res.success) {
    logLimited(ros::console::levels::Info, "start accepted", "start: " + res.message);
  } else {
    logLimited(ros::console::levels::Warn, "start refused", "start refused: " + res.message);
  }
  return true;
}

bool LandingFsmNodelet::onAbort(std_srvs::Trigger::Request& /*req*/,
                                std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto_start_pending_ = false;  // an abort also cancels a pending auto start
  res.success = machine_.abort(ros::Time::now().toSec(), &res.message);
  if (res.success) {
    logLimited(ros::console::levels::Warn, "abort accepted", "abort: " + res.message);
  } else {
    logLimited(ros::console::levels::Info, "abort refused", "abort refused: " + res.message);
  }
  return true;
}

void LandingFsmNodelet::onReconfigure(LandingFsmConfig& config, uint32_t /*level*/) {
  // The server does not clamp (the cfg sets no min/max), so `config` holds the raw
  // request: validate() is the only judge. On refusal `config` is set back to the
  // values in force, which the server then publishes and returns to the caller.
  std::lock_guard<std::mutex> lock(mutex_);
  Params candidate = params_;
  applyConfig(config, &candidate);
  const std::vector<std::string> changed = changedParams(params_, candidate);
  if (changed.empty()) return;  // e.g. the server's initial call: nothing to judge
  std::string request;
  for (const std::string& key : changed) {
    double from = 0.0, to = 0.0;
    getParam(params_, key, &from);
    getParam(candidate, key, &to);
    std::ostringstream s;
    s << (request.empty() ? "" : ", ") << key << " " << from << " -> " << to;
    request += s.str();
  }
  const State state = machine_.state();
  if (!reconfigureAllowed(options_.reconfigure_lock, state)) {
    logLimited(ros::console::levels::Error, "reconfigure locked",
               std::string("reconfigure refused in ") + stateName(state) + " (~reconfigure_lock " +
                   reconfigureLockName(options_.reconfigure_lock) +
                   "), the values in force are kept; requested: " + request);
    config = toConfig(params_);
    return;
  }
  const std::string error = validate(candidate);
  if (!error.empty()) {
    logLimited(ros::console::levels::Error, "reconfigure rejected",
               "reconfigure rejected, the values in force are kept: " + error);
    config = toConfig(params_);
    return;
  }
  logLimited(ros::console::levels::Info, "reconfigure accepted",
             std::string("reconfigure accepted in ") + stateName(state) + ": " + request);
  params_ = candidate;
  machine_.setParams(params_);
}

void LandingFsmNodelet::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  // Called from onTimer with mutex_ held.
  const double now = inputs_.now;
  const Params& p = params_;
  struct Age {
    const char* name;
    bool received;
    double stamp;
    double timeout;
    bool required;
  };
  const bool active = isActive(last_output_.state);
  const Age ages[] = {
      {"pad_estimator/target", inputs_.target.received, inputs_.target.stamp, p.target_timeout_s,
       false},
      {"mavros/state", inputs_.autopilot.received, inputs_.autopilot.stamp, p.state_timeout_s,
       active},
      {"mavros/local_position/pose", inputs_.pose.received, inputs_.pose.stamp, p.pose_timeout_s,
       active},
      {"mavros/local_position/velocity_local", inputs_.velocity.received, inputs_.velocity.stamp,
       p.velocity_timeout_s, active},
      {"mavros/imu/data", inputs_.acceleration.received, inputs_.acceleration.stamp,
       p.velocity_timeout_s, false},
  };
  std::string stale;
  for (const Age& a : ages) {
    const double value = age(a.received, a.stamp, now);
    status.add(std::string(a.name) + " age (s)", a.received ? std::to_string(value) : "never");
    if (a.required && (!a.received || value > a.timeout)) stale += std::string(" ") + a.name;
  }
  for (const auto& r : rejected_) status.add(r.first + " rejected", r.second);
  // Service calls, reconfigure requests, transitions, requests and rejections by
  // kind: how many, and how many of them the log limiter kept out of the log.
  for (const auto& c : logs_.counts()) {
    status.add("events: " + c.first, std::to_string(c.second.total) + " (" +
                                         std::to_string(c.second.suppressed) + " not logged)");
  }
  status.add("log lines suppressed", logs_.totalSuppressed());
  status.add("s since the estimate's last UWB fix",
             inputs_.target.received ? inputs_.target.uwb_age : -1.0);
  status.add("velocity disturbance source",
             last_output_.disturbance_from_acceleration ? "IMU acceleration" : "velocity");
  status.add("accelerometer bias (m/s^2)", last_output_.acceleration_bias.norm());
  status.add("reconfigure_lock", reconfigureLockName(options_.reconfigure_lock));
  status.add("state", stateName(last_output_.state));
  status.add("reason", last_output_.reason);
  status.add("retries", last_output_.retries);
  if (!params_error_.empty()) {
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR,
                   "invalid parameters: " + params_error_);
  } else if (!stale.empty()) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "stale inputs:" + stale);
  } else if (last_output_.state == State::kHold) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "HOLD: " + last_output_.reason);
  } else {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, stateName(last_output_.state));
  }
}

}  // namespace landing_fsm

PLUGINLIB_EXPORT_CLASS(landing_fsm::LandingFsmNodelet, nodelet::Nodelet)
