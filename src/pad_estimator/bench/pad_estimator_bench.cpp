// pad_estimator_bench: the filter's benefit over the raw detections, its latency
// compensation, and its models (turn, IMM, sway bank), on detection streams that
// tag_servo_bench made from rendered 640x480 frames (test/data/streams/README.md). Every
// filter of one stream is fed the same detections, each at its own latency; every figure
// is printed beside the baseline measured in the same run, one "name: value unit" per line.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "pad_estimator/target_filter.h"

#ifndef PAD_ESTIMATOR_STREAMS_DIR
#define PAD_ESTIMATOR_STREAMS_DIR "."
#endif

namespace pad_estimator {
namespace {

// One 50 Hz tick of a stream: the velocity sample, the poses captured up to it, the truth.
struct Tick {
  double now = 0.0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  std::vector<PositionMeasurement> poses;
  Eigen::Vector3d relative = Eigen::Vector3d::Zero();  // pad minus vehicle, m
  Eigen::Vector3d pad_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector2d pad_acceleration = Eigen::Vector2d::Zero();
};

struct Stream {
  std::string description;
  std::vector<Tick> ticks;
  int frames = 0, poses = 0;
};

std::vector<double> numbers(const std::string& line, std::string* kind) {
  std::stringstream in(line);
  std::getline(in, *kind, ',');
  std::vector<double> v;
  for (std::string field; std::getline(in, field, ',');) v.push_back(std::stod(field));
  return v;
}

Stream readStream(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  Stream s;
  Tick tick;
  std::vector<PositionMeasurement> pending;
  for (std::string line; std::getline(f, line);) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (s.description.empty()) s.description = line.substr(2);
      continue;
    }
    std::string kind;
    const std::vector<double> v = numbers(line, &kind);
    const auto need = [&](std::size_t n) {
      if (v.size() != n) throw std::runtime_error(path + ": bad " + kind + " record: " + line);
    };
    if (kind == "velocity") {
      need(4);
      tick = Tick();
      tick.now = v[0];
      tick.velocity = Eigen::Vector3d(v[1], v[2], v[3]);
    } else if (kind == "pose") {
      need(16);
      PositionMeasurement m;
      m.stamp = v[0];
      m.position = Eigen::Vector3d(v[1], v[2], v[3]);
      for (int i = 0; i < 9; ++i) m.covariance(i / 3, i % 3) = v[4 + i];
      m.has_yaw = v[13] != 0.0;
      m.yaw = v[14];
      m.yaw_variance = v[15];
      tick.poses.push_back(m);
      ++s.poses;
    } else if (kind == "truth") {
      need(9);
      tick.relative = Eigen::Vector3d(v[1], v[2], v[3]);
      tick.pad_velocity = Eigen::Vector3d(v[4], v[5], v[6]);
      tick.pad_acceleration = Eigen::Vector2d(v[7], v[8]);
      s.ticks.push_back(tick);
    } else if (kind == "frames") {
      need(1);
      s.frames = static_cast<int>(v[0]);
    } else {
      throw std::runtime_error(path + ": unknown record " + kind);
    }
  }
  if (s.ticks.empty()) throw std::runtime_error(path + ": no ticks");
  return s;
}

// A filter and the latency at which the detections reach it.
struct FilterUnderTest {
  FilterConfig config;
  double latency = 0.0;  // s
};

// Each filter's RMS error, predicted to now, over a stream (from `settle` s on).
struct StreamErrors {
  double position = 0.0;              // m, relative position (horizontal)
  double raw = 0.0;                   // m, the newest delivered detection's (horizontal)
  double velocity = 0.0;              // m/s, the pad's own velocity (horizontal)
  double acceleration = 0.0;          // m/s^2, the pad's own acceleration (horizontal)
  double maneuver_probability = 0.0;  // mean over the stream (1 with one model)
  double sway_probability = 0.0;      // mean over the stream
  int fused = 0;                      // detections fused or starting the estimate
};

std::vector<StreamErrors> replay(const Stream& stream, const std::vector<FilterUnderTest>& tested,
                                 double settle) {
  std::vector<TargetFilter> filters;
  for (const auto& c : tested) filters.emplace_back(c.config);
  const std::size_t kFilters = filters.size();
  std::vector<std::deque<PositionMeasurement>> in_flight(kFilters);
  std::vector<StreamErrors> sq(kFilters);
  std::vector<bool> delivered(kFilters, false);
  std::vector<Eigen::Vector3d> raw(kFilters, Eigen::Vector3d::Zero());
  int n = 0;
  for (const Tick& tick : stream.ticks) {
    const double now = tick.now;
    for (auto& f : filters) f.addVehicleVelocity(now, tick.velocity);
    for (auto& queue : in_flight) queue.insert(queue.end(), tick.poses.begin(), tick.poses.end());
    for (std::size_t k = 0; k < kFilters; ++k) {
      auto& queue = in_flight[k];
      while (!queue.empty() && queue.front().stamp + tested[k].latency <= now + 1e-9) {
        const auto r = filters[k].addMeasurement(queue.front());
        sq[k].fused += r == TargetFilter::Result::kFused || r == TargetFilter::Result::kStarted;
        raw[k] = queue.front().position;
        delivered[k] = true;
        queue.pop_front();
      }
    }
    if (now < settle) continue;
    std::vector<FilterState> s(kFilters);
    bool all = true;
    for (std::size_t k = 0; k < kFilters; ++k) {
      all = all && delivered[k] && filters[k].predict(now, &s[k]);
    }
    if (!all) continue;
    for (std::size_t k = 0; k < kFilters; ++k) {
      sq[k].position += (s[k].x.head<2>() - tick.relative.head<2>()).squaredNorm();
      sq[k].raw += (raw[k].head<2>() - tick.relative.head<2>()).squaredNorm();
      sq[k].velocity +=
          (filters[k].padVelocity(s[k]).head<2>() - tick.pad_velocity.head<2>()).squaredNorm();
      sq[k].acceleration +=
          (filters[k].padAcceleration(s[k]).head<2>() - tick.pad_acceleration).squaredNorm();
      sq[k].maneuver_probability += s[k].maneuver_probability;
      sq[k].sway_probability += s[k].sway_probability;
    }
    ++n;
  }
  for (auto& e : sq) {
    e.position = std::sqrt(e.position / n);
    e.raw = std::sqrt(e.raw / n);
    e.velocity = std::sqrt(e.velocity / n);
    e.acceleration = std::sqrt(e.acceleration / n);
    e.maneuver_probability /= n;
    e.sway_probability /= n;
  }
  return sq;
}

// launch/config/sitl/pad_estimator.yaml's filter without the heading states, with them,
// with the steady model beside them, and with the sway models too (the SITL filter).
FilterConfig sitlSinger() {
  FilterConfig c;
  c.pad_accel_std = 0.2;
  c.pad_accel_tau_s = 5.0;
  c.accel_noise = 0.05;
  return c;
}
FilterConfig sitlHeading() {
  FilterConfig c = sitlSinger();
  c.pad_yaw_rate_std = 0.3;
  c.pad_yaw_rate_tau_s = 20.0;
  return c;
}
FilterConfig sitlImm() {
  FilterConfig c = sitlHeading();
  c.maneuver_switch_s = 10.0;
  return c;
}
FilterConfig sitlFilter() {
  FilterConfig c = sitlImm();
  c.sway_models = 9;  // the bank's periods, std and damping: FilterConfig's defaults, as SITL's
  return c;
}

std::string streamPath(const std::string& dir, const char* name) {
  return dir + "/" + name + ".csv";
}

// Paper stream, delivered 0.37 s late: the package's default filter against the newest
// detection it was given (baseline).
void benchFilter(const std::string& dir) {
  const Stream s = readStream(streamPath(dir, "paper"));
  const double latency = 0.37;
  const StreamErrors e = replay(s, {{FilterConfig(), latency}}, 3.0)[0];
  std::printf("# %s, %.2f s latency, %d frames, %d fused\n", s.description.c_str(), latency,
              s.frames, e.fused);
  std::printf("target_rms_raw_latest_detection: %.1f cm (baseline)\n", 100.0 * e.raw);
  std::printf("target_rms_filtered_latency_compensated: %.1f cm\n", 100.0 * e.position);
  std::printf("target_rms_improvement: %.1f x (target >= 3 x)\n", e.raw / e.position);
}

// fast.yaml's pad (1.5 m/s on a 10 m circle), 0.37 s late: the Singer filter against the
// same with the heading states (the heading measured from the rendered tag) and with the IMM.
void benchTurningFilter(const std::string& dir) {
  const Stream s = readStream(streamPath(dir, "turning"));
  const double latency = 0.37;
  const auto e = replay(s,
                        {{sitlSinger(), latency},
                         {sitlHeading(), latency},
                         {sitlImm(), latency},
                         {sitlFilter(), latency}},
                        8.0);
  std::printf("# %s, %.2f s latency, %d frames, %d poses\n", s.description.c_str(), latency,
              s.frames, s.poses);
  std::printf("turning_target_rms_singer: %.2f cm (baseline: SITL filter without heading)\n",
              100.0 * e[0].position);
  std::printf("turning_target_rms_singer_heading: %.2f cm\n", 100.0 * e[1].position);
  std::printf("turning_acceleration_rms_singer: %.3f m/s^2 (baseline)\n", e[0].acceleration);
  std::printf("turning_acceleration_rms_singer_heading: %.3f m/s^2\n", e[1].acceleration);
  std::printf("turning_target_rms_singer_heading_imm: %.2f cm\n", 100.0 * e[2].position);
  std::printf("turning_acceleration_rms_singer_heading_imm: %.3f m/s^2\n", e[2].acceleration);
  std::printf("turning_target_rms_sitl_sway_models: %.2f cm\n", 100.0 * e[3].position);
  std::printf("turning_acceleration_rms_sitl_sway_models: %.3f m/s^2\n", e[3].acceleration);
}

// random_056's sway, 0.41 s late: the SITL filter's errors predicted to now, against the
// same filter fed the same detections without latency (baseline): what the prediction
// over the latency adds to the filter's own lag; without the sway models and with them.
void benchSwayFilter(const std::string& dir) {
  const Stream s = readStream(streamPath(dir, "sway"));
  const double latency = 0.41;
  const auto e = replay(
      s, {{sitlImm(), latency}, {sitlImm(), 0.0}, {sitlFilter(), latency}, {sitlFilter(), 0.0}},
      8.0);
  std::printf(
      "# %s, %d frames, %d poses; the SITL filter without its sway models (baseline) and with "
      "them\n",
      s.description.c_str(), s.frames, s.poses);
  const char* names[2] = {"", "_sway_models"};
  for (int k = 0; k < 2; ++k) {
    const StreamErrors &late = e[2 * k], &now = e[2 * k + 1];
    const char* baseline = k == 0 ? " (baseline)" : "";
    std::printf("sway_target_rms%s_no_latency: %.2f cm%s\n", names[k], 100.0 * now.position,
                baseline);
    std::printf("sway_target_rms%s_latency_%.2f: %.2f cm%s\n", names[k], latency,
                100.0 * late.position, baseline);
    std::printf("sway_velocity_rms%s_no_latency: %.3f m/s%s\n", names[k], now.velocity, baseline);
    std::printf("sway_velocity_rms%s_latency_%.2f: %.3f m/s%s\n", names[k], latency, late.velocity,
                baseline);
    std::printf("sway_acceleration_rms%s_no_latency: %.3f m/s^2%s\n", names[k], now.acceleration,
                baseline);
    std::printf("sway_acceleration_rms%s_latency_%.2f: %.3f m/s^2%s\n", names[k], latency,
                late.acceleration, baseline);
  }
}

// random_034's slow sway, 0.30 s late. A sway this slow accelerates little, and a filter
// that takes it for steady motion trails it: fed forward over the vehicle's lag, the
// missing acceleration is the tracking offset. The Singer filter alone (baseline), the IMM
// with the steady model, and the SITL filter (IMM with the sway bank); the mean
// probability the IMM gives the manoeuvring and the sway models.
void benchSlowSwayFilter(const std::string& dir) {
  const Stream s = readStream(streamPath(dir, "slow_sway"));
  const double latency = 0.30;
  const auto e =
      replay(s, {{sitlHeading(), latency}, {sitlImm(), latency}, {sitlFilter(), latency}}, 8.0);
  std::printf("# %s, %.2f s latency, %d frames, %d poses\n", s.description.c_str(), latency,
              s.frames, s.poses);
  const char* names[3] = {"singer", "imm", "sitl_sway_models"};
  for (int k = 0; k < 3; ++k) {
    const char* baseline = k == 0 ? " (baseline)" : "";
    std::printf("slow_sway_target_rms_%s: %.2f cm%s\n", names[k], 100.0 * e[k].position, baseline);
    std::printf("slow_sway_acceleration_rms_%s: %.3f m/s^2%s\n", names[k], e[k].acceleration,
                baseline);
    std::printf("slow_sway_maneuver_probability_%s: %.2f\n", names[k], e[k].maneuver_probability);
    std::printf("slow_sway_sway_probability_%s: %.2f\n", names[k], e[k].sway_probability);
  }
}

}  // namespace
}  // namespace pad_estimator

// With no argument every bench runs on the package's streams; otherwise those named
// (filter, turning, sway, slow_sway). `--streams DIR` replays streams written by
// `tag_servo_bench streams DIR` instead.
int main(int argc, char** argv) {
  const std::vector<std::pair<std::string, void (*)(const std::string&)>> benches = {
      {"filter", pad_estimator::benchFilter},
      {"turning", pad_estimator::benchTurningFilter},
      {"sway", pad_estimator::benchSwayFilter},
      {"slow_sway", pad_estimator::benchSlowSwayFilter}};
  std::string dir = PAD_ESTIMATOR_STREAMS_DIR;
  std::vector<std::string> named;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--streams" && i + 1 < argc) {
      dir = argv[++i];
    } else if (std::none_of(benches.begin(), benches.end(),
                            [&](const auto& b) { return b.first == a; })) {
      std::fprintf(stderr, "usage: pad_estimator_bench [--streams DIR] [%s]...\n",
                   "filter|turning|sway|slow_sway");
      return 2;
    } else {
      named.push_back(a);
    }
  }
  try {
    for (const auto& [name, run] : benches) {
      if (named.empty() || std::find(named.begin(), named.end(), name) != named.end()) run(dir);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pad_estimator_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
