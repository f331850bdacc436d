// Thin ROS layer over tag_servo_core: images in; tag detections, the pad tf and the
// pad's pose in the level frame (tag_servo/pad_measurement, for pad_estimator) out.
// Nothing here filters or predicts: that is pad_estimator's job.
#include <cv_bridge/cv_bridge.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/TransformStamped.h>
#include <image_transport/image_transport.h>
#include <landing_msgs/BoardVisibility.h>
#include <landing_msgs/PadMeasurement.h>
#include <landing_msgs/TagDetectionArray.h>
#include <nodelet/nodelet.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Imu.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <pluginlib/class_list_macros.hpp>

#include "landing_common/ros/camera_info.h"
#include "landing_common/stamp_guard.h"
#include "tag_servo/attitude_history.h"
#include "tag_servo/board_visibility.h"
#include "tag_servo/frames.h"
#include "tag_servo/image_convert.h"
#include "tag_servo/level_measurement.h"
#include "tag_servo/pad_detector.h"
#include "tag_servo/ros/tag_servo_params.h"

namespace tag_servo {
namespace {

using landing_common::StampOrder;
using landing_common::StampVerdict;

constexpr double kThrottle = 2.0;  // s between repeats of one warning

// A tf transform as Eigen. tf2 admits quaternions up to 1e-2 off unit length; Eigen's
// matrix of such a quaternion is no rotation, so it is normalised first.
Eigen::Isometry3d toEigen(const geometry_msgs::Transform& t) {
  Eigen::Quaterniond q;
  tf2::fromMsg(t.rotation, q);
  Eigen::Vector3d p;
  tf2::fromMsg(t.translation, p);
  return Eigen::Translation3d(p) * q.normalized();
}

}  // namespace

class TagServoNodelet : public nodelet::Nodelet {
 public:
  ~TagServoNodelet() override {
    // Logged first, so that a crash during an unload is attributable in the logs (the
    // unload rostest also waits for this line).
    NODELET_INFO("tag_servo: unloading");
    if (spinner_) spinner_->stop();
  }

 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      readParameters(pnh);
    } catch (const std::exception& e) {
      NODELET_FATAL("tag_servo: %s", e.what());
      throw;
    }
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(10.0));
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);

    detections_pub_ = nh.advertise<landing_msgs::TagDetectionArray>("tag_servo/detections", 10);
    measurement_pub_ = nh.advertise<landing_msgs::PadMeasurement>("tag_servo/pad_measurement", 10);
    // Latched: landing_fsm needs the board's heights before the first detection.
    visibility_pub_ =
        nh.advertise<landing_msgs::BoardVisibility>("tag_servo/board_visibility", 1, true);
    image_transport::ImageTransport it(nh);
    debug_pub_ = it.advertise("tag_servo/debug_image", 1);

    imu_sub_ = nh.subscribe("mavros/imu/data", 50, &TagServoNodelet::onImu, this);
    info_sub_ = nh.subscribe("camera/camera_info", 5, &TagServoNodelet::onCameraInfo, this);

    // Detection runs on its own queue and thread so that it never delays the IMU
    // callbacks it waits for.
    ros::NodeHandle image_nh(nh);
    image_nh.setCallbackQueue(&image_queue_);
    image_transport::ImageTransport image_it(image_nh);
    image_sub_ =
        image_it.subscribe("camera/image_raw", 5, &TagServoNodelet::onImage, this,
                           image_transport::TransportHints("raw", ros::TransportHints(), pnh));
    spinner_ = std::make_unique<ros::AsyncSpinner>(1, &image_queue_);
    spinner_->start();

    diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh);
    diagnostics_->setHardwareID("tag_servo");
    diagnostics_->add("tag detection", this, &TagServoNodelet::diagnose);
    timer_ = nh.createTimer(ros::Duration(1.0),
                            [this](const ros::TimerEvent&) { diagnostics_->update(); });
    NODELET_INFO("tag_servo: %zu board tag(s) of %s", board_.tags.size(), board_.family.c_str());
  }

  void readParameters(const ros::NodeHandle& pnh) {
    const TagServoParams p = loadTagServoParams(pnh);  // throws naming the bad key
    board_ = p.board;
    surface_radius_ = board_.surfaceRadius();
    pad_detector_ = std::make_unique<PadDetector>(board_, p.pad_detector);
    base_frame_ = p.base_frame;
    stabilized_frame_ = p.stabilized_frame;
    camera_frame_ = p.camera_frame;
    level_axes_frame_ = p.level_axes_frame;
    pad_frame_ = p.pad_frame;
    publish_stabilized_tf_ = p.publish_stabilized_tf;
    input_wait_s_ = p.input_wait_s;
    max_future_stamp_s_ = p.max_future_stamp_s;
    input_max_gap_s_ = p.input_max_gap_s;
    // The attitude is looked up at the capture stamp of an image up to ~input_wait late;
    // a second of history covers any latency a camera has.
    attitude_ = AttitudeHistory(kAttitudeHistoryS, input_max_gap_s_);
  }

  // --- inputs on the default queue ---------------------------------------------------

  void onImu(const sensor_msgs::ImuConstPtr& msg) {
    const auto& o = msg->orientation;
    const Eigen::Quaterniond q(o.w, o.x, o.y, o.z);
    if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 0.1) {
      NODELET_WARN_THROTTLE(kThrottle, "tag_servo: IMU orientation is not a unit quaternion");
      return;
    }
    {
      std::unique_lock<std::mutex> lock(mutex_);
      const StampVerdict v =
          admit(msg->header.stamp, attitude_.newest(), [this] { attitude_.clear(); });
      if (v != StampVerdict::kAccept) {
        ++refused_imu_;
        lock.unlock();
        return refused("IMU", msg->header.stamp, v);
      }
      attitude_.add(msg->header.stamp.toSec(), q);
      attitude_stalled_ = false;
    }
    inputs_cv_.notify_all();
    if (publish_stabilized_tf_) {
      geometry_msgs::TransformStamped tf;
      tf.header.stamp = msg->header.stamp;
      tf.header.frame_id = base_frame_;
      tf.child_frame_id = stabilized_frame_;
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = stabilizedInBody(q).toRotationMatrix();
      tf.transform = tf2::eigenToTransform(T).transform;
      tf_broadcaster_.sendTransform(tf);
    }
  }

  // Stamp admission of one time-ordered input (called with mutex_ held): refuses stamps
  // too far in the future and resets the input's history when the clock went back, so
  // that one bad stamp can neither silence the input nor leave it waiting for real time
  // to catch up.
  template <typename Reset>
  StampVerdict admit(const ros::Time& stamp, double newest, Reset reset) {
    const ros::Time now = ros::Time::now();
    if (now.isZero()) return StampVerdict::kAccept;  // simulated clock not started
    return admitStamp(stamp.toSec(), now.toSec(), newest, max_future_stamp_s_,
                      StampOrder::kAnyOrder, [&] {
                        reset();
                        clock_resets_++;
                      });
  }

  void refused(const char* input, const ros::Time& stamp, StampVerdict v) {
    const double ahead = (stamp - ros::Time::now()).toSec();
    problem(std::string(input) + " message " + name(v) + " ignored",
            "stamp " + std::to_string(stamp.toSec()) + " is " + std::to_string(ahead) +
                " s ahead of now (~max_future_stamp " + std::to_string(max_future_stamp_s_) +
                " s)");
  }

  void onCameraInfo(const sensor_msgs::CameraInfoConstPtr& msg) {
    CameraModel cam;
    const std::string problem = landing_common::fromCameraInfo(*msg, &cam);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      camera_problem_ = problem;
      camera_valid_ = problem.empty();
      if (!camera_valid_) {
        NODELET_WARN_THROTTLE(kThrottle, "tag_servo: camera_info unusable: %s", problem.c_str());
        return;
      }
      camera_ = cam;
    }
    publishVisibility(cam, msg->header);
  }

  // The board's heights for this camera, published (latched) and logged when they change.
  void publishVisibility(const CameraModel& cam, const std_msgs::Header& header) {
    const double min_tag_px = pad_detector_->config().missing_tag.min_tag_px;
    const BoardVisibility v = boardVisibility(board_, cam, min_tag_px);
    if (visibility_published_ && std::abs(v.fit_height - visibility_.fit_height) < 1e-6 &&
        std::abs(v.detect_height - visibility_.detect_height) < 1e-6) {
      return;
    }
    visibility_ = v;
    visibility_published_ = true;
    landing_msgs::BoardVisibility out;
    out.header = header;
    out.fit_height = v.fit_height;
    out.detect_height = v.detect_height;
    out.footprint_half_per_m = v.footprint_half_per_m;
    out.min_tag_px = min_tag_px;
    visibility_pub_.publish(out);
    NODELET_INFO(
        "tag_servo: with this %dx%d camera (fx %.1f px) the board fits the image above %.2f m and "
        "is decodable (>= %.0f px) below %.2f m above the pad",
        cam.width, cam.height, cam.fx, v.fit_height, min_tag_px, v.detect_height);
  }

  // --- images on their own queue ---------------------------------------------------

  void onImage(const sensor_msgs::ImageConstPtr& msg) {
    landing_msgs::TagDetectionArray out;
    out.header = msg->header;
    if (out.header.frame_id.empty()) out.header.frame_id = camera_frame_;
    try {
      process(*msg, &out);
    } catch (const std::exception& e) {  // e.g. a vpException on degenerate geometry
      out.detections.clear();
      problem("image processing failed", e.what());
    }
    // Every processed image is acknowledged, with or without tags (lockstep protocol).
    detections_pub_.publish(out);
  }

  // Throttled per kind of problem (`what`, a fixed text), so that one recurring problem
  // does not hide another; `detail` (stamps, residuals, exception texts) varies per image
  // and is only printed.
  void problem(const std::string& what, const std::string& detail = "") {
    const ros::WallTime now = ros::WallTime::now();
    const std::string text = detail.empty() ? what : what + ": " + detail;
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = warned_.find(what);
    if (it == warned_.end() || (now - it->second).toSec() >= kThrottle) {
      NODELET_WARN("tag_servo: %s", text.c_str());
      warned_[what] = now;
    }
    last_problem_ = text;
    last_problem_wall_ = now;
  }

  void process(const sensor_msgs::Image& msg, landing_msgs::TagDetectionArray* out) {
    ++images_;
    RawImage raw{
        msg.data.data(), msg.data.size(), static_cast<int>(msg.width), static_cast<int>(msg.height),
        msg.step,        msg.encoding,    msg.is_bigendian != 0};
    const std::string bad_image = toMono8(raw, mono_);
    if (!bad_image.empty()) return problem(bad_image);

    CameraModel cam;
    std::string no_camera;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (camera_valid_) {
        cam = camera_;
      } else {
        no_camera = camera_problem_.empty() ? "no camera_info received yet"
                                            : "camera_info unusable: " + camera_problem_;
      }
    }
    if (!no_camera.empty()) return problem(no_camera);
    if (cam.width != static_cast<int>(msg.width) || cam.height != static_cast<int>(msg.height)) {
      return problem("camera_info size " + std::to_string(cam.width) + "x" +
                     std::to_string(cam.height) + " differs from the image's");
    }
    const ros::Time stamp = msg.header.stamp;
    Eigen::Isometry3d T_bl_cam;
    try {
      // The camera mount (static tf) at the capture stamp.
      T_bl_cam =
          toEigen(tf_buffer_->lookupTransform(base_frame_, out->header.frame_id, stamp).transform);
    } catch (const tf2::TransformException& e) {
      return problem(
          "no transform " + base_frame_ + " -> " + out->header.frame_id + " at the image stamp",
          e.what());
    }
    Eigen::Quaterniond q_world_body;
    bool have_attitude = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      waitForAttitudeAt(stamp.toSec(), &lock);
      have_attitude = attitude_.attitudeAt(stamp.toSec(), &q_world_body);
    }
    if (!have_attitude) {
      return problem("no IMU attitude at the image stamp",
                     "no IMU samples around it within ~input_max_gap, or none after it within "
                     "~input_wait");
    }
    // Eq. 9-10: camera in the level frame = the IMU attitude at the capture (roll and
    // pitch as in the published base_link -> base_stabilized, then the heading) times the
    // mount.
    const Eigen::Isometry3d T_level_cam = Eigen::Isometry3d(q_world_body) * T_bl_cam;
    const Eigen::Vector3d up = upInCamera(T_level_cam);
    const PadDetectorResult r = pad_detector_->process(stamp.toSec(), mono_, cam, &up);
    if (r.roi_hit) ++roi_hits_;
    if (r.contradicted) ++contradicted_;

    std::string unconfigured;  // ids of this image's tags that are not on the board
    for (const auto& obs : r.observations) {
      if (board_.find(obs.id) == nullptr) {
        unconfigured += (unconfigured.empty() ? "" : ", ") + std::to_string(obs.id);
        continue;
      }
      landing_msgs::TagDetection d;
      d.id = obs.id;
      d.family = board_.family;
      d.size = obs.size;
      for (int k = 0; k < 4; ++k) {
        d.corners[2 * k] = obs.corners[k].x();
        d.corners[2 * k + 1] = obs.corners[k].y();
      }
      for (const auto& tp : r.pad.tags) {
        if (r.pad_found && tp.id == obs.id) {
          d.pose_valid = true;
          d.pose = tf2::toMsg(tag_servo::toEigen(tp.cMt));
          d.reprojection_error = tp.residual_px;
          d.reprojection_error_alt = tp.residual_alt_px;
        }
      }
      out->detections.push_back(d);
    }
    // One throttled line for all of them: a family with few bits (tag16h5) decodes noise
    // as a different id in many frames, and one line per id flooded the log.
    if (!unconfigured.empty())
      problem("tags seen but not configured; ignored", "ids " + unconfigured);
    if (!r.pad_found) {
      if (r.contradicted) {
        problem("board pose refused", r.why);
      } else if (!out->detections.empty()) {
        problem("board tags seen but no pose", r.why);
      }
      publishDebug(msg, r);
      return;
    }
    ++pads_;
    const Eigen::Isometry3d T_cam_pad = tag_servo::toEigen(r.pad.cMp);
    const LevelPadPose m = levelMeasurement(stamp.toSec(), T_level_cam, r.pad);
    landing_msgs::PadMeasurement pm;
    pm.header.stamp = stamp;
    pm.header.frame_id = level_axes_frame_;
    pm.position.x = m.position.x();
    pm.position.y = m.position.y();
    pm.position.z = m.position.z();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) pm.covariance[3 * i + j] = m.covariance(i, j);
    }
    pm.has_yaw = m.has_yaw;
    pm.yaw = m.yaw;
    pm.yaw_variance = m.yaw_variance;
    pm.tags = static_cast<uint32_t>(r.pad.tags.size());
    pm.surface_radius = surface_radius_;
    measurement_pub_.publish(pm);
    geometry_msgs::TransformStamped tf;
    tf.header.stamp = stamp;
    tf.header.frame_id = out->header.frame_id;
    tf.child_frame_id = pad_frame_;
    tf.transform = tf2::eigenToTransform(T_cam_pad).transform;
    tf_broadcaster_.sendTransform(tf);
    publishDebug(msg, r);
  }

  void publishDebug(const sensor_msgs::Image& msg, const PadDetectorResult& r) {
    if (debug_pub_.getNumSubscribers() == 0) return;  // drawing costs: only when watched
    cv::Mat gray(mono_.getHeight(), mono_.getWidth(), CV_8UC1, mono_.bitmap);
    cv::Mat bgr;
    cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
    if (!r.roi.fullFrame()) {
      cv::rectangle(bgr, cv::Rect(r.roi.x, r.roi.y, r.roi.width, r.roi.height),
                    cv::Scalar(255, 128, 0), 1);
    }
    for (const auto& obs : r.observations) {
      const bool used = board_.find(obs.id) != nullptr;
      const cv::Scalar colour = used ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 0, 255);
      for (int k = 0; k < 4; ++k) {
        const auto& a = obs.corners_raw[k];
        const auto& b = obs.corners_raw[(k + 1) % 4];
        cv::line(bgr, cv::Point2d(a.x(), a.y()), cv::Point2d(b.x(), b.y()), colour, 2);
      }
      cv::putText(bgr, std::to_string(obs.id),
                  cv::Point2d(obs.corners_raw[0].x(), obs.corners_raw[0].y()),
                  cv::FONT_HERSHEY_SIMPLEX, 0.5, colour, 1);
    }
    debug_pub_.publish(cv_bridge::CvImage(msg.header, "bgr8", bgr).toImageMsg());
  }

  // The IMU sample at or after a capture has normally arrived long before the image (the
  // camera's latency is many IMU periods), but it travels on a connection of its own and,
  // in lockstep simulation or on a loaded computer, the image can overtake it. Processing
  // it before would rotate it with whatever attitude happened to be the newest, so it
  // waits, bounded by ~input_wait of wall time: the wait is for message delivery, which
  // only wall time measures (a simulator may hold the simulated clock until this image is
  // answered). An IMU that did not arrive in time is not waited for again until its next
  // sample arrives, so a dead stream costs one wait, not one per image.
  void waitForAttitudeAt(double t, std::unique_lock<std::mutex>* lock) {
    Eigen::Quaterniond unused;
    const auto covered = [&] { return attitude_stalled_ || attitude_.attitudeAt(t, &unused); };
    if (covered() || input_wait_s_ <= 0.0) return;
    if (inputs_cv_.wait_for(*lock, std::chrono::duration<double>(input_wait_s_), covered)) return;
    ++input_wait_timeouts_;
    attitude_stalled_ = true;
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool recent = !last_problem_.empty() &&
                        (ros::WallTime::now() - last_problem_wall_).toSec() < 2.0 * kThrottle;
    if (!camera_valid_) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                   camera_problem_.empty() ? "no camera_info" : camera_problem_);
    } else if (recent) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, last_problem_);
    } else {
      stat.summary(diagnostic_msgs::DiagnosticStatus::OK,
                   pads_.load() > 0 ? "pad poses published" : "searching");
    }
    stat.add("images processed", images_.load());
    stat.add("pad poses", pads_.load());
    stat.add("ROI hits", roi_hits_.load());
    stat.add("board poses contradicted", contradicted_.load());
    stat.add("IMU messages refused (stamp)", refused_imu_);
    stat.add("clock went back (histories reset)", clock_resets_);
    stat.add("images that waited ~input_wait in vain", input_wait_timeouts_);
    stat.add("last problem", last_problem_);
  }

  static constexpr double kAttitudeHistoryS = 2.5;

  // Parameters and core objects.
  PadBoard board_;
  double surface_radius_ = 0.0;  // board_.surfaceRadius(), once per configuration
  ros::Publisher visibility_pub_;
  BoardVisibility visibility_;  // last published (camera_info callback only)
  bool visibility_published_ = false;
  std::unique_ptr<PadDetector> pad_detector_;  // used by the image thread only
  AttitudeHistory attitude_{kAttitudeHistoryS};
  std::string base_frame_, stabilized_frame_, camera_frame_, pad_frame_, level_axes_frame_;
  bool publish_stabilized_tf_ = true;
  double input_wait_s_ = 0.3;
  double max_future_stamp_s_ = 0.5;
  double input_max_gap_s_ = 0.1;

  // Shared between the image thread and the default queue.
  std::mutex mutex_;
  CameraModel camera_;
  bool camera_valid_ = false;
  std::string camera_problem_;
  std::string last_problem_;
  ros::WallTime last_problem_wall_;
  std::map<std::string, ros::WallTime> warned_;
  std::condition_variable inputs_cv_;  // an IMU sample was added
  bool attitude_stalled_ = false;      // see waitForAttitudeAt
  int refused_imu_ = 0, clock_resets_ = 0, input_wait_timeouts_ = 0;
  std::atomic<int> images_{0}, pads_{0}, roi_hits_{0}, contradicted_{0};
  vpImage<unsigned char> mono_;  // image thread only

  // Declared before the subscriptions that use it: they are destroyed first and
  // unregister from it (the other order aborts the manager at unload).
  ros::CallbackQueue image_queue_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Publisher detections_pub_, measurement_pub_;
  image_transport::Publisher debug_pub_;
  ros::Subscriber imu_sub_, info_sub_;
  image_transport::Subscriber image_sub_;
  ros::Timer timer_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;  // serves image_queue_
};

}  // namespace tag_servo

PLUGINLIB_EXPORT_CLASS(tag_servo::TagServoNodelet, nodelet::Nodelet)
