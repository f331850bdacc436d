// tag_servo_detect IMAGE [--family F] [--decimate D] [--size S --fx FX --fy FY --cx CX --cy CY]
// Prints one JSON line per detected tag (see ARCHITECTURE.md). Without an attitude
// the flip ambiguity is resolved by the lower residual.
#include <cstdlib>
#include <iostream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "tag_servo/camera_model.h"
#include "tag_servo/json_output.h"
#include "tag_servo/tag_detector.h"

namespace {

int usage(const std::string& why) {
  std::cerr << "tag_servo_detect: " << why << "\n"
            << "usage: tag_servo_detect IMAGE [--family F] [--decimate D]"
               " [--size S --fx FX --fy FY --cx CX --cy CY]\n";
  return 2;
}

bool parseNumber(const std::string& text, double* out) {
  char* end = nullptr;
  *out = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0';
}

}  // namespace

int main(int argc, char** argv) {
  std::string image_path;
  tag_servo::DetectorConfig config;
  std::map<std::string, double> numbers;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) == 0) {
      if (i + 1 >= argc) return usage("missing value after " + arg);
      const std::string value = argv[++i];
      if (arg == "--family") {
        config.family = value;
        continue;
      }
      double v = 0.0;
      if (!parseNumber(value, &v)) return usage("not a number for " + arg + ": '" + value + "'");
      if (arg == "--decimate") {
        config.decimate = v;
      } else if (arg == "--size" || arg == "--fx" || arg == "--fy" || arg == "--cx" ||
                 arg == "--cy") {
        numbers[arg.substr(2)] = v;
      } else {
        return usage("unknown option " + arg);
      }
    } else if (image_path.empty()) {
      image_path = arg;
    } else {
      return usage("more than one image given");
    }
  }
  if (image_path.empty()) return usage("no image given");
  const bool want_pose = numbers.count("size") > 0;
  if (want_pose && numbers.size() != 5) {
    return usage("--size needs all of --fx --fy --cx --cy");
  }
  if (!want_pose && !numbers.empty()) return usage("intrinsics given without --size");
  const std::string why = config.invalidReason();
  if (!why.empty()) return usage(why);

  const cv::Mat gray = cv::imread(image_path, cv::IMREAD_GRAYSCALE);
  if (gray.empty()) {
    std::cerr << "tag_servo_detect: cannot read image '" << image_path << "'\n";
    return 1;
  }
  vpImage<unsigned char> image(gray.rows, gray.cols);
  for (int r = 0; r < gray.rows; ++r) {
    std::copy(gray.ptr<unsigned char>(r), gray.ptr<unsigned char>(r) + gray.cols, image[r]);
  }
  tag_servo::CameraModel cam;
  std::map<int, double> sizes;
  if (want_pose) {
    cam.width = gray.cols;
    cam.height = gray.rows;
    cam.fx = numbers["fx"];
    cam.fy = numbers["fy"];
    cam.cx = numbers["cx"];
    cam.cy = numbers["cy"];
    if (!cam.valid()) return usage("bad intrinsics: " + cam.invalidReason());
    if (!(numbers["size"] > 0.0)) return usage("--size must be > 0");
  }
  tag_servo::TagDetector detector(config);
  if (want_pose) sizes[tag_servo::kAnyTagId] = numbers["size"];
  const std::vector<tag_servo::TagObservation> found =
      detector.detect(image, want_pose ? &cam : nullptr, sizes);
  for (const auto& obs : found) {
    const tag_servo::PoseCandidate* pose = obs.candidates.empty() ? nullptr : &obs.candidates[0];
    std::cout << tag_servo::detectionJson(obs, pose) << "\n";
  }
  return 0;
}
