// rostest of tag_servo_node and, on its pad poses, pad_estimator_node: a generated image
// stream (landing_sim's renderer) with camera_info, IMU, vehicle velocity and the static
// camera mount; checks the detections acknowledgement, bad-input handling, the pad poses
// and the estimate made of them (image -> detection -> estimate).
// Wall time, not simulated time: every image is awaited (its acknowledgement, bounded
// at 5 s), and the only rate asserted is the target timer's, measured on the targets'
// own stamps; the 0.125 s pauses only space the frames like an 8 Hz camera.
#include <geometry_msgs/TwistStamped.h>
#include <gtest/gtest.h>
#include <landing_msgs/LandingTarget.h>
#include <landing_msgs/PadMeasurement.h>
#include <landing_msgs/TagDetectionArray.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <mutex>
#include <random>
#include <thread>

#include "rendered_scene.h"
#include "tag_servo/frames.h"

namespace tag_servo {
namespace {

constexpr double kLatency = 0.15;  // s, capture -> publication
constexpr double kHeight = 3.0;    // m, vehicle above the pad
constexpr double kYaw = 0.4;       // rad, vehicle heading
constexpr double kPadSpeed = 0.3;  // m/s, pad along world x

// Pad minus vehicle in world axes at time t (s since the stream started).
Eigen::Vector3d padRelative(double t) { return {0.2 + kPadSpeed * t, -0.1, -kHeight}; }

class NodeletTest : public ::testing::Test {
 protected:
  void SetUp() override {
    image_pub_ = nh_.advertise<sensor_msgs::Image>("camera/image_raw", 5);
    info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("camera/camera_info", 5, true);
    imu_pub_ = nh_.advertise<sensor_msgs::Imu>("mavros/imu/data", 50);
    vel_pub_ =
        nh_.advertise<geometry_msgs::TwistStamped>("mavros/local_position/velocity_local", 50);
    det_sub_ = nh_.subscribe("tag_servo/detections", 50, &NodeletTest::onDetections, this);
    target_sub_ = nh_.subscribe("pad_estimator/target", 200, &NodeletTest::onTarget, this);
    measurement_sub_ =
        nh_.subscribe("tag_servo/pad_measurement", 50, &NodeletTest::onMeasurement, this);
    geometry_msgs::TransformStamped mount;
    mount.header.stamp = ros::Time::now();
    mount.header.frame_id = "base_link";
    mount.child_frame_id = "camera_optical_frame";
    const Eigen::Isometry3d T = toEigen(scene_.simCamera().baseToOptical());
    const Eigen::Quaterniond q(T.linear());
    mount.transform.rotation.x = q.x();
    mount.transform.rotation.y = q.y();
    mount.transform.rotation.z = q.z();
    mount.transform.rotation.w = q.w();
    static_tf_.sendTransform(mount);
    spinner_.start();
    start_ = ros::Time::now();
    imu_thread_ = std::thread([this] { streamImu(); });
    // Let the node connect to every topic.
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
    while ((image_pub_.getNumSubscribers() == 0 || det_sub_.getNumPublishers() == 0) &&
           ros::WallTime::now() < deadline) {
      ros::WallDuration(0.05).sleep();
    }
    ros::WallDuration(0.5).sleep();  // IMU history and tf buffer fill
  }

  void TearDown() override {
    stop_ = true;
    imu_thread_.join();
    spinner_.stop();
  }

  Eigen::Quaterniond attitude() const {
    return Eigen::Quaterniond(rotationYawPitchRoll(kYaw, 0.03, -0.02));
  }

  void streamImu() {
    ros::WallRate rate(100.0);
    while (!stop_ && ros::ok()) {
      sensor_msgs::Imu imu;
      imu.header.stamp = ros::Time::now();
      imu.header.frame_id = "base_link";
      const Eigen::Quaterniond q = attitude();
      imu.orientation.x = q.x();
      imu.orientation.y = q.y();
      imu.orientation.z = q.z();
      imu.orientation.w = q.w();
      imu_pub_.publish(imu);
      geometry_msgs::TwistStamped v;  // hovering
      v.header = imu.header;
      v.header.frame_id = "map";
      vel_pub_.publish(v);
      rate.sleep();
    }
  }

  void publishInfo() {
    const CameraModel cam = scene_.camera();
    sensor_msgs::CameraInfo info;
    info.header.stamp = ros::Time::now();
    info.header.frame_id = "camera_optical_frame";
    info.width = cam.width;
    info.height = cam.height;
    info.distortion_model = "plumb_bob";
    info.D = {0, 0, 0, 0, 0};
    info.K = {cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1};
    info_pub_.publish(info);
  }

  // Renders the view at capture time `capture` and publishes it with that stamp.
  sensor_msgs::Image frame(const ros::Time& capture, const std::string& encoding = "mono8") {
    const double t = (capture - start_).toSec();
    // Vehicle in the pad frame (pad axes = world axes): minus the relative position.
    const Eigen::Vector3d rel = padRelative(t);
    const Eigen::Matrix3d R = attitude().toRotationMatrix();
    const Eigen::Vector3d ypr = R.eulerAngles(2, 1, 0);
    const vpHomogeneousMatrix pMb =
        RenderedScene::bodyInPad(-rel.x(), -rel.y(), -rel.z(), ypr[2], ypr[1], ypr[0]);
    vpImage<unsigned char> image;
    scene_.render(scene_.cameraInPad(pMb), 2.0, rng_, image);
    sensor_msgs::Image msg;
    msg.header.stamp = capture;
    msg.header.frame_id = "camera_optical_frame";
    msg.width = image.getWidth();
    msg.height = image.getHeight();
    msg.encoding = encoding;
    const int channels = encoding == "mono8" ? 1 : (encoding == "yuv422" ? 2 : 3);
    msg.step = msg.width * channels;
    msg.data.resize(msg.step * msg.height);
    for (unsigned i = 0; i < image.getSize(); ++i) {
      for (int c = 0; c < channels; ++c) msg.data[i * channels + c] = image.bitmap[i];
    }
    return msg;
  }

  // Publishes one frame and waits for its acknowledgement.
  landing_msgs::TagDetectionArray send(const std::string& encoding = "mono8") {
    const ros::Time capture = ros::Time::now() - ros::Duration(kLatency);
    image_pub_.publish(frame(capture, encoding));
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(5.0);
    while (ros::WallTime::now() < deadline) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        for (const auto& d : detections_) {
          if (d.header.stamp == capture) return d;
        }
      }
      ros::WallDuration(0.005).sleep();
    }
    ADD_FAILURE() << "no tag_servo/detections for the image stamped " << capture;
    return {};
  }

  void onDetections(const landing_msgs::TagDetectionArray& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    detections_.push_back(msg);
  }
  void onTarget(const landing_msgs::LandingTarget& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (msg.position_valid) targets_.push_back(msg);
  }
  void onMeasurement(const landing_msgs::PadMeasurement& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    measurements_.push_back(msg);
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{2};
  ros::Publisher image_pub_, info_pub_, imu_pub_, vel_pub_;
  ros::Subscriber det_sub_, target_sub_, measurement_sub_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  RenderedScene scene_{landing_sim::paperBoard()};
  std::mt19937 rng_{7};
  ros::Time start_;
  std::thread imu_thread_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<landing_msgs::TagDetectionArray> detections_;
  std::vector<landing_msgs::LandingTarget> targets_;
  std::vector<landing_msgs::PadMeasurement> measurements_;
};

TEST_F(NodeletTest, AcknowledgesEveryImageAndTracksThePad) {
  // No camera_info yet: acknowledged, empty, and no target.
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(send().detections.empty());
    ros::WallDuration(0.125).sleep();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    EXPECT_TRUE(targets_.empty());
  }
  publishInfo();
  ros::WallDuration(0.2).sleep();
  int with_pose = 0;
  for (int k = 0; k < 20; ++k) {  // 2.5 s at 8 Hz
    const landing_msgs::TagDetectionArray d = send();
    if (d.detections.size() == 1 && d.detections[0].id == 0 && d.detections[0].pose_valid) {
      ++with_pose;
      EXPECT_EQ(d.header.frame_id, "camera_optical_frame");
      // Tag 3 m in front of the lens (the vehicle tilts by only a few degrees).
      EXPECT_NEAR(d.detections[0].pose.position.z, kHeight, 0.15);
    }
    ros::WallDuration(0.125).sleep();
  }
  EXPECT_GE(with_pose, 19);

  // The pad poses: one per posed image, at its capture stamp, in the level frame (ENU
  // axes: the vehicle's heading does not enter).
  std::vector<landing_msgs::LandingTarget> targets;
  std::vector<landing_msgs::PadMeasurement> measurements;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    targets = targets_;
    measurements = measurements_;
  }
  ASSERT_GE(measurements.size(), 19u);
  for (const auto& m : measurements) {
    EXPECT_EQ(m.header.frame_id, "map");
    const Eigen::Vector3d truth = padRelative((m.header.stamp - start_).toSec());
    EXPECT_NEAR(m.position.x, truth.x(), 0.08);
    EXPECT_NEAR(m.position.y, truth.y(), 0.08);
    EXPECT_NEAR(m.position.z, truth.z(), 0.15);
    EXPECT_GT(m.covariance[0], 0.0);
    EXPECT_EQ(m.tags, 1u);
  }

  // The estimate: >= 30 Hz, visible, predicted to its stamp, in the level frame.
  ASSERT_GT(targets.size(), 10u);
  const landing_msgs::LandingTarget& last = targets.back();
  double span = (last.header.stamp - targets.front().header.stamp).toSec();
  EXPECT_GE((targets.size() - 1) / span, 30.0);
  EXPECT_TRUE(last.visible);
  EXPECT_EQ(last.header.frame_id, "map");
  EXPECT_EQ(last.source, landing_msgs::LandingTarget::SOURCE_TAG);
  EXPECT_GT(last.age, kLatency - 0.02);
  EXPECT_LT(last.age, kLatency + 0.3);
  const Eigen::Vector3d truth = padRelative((last.header.stamp - start_).toSec());
  EXPECT_NEAR(last.position.x, truth.x(), 0.08);
  EXPECT_NEAR(last.position.y, truth.y(), 0.08);
  EXPECT_NEAR(last.position.z, truth.z(), 0.15);
  EXPECT_TRUE(last.height_valid);
  EXPECT_NEAR(last.height, kHeight, 0.15);
  const Eigen::Vector2d v_truth(kPadSpeed, 0.0);
  EXPECT_NEAR(last.velocity.x, v_truth.x(), 0.15);
  EXPECT_NEAR(last.velocity.y, v_truth.y(), 0.15);
  // Hovering: the pad's own velocity is the relative one.
  EXPECT_NEAR(last.pad_velocity.x, v_truth.x(), 0.15);
  EXPECT_NEAR(last.pad_velocity.y, v_truth.y(), 0.15);
  // tag_servo_nodelet.test: the package default, the paper's constant-velocity filter (no
  // acceleration, no heading). tag_servo_heading.test: with the heading states, the pad's
  // heading is measured from the tag: the pad frame has world axes (yaw 0), and so has the
  // level frame (the vehicle's heading, kYaw, does not enter); the pad does not turn.
  if (!ros::NodeHandle("~").param("expect_heading", false)) {
    EXPECT_FALSE(last.acceleration_valid);
    EXPECT_FALSE(last.heading_valid);
    EXPECT_EQ(last.acceleration.x, 0.0);
    EXPECT_EQ(last.acceleration.y, 0.0);
  } else {
    EXPECT_TRUE(last.acceleration_valid);
    EXPECT_TRUE(last.heading_valid);
    EXPECT_NEAR(std::remainder(last.pad_yaw, 2.0 * M_PI), 0.0, 0.03);
    EXPECT_NEAR(last.pad_yaw_rate, 0.0, 0.05);
  }
  EXPECT_GT(last.covariance[0], 0.0);

  // Other encodings are converted; unsupported ones are refused, still acknowledged.
  EXPECT_EQ(send("rgb8").detections.size(), 1u);
  EXPECT_TRUE(send("yuv422").detections.empty());
  // Zero intrinsics: no pose, acknowledged.
  sensor_msgs::CameraInfo bad;
  bad.width = 640;
  bad.height = 480;
  info_pub_.publish(bad);
  ros::WallDuration(0.2).sleep();
  EXPECT_TRUE(send().detections.empty());
}

// One IMU and one velocity message stamped 100 s ahead (a driver's clock jump) must not
// silence the real ones: they are refused by name, and the detections keep their pose.
TEST_F(NodeletTest, FutureStampedImuAndVelocityDoNotSilenceTheRealOnes) {
  publishInfo();
  ros::WallDuration(0.2).sleep();
  sensor_msgs::Imu imu;
  imu.header.stamp = ros::Time::now() + ros::Duration(100.0);
  imu.header.frame_id = "base_link";
  const Eigen::Quaterniond wrong(rotationYawPitchRoll(kYaw + 1.5, 0.0, 0.0));
  imu.orientation.x = wrong.x();
  imu.orientation.y = wrong.y();
  imu.orientation.z = wrong.z();
  imu.orientation.w = wrong.w();
  imu_pub_.publish(imu);
  geometry_msgs::TwistStamped v;
  v.header.stamp = imu.header.stamp;
  v.header.frame_id = "map";
  v.twist.linear.x = 5.0;
  vel_pub_.publish(v);
  ros::WallDuration(0.2).sleep();
  int with_pose = 0;
  for (int k = 0; k < 12; ++k) {
    const landing_msgs::TagDetectionArray d = send();
    if (d.detections.size() == 1 && d.detections[0].pose_valid) {
      ++with_pose;
      EXPECT_NEAR(d.detections[0].pose.position.z, kHeight, 0.15);
    }
    ros::WallDuration(0.125).sleep();
  }
  EXPECT_GE(with_pose, 11);
  // The pad poses stay rotated by the real heading (the fake one is 1.5 rad off: 0.5 m of
  // error here), and the estimate follows the real, hovering vehicle velocity.
  landing_msgs::LandingTarget last;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ASSERT_FALSE(targets_.empty());
    last = targets_.back();
  }
  const Eigen::Vector3d truth = padRelative((last.header.stamp - start_).toSec());
  EXPECT_NEAR(last.position.x, truth.x(), 0.08);
  EXPECT_NEAR(last.position.y, truth.y(), 0.08);
  const Eigen::Vector2d v_truth(kPadSpeed, 0.0);
  EXPECT_NEAR(last.velocity.x, v_truth.x(), 0.15);
  EXPECT_NEAR(last.velocity.y, v_truth.y(), 0.15);
}

}  // namespace
}  // namespace tag_servo

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tag_servo_nodelet");
  return RUN_ALL_TESTS();
}
