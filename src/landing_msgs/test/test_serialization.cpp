// Every landing message survives a serialize/deserialize round trip unchanged,
// including the fixed-size arrays whose layout consumers index into.
#include <gtest/gtest.h>
#include <landing_msgs/EstimatorInnovation.h>
#include <landing_msgs/LandingResult.h>
#include <landing_msgs/LandingStatus.h>
#include <landing_msgs/LandingTarget.h>
#include <landing_msgs/PadMeasurement.h>
#include <landing_msgs/TagDetectionArray.h>
#include <landing_msgs/UwbRangeArray.h>
#include <ros/serialization.h>

#include <cmath>
#include <limits>
#include <vector>

namespace {

template <typename M>
M roundTrip(const M& in) {
  namespace ser = ros::serialization;
  const uint32_t size = ser::serializationLength(in);
  std::vector<uint8_t> buffer(size);
  ser::OStream out(buffer.data(), size);
  ser::serialize(out, in);
  M result;
  ser::IStream is(buffer.data(), size);
  ser::deserialize(is, result);
  return result;
}

TEST(Serialization, UwbRangeArrayRoundTrips) {
  landing_msgs::UwbRangeArray msg;
  msg.header.stamp = ros::Time(12, 345);
  msg.header.frame_id = "base_link";
  for (int i = 0; i < 6; ++i) {
    landing_msgs::UwbRange r;
    r.anchor_id = "A" + std::to_string(i);
    r.range = 1.5 + i;
    r.range_std = 0.1;
    r.quality = std::numeric_limits<float>::quiet_NaN();
    msg.ranges.push_back(r);
  }
  const auto out = roundTrip(msg);
  ASSERT_EQ(out.ranges.size(), 6u);
  EXPECT_EQ(out.header.stamp, msg.header.stamp);
  EXPECT_EQ(out.header.frame_id, "base_link");
  EXPECT_EQ(out.ranges[5].anchor_id, "A5");
  EXPECT_DOUBLE_EQ(out.ranges[5].range, 6.5);
  EXPECT_TRUE(std::isnan(out.ranges[0].quality));
}

TEST(Serialization, TagDetectionArrayKeepsCornerOrder) {
  landing_msgs::TagDetectionArray msg;
  landing_msgs::TagDetection d;
  d.id = 3;
  d.family = "tag36h11";
  d.size = 0.38;
  for (size_t i = 0; i < d.corners.size(); ++i) d.corners[i] = 10.0 * i;
  d.pose_valid = true;
  d.pose.position.z = 2.0;
  d.pose.orientation.w = 1.0;
  d.reprojection_error = 0.4;
  d.reprojection_error_alt = 3.2;
  msg.detections.push_back(d);
  const auto out = roundTrip(msg);
  ASSERT_EQ(out.detections.size(), 1u);
  for (size_t i = 0; i < 8; ++i) EXPECT_DOUBLE_EQ(out.detections[0].corners[i], 10.0 * i);
  EXPECT_EQ(out.detections[0].family, "tag36h11");
  EXPECT_DOUBLE_EQ(out.detections[0].pose.position.z, 2.0);
  EXPECT_DOUBLE_EQ(out.detections[0].reprojection_error_alt, 3.2);
}

TEST(Serialization, LandingTargetCovarianceIsRowMajor9x9) {
  landing_msgs::LandingTarget msg;
  ASSERT_EQ(msg.covariance.size(), 81u);
  for (size_t i = 0; i < 81; ++i) msg.covariance[i] = static_cast<double>(i);
  msg.visible = true;
  msg.position_valid = true;
  msg.source = landing_msgs::LandingTarget::SOURCE_TAG;
  msg.age = 0.37;
  msg.position.x = -1.0;
  msg.velocity.y = 0.3;
  msg.height = 1.5;
  const auto out = roundTrip(msg);
  EXPECT_TRUE(out.visible);
  EXPECT_TRUE(out.position_valid);
  EXPECT_EQ(out.source, landing_msgs::LandingTarget::SOURCE_TAG);
  EXPECT_DOUBLE_EQ(out.age, 0.37);
  EXPECT_DOUBLE_EQ(out.position.x, -1.0);
  EXPECT_DOUBLE_EQ(out.velocity.y, 0.3);
  EXPECT_DOUBLE_EQ(out.height, 1.5);
  EXPECT_DOUBLE_EQ(out.covariance[9 * 2 + 3], 21.0);
}

TEST(Serialization, PadMeasurementAndInnovationRoundTrip) {
  landing_msgs::PadMeasurement m;
  for (size_t i = 0; i < 9; ++i) m.covariance[i] = static_cast<double>(i);
  m.has_yaw = true;
  m.yaw = -0.5;
  const auto mo = roundTrip(m);
  EXPECT_TRUE(mo.has_yaw);
  EXPECT_DOUBLE_EQ(mo.yaw, -0.5);
  EXPECT_DOUBLE_EQ(mo.covariance[5], 5.0);

  landing_msgs::EstimatorInnovation e;
  e.result = "gated";
  e.dof = 3;
  e.innovation = {0.1, -0.2, 0.3};
  e.nis = std::numeric_limits<double>::quiet_NaN();
  const auto eo = roundTrip(e);
  EXPECT_EQ(eo.result, "gated");
  ASSERT_EQ(eo.innovation.size(), 3u);
  EXPECT_DOUBLE_EQ(eo.innovation[1], -0.2);
  EXPECT_TRUE(std::isnan(eo.nis));
}

TEST(Serialization, StatusAndResultRoundTripNaN) {
  landing_msgs::LandingStatus status;
  status.state = "DESCENDING";
  status.reason = "error within tolerance";
  status.error_x = std::numeric_limits<double>::quiet_NaN();
  status.retries = 2;
  const auto s = roundTrip(status);
  EXPECT_EQ(s.state, "DESCENDING");
  EXPECT_TRUE(std::isnan(s.error_x));
  EXPECT_EQ(s.retries, 2u);

  landing_msgs::LandingResult result;
  result.success = true;
  result.reason = "landed";
  result.error_x = 0.012;
  result.flight_time = 42.5;
  const auto r = roundTrip(result);
  EXPECT_TRUE(r.success);
  EXPECT_DOUBLE_EQ(r.error_x, 0.012);
  EXPECT_DOUBLE_EQ(r.flight_time, 42.5);
}

}  // namespace
