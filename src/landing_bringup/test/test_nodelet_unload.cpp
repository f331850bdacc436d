// Unloads and reloads the two nodelets of vehicle.launch's landing_manager,
// tag_servo/TagServoNodelet and landing_fsm/LandingFsmNodelet, through the manager's
// unload_nodelet / load_nodelet services, in twelve cycles, while the camera, the IMU,
// the vehicle velocity and mavros/state stream at their real rates. Time is SIMULATED:
// this test owns /clock and nodelet_unload.test sets /use_sim_time. The camera shows a
// rendered landing pad (landing_sim's PadRenderer; the vehicle hovers 2.5 m above it),
// so a reloaded tag_servo has to detect and track it again.
//
// Each cycle unloads the nodelets, tag_servo first or landing_fsm first, at one of four
// moments:
//   image        right after an image is published, while its detection runs;
//   imu_late     after an image stamped later than the newest IMU sample, with the IMU
//                held back: tag_servo's image thread sits in its callback waiting for
//                that sample (~input_wait) while the unload runs;
//   call_busy    after landing_fsm/start, while landing_fsm's service worker is blocked
//                in a mavros/set_mode call. The fake autopilot answers it only once the
//                manager has logged "landing_fsm: unloading", so the destructor runs
//                with the call still pending and has to wait for it;
//   reconfigure  while landing_fsm's set_parameters callback runs on a manager worker
//                thread; landing_fsm is loaded again at once, three times in a row.
//                The running callback keeps the unloaded nodelet alive, so its
//                destructor runs on that thread after unload_nodelet has returned.
// It then loads them again: either both go down and come back in either order, or
// each one is restarted in turn (unloaded and loaded at once) while the other runs.
// The test checks that:
//   - every load and unload call succeeds within its time bound;
//   - `list` shows exactly the nodelets that should be loaded;
//   - the manager stays the same live process: registered with the master, answering
//     `list`, and reporting the same pid over XML-RPC (the .test also marks it
//     required, so a crash ends the launch);
//   - the nodelet still loaded keeps publishing while the other one is gone;
//   - after every reload, tag_servo publishes the pose of the rendered pad
//     (tag_servo/pad_measurement) from the streamed images, and landing_fsm streams setpoints and
//     an IDLE status (a new instance) and answers abort and set_parameters;
//   - a new landing_fsm starts only after its previous instance has begun its
//     destruction (the order of their log lines), keeps a kp_xy change accepted by the
//     previous instance, and no service ends up "already advertised".
// Timing: the stream runs on its own thread, paced at real time in 10 ms wall-clock
// steps. CPU load only slows it down, because every stamp is simulated time. The
// cycles wait for outcomes (stamps newer than the unload, log lines), never for a
// fixed time, and every wait has a wall-clock bound and a stated reason.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <gtest/gtest.h>
#include <landing_msgs/LandingStatus.h>
#include <landing_msgs/PadMeasurement.h>
#include <landing_msgs/TagDetectionArray.h>
#include <landing_sim/camera_model.h>
#include <landing_sim/pad_renderer.h>
#include <mavros_msgs/SetMode.h>
#include <mavros_msgs/State.h>
#include <nodelet/NodeletList.h>
#include <nodelet/NodeletLoad.h>
#include <nodelet/NodeletUnload.h>
#include <ros/callback_queue.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visp3/core/vpQuaternionVector.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpRzyxVector.h>
#include <visp3/core/vpTranslationVector.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

// --- the streamed world (simulated time) ------------------------------------------
constexpr double kStep = 0.01;         // s per stream step: the IMU period (100 Hz)
constexpr int kVelocityEvery = 3;      // steps: mavros local velocity at 33 Hz
constexpr int kImageEvery = 10;        // steps: camera at 10 Hz
constexpr int kStateEvery = 20;        // steps: mavros/state at 5 Hz
constexpr double kLatency = 0.1;       // s, capture -> publication of an image
constexpr double kClockStart = 100.0;  // s, simulated time of the first /clock
constexpr double kHeight = 2.5;        // m, vehicle above the pad
constexpr double kBodyX = 0.2;         // m, vehicle in the pad frame (= world axes)
constexpr double kBodyY = -0.1;
constexpr double kYaw = 0.4;  // rad, vehicle heading
constexpr int kNoiseVariants = 4;

// --- wall-clock bounds, each with its reason ---------------------------------------
// roslaunch starts the manager next to this test. On a loaded machine the process and
// its services can take seconds to come up.
constexpr double kManagerUpTimeoutS = 30.0;
// A load or unload runs onInit or the destructor in the manager's main thread: a few
// ms of work. An unload can also wait out an image callback (~input_wait, 1 s) or a
// pending autopilot call, and landing_fsm's onInit waits for a previous instance still
// being destroyed. 20 s still covers a starved process.
constexpr double kCallTimeoutS = 20.0;
// After a reload, the first visible target needs camera_info, a frame (10 Hz) and
// its detection (~10 ms), then the filter's first fusion. The first setpoint needs one
// 30 Hz tick. 20 s covers a manager that barely gets the CPU.
constexpr double kWorkTimeoutS = 20.0;
// The nodelet still loaded publishes at 30 / 50 Hz of simulated time; the same margin.
constexpr double kKeepsWorkingTimeoutS = 10.0;
// The next camera frame is due within 0.1 s of simulated time.
constexpr double kFrameTimeoutS = 10.0;
// landing_fsm asks for OFFBOARD 1 s (~stream_before_request_s) after its first tick.
constexpr double kRequestTimeoutS = 15.0;
// An unload's log line travels through the manager's rosout thread; the connection
// carries every line the manager logged after it was established.
constexpr double kLogTimeoutS = 10.0;
// landing_fsm publishes its diagnostics once per second of simulated time.
constexpr double kDiagnosticsTimeoutS = 15.0;
// The IMU is never held longer than this, whatever the cycle script does.
constexpr double kImuHoldMaxS = 10.0;

constexpr double kNever = -std::numeric_limits<double>::infinity();

template <typename Pred>
bool waitWall(double wall_s, Pred pred) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_s);
  while (ros::ok() && ros::WallTime::now() < end) {
    if (pred()) return true;
    ros::WallDuration(0.002).sleep();  // poll; the callbacks run on the spinner threads
  }
  return pred();
}

// Runs `call` on a thread of its own and waits at most `wall_s` for it. roscpp's service
// calls and XML-RPC requests have no timeout, and a hung manager should fail the test by
// name, not by rostest's time limit. On a timeout the thread is abandoned; the test has
// failed anyway.
bool bounded(double wall_s, std::function<bool()> call, bool* timed_out) {
  struct State {
    std::mutex mutex;
    std::condition_variable cv;
    bool done = false, ok = false;
  };
  auto state = std::make_shared<State>();
  std::thread([state, call] {
    const bool ok = call();
    std::lock_guard<std::mutex> lock(state->mutex);
    state->ok = ok;
    state->done = true;
    state->cv.notify_all();
  }).detach();
  std::unique_lock<std::mutex> lock(state->mutex);
  const bool done =
      state->cv.wait_for(lock, std::chrono::duration<double>(wall_s), [&] { return state->done; });
  *timed_out = !done;
  return done && state->ok;
}

template <typename Srv>
bool callService(const std::string& name, Srv* srv, double* took_s = nullptr) {
  auto shared = std::make_shared<Srv>(*srv);
  const ros::WallTime start = ros::WallTime::now();
  bool timed_out = false;
  const bool ok = bounded(
      kCallTimeoutS, [shared, name] { return ros::service::call(name, *shared); }, &timed_out);
  if (took_s) *took_s = (ros::WallTime::now() - start).toSec();
  if (timed_out) {
    ADD_FAILURE() << name << " did not answer within " << kCallTimeoutS << " s (wall)";
    return false;
  }
  if (ok) *srv = *shared;  // the thread is done with it
  return ok;
}

// What the nodelets publish, as the test receives it.
class Observer {
 public:
  Observer(ros::NodeHandle& nh, const std::string& manager) : manager_(manager) {
    target_sub_ = nh.subscribe("tag_servo/pad_measurement", 100, &Observer::onTarget, this);
    detections_sub_ = nh.subscribe("tag_servo/detections", 20, &Observer::onDetections, this);
    cmd_sub_ = nh.subscribe("mavros/setpoint_velocity/cmd_vel", 100, &Observer::onCmd, this);
    status_sub_ = nh.subscribe("landing_fsm/status", 100, &Observer::onStatus, this);
    rosout_sub_ = nh.subscribe("/rosout", 1000, &Observer::onLog, this);
    diag_sub_ = nh.subscribe("/diagnostics", 20, &Observer::onDiagnostics, this);
  }

  // landing_fsm's diagnostics, stamped after `since`, show a mavros/state received
  // (start right after a reload would otherwise see no autopilot and go to HOLD).
  bool autopilotSeenSince(double since) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return fsm_diag_stamp_ > since && !fsm_state_age_.empty() && fsm_state_age_ != "never";
  }

  landing_msgs::PadMeasurement target() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return target_;
  }
  double cmdStamp() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return cmd_stamp_;
  }
  landing_msgs::LandingStatus status() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
  }
  int detections() const { return detections_; }
  int detectionsWithPose() const { return with_pose_; }
  size_t logCount() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return logs_.size();
  }
  // Wall time at which a line of the manager's containing `text` arrived, at index
  // `from` or later; false if none has.
  bool findLog(const std::string& text, size_t from, ros::WallTime* at) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const long i = indexOf(text, from);
    if (i >= 0) *at = logs_[static_cast<size_t>(i)].first;
    return i >= 0;
  }
  // Index of the first such line (the order the manager logged them in: one rosout
  // publisher, one connection), -1 if none.
  long findLogIndex(const std::string& text, size_t from) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return indexOf(text, from);
  }
  int countLogs(const std::string& text) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<int>(std::count_if(logs_.begin(), logs_.end(), [&](const auto& line) {
      return line.second.find(text) != std::string::npos;
    }));
  }

 private:
  long indexOf(const std::string& text, size_t from) const {  // mutex_ held
    for (size_t i = from; i < logs_.size(); ++i) {
      if (logs_[i].second.find(text) != std::string::npos) return static_cast<long>(i);
    }
    return -1;
  }

  void onTarget(const landing_msgs::PadMeasurement& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (msg.header.stamp.toSec() >= target_.header.stamp.toSec()) target_ = msg;
  }
  void onDetections(const landing_msgs::TagDetectionArray& msg) {
    ++detections_;
    for (const auto& d : msg.detections) {
      if (d.pose_valid) {
        ++with_pose_;
        break;
      }
    }
  }
  void onCmd(const geometry_msgs::TwistStamped& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    cmd_stamp_ = std::max(cmd_stamp_, msg.header.stamp.toSec());
  }
  void onStatus(const landing_msgs::LandingStatus& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (msg.header.stamp.toSec() >= status_.header.stamp.toSec()) status_ = msg;
  }
  void onDiagnostics(const diagnostic_msgs::DiagnosticArray& msg) {
    for (const auto& status : msg.status) {
      bool landing_fsm = false;
      std::string state_age;
      for (const auto& kv : status.values) {
        landing_fsm = landing_fsm || kv.key == "reconfigure_lock";
        if (kv.key == "mavros/state age (s)") state_age = kv.value;
      }
      if (!landing_fsm) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      if (msg.header.stamp.toSec() >= fsm_diag_stamp_) {
        fsm_diag_stamp_ = msg.header.stamp.toSec();
        fsm_state_age_ = state_age;
      }
    }
  }
  void onLog(const rosgraph_msgs::Log& msg) {
    if (msg.name != manager_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    logs_.emplace_back(ros::WallTime::now(), msg.msg);
  }

  const std::string manager_;
  mutable std::mutex mutex_;
  landing_msgs::PadMeasurement target_;
  landing_msgs::LandingStatus status_;
  double cmd_stamp_ = kNever;
  double fsm_diag_stamp_ = kNever;
  std::string fsm_state_age_;
  std::atomic<int> detections_{0}, with_pose_{0};
  std::vector<std::pair<ros::WallTime, std::string>> logs_;
  ros::Subscriber target_sub_, detections_sub_, cmd_sub_, status_sub_, rosout_sub_, diag_sub_;
};

// The camera, IMU, local velocity and mavros/state of a vehicle hovering over the pad,
// and /clock; on a thread of its own.
class Stream {
 public:
  explicit Stream(ros::NodeHandle& nh) {
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    image_pub_ = nh.advertise<sensor_msgs::Image>("camera/image_raw", 5);
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/camera_info", 5);
    imu_pub_ = nh.advertise<sensor_msgs::Imu>("mavros/imu/data", 50);
    vel_pub_ =
        nh.advertise<geometry_msgs::TwistStamped>("mavros/local_position/velocity_local", 20);
    state_pub_ = nh.advertise<mavros_msgs::State>("mavros/state", 5);
    render();
    // The camera mount, as the rendering used it (latched for every new tf listener).
    const vpHomogeneousMatrix bMc = camera_.baseToOptical();
    const vpTranslationVector t = bMc.getTranslationVector();
    const vpQuaternionVector q(bMc.getRotationMatrix());
    geometry_msgs::TransformStamped mount;
    mount.header.stamp = ros::Time(kClockStart);
    mount.header.frame_id = "base_link";
    mount.child_frame_id = "camera_optical_frame";
    mount.transform.translation.x = t[0];
    mount.transform.translation.y = t[1];
    mount.transform.translation.z = t[2];
    mount.transform.rotation.x = q.x();
    mount.transform.rotation.y = q.y();
    mount.transform.rotation.z = q.z();
    mount.transform.rotation.w = q.w();
    static_tf_.sendTransform(mount);
  }
  ~Stream() { stop(); }

  void start() {
    thread_ = std::thread([this] {
      ros::WallRate rate(1.0 / kStep);
      while (!stop_ && ros::ok()) {
        step();
        rate.sleep();
      }
    });
  }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

  double now() const { return t_.load(); }
  int images() const { return images_; }

  // imu_late: the next image is stamped half a step after the newest IMU sample, and
  // the IMU is held back from then on until releaseImu() (at most kImuHoldMaxS).
  void holdImuWithNextImage() {
    std::lock_guard<std::mutex> lock(mutex_);
    late_image_wanted_ = true;
    late_image_published_ = false;
  }
  bool lateImagePublished(ros::WallTime* at) const {
    std::lock_guard<std::mutex> lock(mutex_);
    *at = late_image_wall_;
    return late_image_published_;
  }
  void releaseImu() {
    std::lock_guard<std::mutex> lock(mutex_);
    late_image_wanted_ = false;
    imu_held_ = false;
  }

  // What tag_servo should report: the pad relative to the vehicle in the level frame
  // (world axes: the vehicle's heading does not enter).
  static void truth(double* x, double* y, double* z) {
    *x = -kBodyX;
    *y = -kBodyY;
    *z = -kHeight;
  }

 private:
  // One view of the pad from the hovering vehicle, with kNoiseVariants draws of the
  // camera's sensor noise.
  void render() {
    const vpHomogeneousMatrix pMb(vpTranslationVector(kBodyX, kBodyY, kHeight),
                                  vpRotationMatrix(vpRzyxVector(kYaw, 0.0, 0.0)));
    const vpHomogeneousMatrix cMp = (pMb * camera_.baseToOptical()).inverse();
    vpImage<unsigned char> clean(camera_.config().height, camera_.config().width);
    renderer_.render(camera_.intrinsics(), cMp, clean);
    std::mt19937 rng(11);
    for (int k = 0; k < kNoiseVariants; ++k) {
      vpImage<unsigned char> noisy = clean;
      camera_.addNoise(noisy, rng);
      sensor_msgs::Image msg;
      msg.header.frame_id = "camera_optical_frame";
      msg.width = noisy.getWidth();
      msg.height = noisy.getHeight();
      msg.encoding = "mono8";
      msg.step = msg.width;
      msg.data.assign(noisy.bitmap, noisy.bitmap + noisy.getSize());
      frames_.push_back(msg);
    }
    const vpCameraParameters& k = camera_.intrinsics();
    info_.header.frame_id = "camera_optical_frame";
    info_.width = camera_.config().width;
    info_.height = camera_.config().height;
    info_.distortion_model = "plumb_bob";
    info_.D = {0, 0, 0, 0, 0};
    info_.K = {k.get_px(), 0, k.get_u0(), 0, k.get_py(), k.get_v0(), 0, 0, 1};
    info_.P = {k.get_px(), 0, k.get_u0(), 0, 0, k.get_py(), k.get_v0(), 0, 0, 0, 1, 0};
  }

  void step() {
    ++steps_;
    const double t = t_.load() + kStep;
    t_.store(t);
    const ros::Time stamp(t);
    rosgraph_msgs::Clock clock;
    clock.clock = stamp;
    clock_pub_.publish(clock);

    bool imu_held = false, late_image = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (imu_held_ && (ros::WallTime::now() - hold_since_).toSec() > kImuHoldMaxS) {
        imu_held_ = false;
      }
      imu_held = imu_held_;
      late_image = late_image_wanted_ && steps_ % kImageEvery == 0;
    }
    if (!imu_held) {
      sensor_msgs::Imu imu;
      imu.header.stamp = stamp;
      imu.header.frame_id = "base_link";
      imu.orientation.z = std::sin(kYaw / 2);  // level, heading kYaw
      imu.orientation.w = std::cos(kYaw / 2);
      imu_pub_.publish(imu);
    }
    if (steps_ % kVelocityEvery == 0) {
      geometry_msgs::TwistStamped v;  // hovering
      v.header.stamp = stamp;
      v.header.frame_id = "map";
      vel_pub_.publish(v);
    }
    if (steps_ % kStateEvery == 0) {
      mavros_msgs::State s;
      s.header.stamp = stamp;
      s.connected = true;
      s.armed = false;
      s.mode = "POSCTL";  // the fake never switches: the landing stays in its handshake
      state_pub_.publish(s);
    }
    if (steps_ % kImageEvery == 0) {
      // A camera driver publishes camera_info with every frame; a reloaded tag_servo
      // needs one.
      const ros::Time capture =
          late_image ? ros::Time(t + kStep / 2) : stamp - ros::Duration(kLatency);
      sensor_msgs::Image image = frames_[(steps_ / kImageEvery) % frames_.size()];
      image.header.stamp = capture;
      info_.header.stamp = capture;
      info_pub_.publish(info_);
      image_pub_.publish(image);
      ++images_;
      if (late_image) {
        std::lock_guard<std::mutex> lock(mutex_);
        late_image_wanted_ = false;
        late_image_published_ = true;
        late_image_wall_ = ros::WallTime::now();
        imu_held_ = true;
        hold_since_ = late_image_wall_;
      }
    }
  }

  landing_sim::CameraModel camera_{landing_sim::CameraConfig()};
  landing_sim::PadRenderer renderer_{landing_sim::paperBoard()};  // tag36h11 id 0, 0.38 m
  std::vector<sensor_msgs::Image> frames_;
  sensor_msgs::CameraInfo info_;
  ros::Publisher clock_pub_, image_pub_, info_pub_, imu_pub_, vel_pub_, state_pub_;
  tf2_ros::StaticTransformBroadcaster static_tf_;

  std::atomic<double> t_{kClockStart};
  long steps_ = 0;  // stream thread only
  std::atomic<int> images_{0};
  mutable std::mutex mutex_;
  bool late_image_wanted_ = false, late_image_published_ = false, imu_held_ = false;
  ros::WallTime late_image_wall_, hold_since_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
};

// mavros/set_mode of an autopilot that can hold one request until the manager has
// logged that landing_fsm is unloading. Served on a queue and thread of its own, so
// that a held request blocks nothing else in this test.
class FakeAutopilot {
 public:
  FakeAutopilot(ros::NodeHandle nh, const Observer& observer) : observer_(observer) {
    nh.setCallbackQueue(&queue_);
    server_ = nh.advertiseService("mavros/set_mode", &FakeAutopilot::onSetMode, this);
    spinner_.start();
  }
  ~FakeAutopilot() { spinner_.stop(); }

  void holdNextRequest() {
    std::lock_guard<std::mutex> lock(mutex_);
    hold_ = true;
    holding_ = false;
    released_by_unload_ = false;
    held_from_log_ = observer_.logCount();
  }
  bool holding() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return holding_;
  }
  // Whether the last held request was answered after the unloading line arrived (and
  // not because kCallTimeoutS ran out).
  bool releasedByUnload() const { return released_by_unload_; }

 private:
  bool onSetMode(mavros_msgs::SetMode::Request&, mavros_msgs::SetMode::Response& res) {
    size_t from = 0;
    bool hold = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      hold = hold_;
      if (hold) {
        hold_ = false;
        holding_ = true;
        from = held_from_log_;
      }
    }
    if (hold) {
      // Bounded below the unload call's own bound, so that a destructor waiting for
      // this call still returns before the test gives up on the unload.
      ros::WallTime at;
      released_by_unload_ = waitWall(kCallTimeoutS / 2, [&] {
        return observer_.findLog("landing_fsm: unloading", from, &at);
      });
      std::lock_guard<std::mutex> lock(mutex_);
      holding_ = false;
    }
    res.mode_sent = true;
    return true;
  }

  const Observer& observer_;
  ros::CallbackQueue queue_;  // outlives the server and the spinner
  ros::ServiceServer server_;
  ros::AsyncSpinner spinner_{1, &queue_};
  mutable std::mutex mutex_;
  bool hold_ = false, holding_ = false;
  size_t held_from_log_ = 0;
  std::atomic<bool> released_by_unload_{false};
};

// The nodelet manager through its ROS API and its XML-RPC server.
class Manager {
 public:
  explicit Manager(const std::string& name) : name_(name) {}

  bool waitUp() {
    return waitWall(kManagerUpTimeoutS, [&] {
      return ros::service::exists(name_ + "/load_nodelet", false) &&
             ros::service::exists(name_ + "/unload_nodelet", false) &&
             ros::service::exists(name_ + "/list", false);
    });
  }

  bool load(const std::string& name, const std::string& type, double* took) {
    nodelet::NodeletLoad srv;
    srv.request.name = name;
    srv.request.type = type;
    return callService(name_ + "/load_nodelet", &srv, took) && srv.response.success;
  }
  bool unload(const std::string& name, double* took) {
    nodelet::NodeletUnload srv;
    srv.request.name = name;
    return callService(name_ + "/unload_nodelet", &srv, took) && srv.response.success;
  }
  bool list(std::vector<std::string>* nodelets) {
    nodelet::NodeletList srv;
    if (!callService(name_ + "/list", &srv)) return false;
    *nodelets = srv.response.nodelets;
    std::sort(nodelets->begin(), nodelets->end());
    return true;
  }

  // The pid of the process registered with the master under the manager's name, asked
  // from that process over its XML-RPC server (0 if either does not answer).
  int pid() const {
    XmlRpc::XmlRpcValue request, response, payload;
    request[0] = ros::this_node::getName();
    request[1] = name_;
    if (!ros::master::execute("lookupNode", request, response, payload, false)) return 0;
    std::string host;
    uint32_t port = 0;
    if (!ros::network::splitURI(static_cast<std::string>(payload), host, port)) return 0;
    auto pid = std::make_shared<std::atomic<int>>(0);
    const std::string caller = ros::this_node::getName();
    bool timed_out = false;
    bounded(
        kCallTimeoutS,
        [pid, host, port, caller] {
          XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
          XmlRpc::XmlRpcValue args, result;
          args[0] = caller;
          if (!client.execute("getPid", args, result) ||
              result.getType() != XmlRpc::XmlRpcValue::TypeArray || result.size() != 3 ||
              static_cast<int>(result[0]) != 1) {
            return false;
          }
          pid->store(static_cast<int>(result[2]));
          return true;
        },
        &timed_out);
    return pid->load();
  }

  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

enum class Moment { kImage, kImuLate, kCallBusy, kReconfigure };

const char* momentName(Moment m) {
  switch (m) {
    case Moment::kImage:
      return "image";
    case Moment::kImuLate:
      return "imu_late";
    case Moment::kCallBusy:
      return "call_busy";
    default:
      return "reconfigure";
  }
}

struct Cycle {
  bool tag_servo_first;  // unload order
  Moment moment;         // when the first unload comes
  // Both down, then both loaded (reload_tag_servo_first: in which order); or one at a
  // time, each loaded again at once after its unload while the other one runs (a
  // quick restart, as `rosservice call .../unload_nodelet` then `load_nodelet` does).
  bool one_at_a_time;
  bool reload_tag_servo_first;
};

// landing_fsm restarts per reconfigure cycle.
constexpr int kRestartsPerReconfigureCycle = 3;

// Both unload orders at each moment, both load orders. imu_late only with tag_servo
// first, so that its unload falls inside the image thread's ~input_wait; reconfigure
// only with landing_fsm first and restarted at once, while the callback may still run.
const std::vector<Cycle> kCycles = {
    {true, Moment::kImage, false, true},        {false, Moment::kImage, false, false},
    {true, Moment::kImuLate, false, false},     {false, Moment::kCallBusy, false, true},
    {false, Moment::kReconfigure, true, false}, {true, Moment::kCallBusy, false, true},
    {true, Moment::kImuLate, false, true},      {false, Moment::kCallBusy, false, false},
    {true, Moment::kImage, true, false},        {false, Moment::kReconfigure, true, false},
    {true, Moment::kImuLate, false, true},      {false, Moment::kImage, false, false},
};

struct Nodelet {
  std::string name, type;
  double since = kNever;      // simulated s; its earlier instances published at or before it
  long unloaded_at_log = -1;  // the manager's log line count when it was last unloaded
};

class NodeletUnloadTest : public ::testing::Test {
 protected:
  NodeletUnloadTest()
      : manager_(ros::names::resolve("landing_manager")),
        observer_(nh_, manager_.name()),
        stream_(nh_),
        autopilot_(nh_, observer_) {
    tag_servo_ = {ros::names::resolve("tag_servo"), "tag_servo/TagServoNodelet"};
    landing_fsm_ = {ros::names::resolve("landing_fsm"), "landing_fsm/LandingFsmNodelet"};
    ros::param::param(tag_servo_.name + "/input_wait", input_wait_, 0.3);
  }

  void SetUp() override { spinner_.start(); }
  void TearDown() override {
    stream_.stop();
    spinner_.stop();
  }

  // The manager is the process it was at the start, registered and answering, with
  // exactly `expected` loaded.
  ::testing::AssertionResult managerAlive(std::vector<std::string> expected) {
    const int pid = manager_.pid();
    if (pid == 0) {
      return ::testing::AssertionFailure()
             << manager_.name() << " is not registered with the master or does not answer";
    }
    if (pid != pid_) {
      return ::testing::AssertionFailure() << "manager pid " << pid << ", was " << pid_;
    }
    std::vector<std::string> loaded;
    if (!manager_.list(&loaded)) {
      return ::testing::AssertionFailure() << manager_.name() << "/list failed";
    }
    std::sort(expected.begin(), expected.end());
    if (loaded != expected) {
      std::string text;
      for (const auto& n : loaded) text += n + " ";
      return ::testing::AssertionFailure() << "loaded: [ " << text << "]";
    }
    return ::testing::AssertionSuccess();
  }

  bool load(Nodelet& n) {
    double took = 0.0;
    const bool ok = manager_.load(n.name, n.type, &took);
    load_times_.push_back(took);
    EXPECT_TRUE(ok) << "load_nodelet " << n.name << " (" << n.type << ") failed";
    if (ok && &n == &landing_fsm_ && n.unloaded_at_log >= 0) {
      // Never two landing_fsm at once: the new instance's onInit logged its first line
      // after the previous instance's destructor logged its first line, even when the
      // unload returned before that destructor ran (then onInit waits for it).
      const size_t from = static_cast<size_t>(n.unloaded_at_log);
      long loading = -1;
      EXPECT_TRUE(waitWall(kLogTimeoutS, [&] {
        loading = observer_.findLogIndex("landing_fsm: loading", from);
        return loading >= 0;
      })) << "no line of the new landing_fsm's onInit";
      const long unloading = observer_.findLogIndex("landing_fsm: unloading", from);
      EXPECT_TRUE(unloading >= 0 && unloading < loading)
          << "the new landing_fsm started before the previous one was destroyed";
    }
    return ok;
  }
  bool unload(Nodelet& n, double* took_s = nullptr) {
    n.unloaded_at_log = static_cast<long>(observer_.logCount());
    double took = 0.0;
    const bool ok = manager_.unload(n.name, &took);
    unload_times_.push_back(took);
    if (took_s) *took_s = took;
    // Whatever the old instance published is stamped at or before now.
    n.since = stream_.now();
    EXPECT_TRUE(ok) << "unload_nodelet " << n.name << " failed";
    return ok;
  }

  // tag_servo: a pose of the pad (one was received: its frame is set), captured after
  // tag_servo.since.
  bool targetSince(double since) const {
    const landing_msgs::PadMeasurement t = observer_.target();
    return !t.header.frame_id.empty() && t.header.stamp.toSec() > since;
  }
  // landing_fsm: a setpoint and an IDLE status, stamped after landing_fsm.since.
  bool setpointsSince(double since) const {
    const landing_msgs::LandingStatus s = observer_.status();
    return observer_.cmdStamp() > since && s.header.stamp.toSec() > since && s.state == "IDLE";
  }

  // landing_fsm's services answer: abort (refused in IDLE) and an empty
  // set_parameters. A service that a reloaded instance failed to advertise is gone for
  // good once the instance before it has been destroyed, and its call then fails.
  ::testing::AssertionResult landingFsmServicesAnswer(double* kp_xy = nullptr) {
    std_srvs::Trigger abort;
    if (!callService(ros::names::resolve("landing_fsm/abort"), &abort)) {
      return ::testing::AssertionFailure() << "landing_fsm/abort is not served";
    }
    if (abort.response.success) {
      return ::testing::AssertionFailure() << "abort accepted in IDLE: " << abort.response.message;
    }
    dynamic_reconfigure::Reconfigure nothing;
    if (!callService(ros::names::resolve("landing_fsm/set_parameters"), &nothing)) {
      return ::testing::AssertionFailure() << "landing_fsm/set_parameters is not served";
    }
    if (kp_xy) {  // the value in force, as the answer reports it
      *kp_xy = std::numeric_limits<double>::quiet_NaN();
      for (const auto& d : nothing.response.config.doubles) {
        if (d.name == "kp_xy") *kp_xy = d.value;
      }
    }
    return ::testing::AssertionSuccess();
  }

  // Sends a kp_xy change (accepted in IDLE) from a thread of its own and returns once
  // landing_fsm has logged accepting it. It logs that inside the set_parameters
  // callback, before the server writes its 46 values back to the parameter server (one
  // master round trip each), so an unload right after comes while the callback still
  // runs on a manager worker thread.
  ::testing::AssertionResult reconfigureInProgress(double kp_xy) {
    if (!waitWall(kLogTimeoutS, [&] { return observer_.logCount() > 0; })) {
      return ::testing::AssertionFailure() << "no /rosout line from " << manager_.name();
    }
    const size_t from = observer_.logCount();
    auto request = std::make_shared<dynamic_reconfigure::Reconfigure>();
    dynamic_reconfigure::DoubleParameter kp;
    kp.name = "kp_xy";
    kp.value = kp_xy;
    request->request.config.doubles.push_back(kp);
    const std::string service = ros::names::resolve("landing_fsm/set_parameters");
    // Not awaited: it may fail when the nodelet goes (its connection closes).
    std::thread([request, service] { ros::service::call(service, *request); }).detach();
    ros::WallTime at;
    if (!waitWall(kLogTimeoutS, [&] {
          return observer_.findLog("reconfigure accepted in IDLE: kp_xy", from, &at);
        })) {
      return ::testing::AssertionFailure() << "landing_fsm did not log the kp_xy change";
    }
    return ::testing::AssertionSuccess();
  }

  // After a (re)load: both nodelets work, and the target is the rendered pad.
  ::testing::AssertionResult bothWork() {
    const bool ok = waitWall(kWorkTimeoutS, [&] {
      return targetSince(tag_servo_.since) && setpointsSince(landing_fsm_.since);
    });
    if (!ok) {
      const landing_msgs::PadMeasurement t = observer_.target();
      const landing_msgs::LandingStatus s = observer_.status();
      return ::testing::AssertionFailure()
             << "within " << kWorkTimeoutS << " s: pad pose at " << t.header.stamp.toSec()
             << " (wanted after " << tag_servo_.since << "), setpoint at " << observer_.cmdStamp()
             << ", status " << s.state << " at " << s.header.stamp.toSec() << " (wanted after "
             << landing_fsm_.since << ")";
    }
    double x = 0.0, y = 0.0, z = 0.0;
    Stream::truth(&x, &y, &z);
    const landing_msgs::PadMeasurement t = observer_.target();
    if (std::abs(t.position.x - x) > 0.1 || std::abs(t.position.y - y) > 0.1 ||
        std::abs(t.position.z - z) > 0.2) {
      return ::testing::AssertionFailure()
             << "target (" << t.position.x << ", " << t.position.y << ", " << t.position.z
             << "), the pad is at (" << x << ", " << y << ", " << z << ")";
    }
    return ::testing::AssertionSuccess();
  }

  ros::NodeHandle nh_;
  Manager manager_;
  Observer observer_;
  Stream stream_;
  FakeAutopilot autopilot_;
  ros::AsyncSpinner spinner_{2};
  Nodelet tag_servo_, landing_fsm_;
  double input_wait_ = 0.3;
  int pid_ = 0;
  std::vector<double> load_times_, unload_times_;
};

TEST_F(NodeletUnloadTest, ReloadsWhileImagesStream) {
  const ros::WallTime began = ros::WallTime::now();
  ASSERT_TRUE(manager_.waitUp()) << manager_.name() << "'s services did not appear within "
                                 << kManagerUpTimeoutS << " s";
  pid_ = manager_.pid();
  ASSERT_NE(pid_, 0) << "no pid from " << manager_.name();
  ASSERT_TRUE(managerAlive({}));
  stream_.start();
  ASSERT_TRUE(load(tag_servo_));
  ASSERT_TRUE(load(landing_fsm_));

  int imu_late_inside = 0, call_busy_inside = 0, reconfigure_restarts = 0;
  std::vector<double> busy_unloads;  // s, unloads that had to wait for a busy thread
  for (size_t i = 0; i < kCycles.size(); ++i) {
    const Cycle& c = kCycles[i];
    SCOPED_TRACE("cycle " + std::to_string(i) + ": " + momentName(c.moment) + ", unload " +
                 (c.tag_servo_first ? "tag_servo" : "landing_fsm") + " first" +
                 (c.one_at_a_time ? ", one at a time" : ", both down"));
    ASSERT_TRUE(bothWork());
    ASSERT_TRUE(landingFsmServicesAnswer());
    ASSERT_TRUE(managerAlive({tag_servo_.name, landing_fsm_.name}));
    Nodelet& first = c.tag_servo_first ? tag_servo_ : landing_fsm_;
    Nodelet& second = c.tag_servo_first ? landing_fsm_ : tag_servo_;

    if (c.moment == Moment::kReconfigure) {
      // landing_fsm restarted at once, each time while a set_parameters callback runs,
      // then tag_servo.
      for (int k = 0; k < kRestartsPerReconfigureCycle; ++k) {
        SCOPED_TRACE("restart " + std::to_string(k));
        const double kp_xy = 1.0 + 0.01 * ++reconfigure_restarts;
        ASSERT_TRUE(reconfigureInProgress(kp_xy));
        ASSERT_TRUE(unload(landing_fsm_));
        ASSERT_TRUE(load(landing_fsm_));
        ASSERT_TRUE(managerAlive({tag_servo_.name, landing_fsm_.name}));
        ASSERT_TRUE(bothWork());
        double in_force = 0.0;
        ASSERT_TRUE(landingFsmServicesAnswer(&in_force));
        // The previous instance accepted the change and its server wrote it to the
        // parameter server before that instance was gone; the new one read its
        // parameters after that, so it runs with the change (a restart keeps the
        // tuning, as dynamic_reconfigure intends).
        EXPECT_DOUBLE_EQ(in_force, kp_xy) << "the restarted landing_fsm lost the kp_xy change";
      }
      ASSERT_TRUE(unload(tag_servo_));
      ASSERT_TRUE(load(tag_servo_));
      ASSERT_TRUE(managerAlive({tag_servo_.name, landing_fsm_.name}));
      continue;  // the next cycle begins by checking both
    }

    ros::WallTime late_image_at;
    switch (c.moment) {
      case Moment::kImage: {
        const int n = stream_.images();
        ASSERT_TRUE(waitWall(kFrameTimeoutS, [&] { return stream_.images() > n; }))
            << "no camera frame";
        break;
      }
      case Moment::kImuLate:
        stream_.holdImuWithNextImage();
        ASSERT_TRUE(waitWall(kFrameTimeoutS, [&] {
          return stream_.lateImagePublished(&late_image_at);
        })) << "no camera frame";
        break;
      default: {  // kCallBusy
        // The unloading line must be able to reach us: the /rosout connection exists
        // once any line of the manager's arrived (every load logs one).
        ASSERT_TRUE(waitWall(kLogTimeoutS, [&] { return observer_.logCount() > 0; }))
            << "no /rosout line from " << manager_.name();
        ASSERT_TRUE(waitWall(kDiagnosticsTimeoutS, [&] {
          return observer_.autopilotSeenSince(landing_fsm_.since);
        })) << "landing_fsm's diagnostics show no mavros/state";
        autopilot_.holdNextRequest();
        std_srvs::Trigger start;
        ASSERT_TRUE(callService(ros::names::resolve("landing_fsm/start"), &start));
        ASSERT_TRUE(start.response.success) << start.response.message;
        ASSERT_TRUE(waitWall(kRequestTimeoutS, [&] { return autopilot_.holding(); }))
            << "no mavros/set_mode request after start";
        break;
      }
    }

    const size_t logs_before = observer_.logCount();
    double took = 0.0, landing_fsm_took = 0.0;
    ASSERT_TRUE(unload(first, &took));
    if (!c.tag_servo_first) landing_fsm_took = took;
    if (c.moment == Moment::kImuLate) {
      stream_.releaseImu();
      // The destructor logs its first line before it stops the image thread. If that
      // line arrived before the image thread's wait for the IMU could end (the image
      // was published at late_image_at), the unload came while the callback waited.
      ros::WallTime logged;
      if (waitWall(
              kLogTimeoutS,
              [&] { return observer_.findLog("tag_servo: unloading", logs_before, &logged); }) &&
          (logged - late_image_at).toSec() < input_wait_) {
        ++imu_late_inside;
        busy_unloads.push_back(took);
      }
    }
    if (c.one_at_a_time) {
      ASSERT_TRUE(load(first));  // at once
      ASSERT_TRUE(managerAlive({tag_servo_.name, landing_fsm_.name}));
      ASSERT_TRUE(bothWork()) << "after restarting " << first.name;
      ASSERT_TRUE(landingFsmServicesAnswer()) << "after restarting " << first.name;
      ASSERT_TRUE(unload(second));
      ASSERT_TRUE(load(second));
      ASSERT_TRUE(managerAlive({tag_servo_.name, landing_fsm_.name}));
      continue;  // the next cycle begins by checking both
    }
    ASSERT_TRUE(managerAlive({second.name}));
    // The one still loaded keeps working without the other.
    const double since = stream_.now();
    if (c.tag_servo_first) {
      EXPECT_TRUE(waitWall(kKeepsWorkingTimeoutS, [&] { return observer_.cmdStamp() > since; }))
          << "no setpoint from landing_fsm after tag_servo's unload";
    } else {
      EXPECT_TRUE(waitWall(kKeepsWorkingTimeoutS, [&] { return targetSince(since); }))
          << "no pad pose from tag_servo after landing_fsm's unload";
    }
    ASSERT_TRUE(unload(second, &took));
    if (c.tag_servo_first) landing_fsm_took = took;
    if (c.moment == Moment::kCallBusy) {
      // The held set_mode call is answered once the destructor has begun (its line
      // arrived). That is before the unload returns, or, when a callback of the
      // nodelet was running at the unload and the destructor runs after it on a
      // manager worker thread, shortly after.
      EXPECT_TRUE(waitWall(kCallTimeoutS, [&] { return !autopilot_.holding(); }))
          << "the set_mode call is still held";
      if (autopilot_.releasedByUnload()) {
        ++call_busy_inside;
        busy_unloads.push_back(landing_fsm_took);
      }
    }
    ASSERT_TRUE(managerAlive({}));

    Nodelet& load_first = c.reload_tag_servo_first ? tag_servo_ : landing_fsm_;
    Nodelet& load_second = c.reload_tag_servo_first ? landing_fsm_ : tag_servo_;
    ASSERT_TRUE(load(load_first));
    ASSERT_TRUE(load(load_second));
  }
  ASSERT_TRUE(bothWork()) << "after the last reload";
  EXPECT_TRUE(landingFsmServicesAnswer()) << "after the last reload";
  EXPECT_TRUE(managerAlive({tag_servo_.name, landing_fsm_.name}));
  // roscpp refuses to advertise a service name twice in one process and only logs it:
  // a nodelet loaded while its previous instance still held its services would run
  // without them.
  ros::WallTime at;
  EXPECT_FALSE(observer_.findLog("already advertised", 0, &at))
      << "a reloaded nodelet could not advertise a service";

  // Each call_busy unload came with the call pending, by construction, provided the
  // manager's line came (/rosout carries it). imu_late is a race against
  // ~input_wait (1 s), won when the manager serves the unload within that second.
  const auto count = [](Moment m) {
    return static_cast<int>(std::count_if(kCycles.begin(), kCycles.end(),
                                          [m](const Cycle& c) { return c.moment == m; }));
  };
  EXPECT_EQ(call_busy_inside, count(Moment::kCallBusy))
      << "landing_fsm unloads with a set_mode call pending";
  EXPECT_GE(imu_late_inside, 1) << "no unload came while tag_servo's image callback waited";

  const auto summary = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    char text[64];
    std::snprintf(text, sizeof(text), "median %.3f s, max %.3f s", v[v.size() / 2], v.back());
    return std::string(text);
  };
  std::printf(
      "%zu cycles in %.1f s (wall), %.1f s simulated; %d frames, %d acknowledged, %d "
      "with a pad pose\n",
      kCycles.size(), (ros::WallTime::now() - began).toSec(), stream_.now() - kClockStart,
      stream_.images(), observer_.detections(), observer_.detectionsWithPose());
  std::printf("%zu loads: %s; %zu unloads: %s\n", load_times_.size(), summary(load_times_).c_str(),
              unload_times_.size(), summary(unload_times_).c_str());
  std::printf(
      "unloads inside a waiting image callback: %d of %d; with a set_mode call pending: %d of "
      "%d; restarts during a set_parameters callback: %d; landing_fsm loads that waited for "
      "their previous instance: %d\n",
      imu_late_inside, count(Moment::kImuLate), call_busy_inside, count(Moment::kCallBusy),
      reconfigure_restarts, observer_.countLogs("for the previous instance to be destroyed"));
  for (double t : busy_unloads) std::printf("  busy unload took %.3f s\n", t);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_nodelet_unload");
  return RUN_ALL_TESTS();
}
