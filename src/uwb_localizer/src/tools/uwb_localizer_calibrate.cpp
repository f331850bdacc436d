// uwb_localizer_calibrate: the anchors' range biases from a recorded segment, written into
// an anchors file the node applies ({ID: {position: [x, y, z], bias: b}}). See the README.
//
//   uwb_localizer_calibrate --anchors A.yaml --ranges R.csv [--truth T.csv] [--height H.csv]
//                           [--params P.yaml] --out A_calibrated.yaml
//
// With ground truth of the tag (T.csv: t,x,y,z on the ranges' clock) each anchor's bias is
// the median of range - true distance (robust to NLOS and gross outliers), and its range
// scale is fitted on the inliers and reported. Without, the segment is run twice through
// the node's online estimator (FixPipeline with estimate_range_bias), the second pass
// starting from the first's biases, and the anchors it could not observe are named.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tools/replay_input.h"
#include "tools/yaml_param_value.h"

namespace {

using namespace uwb_localizer;

const char* kUsage =
    "usage: uwb_localizer_calibrate --anchors A.yaml --ranges R.csv [--truth T.csv] "
    "[--height H.csv] [--params P.yaml] --out A_calibrated.yaml\n"
    "  (files as for uwb_localizer_replay; T.csv: t,x,y,z of the tag on the ranges' clock)\n";

// Truth interpolated at t; false outside the truth's span or across a gap over max_gap s.
bool truthAt(const std::vector<TimedPoint>& truth, double t, double max_gap, Eigen::Vector3d* p) {
  const auto after = std::lower_bound(truth.begin(), truth.end(), t,
                                      [](const TimedPoint& a, double x) { return a.t < x; });
  if (after == truth.begin() || after == truth.end()) return false;
  const auto before = after - 1;
  if (after->t - before->t > max_gap) return false;
  const double w = (t - before->t) / std::max(after->t - before->t, 1e-12);
  *p = (1.0 - w) * before->position + w * after->position;
  return true;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Per-anchor median of (range - true distance), and the scale fitted on the inliers.
std::string calibrateWithTruth(const std::vector<RangeEpoch>& epochs,
                               const std::vector<TimedPoint>& truth, std::vector<Anchor>* anchors) {
  constexpr double kMaxTruthGap = 0.1;  // s: interpolate the truth no further
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < anchors->size(); ++i) index[(*anchors)[i].id] = i;
  std::vector<std::vector<double>> residuals(anchors->size()), distances(anchors->size());
  for (const auto& epoch : epochs) {
    Eigen::Vector3d p;
    if (!truthAt(truth, epoch.t, kMaxTruthGap, &p)) continue;
    for (const auto& r : epoch.ranges) {
      const auto it = index.find(r.anchor_id);
      if (it == index.end() || !std::isfinite(r.range)) continue;
      const double d = (p - (*anchors)[it->second].position).norm();
      residuals[it->second].push_back(r.range - d);
      distances[it->second].push_back(d);
    }
  }
  std::ostringstream report;
  for (size_t i = 0; i < anchors->size(); ++i) {
    Anchor& a = (*anchors)[i];
    if (residuals[i].size() < 10) {
      report << a.id << ": " << residuals[i].size() << " ranges with truth, bias kept at " << a.bias
             << " m\n";
      continue;
    }
    const double m = median(residuals[i]);
    std::vector<double> deviations;
    for (double r : residuals[i]) deviations.push_back(std::abs(r - m));
    const double sigma = 1.4826 * median(deviations);
    // Scale: least squares of residual = s * d + c over the inliers (3 robust sigmas).
    double n = 0, sd = 0, sr = 0, sdd = 0, sdr = 0;
    for (size_t k = 0; k < residuals[i].size(); ++k) {
      if (std::abs(residuals[i][k] - m) > 3.0 * sigma) continue;
      const double d = distances[i][k], r = residuals[i][k];
      n += 1;
      sd += d;
      sr += r;
      sdd += d * d;
      sdr += d * r;
    }
    const double denominator = n * sdd - sd * sd;
    const double scale = denominator > 1e-9 ? (n * sdr - sd * sr) / denominator : 0.0;
    a.bias = m;
    char line[200];
    std::snprintf(line, sizeof(line),
                  "%s: bias %.3f m (robust sigma %.3f m, %zu ranges, %.0f inliers), scale error "
                  "%+.4f (reported, not applied)\n",
                  a.id.c_str(), m, sigma, residuals[i].size(), n, scale);
    report << line;
  }
  return report.str();
}

std::string calibrateOnline(const NodeParameters& parameters, const std::vector<RangeEpoch>& epochs,
                            const std::vector<TimedPoint>& heights, std::vector<Anchor>* anchors) {
  PipelineOptions options = parameters.pipeline;
  options.estimate_range_bias = true;
  options.smoothing = false;
  std::ostringstream report;
  for (int pass = 0; pass < 2; ++pass) {
    FixPipeline pipeline(*anchors, options);
    size_t fixes = 0;
    replay(epochs, heights, &pipeline,
           [&fixes](const RangeEpoch&, const EpochResult& r) { fixes += r.published; });
    const RangeBiasEstimator& b = pipeline.biases();
    for (int i = 0; i < b.size(); ++i) (*anchors)[i].bias = b.bias(i);
    if (pass == 1) {
      report << fixes << " fixes of " << epochs.size() << " epochs\n";
      for (int i = 0; i < b.size(); ++i) {
        char line[200];
        std::snprintf(line, sizeof(line), "%s: bias %.3f +- %.3f m%s\n", (*anchors)[i].id.c_str(),
                      b.bias(i), b.stddev(i),
                      b.observed(i) ? ""
                                    : " - NOT OBSERVED: record a segment that moves through "
                                      "the anchors' field");
        report << line;
      }
    }
  }
  return report.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> args;
  const int exit_code = parseArguments(argc, argv, "uwb_localizer_calibrate", kUsage,
                                       {"anchors", "ranges", "truth", "height", "params", "out"},
                                       {"anchors", "ranges", "out"}, &args);
  if (exit_code >= 0) return exit_code;
  const std::string anchors_path = args["anchors"], ranges = args["ranges"],
                    truth_path = args["truth"], height = args["height"], params = args["params"],
                    out_path = args["out"];
  NodeParameters parameters;
  std::vector<RangeEpoch> epochs;
  std::vector<TimedPoint> heights, truth;
  std::string error;
  if (!loadToolParameters(anchors_path, params, &parameters, &error) ||
      !readRangesCsv(ranges, &epochs, &error) ||
      (!height.empty() && !readHeightsCsv(height, &heights, &error)) ||
      (!truth_path.empty() && !readTruthCsv(truth_path, &truth, &error))) {
    std::fprintf(stderr, "uwb_localizer_calibrate: %s\n", error.c_str());
    return 1;
  }
  std::vector<Anchor> anchors = parameters.anchors;
  const std::string report = truth.empty() ? calibrateOnline(parameters, epochs, heights, &anchors)
                                           : calibrateWithTruth(epochs, truth, &anchors);
  std::fputs(report.c_str(), stderr);
  const std::string comment =
      "Written by uwb_localizer_calibrate from " + ranges +
      (truth.empty() ? " (online estimate, no ground truth)" : " against " + truth_path) +
      ".\nbias: m, removed from every range of the anchor.\n" + report;
  if (!writeAnchorsYaml(out_path, anchors, comment, &error)) {
    std::fprintf(stderr, "uwb_localizer_calibrate: %s\n", error.c_str());
    return 1;
  }
  return 0;
}
