#include "landing_sim/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

namespace landing_sim {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw ScenarioError("scenario: " + key + ": " + what);
}

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

// Reads the keys of one YAML map, remembering which were consumed so that any
// key left over (a typo, an unsupported option) is reported by finish().
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string path) : node_(node), path_(std::move(path)) {
    if (!node_.IsMap()) fail(path_.empty() ? "<root>" : path_, "must be a map");
  }

  template <typename T, typename Check>
  void scalar(const std::string& key, T* value, Check check, const char* requirement) {
    const YAML::Node n = take(key);
    if (!n) return;
    if (!n.IsScalar()) fail(join(path_, key), "must be a scalar");
    T v;
    try {
      v = n.as<T>();
    } catch (const YAML::Exception&) {
      fail(join(path_, key), "cannot parse '" + n.Scalar() + "'");
    }
    if (!check(v)) {
      std::ostringstream s;
      s << requirement << ", got " << n.Scalar();
      fail(join(path_, key), s.str());
    }
    *value = v;
  }

  void number(const std::string& key, double* value, std::function<bool(double)> check,
              const char* requirement) {
    scalar<double>(
        key, value, [&](double v) { return std::isfinite(v) && check(v); }, requirement);
  }

  template <int N>
  void vector(const std::string& key, Eigen::Matrix<double, N, 1>* value) {
    const YAML::Node n = take(key);
    if (!n) return;
    *value = parseVector<N>(n, join(path_, key));
  }

  YAML::Node take(const std::string& key) {
    used_.insert(key);
    return node_[key];
  }

  std::string path(const std::string& key) const { return join(path_, key); }

  void finish() const {
    for (const auto& kv : node_) {
      // A list, map or null as a key (`{[1, 2]: 3}`) names nothing: as<std::string>() would
      // throw a YAML exception instead of a ScenarioError.
      if (!kv.first.IsScalar()) fail(path_.empty() ? "<root>" : path_, "a key is not a name");
      const std::string key = kv.first.Scalar();
      if (!used_.count(key)) fail(join(path_, key), "unknown key");
    }
  }

  template <int N>
  static Eigen::Matrix<double, N, 1> parseVector(const YAML::Node& n, const std::string& path) {
    if (!n.IsSequence() || n.size() != N) {
      fail(path, "must be a list of " + std::to_string(N) + " numbers");
    }
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) {
      try {
        v[i] = n[i].as<double>();
      } catch (const YAML::Exception&) {
        fail(path, "element " + std::to_string(i) + " is not a number");
      }
      if (!std::isfinite(v[i])) fail(path, "element " + std::to_string(i) + " is not finite");
    }
    return v;
  }

 private:
  YAML::Node node_;
  std::string path_;
  std::set<std::string> used_;
};

const auto positive = [](double v) { return v > 0.0; };
const auto non_negative = [](double v) { return v >= 0.0; };
const auto probability = [](double v) { return v >= 0.0 && v <= 1.0; };
const auto any_value = [](double) { return true; };

void readVehicle(const YAML::Node& n, VehicleConfig* c) {
  MapReader r(n, "vehicle");
  r.vector<3>("start", &c->start);
  r.number("yaw_deg", &c->yaw_deg, any_value, "must be a number");
  r.number("max_speed", &c->max_speed, positive, "must be > 0");
  r.number("tau_s", &c->tau_s, positive, "must be > 0");
  r.number("max_accel", &c->max_accel, positive, "must be > 0");
  r.number("attitude_tau_s", &c->attitude_tau_s, positive, "must be > 0");
  r.number("gear_height", &c->gear_height, non_negative, "must be >= 0");
  r.number("drag", &c->drag, non_negative, "must be >= 0");
  r.number("wind_reject_tau_s", &c->wind_reject_tau_s, positive, "must be > 0");
  r.number("max_touchdown_speed", &c->max_touchdown_speed, positive, "must be > 0");
  r.finish();
  if (c->start.z() <= c->gear_height) fail("vehicle.start", "must start in the air");
}

void readPlatform(const YAML::Node& n, PlatformConfig* c) {
  MapReader r(n, "platform");
  if (const YAML::Node m = r.take("motion")) {
    const std::string s = m.IsScalar() ? m.Scalar() : "";
    if (s == "static") {
      c->motion = PlatformMotionKind::kStatic;
    } else if (s == "line") {
      c->motion = PlatformMotionKind::kLine;
    } else if (s == "circle") {
      c->motion = PlatformMotionKind::kCircle;
    } else if (s == "sine") {
      c->motion = PlatformMotionKind::kSine;
    } else {
      fail("platform.motion", "must be one of static, line, circle, sine, got '" + s + "'");
    }
  }
  r.number("speed", &c->speed, non_negative, "must be >= 0");
  r.number("heading_deg", &c->heading_deg, any_value, "must be a number");
  r.number("radius", &c->radius, non_negative, "must be >= 0");
  r.number("amplitude", &c->amplitude, non_negative, "must be >= 0");
  r.number("period_s", &c->period_s, non_negative, "must be >= 0");
  r.number("height", &c->height, non_negative, "must be >= 0");
  r.vector<2>("start", &c->start);
  r.number("size", &c->size, positive, "must be > 0");
  r.finish();
  if (c->motion == PlatformMotionKind::kCircle && c->radius <= 0.0) {
    fail("platform.radius", "must be > 0 for motion circle");
  }
  if (c->motion == PlatformMotionKind::kSine && c->period_s <= 0.0) {
    fail("platform.period_s", "must be > 0 for motion sine");
  }
}

// The families PadRenderer can draw.
const std::set<std::string>& drawableFamilies() {
  static const std::set<std::string> families = {"tag36h11", "tag25h9", "tag16h5",
                                                 "tagStandard41h12"};
  return families;
}

std::string familiesRule() { return "must be one of tag36h11, tag25h9, tag16h5, tagStandard41h12"; }

void readTag(const YAML::Node& n, TagConfig* c) {
  MapReader r(n, "tag");
  if (const YAML::Node f = r.take("family")) {
    if (!f.IsScalar() || !drawableFamilies().count(f.Scalar())) fail("tag.family", familiesRule());
    c->family = f.Scalar();
  }
  r.scalar<int>(
      "id", &c->id, [](int v) { return v >= 0; }, "must be an integer >= 0");
  r.number("size", &c->size, positive, "must be > 0");
  r.finish();
}

// landing_geometry's board schema, its refusals as the scenario's; a family the renderer
// can draw.
landing_geometry::Board readBoard(const YAML::Node& n) {
  landing_geometry::Board b;
  try {
    b = landing_geometry::readBoard(n, "board");
  } catch (const std::runtime_error& e) {
    throw ScenarioError(std::string("scenario: ") + e.what());
  }
  if (!drawableFamilies().count(b.family)) fail("board.family", familiesRule());
  return b;
}

template <std::size_t N>
void readArray(MapReader& r, const std::string& key, std::array<double, N>* out) {
  Eigen::Matrix<double, static_cast<int>(N), 1> v;
  for (std::size_t i = 0; i < N; ++i) v[i] = (*out)[i];
  r.vector<static_cast<int>(N)>(key, &v);
  for (std::size_t i = 0; i < N; ++i) (*out)[i] = v[i];
}

// A list of finite numbers.
void readNumbers(const YAML::Node& n, const std::string& path, std::vector<double>* out) {
  if (!n.IsSequence()) fail(path, "must be a list of numbers");
  out->clear();
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v) || !std::isfinite(v)) {
      fail(path, "element " + std::to_string(i) + " is not a finite number");
    }
    out->push_back(v);
  }
}

void readCamera(const YAML::Node& n, CameraConfig* c) {
  MapReader r(n, "camera");
  const auto any_int = [](int) { return true; };
  r.scalar<int>("width", &c->width, any_int, "must be an integer");
  r.scalar<int>("height", &c->height, any_int, "must be an integer");
  r.number("hfov_deg", &c->hfov_deg, any_value, "must be a number");
  r.number("rate_hz", &c->rate_hz, any_value, "must be a number");
  r.number("latency_s", &c->latency_s, any_value, "must be a number");
  r.number("noise_std", &c->noise_std, any_value, "must be a number");
  readArray(r, "mount_rpy_deg", &c->mount_rpy_deg);
  readArray(r, "mount_xyz_m", &c->mount_xyz_m);
  if (const YAML::Node m = r.take("distortion_model")) {
    if (!m.IsScalar()) fail("camera.distortion_model", "must be a name");
    c->distortion_model = m.Scalar();
  }
  if (const YAML::Node d = r.take("distortion"))
    readNumbers(d, "camera.distortion", &c->distortion);
  if (const YAML::Node e = r.take("calibration_error")) {
    MapReader er(e, "camera.calibration_error");
    CalibrationError& ce = c->calibration_error;
    er.number("fx_rel", &ce.fx_rel, any_value, "must be a number");
    er.number("fy_rel", &ce.fy_rel, any_value, "must be a number");
    er.number("cx_px", &ce.cx_px, any_value, "must be a number");
    er.number("cy_px", &ce.cy_px, any_value, "must be a number");
    if (const YAML::Node d = er.take("distortion")) {
      readNumbers(d, "camera.calibration_error.distortion", &ce.distortion);
    }
    er.finish();
  }
  r.finish();
  // The camera model owns the rules on its values; its message names the key.
  const std::string error = validateCameraConfig(*c);
  if (!error.empty()) throw ScenarioError("scenario: " + error);
}

void readUwb(const YAML::Node& n, UwbConfig* c) {
  MapReader r(n, "uwb");
  if (const YAML::Node a = r.take("anchors")) {
    if (!a.IsSequence() || a.size() < 1) fail("uwb.anchors", "must be a list of [x, y, z]");
    c->anchors.clear();
    for (std::size_t i = 0; i < a.size(); ++i) {
      c->anchors.push_back(
          MapReader::parseVector<3>(a[i], "uwb.anchors[" + std::to_string(i) + "]"));
    }
  }
  r.number(
      "rate_hz", &c->rate_hz, [](double v) { return v > 0.0 && v <= 200.0; },
      "must be in (0, 200]");
  r.number("range_std", &c->range_std, non_negative, "must be >= 0");
  r.number("nlos_prob", &c->nlos_prob, probability, "must be in [0, 1]");
  r.number("nlos_bias", &c->nlos_bias, non_negative, "must be >= 0");
  r.number("dropout_prob", &c->dropout_prob, probability, "must be in [0, 1]");
  r.finish();
}

void readWind(const YAML::Node& n, WindConfig* c) {
  MapReader r(n, "wind");
  r.vector<2>("mean", &c->mean);
  r.number("gust_std", &c->gust_std, non_negative, "must be >= 0");
  r.number("gust_tau_s", &c->gust_tau_s, positive, "must be > 0");
  r.finish();
}

void readAutopilot(const YAML::Node& n, AutopilotConfig* c) {
  MapReader r(n, "autopilot");
  if (const YAML::Node m = r.take("start_mode")) {
    const std::string s = m.IsScalar() ? m.Scalar() : "";
    if (s != "POSCTL" && s != "AUTO.LOITER") {
      fail("autopilot.start_mode", "must be POSCTL or AUTO.LOITER, got '" + s + "'");
    }
    c->start_mode = s;
  }
  r.number("offboard_stream_s", &c->offboard_stream_s, non_negative, "must be >= 0");
  r.number("setpoint_timeout_s", &c->setpoint_timeout_s, positive, "must be > 0");
  r.number("hold_gain", &c->hold_gain, positive, "must be > 0");
  r.number("land_speed", &c->land_speed, positive, "must be > 0");
  r.number("drift_std", &c->drift_std, non_negative, "must be >= 0");
  r.number("drift_tau_s", &c->drift_tau_s, positive, "must be > 0");
  r.number("velocity_noise_std", &c->velocity_noise_std, non_negative, "must be >= 0");
  r.number("rangefinder_std", &c->rangefinder_std, non_negative, "must be >= 0");
  r.number("rangefinder_min", &c->rangefinder_min, non_negative, "must be >= 0");
  r.number("rangefinder_max", &c->rangefinder_max, positive, "must be > 0");
  r.finish();
  if (c->rangefinder_max <= c->rangefinder_min) {
    fail("autopilot.rangefinder_max", "must be > autopilot.rangefinder_min");
  }
}

std::vector<int> readAnchorList(const YAML::Node& n, const std::string& path,
                                std::size_t anchor_count) {
  if (!n.IsSequence() || n.size() == 0) fail(path, "must be a non-empty list of anchor ids");
  std::vector<int> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string id = n[i].IsScalar() ? n[i].Scalar() : "";
    bool found = false;
    for (std::size_t a = 0; a < anchor_count; ++a) {
      if (anchorId(a) == id) {
        out.push_back(static_cast<int>(a));
        found = true;
      }
    }
    if (!found)
      fail(path, "unknown anchor id '" + id + "' (anchors are A0..A" +
                     std::to_string(anchor_count - 1) + ")");
  }
  return out;
}

// kind name, the kinds that need `mode`, and its allowed values.
struct FaultKindInfo {
  FaultKind kind;
  std::vector<std::string> modes;  // empty = no mode key
};

const std::vector<FaultKindInfo>& faultKinds() {
  static const std::vector<FaultKindInfo> kinds = {
      {FaultKind::kCameraBlackout, {}},
      {FaultKind::kFrozenFrames, {}},
      {FaultKind::kUwbAnchorDropout, {}},
      {FaultKind::kNlosBurst, {}},
      {FaultKind::kLatencySpike, {}},
      {FaultKind::kOffboardReject, {}},
      {FaultKind::kCameraInfoCorrupt, {"zero_focal", "nan_k"}},
      {FaultKind::kImageCorrupt, {"wrong_encoding", "wrong_size"}},
      {FaultKind::kPadUwbDropout, {}},
      {FaultKind::kPilotTakeover, {"POSCTL", "AUTO.LOITER"}},
      {FaultKind::kArmingReject, {}},
      {FaultKind::kPositionJump, {}},
      {FaultKind::kWindGust, {}},
      {FaultKind::kPadManeuver, {}},
      {FaultKind::kOperatorAbort, {}},
      {FaultKind::kOperatorStart, {}},
  };
  return kinds;
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

Fault readFault(const YAML::Node& n, std::size_t index, std::size_t anchor_count) {
  const std::string path = "faults[" + std::to_string(index) + "]";
  MapReader r(n, path);
  Fault f;
  const YAML::Node kind = r.take("kind");
  if (!kind) fail(r.path("kind"), "is required");
  const std::string k = kind.IsScalar() ? kind.Scalar() : "";
  const FaultKindInfo* info = nullptr;
  std::vector<std::string> names;
  for (const FaultKindInfo& candidate : faultKinds()) {
    names.push_back(faultKindName(candidate.kind));
    if (k == faultKindName(candidate.kind)) info = &candidate;
  }
  if (info == nullptr)
    fail(r.path("kind"), "must be one of " + joined(names) + ", got '" + k + "'");
  f.kind = info->kind;
  f.at_s = -1.0;
  f.duration_s = -1.0;
  r.number("at_s", &f.at_s, non_negative, "must be >= 0");
  r.number("at_height", &f.at_height, non_negative, "must be >= 0 (m above the pad top)");
  r.number("duration_s", &f.duration_s, positive, "must be > 0");
  if (f.at_s < 0.0 && !f.heightTriggered()) fail(r.path("at_s"), "is required (or at_height)");
  if (f.at_s < 0.0) f.at_s = 0.0;
  if (f.duration_s < 0.0) fail(r.path("duration_s"), "is required");
  if (!info->modes.empty()) {
    f.mode = info->modes.front();
    if (const YAML::Node m = r.take("mode")) {
      f.mode = m.IsScalar() ? m.Scalar() : "";
      if (std::find(info->modes.begin(), info->modes.end(), f.mode) == info->modes.end()) {
        fail(r.path("mode"), "must be one of " + joined(info->modes) + ", got '" + f.mode + "'");
      }
    } else if (f.kind != FaultKind::kPilotTakeover) {
      fail(r.path("mode"), "is required (" + joined(info->modes) + ")");
    }
  }
  if (f.kind == FaultKind::kUwbAnchorDropout) {
    const YAML::Node a = r.take("anchors");
    if (!a) fail(r.path("anchors"), "is required for uwb_anchor_dropout");
    f.anchors = readAnchorList(a, r.path("anchors"), anchor_count);
  } else if (f.kind == FaultKind::kNlosBurst) {
    if (const YAML::Node a = r.take("anchors")) {
      f.anchors = readAnchorList(a, r.path("anchors"), anchor_count);
    } else {
      for (std::size_t i = 0; i < anchor_count; ++i) f.anchors.push_back(static_cast<int>(i));
    }
    f.bias = -1.0;
    r.number("bias", &f.bias, positive, "must be > 0");
    if (f.bias < 0.0) fail(r.path("bias"), "is required for nlos_burst");
  } else if (f.kind == FaultKind::kLatencySpike) {
    f.extra_latency_s = -1.0;
    r.number("extra_latency_s", &f.extra_latency_s, positive, "must be > 0");
    if (f.extra_latency_s < 0.0) fail(r.path("extra_latency_s"), "is required for latency_spike");
  } else if (f.kind == FaultKind::kPositionJump) {
    const YAML::Node o = r.take("offset");
    if (!o) fail(r.path("offset"), "is required for position_jump");
    f.offset = MapReader::parseVector<3>(o, r.path("offset"));
  } else if (f.kind == FaultKind::kWindGust) {
    const YAML::Node v = r.take("velocity");
    if (!v) fail(r.path("velocity"), "is required for wind_gust");
    f.velocity = MapReader::parseVector<2>(v, r.path("velocity"));
  } else if (f.kind == FaultKind::kPadManeuver) {
    r.number("accel", &f.accel, any_value, "must be a number (m/s^2)");
    r.number("yaw_rate_deg", &f.yaw_rate_deg, any_value, "must be a number (deg/s)");
  }
  r.finish();  // any field of another kind is an unknown key here
  return f;
}

}  // namespace

const char* faultKindName(FaultKind kind) {
  switch (kind) {
    case FaultKind::kCameraBlackout:
      return "camera_blackout";
    case FaultKind::kFrozenFrames:
      return "frozen_frames";
    case FaultKind::kUwbAnchorDropout:
      return "uwb_anchor_dropout";
    case FaultKind::kNlosBurst:
      return "nlos_burst";
    case FaultKind::kLatencySpike:
      return "latency_spike";
    case FaultKind::kOffboardReject:
      return "offboard_reject";
    case FaultKind::kCameraInfoCorrupt:
      return "camera_info_corrupt";
    case FaultKind::kImageCorrupt:
      return "image_corrupt";
    case FaultKind::kPadUwbDropout:
      return "pad_uwb_dropout";
    case FaultKind::kPilotTakeover:
      return "pilot_takeover";
    case FaultKind::kArmingReject:
      return "arming_reject";
    case FaultKind::kPositionJump:
      return "position_jump";
    case FaultKind::kWindGust:
      return "wind_gust";
    case FaultKind::kPadManeuver:
      return "pad_maneuver";
    case FaultKind::kOperatorAbort:
      return "operator_abort";
    case FaultKind::kOperatorStart:
      return "operator_start";
  }
  return "unknown";
}

std::string anchorId(std::size_t index) { return "A" + std::to_string(index); }

Scenario parseScenario(const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(std::string("scenario: YAML syntax error: ") + e.what());
  }
  Scenario s;
  MapReader r(root, "");
  r.scalar<std::uint64_t>(
      "seed", &s.seed, [](std::uint64_t) { return true; }, "must be an integer >= 0");
  r.number("duration_s", &s.duration_s, positive, "must be > 0");
  // uwb first: faults refer to its anchor ids.
  if (const YAML::Node n = r.take("uwb")) readUwb(n, &s.uwb);
  if (const YAML::Node n = r.take("vehicle")) readVehicle(n, &s.vehicle);
  if (const YAML::Node n = r.take("platform")) readPlatform(n, &s.platform);
  const YAML::Node tag = r.take("tag");
  if (tag) readTag(tag, &s.tag);
  if (const YAML::Node n = r.take("board")) {
    if (tag) fail("board", "and tag are exclusive: the board lists every tag");
    s.board = readBoard(n);
    const auto largest =
        std::max_element(s.board.tags.begin(), s.board.tags.end(),
                         [](const landing_geometry::BoardTag& a,
                            const landing_geometry::BoardTag& b) { return a.size < b.size; });
    s.tag = TagConfig{s.board.family, largest->id, largest->size};
  } else {
    s.board.family = s.tag.family;
    s.board.tags = {landing_geometry::BoardTag{s.tag.id, s.tag.size, 0.0, 0.0}};
    s.board.pad_size = 0.0;  // the platform's, below
  }
  if (const YAML::Node n = r.take("camera")) readCamera(n, &s.camera);
  if (const YAML::Node n = r.take("wind")) readWind(n, &s.wind);
  if (const YAML::Node n = r.take("autopilot")) readAutopilot(n, &s.autopilot);
  if (const YAML::Node n = r.take("faults")) {
    if (!n.IsSequence()) fail("faults", "must be a list");
    for (std::size_t i = 0; i < n.size(); ++i) {
      s.faults.push_back(readFault(n[i], i, s.uwb.anchors.size()));
    }
  }
  r.finish();
  if (s.board.pad_size == 0.0) s.board.pad_size = s.platform.size;
  return s;
}

Scenario loadScenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError("scenario: cannot open '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return parseScenario(text.str());
}

}  // namespace landing_sim
