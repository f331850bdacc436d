#include "landing_fsm/ros/landing_fsm_nodelet.h"

#include <landing_msgs/LandingStatus.h>
#include <mavros_msgs/CommandBool.h>
#include <mavros_msgs/SetMode.h>

#include <cmath>
#include <limits>
#include <pluginlib/class_list_macros.hpp>

namespace landing_fsm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool finite(const geometry_msgs::Point& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}
bool finite(const geometry_msgs::Vector3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

double age(bool received, double stamp, double now) { return received ? now - stamp : kNaN; }

}  // namespace

LandingFsmNodelet::~LandingFsmNodelet() {
  timer_.stop();
  worker_.reset();  // joins the service thread before the clients go away
}

void LandingFsmNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();

  if (!loadParams(pnh, &params_, &options_, &params_error_)) {
    NODELET_ERROR_STREAM("invalid parameters, the landing cannot be started: " << params_error_);
    // Stream zero setpoints with safe defaults; `start` is refused.
    params_ = Params();
    options_.rate_hz =
        std::isfinite(options_.rate_hz) && options_.rate_hz >= 20.0 && options_.rate_hz <= 200.0
            ? options_.rate_hz
            : 30.0;
  }
  machine_.setParams(params_);
  if (params_.pad_static) {
    inputs_.pad_uwb.received = true;
    inputs_.pad_uwb.position =
        Eigen::Vector3d(options_.pad_static_position[0], options_.pad_static_position[1],
                        options_.pad_static_position[2]);
  }
  auto_start_pending_ = options_.auto_start && params_error_.empty();

  worker_ = std::make_unique<ServiceWorker>();
  cmd_pub_ = nh.advertise<geometry_msgs::TwistStamped>("mavros/setpoint_velocity/cmd_vel", 10);
  status_pub_ = nh.advertise<landing_msgs::LandingStatus>("landing_fsm/status", 10);
  set_mode_client_ = nh.serviceClient<mavros_msgs::SetMode>("mavros/set_mode");
  arming_client_ = nh.serviceClient<mavros_msgs::CommandBool>("mavros/cmd/arming");

  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  target_sub_ = nh.subscribe("tag_servo/target", 5, &LandingFsmNodelet::onTarget, this, hints);
  uwb_sub_ = nh.subscribe("uwb/pose", 5, &LandingFsmNodelet::onVehicleUwb, this, hints);
  if (!params_.pad_static) {
    pad_uwb_sub_ = nh.subscribe("pad/uwb/pose", 5, &LandingFsmNodelet::onPadUwb, this, hints);
  }
  state_sub_ = nh.subscribe("mavros/state", 5, &LandingFsmNodelet::onState, this, hints);
  pose_sub_ =
      nh.subscribe("mavros/local_position/pose", 5, &LandingFsmNodelet::onPose, this, hints);
  velocity_sub_ = nh.subscribe("mavros/local_position/velocity_local", 5,
                               &LandingFsmNodelet::onVelocity, this, hints);
  range_sub_ = nh.subscribe("mavros/distance_sensor/rangefinder", 5, &LandingFsmNodelet::onRange,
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
                      << " controller" << (options_.auto_start ? ", auto start" : ""));
}

void LandingFsmNodelet::reject(const std::string& input, const std::string& why) {
  ++rejected_[input];
  NODELET_WARN_STREAM_THROTTLE(2.0, "landing_fsm: ignoring " << input << ": " << why);
}

bool LandingFsmNodelet::acceptStamp(const std::string& input, const ros::Time& stamp,
                                    double previous, bool received, double* seconds) {
  const ros::Time now = ros::Time::now();
  if (stamp.isZero()) {
    NODELET_WARN_STREAM_THROTTLE(5.0, "landing_fsm: " << input << " has no stamp, using receipt");
    *seconds = now.toSec();
    return true;
  }
  *seconds = std::min(stamp.toSec(), now.toSec());  // a future stamp must not stay fresh
  if (received && *seconds < previous) {
    reject(input, "out-of-order stamp");
    return false;
  }
  return true;
}

void LandingFsmNodelet::onTarget(const landing_msgs::LandingTarget::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  TargetInput& t = inputs_.target;
  if (!finite(msg->position) || !finite(msg->velocity) || !std::isfinite(msg->age) ||
      msg->age < 0.0) {
    reject("tag_servo/target", "non-finite position/velocity or bad age");
    return;
  }
  if (!msg->header.frame_id.empty() && msg->header.frame_id != "base_stabilized") {
    reject("tag_servo/target", "frame " + msg->header.frame_id + " is not base_stabilized");
    return;
  }
  double stamp = 0.0;
  if (!acceptStamp("tag_servo/target", msg->header.stamp, t.stamp, t.received, &stamp)) return;
  t.received = true;
  t.stamp = stamp;
  t.visible = msg->visible;
  t.detection_age = msg->age;
  t.position = Eigen::Vector3d(msg->position.x, msg->position.y, msg->position.z);
  t.velocity = Eigen::Vector2d(msg->velocity.x, msg->velocity.y);
  // A new target acts at once instead of waiting up to a timer period.
  if (options_.control_on_target) tick(ros::Time::now());
}

void LandingFsmNodelet::onVehicleUwb(
    const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  FixInput& fix = inputs_.vehicle_uwb;
  if (!finite(msg->pose.pose.position)) return reject("uwb/pose", "non-finite position");
  if (!msg->header.frame_id.empty() && msg->header.frame_id != "uwb") {
    return reject("uwb/pose", "frame " + msg->header.frame_id + " is not uwb");
  }
  double stamp = 0.0;
  if (!acceptStamp("uwb/pose", msg->header.stamp, fix.stamp, fix.received, &stamp)) return;
  fix.received = true;
  fix.stamp = stamp;
  const auto& p = msg->pose.pose.position;
  fix.position = Eigen::Vector3d(p.x, p.y, p.z);
}

void LandingFsmNodelet::onPadUwb(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  FixInput& fix = inputs_.pad_uwb;
  if (!finite(msg->pose.pose.position)) return reject("pad/uwb/pose", "non-finite position");
  if (!msg->header.frame_id.empty() && msg->header.frame_id != "uwb") {
    return reject("pad/uwb/pose", "frame " + msg->header.frame_id + " is not uwb");
  }
  double stamp = 0.0;
  if (!acceptStamp("pad/uwb/pose", msg->header.stamp, fix.stamp, fix.received, &stamp)) return;
  fix.received = true;
  fix.stamp = stamp;
  const auto& p = msg->pose.pose.position;
  fix.position = Eigen::Vector3d(p.x, p.y, p.z);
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
  const auto& q = msg->pose.orientation;
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (!finite(msg->pose.position) || !std::isfinite(norm) || norm < 1e-6) {
    return reject("mavros/local_position/pose", "non-finite position or degenerate quaternion");
  }
  double stamp = 0.0;
  if (!acceptStamp("mavros/local_position/pose", msg->header.stamp, pose.stamp, pose.received,
                   &stamp)) {
    return;
  }
  const double w = q.w / norm, x = q.x / norm, y = q.y / norm, z = q.z / norm;
  pose.received = true;
  pose.stamp = stamp;
  pose.position = Eigen::Vector3d(msg->pose.position.x, msg->pose.position.y, msg->pose.position.z);
  // Heading of the ENU body: the yaw that rotates base_stabilized into map.
  pose.yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

void LandingFsmNodelet::onVelocity(const geometry_msgs::TwistStamped::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  VelocityInput& v = inputs_.velocity;
  if (!finite(msg->twist.linear)) {
    return reject("mavros/local_position/velocity_local", "non-finite velocity");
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

void LandingFsmNodelet::onRange(const sensor_msgs::Range::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  RangeInput& r = inputs_.rangefinder;
  double stamp = 0.0;
  if (!acceptStamp("mavros/distance_sensor/rangefinder", msg->header.stamp, r.stamp, r.received,
                   &stamp)) {
    return;
  }
  r.received = true;
  r.stamp = stamp;
  // Out-of-range readings (incl. +-inf, NaN) are "no height", not an error.
  r.in_range =
      std::isfinite(msg->range) && msg->range >= msg->min_range && msg->range <= msg->max_range;
  r.range = r.in_range ? msg->range : 0.0;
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
  status.uwb_age = age(inputs_.vehicle_uwb.received, inputs_.vehicle_uwb.stamp, inputs_.now);
  status.command = cmd.twist.linear;
  status_pub_.publish(status);

  if (out.transitioned) {
    NODELET_INFO_STREAM("landing_fsm: " << stateName(last_output_.state) << " -> "
                                        << stateName(out.state) << " (" << out.reason << ")");
  }
  if (out.request_offboard) requestOffboard();
  if (out.request_arm) requestArming(true);
  if (out.request_disarm) requestArming(false);
  last_output_ = out;
}

void LandingFsmNodelet::requestOffboard() {
  const std::string mode = params_.offboard_mode;
  worker_->post("set_mode", [this, mode] {
    mavros_msgs::SetMode srv;
    srv.request.base_mode = 0;
    srv.request.custom_mode = mode;
    if (!set_mode_client_.call(srv)) {
      NODELET_WARN_STREAM_THROTTLE(2.0, "landing_fsm: mavros/set_mode unavailable");
    } else if (!srv.response.mode_sent) {
      NODELET_WARN_STREAM("landing_fsm: autopilot refused mode " << mode);
    } else {
      NODELET_INFO_STREAM("landing_fsm: requested mode " << mode);
    }
  });
}

void LandingFsmNodelet::requestArming(bool arm) {
  worker_->post(arm ? "arm" : "disarm", [this, arm] {
    mavros_msgs::CommandBool srv;
    srv.request.value = arm;
    const char* what = arm ? "arming" : "disarming";
    if (!arming_client_.call(srv)) {
      NODELET_WARN_STREAM_THROTTLE(2.0, "landing_fsm: mavros/cmd/arming unavailable");
    } else if (!srv.response.success) {
      NODELET_WARN_STREAM("landing_fsm: autopilot refused " << what << " (result "
                                                            << int(srv.response.result) << ")");
    } else {
      NODELET_INFO_STREAM("landing_fsm: " << what << " accepted");
    }
  });
}

bool LandingFsmNodelet::onStart(std_srvs::Trigger::Request& /*req*/,
                                std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!params_error_.empty()) {
    res.success = false;
    res.message = "invalid parameters: " + params_error_;
    return true;
  }
  const ros::Time now = ros::Time::now();
  if (now.isZero()) {
    res.success = false;
    res.message = "no clock yet";
    return true;
  }
  auto_start_pending_ = false;
  res.success = machine_.start(now.toSec(), &res.message);
  NODELET_INFO_STREAM("landing_fsm: start: " << res.message);
  return true;
}

bool LandingFsmNodelet::onAbort(std_srvs::Trigger::Request& /*req*/,
                                std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto_start_pending_ = false;
  res.success = machine_.abort(ros::Time::now().toSec(), &res.message);
  NODELET_WARN_STREAM("landing_fsm: abort: " << res.message);
  return true;
}

void LandingFsmNodelet::onReconfigure(LandingFsmConfig& config, uint32_t /*level*/) {
  std::lock_guard<std::mutex> lock(mutex_);
  Params candidate = params_;
  applyConfig(config, &candidate);
  const std::string error = validate(candidate);
  if (!error.empty()) {
    NODELET_ERROR_STREAM("landing_fsm: reconfigure rejected: " << error);
    config = toConfig(params_);
    return;
  }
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
      {"tag_servo/target", inputs_.target.received, inputs_.target.stamp, p.target_timeout_s,
       false},
      {"uwb/pose", inputs_.vehicle_uwb.received, inputs_.vehicle_uwb.stamp, p.uwb_timeout_s,
       last_output_.state == State::kUwbGuidance},
      {"pad/uwb/pose", inputs_.pad_uwb.received && !p.pad_static, inputs_.pad_uwb.stamp,
       p.uwb_timeout_s, last_output_.state == State::kUwbGuidance && !p.pad_static},
      {"mavros/state", inputs_.autopilot.received, inputs_.autopilot.stamp, p.state_timeout_s,
       active},
      {"mavros/local_position/pose", inputs_.pose.received, inputs_.pose.stamp, p.pose_timeout_s,
       active},
      {"mavros/local_position/velocity_local", inputs_.velocity.received, inputs_.velocity.stamp,
       p.velocity_timeout_s, active},
      {"mavros/distance_sensor/rangefinder", inputs_.rangefinder.received,
       inputs_.rangefinder.stamp, p.rangefinder_timeout_s, false},
  };
  std::string stale;
  for (const Age& a : ages) {
    const double value = age(a.received, a.stamp, now);
    status.add(std::string(a.name) + " age (s)", a.received ? std::to_string(value) : "never");
    if (a.required && (!a.received || value > a.timeout)) stale += std::string(" ") + a.name;
  }
  for (const auto& r : rejected_) status.add(r.first + " rejected", r.second);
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
