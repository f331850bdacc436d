// tag_servo_bench: detection speed and pose accuracy on rendered 640x480 frames with
// sensor noise (landing_sim's renderer and paper camera); and the detection streams that
// pad_estimator_bench replays (the filter's benefit is measured there).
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
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rendered_scene.h"
#include "tag_servo/frames.h"
#include "tag_servo/level_measurement.h"
#include "tag_servo/pad_detector.h"

namespace tag_servo {
namespace {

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
  RenderedScene scene{landing_sim::paperBoard()};
  const CameraModel cam = scene.camera();
  PadDetectorConfig roi_config;  // the node's defaults
  PadDetectorConfig full_config = roi_config;
  full_config.use_roi = false;
  const double heights[] = {1.0, 2.0, 4.0, 6.0, 8.0};

  double t_full = 0.0, t_roi = 0.0, t_plain = 0.0;
  int frames_total = 0, plain_found = 0, full_found = 0, roi_found = 0, roi_hits = 0;
  std::printf("# per height: %u frames each, pad drifting at 0.3 m/s, noise %.0f grey levels\n",
              24 * kPasses, kNoise);
  // Per height, three passes of the pad under the vehicle, from different starting
  // offsets; the stamps continue so that the ROI prediction sees each pass as a new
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
      PadDetector full(scene.board(), full_config), roi(scene.board(), roi_config);
      std::vector<double> err, err_nograv;
      int flips = 0, flips_nograv = 0, poses = 0;
      for (const Frame& f : frames) {
        auto a = std::chrono::steady_clock::now();
        plain_found += plain.detectAndPose(f.image, cam, 0.38) > 0;
        auto b = std::chrono::steady_clock::now();
        const PadDetectorResult rf = full.process(f.stamp, f.image, cam, &f.up);
        auto c = std::chrono::steady_clock::now();
        const PadDetectorResult rr = roi.process(f.stamp, f.image, cam, &f.up);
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
          // The solution PadDetector chose (before level_pad replaces its tilt).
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
              obs.candidates[k].cMt * tagToPad(scene.board(), scene.board().tags[0]).inverse();
          err_nograv.push_back(horizontalError(f, cMp));
          flips_nograv += isFlip(f, obs, obs.candidates[k]);
        }
      }
      // Accuracy of the deployed configuration (ROI prediction with the IMU's gravity).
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

// --- Detection streams for pad_estimator_bench ------------------------------------------
// What the camera gives the estimator, written as pad_estimator's replay reads it
// (src/pad_estimator/test/data/streams/README.md): per 50 Hz tick, the vehicle velocity
// sample the estimator is fed (noisy and biased, as an autopilot's), the poses of the
// frames captured up to that tick (measured as the nodelets measure them: eq. 9 with the
// camera's attitude, into the level frame), and the truth.
class StreamFile {
 public:
  StreamFile(const std::string& path, const std::string& description)
      : f_(std::fopen(path.c_str(), "w")) {
    if (!f_) throw std::runtime_error("cannot write " + path);
    std::fprintf(f_, "# %s\n", description.c_str());
    std::fprintf(f_,
                 "# velocity,now,vx,vy,vz | pose,stamp,x,y,z,c00..c22 (row-major),has_yaw,yaw,"
                 "yaw_variance | truth,now,rx,ry,rz,pad_vx,pad_vy,pad_vz,pad_ax,pad_ay | "
                 "frames,captured\n");
  }
  ~StreamFile() { std::fclose(f_); }
  void velocity(double now, const Eigen::Vector3d& v) {
    std::fprintf(f_, "velocity,%.10g,%.10g,%.10g,%.10g\n", now, v.x(), v.y(), v.z());
  }
  void pose(const LevelPadPose& p) {
    std::fprintf(f_, "pose,%.10g,%.10g,%.10g,%.10g", p.stamp, p.position.x(), p.position.y(),
                 p.position.z());
    for (int i = 0; i < 9; ++i) std::fprintf(f_, ",%.10g", p.covariance(i / 3, i % 3));
    std::fprintf(f_, ",%d,%.10g,%.10g\n", p.has_yaw ? 1 : 0, p.yaw, p.yaw_variance);
  }
  void truth(double now, const Eigen::Vector3d& relative, const Eigen::Vector3d& pad_velocity,
             const Eigen::Vector2d& pad_acceleration) {
    std::fprintf(f_, "truth,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", now,
                 relative.x(), relative.y(), relative.z(), pad_velocity.x(), pad_velocity.y(),
                 pad_velocity.z(), pad_acceleration.x(), pad_acceleration.y());
  }
  void frames(int captured) { std::fprintf(f_, "frames,%d\n", captured); }

 private:
  std::FILE* f_;
};

// Paper stream: 8 Hz vision, pad at 0.3 m/s, the vehicle following it with a swaying
// velocity it knows (velocity_local), 20 s.
void writePaperStream(const std::string& path) {
  RenderedScene scene{landing_sim::paperBoard()};
  const CameraModel cam = scene.camera();
  const double height = 3.0, duration = 20.0, out_dt = 0.02;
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

  StreamFile out(path,
                 "paper stream: 8 Hz, pad 0.3 m/s, vehicle swaying (velocity input with 0.05 m/s "
                 "noise, 0.036 m/s bias), 3 m");
  PadDetectorConfig config;
  PadDetector pad_detector(scene.board(), config);
  std::mt19937 rng(5);
  std::normal_distribution<double> vel_noise(0.0, 0.05);  // m/s per 50 Hz sample
  const Eigen::Vector3d velocity_bias(0.03, -0.02, 0.0);  // m/s
  double next_capture = 0.0;
  int captured = 0;
  for (double now = 0.0; now <= duration; now += out_dt) {
    // The autopilot's velocity estimate is not perfect: white noise and a small bias.
    out.velocity(now, vehicleVel(now) + velocity_bias +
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
      const PadDetectorResult r = pad_detector.process(t, f.image, cam, &f.up);
      ++captured;
      if (!r.pad_found) continue;
      // Eq. 9 with the (known) camera attitude: pad centre in the level frame.
      const Eigen::Isometry3d bsTc =
          Eigen::Isometry3d(Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitZ())) *
          toEigen(RenderedScene::bodyInPad(0, 0, 0, roll, pitch, 0.0) *
                  scene.simCamera().baseToOptical());
      out.pose(levelMeasurement(t, bsTc, r.pad));
    }
    out.truth(now, relative(now), Eigen::Vector3d(kPadSpeed, 0.0, 0.0), Eigen::Vector2d::Zero());
  }
  out.frames(captured);
}

// A pad's motion in the world (yaw: its heading, the pad frame's x axis).
struct PadMotion {
  std::function<Eigen::Vector3d(double)> position, velocity;
  std::function<Eigen::Vector2d(double)> acceleration;
  std::function<double(double)> yaw;
};

// The pad seen by the paper camera from a vehicle that follows it `behind` s late at 3 m,
// at `rate_hz`, for 30 s.
void writeMotionStream(const std::string& path, const std::string& description,
                       const PadMotion& pad, double rate_hz, unsigned seed) {
  RenderedScene scene{landing_sim::paperBoard()};
  const CameraModel cam = scene.camera();
  const double height = 3.0, duration = 30.0, out_dt = 0.02, behind = 0.3;
  const auto vehiclePos = [&](double t) {
    return Eigen::Vector3d(pad.position(t - behind) + Eigen::Vector3d(0.0, 0.0, height));
  };
  StreamFile out(path, description);
  PadDetectorConfig config;
  PadDetector pad_detector(scene.board(), config);
  std::mt19937 rng(seed);
  std::normal_distribution<double> vel_noise(0.0, 0.05);
  const Eigen::Vector3d velocity_bias(0.03, -0.02, 0.0);
  const double frame_dt = 1.0 / rate_hz;
  double next_capture = 0.0;
  int captured = 0;
  for (double now = 0.0; now <= duration; now += out_dt) {
    out.velocity(now, pad.velocity(now - behind) + velocity_bias +
                          Eigen::Vector3d(vel_noise(rng), vel_noise(rng), vel_noise(rng)));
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
      const PadDetectorResult r = pad_detector.process(t, image, cam, &up);
      ++captured;
      if (!r.pad_found) continue;
      const Eigen::Isometry3d bsTc = toEigen(RenderedScene::bodyInPad(0, 0, 0, roll, pitch, 0.0) *
                                             scene.simCamera().baseToOptical());
      out.pose(levelMeasurement(t, bsTc, r.pad));  // as the nodelets do
    }
    out.truth(now, pad.position(now) - vehiclePos(now), pad.velocity(now), pad.acceleration(now));
  }
  out.frames(captured);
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

// The four streams pad_estimator_bench replays, written to `dir`:
// - paper: the paper's setup (8 Hz; the bench delivers it 0.37 s late);
// - turning: fast.yaml's pad, 1.5 m/s on a 10 m circle (0.15 rad/s), 8 Hz;
// - sway: random_056 of eval-random seed 1 (held), a pad driving at 0.48 m/s while swaying
//   1.14 m sideways every 5.86 s (1.22 m/s, 1.31 m/s^2 peak), 28 Hz;
// - slow_sway: random_034 of eval-random seed 1 (landed 9.0 cm off), 0.74 m/s swaying
//   1.87 m every 18.56 s (0.63 m/s, 0.21 m/s^2 peak), 14 Hz.
void writeStreams(const std::string& dir) {
  writePaperStream(dir + "/paper.csv");
  const double radius = 10.0, speed = 1.5, w = speed / radius;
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
  writeMotionStream(dir + "/turning.csv",
                    "turning stream: pad 1.5 m/s on a 10 m circle (0.225 m/s^2), 8 Hz, vehicle "
                    "0.3 s behind at 3 m",
                    circle, 1.0 / kFrameDt, 6);
  writeMotionStream(dir + "/sway.csv",
                    "sway stream: pad 0.48 m/s swaying 1.14 m every 5.86 s (1.22 m/s, 1.31 m/s^2 "
                    "peak), 28 Hz, vehicle 0.3 s behind at 3 m",
                    swayingPad(0.48, 1.14, 5.86), 28.0, 7);
  writeMotionStream(dir + "/slow_sway.csv",
                    "slow sway stream: pad 0.74 m/s swaying 1.87 m every 18.56 s (0.63 m/s, "
                    "0.21 m/s^2 peak), 14 Hz, vehicle 0.3 s behind at 3 m",
                    swayingPad(0.74, 1.87, 18.56), 14.0, 8);
}

}  // namespace

}  // namespace tag_servo

// With no argument the detection bench runs (`make bench`). `streams DIR` writes the
// detection streams that pad_estimator_bench replays (its test/data/streams: regenerate
// them there after a change to the detection or the pose).
int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || (args.size() == 1 && args[0] == "detection")) {
    tag_servo::benchDetection();
    return 0;
  }
  if (args.size() == 2 && args[0] == "streams") {
    try {
      tag_servo::writeStreams(args[1]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tag_servo_bench: %s\n", e.what());
      return 1;
    }
    return 0;
  }
  std::fprintf(stderr, "usage: tag_servo_bench [detection] | streams DIR\n");
  return 2;
}
