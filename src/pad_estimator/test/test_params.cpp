// loadEstimatorParams() on every parameter set params_check.test puts on the server: the
// shipped files must validate, each negative control must be refused naming its key.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <stdexcept>
#include <string>

#include "landing_common/ros/param.h"
#include "pad_estimator/ros/pad_estimator_params.h"

namespace pad_estimator {
namespace {

// The error of loading /ns, "" when it loads.
std::string error(const std::string& ns, EstimatorConfig* config = nullptr,
                  EstimatorNodeParams* node = nullptr) {
  // The parameters must be there at all (else this passes on defaults).
  EXPECT_TRUE(ros::param::has("/" + ns + "/accel_noise")) << ns << " not loaded";
  try {
    EstimatorNodeParams n;
    const EstimatorConfig c = loadEstimatorParams(ros::NodeHandle("/" + ns), &n);
    if (config) *config = c;
    if (node) *node = n;
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(ShippedParameterFiles, AllValidate) {
  EstimatorConfig c;
  EstimatorNodeParams n;
  EXPECT_EQ(error("defaults", &c, &n), "");
  EXPECT_DOUBLE_EQ(n.target_rate_hz, 50.0);
  EXPECT_EQ(n.level_axes_frame, "map");
  EXPECT_EQ(error("sitl", &c), "");
  EXPECT_DOUBLE_EQ(c.filter.pad_accel_std, 0.2);  // the override took
  EXPECT_DOUBLE_EQ(c.filter.pad_yaw_rate_std, 0.3);
  EXPECT_EQ(c.filter.sway_models, 9);
  EXPECT_EQ(c.invalidReason(), "");  // the ROS checks and the core's agree
  EXPECT_EQ(error("vehicle", &c), "");
}

// The one table of this package's parameters is the loader; config/pad_estimator.yaml documents
// it: every key the loader reads is there with the code's default.
TEST(ShippedParameterFiles, TheConfigDocumentsEveryKeyWithItsDefault) {
  landing_common::param::Recording table;
  EstimatorNodeParams n;
  loadEstimatorParams(ros::NodeHandle("/nothing_set"), &n);  // every default
  EXPECT_GE(table.entries().size(), 20u);
  EXPECT_EQ(landing_common::param::documentationProblemsInFile(table.entries(),
                                                               PAD_ESTIMATOR_CONFIG_YAML),
            "");
}

TEST(BadParameters, AreRefusedNamingTheKey) {
  const std::string noise = error("nan_noise");
  EXPECT_TRUE(startsWith(noise, "~accel_noise = nan must be > 0")) << noise;
  const std::string velocity = error("negative_velocity_noise");
  EXPECT_TRUE(startsWith(velocity, "~vehicle_velocity_std = -0.02 must be in [0, 10] (m/s)"))
      << velocity;
  const std::string yaw_rate = error("wild_yaw_rate");
  EXPECT_TRUE(startsWith(yaw_rate, "~pad_yaw_rate_std = 20 must be in [0, 10] (rad/s)"))
      << yaw_rate;
  const std::string imm = error("imm_without_acceleration");
  EXPECT_TRUE(
      startsWith(imm, "~maneuver_switch = 5 must be 0, or in (0, 1e6] with ~pad_accel_std > 0"))
      << imm;
  const std::string loud = error("imm_loud_steady_model");
  EXPECT_TRUE(startsWith(loud, "~steady_accel_noise = 0.5 must be > 0, and <= ~accel_noise"))
      << loud;
  const std::string sway = error("sway_without_imm");
  EXPECT_TRUE(
      startsWith(sway, "~sway_models = 3 must be 0, or in [1, 16] with ~maneuver_switch > 0"))
      << sway;
  const std::string periods = error("sway_periods_reversed");
  EXPECT_TRUE(startsWith(periods, "~sway_period_max = 5 must be in [~sway_period_min, 1000] (s)"))
      << periods;
  const std::string rate = error("slow_target");
  EXPECT_TRUE(startsWith(rate, "~target_rate = 10 must be in [30, 1000] (Hz)")) << rate;
  const std::string future = error("future_beyond_history");
  EXPECT_TRUE(startsWith(future, "~max_future_stamp = 2 must be in (0, ~history)")) << future;
  const std::string confirm = error("confirm_beyond_history");
  EXPECT_TRUE(startsWith(confirm, "~confirm_window = 3 must be in [0, ~history] (s)")) << confirm;
  const std::string wait = error("velocity_wait_too_long");
  EXPECT_TRUE(startsWith(wait, "~velocity_wait = 5 must be in [0, 1] (s)")) << wait;
  const std::string axes = error("empty_axes");
  EXPECT_TRUE(startsWith(axes, "~level_axes_frame =  must not be empty")) << axes;
}

}  // namespace
}  // namespace pad_estimator

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_pad_estimator_params");
  ros::NodeHandle nh;  // starts the connection to the master
  return RUN_ALL_TESTS();
}
