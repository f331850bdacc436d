#include "tag_servo/ros/tag_servo_params.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <cmath>
#include <stdexcept>

#include "landing_common/ros/param.h"

namespace tag_servo {

namespace param = landing_common::param;

TagServoParams loadTagServoParams(const ros::NodeHandle& pnh) {
  TagServoParams p;
  PadDetectorConfig& tc = p.pad_detector;

  std::string board_file;
  param::read(pnh, "board_file", &board_file, param::any<std::string>(),
              "path of a board YAML, empty = one tag");
  param::read(pnh, "tag_family", &tc.detector.family, param::any<std::string>(),
              "an AprilTag family name");
  if (board_file.empty()) {
    PadTag tag;
    tag.size = 0.38;  // m, the paper's tag (config/tag_servo.yaml documents the same)
    param::read<int>(
        pnh, "tag_id", &tag.id, [](const int& v) { return v >= 0; }, "must be >= 0");
    param::read(pnh, "tag_size", &tag.size, param::positive(), "must be > 0 (m)");
    p.board.family = tc.detector.family;
    p.board.tags = {tag};
  } else {
    try {
      p.board = loadBoard(board_file);
    } catch (const std::exception& e) {
      throw std::invalid_argument("~board_file: " + std::string(e.what()));
    }
    tc.detector.family = p.board.family;
  }
  param::read(pnh, "decimate", &tc.detector.decimate, param::inRange(1.0, 16.0),
              "must be in [1, 16]");
  param::read(pnh, "quad_sigma", &tc.detector.quad_sigma, param::inRange(0.0, 10.0),
              "must be in [0, 10] (px)");
  param::read<int>(
      pnh, "threads", &tc.detector.threads, [](const int& v) { return v >= 1 && v <= 64; },
      "must be in [1, 64]");
  param::read(pnh, "refine_edges", &tc.detector.refine_edges, param::any<bool>(), "bool");
  param::read(pnh, "use_roi", &tc.use_roi, param::any<bool>(), "bool");
  param::read(pnh, "roi_margin", &tc.roi.margin, param::nonNegative(), "must be >= 0");
  param::read<int>(
      pnh, "roi_margin_px", &tc.roi.margin_px, [](const int& v) { return v >= 0; },
      "must be >= 0 (px)");
  param::read(pnh, "roi_max_age", &tc.roi.max_age_s, param::positive(), "must be > 0 (s)");
  param::read(pnh, "roi_full_resolution_below_px", &tc.roi.full_resolution_below_px,
              param::nonNegative(), "must be >= 0 (px)");
  param::read<double>(
      pnh, "flip_residual_ratio", &tc.pose.flip_residual_ratio,
      [](const double& v) { return v >= 1.0 && std::isfinite(v); }, "must be >= 1");
  param::read(pnh, "flip_residual_px", &tc.pose.flip_residual_px, param::nonNegative(),
              "must be >= 0 (px)");
  param::read<double>(
      pnh, "max_tilt_deg", &tc.pose.max_tilt_deg,
      [](const double& v) { return v > 0.0 && v <= 90.0; }, "must be in (0, 90] (deg)");
  param::read(pnh, "max_residual_px", &tc.pose.max_residual_px, param::positive(),
              "must be > 0 (px)");
  param::read(pnh, "pixel_noise_px", &tc.pose.pixel_noise_px, param::positive(),
              "must be > 0 (px)");
  param::read(pnh, "level_pad", &tc.pose.level_pad, param::any<bool>(), "bool");
  param::read(pnh, "min_tag_px", &tc.missing_tag.min_tag_px, param::inRange(4.0, 200.0),
              "must be in [4, 200] (px)");
  param::read<double>(
      pnh, "missing_tag_ratio", &tc.missing_tag.ratio,
      [](const double& v) { return v == 0.0 || (v >= 1.0 && v <= 100.0); },
      "must be 0 (off) or in [1, 100]");
  try {
    PadDetector probe(p.board, tc);  // the board and the options together (family, sizes)
  } catch (const std::exception& e) {
    throw std::invalid_argument(
        (board_file.empty() ? "~tag_family / ~tag_id / ~tag_size: " : "~board_file: ") +
        std::string(e.what()));
  }

  param::read(pnh, "base_frame", &p.base_frame, param::nonEmpty(), "must not be empty");
  param::read(pnh, "stabilized_frame", &p.stabilized_frame, param::nonEmpty(), "must not be empty");
  param::read(pnh, "camera_frame", &p.camera_frame, param::nonEmpty(), "must not be empty");
  param::read(pnh, "pad_frame", &p.pad_frame, param::nonEmpty(), "must not be empty");
  param::read(pnh, "level_axes_frame", &p.level_axes_frame, param::nonEmpty(), "must not be empty");
  param::read(pnh, "publish_stabilized_tf", &p.publish_stabilized_tf, param::any<bool>(), "bool");
  param::read(pnh, "input_wait", &p.input_wait_s, param::inRange(0.0, 1.0),
              "must be in [0, 1] (s)");
  param::read(pnh, "max_future_stamp", &p.max_future_stamp_s, param::inRange(1e-3, 1.0),
              "must be in [0.001, 1] (s)");
  param::read(pnh, "input_max_gap", &p.input_max_gap_s, param::positive(), "must be > 0 (s)");
  return p;
}

}  // namespace tag_servo
