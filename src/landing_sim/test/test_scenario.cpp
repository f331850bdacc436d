// Scenario parsing: the shipped files load; unknown keys and bad values are
// rejected with a message naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "landing_sim/scenario.h"

namespace landing_sim {
namespace {

const std::string kDir = LANDING_SIM_SCENARIO_DIR;

// The error message of parsing `yaml`, or "" if it parsed.
std::string errorOf(const std::string& yaml) {
  try {
    parseScenario(yaml);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// Every shipped scenario (config/scenarios/*.yaml, the faults in faults/), whatever its
// name: a file added there is parsed here.
TEST(Scenario, ShippedFilesLoad) {
  int shipped = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(loadScenario(entry.path().string()));
    ++shipped;
  }
  EXPECT_GE(shipped,
            7);      // paper, static, fast, gusty, fast_slow_autopilot, narrow_camera_sway, faults
  int campaign = 0;  // make faults' scenarios
  for (const auto& entry : std::filesystem::directory_iterator(kDir + "/faults")) {
    SCOPED_TRACE(entry.path().string());
    EXPECT_FALSE(loadScenario(entry.path().string()).faults.empty());
    ++campaign;
  }
  EXPECT_GE(campaign, 20);
}

TEST(Scenario, PaperMatchesThePaperSetup) {
  const Scenario s = loadScenario(kDir + "/paper.yaml");
  EXPECT_EQ(s.tag.family, "tag36h11");
  EXPECT_EQ(s.tag.id, 0);
  EXPECT_DOUBLE_EQ(s.tag.size, 0.38);
  EXPECT_EQ(s.platform.motion, PlatformMotionKind::kLine);
  EXPECT_DOUBLE_EQ(s.platform.speed, 0.3);
  EXPECT_EQ(s.camera.width, 640);
  EXPECT_EQ(s.camera.height, 480);
  EXPECT_DOUBLE_EQ(s.camera.hfov_deg, 94.0);
  EXPECT_DOUBLE_EQ(s.camera.rate_hz, 8.0);
  EXPECT_DOUBLE_EQ(s.camera.latency_s, 0.37);
  EXPECT_DOUBLE_EQ(s.uwb.range_std, 0.10);
  EXPECT_DOUBLE_EQ(s.uwb.rate_hz, 10.0);
  EXPECT_EQ(s.uwb.anchors.size(), 6u);
  const double d = (s.vehicle.start.head<2>() - s.platform.start).norm();
  EXPECT_GE(d, 8.0);
  EXPECT_LE(d, 15.0);
  EXPECT_GE(s.vehicle.start.z(), 3.0);
  EXPECT_LE(s.vehicle.start.z(), 5.0);
  // Tag out of view at the start: the ground footprint half-width of a level camera
  // at height h is h tan(hfov / 2); the pad must lie beyond it.
  const double half = s.vehicle.start.z() * std::tan(s.camera.hfov_deg * M_PI / 360.0);
  EXPECT_GT(d, half * std::hypot(1.0, 480.0 / 640.0));
}

// The board block is landing_geometry's one schema: tag_servo's own board file is a valid
// scenario board, and the tag form is the board of one centred tag on the platform.
TEST(Scenario, BoardIsTheVehicleConfigsSchema) {
  const Scenario single = parseScenario(
      "tag: {family: tag25h9, id: 3, size: 0.2}\n"
      "platform: {size: 0.8}\n");
  ASSERT_EQ(single.board.tags.size(), 1u);
  EXPECT_EQ(single.board.family, "tag25h9");
  EXPECT_EQ(single.board.tags[0].id, 3);
  EXPECT_DOUBLE_EQ(single.board.tags[0].x, 0.0);
  EXPECT_DOUBLE_EQ(single.board.pad_size, 0.8);

  const landing_geometry::Board file =
      landing_geometry::loadBoard(kDir + "/../../../tag_servo/config/landing_board.yaml");
  std::string block = "board:\n";
  std::istringstream lines(landing_geometry::boardYaml(file));
  for (std::string line; std::getline(lines, line);) block += "  " + line + "\n";
  const Scenario s = parseScenario(block);
  EXPECT_EQ(landing_geometry::boardYaml(s.board), landing_geometry::boardYaml(file));
  // The stack's main tag is the board's largest.
  EXPECT_EQ(s.tag.id, 0);
  EXPECT_DOUBLE_EQ(s.tag.size, 0.38);
  // No pad_size: the platform's.
  EXPECT_DOUBLE_EQ(
      parseScenario("board: {tags: [{id: 2, size: 0.1}]}\nplatform: {size: 0.7}\n").board.pad_size,
      0.7);
}

// The fisheye variant of the paper: camera_info's model and coefficients reach the camera.
TEST(Scenario, TheLensIsCameraInfosModel) {
  const Scenario s = loadScenario(kDir + "/paper_fisheye.yaml");
  EXPECT_EQ(s.camera.distortion_model, "equidistant");
  ASSERT_EQ(s.camera.distortion.size(), 4u);
  const CameraModel camera(s.camera);
  EXPECT_EQ(camera.pinhole().model, landing_geometry::DistortionModel::kEquidistant);
  EXPECT_NEAR(camera.pinhole().fx, 390.3, 0.1);
  // The image's half width is ~47 deg of ray angle: the paper's 94 deg.
  const Eigen::Vector2d edge = camera.pinhole().undistortPoint({639.5, 239.5});
  EXPECT_NEAR(std::atan((edge.x() - 319.5) / camera.pinhole().fx) * 180.0 / M_PI, 47.0, 1.5);
  EXPECT_TRUE(parseScenario("seed: 1\n").camera.distortion.empty());  // off by default
  EXPECT_EQ(camera.calibrated().fx, camera.pinhole().fx);             // a perfect calibration

  // A calibration error: camera_info's camera differs from the lens by it.
  const Scenario e = parseScenario(
      "camera: {distortion_model: equidistant, distortion: [0.02, 0, 0, 0],\n"
      "         calibration_error: {fx_rel: 0.01, fy_rel: -0.01, cx_px: 2, cy_px: -1.5,\n"
      "                             distortion: [-0.02, 0.001, 0, 0]}}\n");
  const CameraModel c(e.camera);
  EXPECT_DOUBLE_EQ(c.calibrated().fx, c.pinhole().fx * 1.01);
  EXPECT_DOUBLE_EQ(c.calibrated().fy, c.pinhole().fy * 0.99);
  EXPECT_DOUBLE_EQ(c.calibrated().cx, c.pinhole().cx + 2.0);
  EXPECT_DOUBLE_EQ(c.calibrated().cy, c.pinhole().cy - 1.5);
  EXPECT_DOUBLE_EQ(c.calibrated().distortion[0], 0.0);
  EXPECT_DOUBLE_EQ(c.calibrated().distortion[1], 0.001);
  EXPECT_EQ(c.calibrated().model, landing_geometry::DistortionModel::kEquidistant);
  EXPECT_NE(errorOf("camera: {calibration_error: {fx: 0.01}}")
                .find("camera.calibration_error.fx: unknown key"),
            std::string::npos);
}

TEST(Scenario, EmptyDocumentGivesTheArchitectureDefaults) {
  const Scenario s = parseScenario("{}");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_DOUBLE_EQ(s.duration_s, 120.0);
  EXPECT_DOUBLE_EQ(s.vehicle.tau_s, 0.3);
  EXPECT_EQ(s.uwb.anchors.size(), 6u);
  EXPECT_TRUE(s.faults.empty());
}

TEST(Scenario, UnknownKeysAreRejectedByName) {
  EXPECT_NE(errorOf("vehicle: {tau: 0.3}").find("vehicle.tau: unknown key"), std::string::npos)
      << errorOf("vehicle: {tau: 0.3}");
  EXPECT_NE(errorOf("speed: 3").find("speed: unknown key"), std::string::npos);
  EXPECT_NE(errorOf("camera: {fov: 90}").find("camera.fov"), std::string::npos);
  EXPECT_NE(errorOf("board: {tags: [{id: 3, size: 0.1, x: 0.3, y: 0, z: 1}]}")
                .find("board.tags[0].z: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf("tag: {board: [{id: 3, size: 0.1}]}").find("tag.board: unknown key"),
            std::string::npos);
  // A field of another fault kind is unknown for this kind.
  EXPECT_NE(errorOf("faults: [{kind: camera_blackout, at_s: 1, duration_s: 2, bias: 1}]")
                .find("faults[0].bias: unknown key"),
            std::string::npos);
}

TEST(Scenario, BadValuesAreRejectedByName) {
  const std::pair<const char*, const char*> cases[] = {
      {"vehicle: {tau_s: -1}", "vehicle.tau_s"},
      {"vehicle: {max_accel: .nan}", "vehicle.max_accel"},
      {"vehicle: {start: [1, 2]}", "vehicle.start"},
      {"vehicle: {start: [1, 2, 0.0]}", "vehicle.start"},
      {"duration_s: 0", "duration_s"},
      {"seed: abc", "seed"},
      {"platform: {motion: zigzag}", "platform.motion"},
      {"platform: {motion: circle, radius: 0}", "platform.radius"},
      {"platform: {motion: sine, amplitude: 1}", "platform.period_s"},
      {"platform: {speed: -0.3}", "platform.speed"},
      {"tag: {family: tag99}", "tag.family"},
      {"tag: {id: -2}", "tag.id"},
      {"board: {tags: [{id: 0, size: 0.1}, {id: 0, size: 0.2}]}", "board.tags[1].id"},
      {"board: {tags: [{id: 1, size: 0}]}", "board.tags[0].size"},
      {"board: {family: tagCircle21h7, tags: [{id: 1, size: 0.2}]}", "board.family"},
      {"tag: {id: 1}\nboard: {tags: [{id: 1, size: 0.2}]}", "board"},
      {"camera: {hfov_deg: 200}", "camera.hfov_deg"},
      {"camera: {distortion_model: fisheye}", "camera.distortion_model"},
      {"camera: {calibration_error: {fx_rel: .inf}}", "camera.calibration_error"},
      {"camera: {distortion: [0.1, 0, 0, 0, 0], calibration_error: {distortion: [0.1]}}",
       "camera.calibration_error.distortion"},
      {"camera: {calibration_error: {fx_rel: -1}}", "camera.calibration_error"},
      {"camera: {distortion_model: equidistant, distortion: [0.1, 0, 0, 0, 0]}",
       "camera.distortion"},
      {"camera: {distortion: [0.1, .nan, 0, 0, 0]}", "camera.distortion"},
      {"camera: {width: 640.5}", "camera.width"},
      {"camera: {latency_s: -0.1}", "camera.latency_s"},
      {"uwb: {nlos_prob: 1.5}", "uwb.nlos_prob"},
      {"uwb: {anchors: [[0, 0]]}", "uwb.anchors[0]"},
      {"wind: {gust_std: -1}", "wind.gust_std"},
      {"autopilot: {start_mode: MANUAL}", "autopilot.start_mode"},
      {"faults: [{kind: meteor, at_s: 1, duration_s: 1}]", "faults[0].kind"},
      {"faults: [{kind: camera_blackout, duration_s: 1}]", "faults[0].at_s"},
      {"faults: [{kind: camera_blackout, at_s: 1, duration_s: 0}]", "faults[0].duration_s"},
      {"faults: [{kind: uwb_anchor_dropout, at_s: 1, duration_s: 1, anchors: [A9]}]",
       "faults[0].anchors"},
      {"faults: [{kind: nlos_burst, at_s: 1, duration_s: 1}]", "faults[0].bias"},
      {"faults: [{kind: latency_spike, at_s: 1, duration_s: 1}]", "faults[0].extra_latency_s"},
      {"vehicle: [1, 2]", "vehicle"},
      {"vehicle: {tau_s: 0.3", "YAML syntax error"},
  };
  for (const auto& c : cases) {
    const std::string e = errorOf(c.first);
    EXPECT_NE(e.find(c.second), std::string::npos) << c.first << " -> '" << e << "'";
  }
}

TEST(Scenario, FaultsAreParsedWithTheirFields) {
  const Scenario s = parseScenario(R"(
faults:
  - {kind: camera_blackout, at_s: 30, duration_s: 1.5}
  - {kind: uwb_anchor_dropout, at_s: 5, duration_s: 2, anchors: [A1, A4]}
  - {kind: nlos_burst, at_s: 6, duration_s: 1, bias: 0.8}
  - {kind: latency_spike, at_s: 7, duration_s: 1, extra_latency_s: 0.3}
  - {kind: offboard_reject, at_s: 0, duration_s: 3}
  - {kind: frozen_frames, at_s: 9, duration_s: 1}
)");
  ASSERT_EQ(s.faults.size(), 6u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kCameraBlackout);
  EXPECT_DOUBLE_EQ(s.faults[0].duration_s, 1.5);
  EXPECT_EQ(s.faults[1].anchors, (std::vector<int>{1, 4}));
  EXPECT_EQ(s.faults[2].anchors.size(), 6u);  // all anchors by default
  EXPECT_DOUBLE_EQ(s.faults[2].bias, 0.8);
  EXPECT_DOUBLE_EQ(s.faults[3].extra_latency_s, 0.3);
  EXPECT_EQ(s.faults[4].kind, FaultKind::kOffboardReject);
  EXPECT_EQ(s.faults[5].kind, FaultKind::kFrozenFrames);
  EXPECT_TRUE(s.faults[0].activeAt(30.0));
  EXPECT_FALSE(s.faults[0].activeAt(31.5));
}

TEST(Scenario, FaultCampaignKindsAndHeightTriggers) {
  const Scenario s = parseScenario(R"(
faults:
  - {kind: camera_blackout, at_height: 0.6, duration_s: 2}
  - {kind: camera_info_corrupt, at_s: 4, duration_s: 1, mode: nan_k}
  - {kind: image_corrupt, at_s: 4, duration_s: 1, mode: wrong_size}
  - {kind: pilot_takeover, at_height: 1.0, duration_s: 1}
  - {kind: position_jump, at_s: 3, duration_s: 1, offset: [1, 0, 0]}
  - {kind: wind_gust, at_s: 3, duration_s: 5, velocity: [3, 0]}
  - {kind: pad_maneuver, at_height: 2, duration_s: 3, accel: 0.3, yaw_rate_deg: 15}
  - {kind: operator_abort, at_height: 1.2, duration_s: 1}
)");
  ASSERT_EQ(s.faults.size(), 8u);
  EXPECT_TRUE(s.faults[0].heightTriggered());
  EXPECT_DOUBLE_EQ(s.faults[0].at_height, 0.6);
  EXPECT_FALSE(s.faults[0].activeAt(1.0)) << "a height trigger is not a time";
  EXPECT_EQ(s.faults[1].mode, "nan_k");
  EXPECT_EQ(s.faults[3].mode, "POSCTL");  // the default
  EXPECT_DOUBLE_EQ(s.faults[4].offset.x(), 1.0);
  EXPECT_DOUBLE_EQ(s.faults[5].velocity.x(), 3.0);
  EXPECT_DOUBLE_EQ(s.faults[6].yaw_rate_deg, 15.0);
  EXPECT_NE(errorOf("faults: [{kind: image_corrupt, at_s: 1, duration_s: 1}]")
                .find("faults[0].mode: is required"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: [{kind: image_corrupt, at_s: 1, duration_s: 1, mode: x}]")
                .find("faults[0].mode: must be one of wrong_encoding, wrong_size"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: [{kind: camera_blackout, duration_s: 1}]")
                .find("faults[0].at_s: is required (or at_height)"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: [{kind: position_jump, at_s: 1, duration_s: 1}]")
                .find("faults[0].offset: is required"),
            std::string::npos);
  EXPECT_NE(errorOf("faults: [{kind: wind_gust, at_s: 1, duration_s: 1, offset: [1, 0, 0]}]")
                .find("faults[0].velocity: is required"),
            std::string::npos);
}

// fuzz_scenario (make fuzz) found this: a key that is a list (here `{ [-4.0, -3.0]}` at the
// top, a mangled shipped scenario) escaped as YAML::TypedBadConversion instead of a
// ScenarioError naming where it is. The fuzzer's input, then the smallest forms.
TEST(Scenario, FuzzRegressionNonScalarKeyIsAScenarioError) {
  const std::string fuzzer_input =
      "\n{ [-4.0, -3.0]}\ntag: {family: tag36h11, id: 0, size: 0.38}\ncamera: {width: 640, "
      "height: 480, hfov_deg: 94, rate_hz: 8, latency_s: 0.37, noise_std: 2.0, mount_rpy_deg: "
      "[0, 0, 0]}\nuwb:\n  anchors: [[-10, -10, 0.2], [10, -10}";
  for (const std::string& yaml : {fuzzer_input, std::string("{[1, 2]: 3}"),
                                  std::string("? {a: 1}\n: 2"), std::string("~: 1")}) {
    SCOPED_TRACE(yaml);
    try {
      parseScenario(yaml);
      ADD_FAILURE() << "parsed";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("scenario: ", 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a ScenarioError: " << e.what();
    }
  }
  EXPECT_EQ(errorOf("{[1, 2]: 3}"), "scenario: <root>: a key is not a name");
  EXPECT_EQ(errorOf("vehicle: {[1]: 2}"), "scenario: vehicle: a key is not a name");
}

TEST(Scenario, MissingFileIsReported) {
  EXPECT_THROW(loadScenario("/nonexistent/scenario.yaml"), ScenarioError);
}

}  // namespace
}  // namespace landing_sim
