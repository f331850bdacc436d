#include "tag_servo/ros/tag_servo_params.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace tag_servo {
namespace {

// Whether a parameter server value has the type of T. roscpp's own conversions are too
// lenient for a flight configuration: getParam() rounds 1.5 to an int, and param()
// silently keeps the default for a value of the wrong type (`tag_size: "0.5 m"` must not
// fly 0.38 m).
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const int*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeInt;
}
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const double*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeInt ||
         v.getType() == XmlRpc::XmlRpcValue::TypeDouble;
}
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const bool*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeBoolean;
}
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const std::string*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeString;
}

// Reads ~name into *value when it is set (else *value keeps the documented default).
// Throws naming the key for a value of the wrong type, or one failing `ok`.
template <typename T>
void read(const ros::NodeHandle& pnh, const std::string& name, T* value,
          const std::function<bool(const T&)>& ok, const char* requirement) {
  XmlRpc::XmlRpcValue raw;
  if (pnh.getParam(name, raw)) {
    if (!hasTypeOf(raw, value) || !pnh.getParam(name, *value)) {
      throw std::invalid_argument("~" + name + " has the wrong type (" + requirement + ")");
    }
  }
  if (!ok(*value)) {
    std::ostringstream s;
    s << "~" << name << " = " << *value << " " << requirement;
    throw std::invalid_argument(s.str());
  }
}

const std::function<bool(const double&)> kPositive = [](const double& v) {
  return v > 0.0 && std::isfinite(v);
};
const std::function<bool(const double&)> kNonNegative = [](const double& v) {
  return v >= 0.0 && std::isfinite(v);
};
const std::function<bool(const bool&)> kAnyBool = [](const bool&) { return true; };
const std::function<bool(const std::string&)> kAnyString = [](const std::string&) { return true; };
const std::function<bool(const std::string&)> kFrameName = [](const std::string& s) {
  return !s.empty();
};

std::function<bool(const double&)> inRange(double lo, double hi) {
  return [lo, hi](const double& v) { return v >= lo && v <= hi; };  // false for NaN
}

}  // namespace

TagServoParams loadTagServoParams(const ros::NodeHandle& pnh) {
  TagServoParams p;
  TrackerConfig& tc = p.tracker;

  std::string board_file;
  read(pnh, "board_file", &board_file, kAnyString, "path of a board YAML, empty = one tag");
  read(pnh, "tag_family", &tc.detector.family, kAnyString, "an AprilTag family name");
  if (board_file.empty()) {
    PadTag tag;
    read<int>(
        pnh, "tag_id", &tag.id, [](const int& v) { return v >= 0; }, "must be >= 0");
    read(pnh, "tag_size", &tag.size, kPositive, "must be > 0 (m)");
    p.board.family = tc.detector.family;
    p.board.tags = {tag};
  } else {
    try {
      p.board = loadPadBoard(board_file);
    } catch (const std::exception& e) {
      throw std::invalid_argument("~board_file: " + std::string(e.what()));
    }
    tc.detector.family = p.board.family;
  }
  read(pnh, "decimate", &tc.detector.decimate, inRange(1.0, 16.0), "must be in [1, 16]");
  read(pnh, "quad_sigma", &tc.detector.quad_sigma, inRange(0.0, 10.0), "must be in [0, 10] (px)");
  read<int>(
      pnh, "threads", &tc.detector.threads, [](const int& v) { return v >= 1 && v <= 64; },
      "must be in [1, 64]");
  read(pnh, "refine_edges", &tc.detector.refine_edges, kAnyBool, "bool");
  read(pnh, "use_roi", &tc.use_roi, kAnyBool, "bool");
  read(pnh, "roi_margin", &tc.roi.margin, kNonNegative, "must be >= 0");
  read<int>(
      pnh, "roi_margin_px", &tc.roi.margin_px, [](const int& v) { return v >= 0; },
      "must be >= 0 (px)");
  read(pnh, "roi_max_age", &tc.roi.max_age_s, kPositive, "must be > 0 (s)");
  read(pnh, "roi_full_resolution_below_px", &tc.roi.full_resolution_below_px, kNonNegative,
       "must be >= 0 (px)");
  read<double>(
      pnh, "flip_residual_ratio", &tc.pose.flip_residual_ratio,
      [](const double& v) { return v >= 1.0 && std::isfinite(v); }, "must be >= 1");
  read(pnh, "flip_residual_px", &tc.pose.flip_residual_px, kNonNegative, "must be >= 0 (px)");
  read<double>(
      pnh, "max_tilt_deg", &tc.pose.max_tilt_deg,
      [](const double& v) { return v > 0.0 && v <= 90.0; }, "must be in (0, 90] (deg)");
  read(pnh, "max_residual_px", &tc.pose.max_residual_px, kPositive, "must be > 0 (px)");
  read(pnh, "pixel_noise_px", &tc.pose.pixel_noise_px, kPositive, "must be > 0 (px)");
  read(pnh, "level_pad", &tc.pose.level_pad, kAnyBool, "bool");
  read(pnh, "min_tag_px", &tc.missing_tag.min_tag_px, inRange(4.0, 200.0),
       "must be in [4, 200] (px)");
  read<double>(
      pnh, "missing_tag_ratio", &tc.missing_tag.ratio,
      [](const double& v) { return v == 0.0 || (v >= 1.0 && v <= 100.0); },
      "must be 0 (off) or in [1, 100]");
  try {
    PadTracker probe(p.board, tc);  // the board and the options together (family, sizes)
  } catch (const std::exception& e) {
    throw std::invalid_argument(
        (board_file.empty() ? "~tag_family / ~tag_id / ~tag_size: " : "~board_file: ") +
        std::string(e.what()));
  }

  read(pnh, "base_frame", &p.base_frame, kFrameName, "must not be empty");
  read(pnh, "stabilized_frame", &p.stabilized_frame, kFrameName, "must not be empty");
  read(pnh, "camera_frame", &p.camera_frame, kFrameName, "must not be empty");
  read(pnh, "pad_frame", &p.pad_frame, kFrameName, "must not be empty");
  read(pnh, "level_axes_frame", &p.level_axes_frame, kFrameName, "must not be empty");
  read(pnh, "publish_stabilized_tf", &p.publish_stabilized_tf, kAnyBool, "bool");
  read(pnh, "input_wait", &p.input_wait_s, inRange(0.0, 1.0), "must be in [0, 1] (s)");
  read(pnh, "max_future_stamp", &p.max_future_stamp_s, inRange(1e-3, 1.0),
       "must be in [0.001, 1] (s)");
  read(pnh, "input_max_gap", &p.input_max_gap_s, kPositive, "must be > 0 (s)");
  return p;
}

}  // namespace tag_servo
