// tag_servo_bench: detection speed, pose accuracy and filter benefit on rendered
// 640x480 frames with sensor noise (landing_sim's renderer and paper camera).
// Every figure is printed beside the baseline measured in the same run, one
// "name: value unit" per line.
#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/tag36h11.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "pad_estimator/target_filter.h"
#include "rendered_scene.h"
#include "tag_servo/frames.h"
#include "tag_servo/level_measurement.h"
#include "tag_servo/pad_tracker.h"

namespace tag_servo {
namespace {

using pad_estimator::FilterConfig;
using pad_estimator::FilterState;
using pad_estimator::PositionMeasurement;
using pad_estimator::TargetFilter;

// A level pad pose as the filter takes it (what pad_estimator's nodelet converts).
PositionMeasurement toFilter(const LevelPadPose& p) {
  PositionMeasurement m;
  m.stamp = p.stamp;
  m.position = p.position;
  m.covariance = p.covariance;
  m.has_yaw = p.has_yaw;
  m.yaw = p.yaw;
  m.yaw_variance = p.yaw_variance;
  return m;
}

constexpr double kDeg = M_PI / 180.0;
constexpr double kNoise = 2.0;      // grey levels, the scenario default
constexpr double kPadSpeed = 0.3;   // m/s
constexpr double kFrameDt = 0.125;  // s, 8 Hz
constexpr unsigned kPasses = 3;     // tracking sequences per height

struct Frame {
  double stamp;
  double height;
  vpHomogeneousMatrix pMc;
  vpImage<unsigned char> image;
  Eigen::Vector3d up;
};

// Per height, 24 frames at 8 Hz of a pad drifting at 0.3 m/s under a vehicle that
// sways by a few degrees: what the camera sees while tracking.
std::vector<Frame> trackingFrames(const RenderedScene& scene, double height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> start(-0.15, 0.15);
  // The pad crosses under the vehicle (0.9 m in 3 s), starting a little off-centre.
  const double x0 = 0.45 + 0.3 * start(rng) * height, y0 = start(rng) * height;
  std::vector<Frame> frames;
  for (int k = 0; k < 24; ++k) {
    Frame f;
    f.stamp = k * kFrameDt;
    f.height = height;
    const double roll = 4 * kDeg * std::sin(1.3 * f.stamp),
                 pitch = 5 * kDeg * std::cos(0.9 * f.stamp);
    f.pMc = scene.cameraInPad(
        RenderedScene::bodyInPad(x0 - kPadSpeed * f.stamp, y0, height, roll, pitch, 0.2));
    scene.render(f.pMc, kNoise, rng, f.image);
    f.up = RenderedScene::upInCamera(f.pMc);
    frames.push_back(std::move(f));
  }
  return frames;
}

double horizontalError(const Frame& f, const vpHomogeneousMatrix& cMp) {
  const Eigen::Isometry3d pTc = toEigen(f.pMc);
  const Eigen::Vector3d d =
      pTc.linear() * (toEigen(cMp).translation() - pTc.inverse().translation());
  return d.head<2>().norm();
}

// The chosen solution is the mirror: its normal is off by more than 10 deg and the
// other solution would have been closer to the truth.
bool isFlip(const Frame& f, const TagObservation& obs, const PoseCandidate& chosen) {
  const double e = padTilt(chosen.cMt, f.up);
  if (e <= 10 * kDeg) return false;
  for (const auto& c : obs.candidates) {
    if (padTilt(c.cMt, f.up) < e - 1e-9) return true;
  }
  return false;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The plain library (what apriltag_ros wraps): full-frame detection and its pose.
class PlainApriltag {
 public:
  explicit PlainApriltag(double decimate) {
    family_ = tag36h11_create();
    detector_ = apriltag_detector_create();
    apriltag_detector_add_family(detector_, family_);
    detector_->quad_decimate = static_cast<float>(decimate);
    detector_->quad_sigma = 0.0f;
    detector_->nthreads = 1;
    detector_->refine_edges = 1;
  }
  ~PlainApriltag() {
    apriltag_detector_destroy(detector_);
    tag36h11_destroy(family_);
  }
  int detectAndPose(const vpImage<unsigned char>& image, const CameraModel& cam, double size) {
    image_u8_t im{static_cast<int32_t>(image.getWidth()), static_cast<int32_t>(image.getHeight()),
                  static_cast<int32_t>(image.getWidth()), image.bitmap};
    zarray_t* detections = apriltag_detector_detect(detector_, &im);
    const int n = zarray_size(detections);
    for (int i = 0; i < n; ++i) {
      apriltag_detection_t* det = nullptr;
      zarray_get(detections, i, &det);
      apriltag_detection_info_t info{det, size, cam.fx, cam.fy, cam.cx, cam.cy};
      apriltag_pose_t pose;
      estimate_tag_pose(&info, &pose);
      // Debian's libapriltag does not export matd_destroy(); a matd_t is one calloc'ed
      // block (flexible array member), which is all matd_destroy() frees.
      std::free(pose.R);
      std::free(pose.t);
    }
    apriltag_detections_destroy(detections);
    return n;
  }

 private:
  apriltag_family_t* family_;
  apriltag_detector_t* detector_;
};

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

void benchDetection() {
  RenderedScene scene{landing_sim::Board()};
  const CameraModel cam = scene.camera();
  TrackerConfig roi_config;  // the node's defaults
  TrackerConfig full_config = roi_config;
  full_config.use_roi = false;
  const double heights[] = {1.0, 2.0, 4.0, 6.0, 8.0};

  double t_full = 0.0, t_roi = 0.0, t_plain = 0.0;
  int frames_total = 0, plain_found = 0, full_found = 0, roi_found = 0, roi_hits = 0;
  std::printf("# per height: %u frames each, pad drifting at 0.3 m/s, noise %.0f grey levels\n",
              24 * kPasses, kNoise);
  // Per height, three passes of the pad under the vehicle, from different starting
  // offsets; the stamps continue so that the ROI tracker sees each pass as a new
  // acquisition. Rendered once, measured at each decimation.
  std::vector<std::vector<Frame>> frames_at(std::size(heights));
  for (size_t i = 0; i < std::size(heights); ++i) {
    const double h = heights[i];
    for (unsigned pass = 0; pass < kPasses; ++pass) {
      for (Frame& f : trackingFrames(scene, h, static_cast<unsigned>(h * 10) + 100 * pass)) {
        f.stamp += 10.0 * pass;
        frames_at[i].push_back(std::move(f));
      }
    }
  }
  for (double decimate : {2.0, 1.0}) {
    roi_config.detector.decimate = full_config.detector.decimate = decimate;
    t_full = t_roi = t_plain = 0.0;
    frames_total = plain_found = full_found = roi_found = roi_hits = 0;
    PlainApriltag plain(decimate);
    for (size_t i = 0; i < std::size(heights); ++i) {
      const double h = heights[i];
      const std::vector<Frame>& frames = frames_at[i];
      PadTracker full(scene.board(), full_config), roi(scene.board(), roi_config);
      std::vector<double> err, err_nograv;
      int flips = 0, flips_nograv = 0, poses = 0;
      for (const Frame& f : frames) {
        auto a = std::chrono::steady_clock::now();
        plain_found += plain.detectAndPose(f.image, cam, 0.38) > 0;
        auto b = std::chrono::steady_clock::now();
        const TrackResult rf = full.process(f.stamp, f.image, cam, &f.up);
        auto c = std::chrono::steady_clock::now();
        const TrackResult rr = roi.process(f.stamp, f.image, cam, &f.up);
        auto d = std::chrono::steady_clock::now();
        t_plain += seconds(a, b);
        t_full += seconds(b, c);
        t_roi += seconds(c, d);
        ++frames_total;
        full_found += rf.pad_found;
        roi_found += rr.pad_found;
        roi_hits += rr.roi_hit;
        if (rr.pad_found) {
          ++poses;
          err.push_back(horizontalError(f, rr.pad.cMp));
          // The solution the tracker chose (before level_pad replaces its tilt).
          for (const auto& obs : rr.observations) {
            const int k = chooseFlip(obs.candidates, &f.up, roi_config.pose);
            if (k >= 0) flips += isFlip(f, obs, obs.candidates[k]);
          }
        }
        // Baseline: the same candidates, lowest residual, no attitude.
        for (const auto& obs : rr.observations) {
          if (obs.candidates.empty()) continue;
          const int k = chooseFlip(obs.candidates, nullptr, roi_config.pose);
          if (k < 0) continue;
          const vpHomogeneousMatrix cMp =
              obs.candidates[k].cMt * scene.board().tagToPad(scene.board().tags[0]).inverse();
          err_nograv.push_back(horizontalError(f, cMp));
          flips_nograv += isFlip(f, obs, obs.candidates[k]);
        }
      }
      // Accuracy of the deployed configuration (ROI tracker with the IMU's gravity).
      const double n = static_cast<double>(frames.size());
      std::printf("accuracy_decimate%.0f_h%.0fm_detected: %.0f %% of frames\n", decimate, h,
                  100.0 * poses / n);
      std::printf(
          "accuracy_decimate%.0f_h%.0fm_median_horizontal_error: %.2f %% of height (%.1f mm; "
          "target <= 0.5 %%)\n",
          decimate, h, 100.0 * median(err) / h, 1000.0 * median(err));
      std::printf(
          "accuracy_decimate%.0f_h%.0fm_flipped: %.1f %% of frames (baseline lowest residual "
          "without IMU: %.1f %%, median error %.2f %% of height; target < 1 %%)\n",
          decimate, h, 100.0 * flips / n, 100.0 * flips_nograv / n, 100.0 * median(err_nograv) / h);
    }
    const double n = frames_total;
    std::printf(
        "detect_pose_decimate%.0f_plain_libapriltag_full_frame: %.2f ms/frame (found %.0f %%)\n",
        decimate, 1000.0 * t_plain / n, 100.0 * plain_found / n);
    std::printf("detect_pose_decimate%.0f_tag_servo_full_frame: %.2f ms/frame (found %.0f %%)\n",
                decimate, 1000.0 * t_full / n, 100.0 * full_found / n);
    std::printf(
        "detect_pose_decimate%.0f_tag_servo_roi_tracking: %.2f ms/frame (found %.0f %%, ROI hits "
        "%.0f %%)\n",
        decimate, 1000.0 * t_roi / n, 100.0 * roi_found / n, 100.0 * roi_hits / n);
    std::printf("detect_pose_decimate%.0f_roi_over_plain: %.2f x (target <= 0.3 x)\n", decimate,
                t_roi / t_plain);
  }
}

// Paper stream: 8 Hz vision delivered 0.37 s late, pad at 0.3 m/s, the vehicle
// following it with a swaying velocity it knows (velocity_local).
void benchFilter() {
  RenderedScene scene{landing_sim::Board()};
  const CameraModel cam = scene.camera();
  const double latency = 0.37, height = 3.0, duration = 20.0, out_dt = 0.02;
  auto vehicleVel = [](double t) {
    return Eigen::Vector3d(kPadSpeed + 0.25 * std::sin(2 * M_PI * t / 5.0),
                           0.15 * std::sin(2 * M_PI * t / 7.0), 0.0);
  };
  auto vehiclePos = [height](double t) {  // integral of vehicleVel, starting 0.5 m behind the pad
    return Eigen::Vector3d(
        -0.5 + kPadSpeed * t + 0.25 * 5.0 / (2 * M_PI) * (1 - std::cos(2 * M_PI * t / 5.0)),
        0.15 * 7.0 / (2 * M_PI) * (1 - std::cos(2 * M_PI * t / 7.0)), height);
  };
  auto padPos = [](double t) { return Eigen::Vector3d(kPadSpeed * t, 0.0, 0.0); };
  auto relative = [&](double t) { return Eigen::Vector3d(padPos(t) - vehiclePos(t)); };

  TrackerConfig config;
  PadTracker tracker(scene.board(), config);
  TargetFilter filter{FilterConfig()};
  std::mt19937 rng(5);
  std::normal_distribution<double> vel_noise(0.0, 0.05);  // m/s per 50 Hz sample
  const Eigen::Vector3d velocity_bias(0.03, -0.02, 0.0);  // m/s
  std::deque<PositionMeasurement> in_flight;
  bool have_raw = false;
  Eigen::Vector3d raw = Eigen::Vector3d::Zero();
  double sq_filter = 0.0, sq_raw = 0.0, next_capture = 0.0;
  int n = 0, fused = 0, captured = 0;
  for (double now = 0.0; now <= duration; now += out_dt) {
    // The autopilot's velocity estimate is not perfect: white noise and a small bias.
    filter.addVehicleVelocity(now,
                              vehicleVel(now) + velocity_bias +
                                  Eigen::Vector3d(vel_noise(rng), vel_noise(rng), vel_noise(rng)));
    while (next_capture <= now + 1e-9) {
      const double t = next_capture;
      next_capture += kFrameDt;
      // The pad frame has world axes (yaw 0): level frame = pad frame axes.
      const double roll = 3 * kDeg * std::sin(1.1 * t), pitch = 4 * kDeg * std::sin(0.7 * t);
      const Eigen::Vector3d rel = relative(t);
      const vpHomogeneousMatrix pMc =
          scene.cameraInPad(RenderedScene::bodyInPad(-rel.x(), -rel.y(), height, roll, pitch, 0.0));
      Frame f;
      scene.render(pMc, kNoise, rng, f.image);
      f.up = RenderedScene::upInCamera(pMc);
      const TrackResult r = tracker.process(t, f.image, cam, &f.up);
      ++captured;
      if (!r.pad_found) continue;
      // Eq. 9 with the (known) camera attitude: pad centre in the level frame.
      const Eigen::Isometry3d bsTc =
          Eigen::Isometry3d(Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitZ())) *
          toEigen(RenderedScene::bodyInPad(0, 0, 0, roll, pitch, 0.0) *
                  scene.simCamera().baseToOptical());
      in_flight.push_back(toFilter(levelMeasurement(t, bsTc, r.pad)));
    }
    while (!in_flight.empty() && in_flight.front().stamp + latency <= now + 1e-9) {
      const auto result = filter.addMeasurement(in_flight.front());
      fused += result == TargetFilter::Result::kFused || result == TargetFilter::Result::kStarted;
      raw = in_flight.front().position;
      have_raw = true;
      in_flight.pop_front();
    }
    FilterState s;
    if (now >= 3.0 && have_raw && filter.predict(now, &s)) {
      const Eigen::Vector3d truth = relative(now);
      sq_filter += (s.x.head<2>() - truth.head<2>()).squaredNorm();
      sq_raw += (raw.head<2>() - truth.head<2>()).squaredNorm();
      ++n;
    }
  }
  const double rms_filter = std::sqrt(sq_filter / n), rms_raw = std::sqrt(sq_raw / n);
  std::printf(
      "# paper stream: 8 Hz, %.2f s latency, pad 0.3 m/s, vehicle swaying (velocity input with "
      "0.05 m/s noise, 0.036 m/s bias), 3 m, %d frames, %d "
      "fused\n",
      latency, captured, fused);
  std::printf("target_rms_raw_latest_detection: %.1f cm (baseline)\n", 100.0 * rms_raw);
  std::printf("target_rms_filtered_latency_compensated: %.1f cm\n", 100.0 * rms_filter);
  std::printf("target_rms_improvement: %.1f x (target >= 3 x)\n", rms_raw / rms_filter);
}

// A pad's motion in the world (yaw: its heading, the pad frame's x axis).
struct PadMotion {
  std::function<Eigen::Vector3d(double)> position, velocity;
  std::function<Eigen::Vector2d(double)> acceleration;
  std::function<double(double)> yaw;
};

// Each filter's RMS error, predicted to now, over a stream.
struct StreamErrors {
  double position = 0.0;              // m, relative position (horizontal)
  double velocity = 0.0;              // m/s, the pad's own velocity (horizontal)
  double acceleration = 0.0;          // m/s^2, the pad's own acceleration (horizontal)
  double maneuver_probability = 0.0;  // mean over the stream (1 with one model)
  double sway_probability = 0.0;      // mean over the stream
};

// A filter and the latency at which the detections reach it.
struct FilterUnderTest {
  FilterConfig config;
  double latency = 0.0;  // s
};

// The pad seen by the paper camera from a vehicle that follows it `behind` s late at 3 m,
// at `rate_hz`, the detections made on rendered frames and measured as the nodelet
// measures them, the vehicle velocity input noisy and biased. Every filter is fed the
// same detections, each at its own latency (one rendering for all); errors from `settle`
// s on.
std::vector<StreamErrors> filterStream(const PadMotion& pad, double rate_hz,
                                       const std::vector<FilterUnderTest>& tested, unsigned seed,
                                       int* captured, int* found) {
  RenderedScene scene{landing_sim::Board()};
  const CameraModel cam = scene.camera();
  const double height = 3.0, duration = 30.0, settle = 8.0, out_dt = 0.02, behind = 0.3;
  const auto vehiclePos = [&](double t) {
    return Eigen::Vector3d(pad.position(t - behind) + Eigen::Vector3d(0.0, 0.0, height));
  };
  std::vector<TargetFilter> filters;
  for (const auto& c : tested) filters.emplace_back(c.config);
  const std::size_t kFilters = filters.size();

  TrackerConfig config;
  PadTracker tracker(scene.board(), config);
  std::mt19937 rng(seed);
  std::normal_distribution<double> vel_noise(0.0, 0.05);
  const Eigen::Vector3d velocity_bias(0.03, -0.02, 0.0);
  std::vector<std::deque<PositionMeasurement>> in_flight(kFilters);
  std::vector<StreamErrors> sq(kFilters);
  const double frame_dt = 1.0 / rate_hz;
  double next_capture = 0.0;
  int n = 0;
  *captured = *found = 0;
  for (double now = 0.0; now <= duration; now += out_dt) {
    const Eigen::Vector3d v = pad.velocity(now - behind) + velocity_bias +
                              Eigen::Vector3d(vel_noise(rng), vel_noise(rng), vel_noise(rng));
    for (auto& f : filters) f.addVehicleVelocity(now, v);
    while (next_capture <= now + 1e-9) {
      const double t = next_capture;
      next_capture += frame_dt;
      const double roll = 3 * kDeg * std::sin(1.1 * t), pitch = 4 * kDeg * std::sin(0.7 * t);
      const double pad_yaw = pad.yaw(t);
      // The body (world yaw 0) in the pad frame, which has turned by pad_yaw.
      const Eigen::Vector3d d =
          Eigen::AngleAxisd(-pad_yaw, Eigen::Vector3d::UnitZ()) * (vehiclePos(t) - pad.position(t));
      const vpHomogeneousMatrix pMc =
          scene.cameraInPad(RenderedScene::bodyInPad(d.x(), d.y(), height, roll, pitch, -pad_yaw));
      vpImage<unsigned char> image;
      scene.render(pMc, kNoise, rng, image);
      const Eigen::Vector3d up = RenderedScene::upInCamera(pMc);
      const TrackResult r = tracker.process(t, image, cam, &up);
      ++*captured;
      if (!r.pad_found) continue;
      ++*found;
      const Eigen::Isometry3d bsTc = toEigen(RenderedScene::bodyInPad(0, 0, 0, roll, pitch, 0.0) *
                                             scene.simCamera().baseToOptical());
      const PositionMeasurement m =
          toFilter(levelMeasurement(t, bsTc, r.pad));  // as the nodelets do
      for (auto& queue : in_flight) queue.push_back(m);
    }
    for (std::size_t k = 0; k < kFilters; ++k) {
      auto& queue = in_flight[k];
      while (!queue.empty() && queue.front().stamp + tested[k].latency <= now + 1e-9) {
        filters[k].addMeasurement(queue.front());
        queue.pop_front();
      }
    }
    if (now < settle) continue;
    std::vector<FilterState> s(kFilters);
    bool all = true;
    for (std::size_t k = 0; k < kFilters; ++k) all = all && filters[k].predict(now, &s[k]);
    if (!all) continue;
    const Eigen::Vector3d truth = pad.position(now) - vehiclePos(now);
    for (std::size_t k = 0; k < kFilters; ++k) {
      sq[k].position += (s[k].x.head<2>() - truth.head<2>()).squaredNorm();
      sq[k].velocity +=
          (filters[k].padVelocity(s[k]).head<2>() - pad.velocity(now).head<2>()).squaredNorm();
      sq[k].acceleration +=
          (filters[k].padAcceleration(s[k]).head<2>() - pad.acceleration(now)).squaredNorm();
      sq[k].maneuver_probability += s[k].maneuver_probability;
      sq[k].sway_probability += s[k].sway_probability;
    }
    ++n;
  }
  for (auto& e : sq) {
    e.position = std::sqrt(e.position / n);
    e.velocity = std::sqrt(e.velocity / n);
    e.acceleration = std::sqrt(e.acceleration / n);
    e.maneuver_probability /= n;
    e.sway_probability /= n;
  }
  return sq;
}

// launch/config/sitl/tag_servo.yaml's filter without the heading states, with them, with
// the steady model beside them, and with the sway models too (the SITL filter).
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

// fast.yaml's pad (1.5 m/s on a 10 m circle, turning at 0.15 rad/s), the paper stream
// (8 Hz, 0.37 s late): the Singer filter against the same with the heading states (the
// heading measured from the rendered tag) and with the IMM.
void benchTurningFilter() {
  const double radius = 10.0, speed = 1.5, w = speed / radius, latency = 0.37;
  PadMotion circle;
  circle.position = [=](double t) {
    return Eigen::Vector3d(radius * std::sin(w * t), radius * (1.0 - std::cos(w * t)), 0.0);
  };
  circle.velocity = [=](double t) {
    return Eigen::Vector3d(speed * std::cos(w * t), speed * std::sin(w * t), 0.0);
  };
  circle.acceleration = [=](double t) {
    return Eigen::Vector2d(-speed * w * std::sin(w * t), speed * w * std::cos(w * t));
  };
  circle.yaw = [=](double t) { return w * t; };  // the pad heads along its velocity
  int captured = 0, found = 0;
  const auto e = filterStream(circle, 1.0 / kFrameDt,
                              {{sitlSinger(), latency},
                               {sitlHeading(), latency},
                               {sitlImm(), latency},
                               {sitlFilter(), latency}},
                              6, &captured, &found);
  std::printf(
      "# turning stream: pad 1.5 m/s on a 10 m circle (0.225 m/s^2), 8 Hz, %.2f s latency, "
      "vehicle 0.3 s behind at 3 m, %d frames, %d poses\n",
      latency, captured, found);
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

// A pad driving east at `speed` (m/s) while swaying north by `amplitude` (m) every
// `period` s, heading east throughout.
PadMotion swayingPad(double speed, double amplitude, double period) {
  const double w = 2.0 * M_PI / period;
  PadMotion sway;
  sway.position = [=](double t) {
    return Eigen::Vector3d(speed * t, amplitude * std::sin(w * t), 0.0);
  };
  sway.velocity = [=](double t) {
    return Eigen::Vector3d(speed, amplitude * w * std::cos(w * t), 0.0);
  };
  sway.acceleration = [=](double t) {
    return Eigen::Vector2d(0.0, -amplitude * w * w * std::sin(w * t));
  };
  sway.yaw = [](double) { return 0.0; };
  return sway;
}

// random_056 of eval-random seed 1 (held): a pad driving at 0.48 m/s while swaying 1.14 m
// sideways with a 5.86 s period (1.22 m/s, 1.31 m/s^2 peak), seen at 28 Hz 0.41 s late. The
// SITL filter's errors predicted to now, against the same filter fed the same detections
// without latency (baseline): what the prediction over the latency adds to the filter's
// own lag. What the vehicle can follow is this velocity and acceleration fed forward.
void benchSwayFilter() {
  const double rate = 28.0, latency = 0.41;
  const PadMotion sway = swayingPad(0.48, 1.14, 5.86);
  int captured = 0, found = 0;
  const auto e = filterStream(
      sway, rate,
      {{sitlImm(), latency}, {sitlImm(), 0.0}, {sitlFilter(), latency}, {sitlFilter(), 0.0}}, 7,
      &captured, &found);
  std::printf(
      "# sway stream: pad 0.48 m/s swaying 1.14 m every 5.86 s (1.22 m/s, 1.31 m/s^2 peak), "
      "28 Hz, vehicle 0.3 s behind at 3 m, %d frames, %d poses; the SITL filter without its "
      "sway models (baseline) and with them\n",
      captured, found);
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

// random_034 of eval-random seed 1 (landed 9.0 cm off): a pad driving at 0.74 m/s while
// swaying 1.87 m sideways every 18.56 s (0.63 m/s, 0.21 m/s^2 peak), seen at 14 Hz 0.30 s
// late. A sway this slow accelerates little, and a filter that takes it for steady motion
// trails it: fed forward over the vehicle's lag, the missing acceleration is the tracking
// offset. The Singer filter alone (baseline), the IMM with the steady model, and the SITL
// filter (IMM with the sway bank); the mean probability the IMM gives the manoeuvring and
// the sway models.
void benchSlowSwayFilter() {
  const double rate = 14.0, latency = 0.30;
  const PadMotion sway = swayingPad(0.74, 1.87, 18.56);
  int captured = 0, found = 0;
  const auto e = filterStream(
      sway, rate, {{sitlHeading(), latency}, {sitlImm(), latency}, {sitlFilter(), latency}}, 8,
      &captured, &found);
  std::printf(
      "# slow sway stream: pad 0.74 m/s swaying 1.87 m every 18.56 s (0.63 m/s, 0.21 m/s^2 "
      "peak), 14 Hz, %.2f s latency, vehicle 0.3 s behind at 3 m, %d frames, %d poses\n",
      latency, captured, found);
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

}  // namespace tag_servo

// With no argument every bench runs; otherwise only those named (detection, filter,
// turning, sway, slow_sway).
int main(int argc, char** argv) {
  const std::vector<std::pair<std::string, void (*)()>> benches = {
      {"detection", tag_servo::benchDetection},
      {"filter", tag_servo::benchFilter},
      {"turning", tag_servo::benchTurningFilter},
      {"sway", tag_servo::benchSwayFilter},
      {"slow_sway", tag_servo::benchSlowSwayFilter}};
  const std::vector<std::string> named(argv + 1, argv + argc);
  for (const std::string& name : named) {
    if (std::none_of(benches.begin(), benches.end(),
                     [&](const auto& b) { return b.first == name; })) {
      std::fprintf(stderr, "unknown bench '%s'\n", name.c_str());
      return 2;
    }
  }
  for (const auto& [name, run] : benches) {
    if (named.empty() || std::find(named.begin(), named.end(), name) != named.end()) run();
  }
  return 0;
}
