// libFuzzer target (built and run by scripts/fuzz, not by catkin): random images and random
// camera intrinsics (NaN, inf, huge, negative, any distortion) through PadDetector, the
// nodelet's path from an image to a pad measurement (tag detection in the predicted ROI,
// full-frame fallback, flip choice, fused pose, covariance), over 1-3 frames so that the
// ROI prediction runs too. Input format: detector_input.h. Any crash, sanitizer report,
// exception or broken invariant aborts:
//  - a searched ROI lies inside the camera's image;
//  - a found pad has a finite pose, a finite residual within max_residual_px and a
//    finite covariance with a non-negative diagonal, and at least one tag.
#include <visp3/core/vpImage.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "detector_input.h"
#include "tag_servo/frames.h"
#include "tag_servo/pad_detector.h"

namespace {

using tag_servo::fuzz::DetectorInput;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_detector: invariant broken: %s\n", what);
  std::abort();
}

tag_servo::PadBoard board() {
  tag_servo::PadBoard b;
  b.family = "tag36h11";
  b.pad_size = 1.0;
  b.tags = {{0, 0.38, 0.0, 0.0}, {1, 0.08, 0.3, 0.3}, {2, 0.04, -0.3, 0.3}};
  return b;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const DetectorInput in = tag_servo::fuzz::decodeHeader(data, size);
  tag_servo::PadDetectorConfig config;
  static const double kDecimate[] = {1.0, 1.5, 2.0, 3.0};
  config.detector.decimate = kDecimate[(in.flags >> 4) & 3];
  config.detector.quad_sigma = (in.flags & 0x40) ? 0.8 : 0.0;
  config.use_roi = !(in.flags & 0x80);
  // One PadDetector per configuration, made once (building the detector's tag family tables is
  // the costly part) and reset for every input, so that an input's result does not depend
  // on the ones before it.
  static std::unique_ptr<tag_servo::PadDetector> trackers[16];
  auto& tracker_ptr = trackers[(in.flags >> 4) & 0x0f];
  if (!tracker_ptr) tracker_ptr = std::make_unique<tag_servo::PadDetector>(board(), config);
  tag_servo::PadDetector& pad_detector = *tracker_ptr;
  pad_detector.reset();

  tag_servo::CameraModel cam;
  cam.width = in.camera_width ? in.camera_width : in.width;
  cam.height = in.camera_height ? in.camera_height : in.height;
  if (in.flags & 1) {
    cam.fx = in.fx;
    cam.fy = in.fy;
    cam.cx = in.cx;
    cam.cy = in.cy;
  } else {
    cam.fx = cam.fy = in.width;
    cam.cx = (in.width - 1) / 2.0;
    cam.cy = (in.height - 1) / 2.0;
  }
  static const int kCoefficients[] = {0, 4, 5, 8};
  for (int i = 0; i < kCoefficients[(in.flags >> 1) & 3]; ++i) {
    cam.distortion.push_back(in.distortion[i] / 1000.0);
  }
  Eigen::Vector3d up(in.up[0], in.up[1], in.up[2]);
  up.normalize();  // zero stays zero: padTilt then sees NaN
  const Eigen::Vector3d* up_cam = (in.flags & 8) ? &up : nullptr;

  const uint8_t* pixels =
      size > tag_servo::fuzz::kHeaderSize ? data + tag_servo::fuzz::kHeaderSize : nullptr;
  const size_t n_pixels = pixels ? size - tag_servo::fuzz::kHeaderSize : 0;
  size_t next = 0;
  vpImage<unsigned char> image(static_cast<unsigned>(in.height), static_cast<unsigned>(in.width));
  const double period = (in.period % 16) * 0.05;
  for (int f = 0; f < in.frames; ++f) {
    for (int r = 0; r < in.height; ++r) {
      for (int c = 0; c < in.width; ++c) {
        image[r][c] = pixels ? pixels[next++ % n_pixels] : 128;
      }
    }
    const double stamp = 100.0 + ((in.order & 1) ? -f : f) * period;
    const tag_servo::PadDetectorResult result = pad_detector.process(stamp, image, cam, up_cam);
    if (!result.roi.fullFrame()) {
      const tag_servo::Roi& roi = result.roi;
      if (roi.x < 0 || roi.y < 0 || roi.x + roi.width > cam.width ||
          roi.y + roi.height > cam.height) {
        fail("ROI outside the camera image");
      }
    }
    if (result.pad_found) {
      const auto& pad = result.pad;
      if (pad.tags.empty()) fail("pad found without tags");
      if (!tag_servo::toEigen(pad.cMp).matrix().allFinite()) fail("non-finite pad pose");
      if (!(pad.residual_px <= config.pose.max_residual_px)) fail("residual");
      if (!pad.covariance_cam.allFinite()) fail("non-finite pad covariance");
      if (pad.covariance_cam.diagonal().minCoeff() < 0.0) fail("negative pad variance");
    }
  }
  return 0;
}
