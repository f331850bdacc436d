// uwb_localizer_replay: a log of ranges through uwb_localizer_node's own code path
// (FixPipeline, the node's parameter reader and file), without ROS. See the README.
//
//   uwb_localizer_replay --anchors A.yaml --ranges R.csv [--height H.csv] [--params P.yaml]
//                        --out F.csv
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <string>

#include "tools/replay_input.h"

namespace {

const char* kUsage =
    "usage: uwb_localizer_replay --anchors A.yaml --ranges R.csv [--height H.csv] "
    "[--params P.yaml] --out F.csv\n"
    "  A.yaml  anchors {ID: [x, y, z]} or {ID: {position: [x, y, z], bias: b}}, or a file\n"
    "          with an anchors: key (the node's parameter file, uwb_localizer_calibrate's)\n"
    "  R.csv   t,anchor,range[,range_std]: one range per row, rows with the same t are one\n"
    "          epoch (s, m)\n"
    "  H.csv   t,z,std: measured heights of the tag (s, m, m), as the height_prior topic\n"
    "  P.yaml  the node's parameters (config/uwb_localizer.yaml's keys); unset = defaults\n"
    "  F.csv   t,x,y,z,var_x,var_y,var_z,cov_xy,cov_xz,cov_yz,used,rejected,height,side:\n"
    "          one row per epoch with a fix\n";

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> args;
  const int exit_code = uwb_localizer::parseArguments(
      argc, argv, "uwb_localizer_replay", kUsage, {"anchors", "ranges", "height", "params", "out"},
      {"anchors", "ranges", "out"}, &args);
  if (exit_code >= 0) return exit_code;
  const std::string anchors = args["anchors"], ranges = args["ranges"], height = args["height"],
                    params = args["params"], out_path = args["out"];
  using namespace uwb_localizer;
  NodeParameters parameters;
  std::vector<RangeEpoch> epochs;
  std::vector<TimedPoint> heights;
  std::string error;
  if (!loadToolParameters(anchors, params, &parameters, &error) ||
      !readRangesCsv(ranges, &epochs, &error) ||
      (!height.empty() && !readHeightsCsv(height, &heights, &error))) {
    std::fprintf(stderr, "uwb_localizer_replay: %s\n", error.c_str());
    return 1;
  }
  std::ofstream out(out_path);
  if (!out) {
    std::fprintf(stderr, "uwb_localizer_replay: cannot write %s\n", out_path.c_str());
    return 1;
  }
  out << "t,x,y,z,var_x,var_y,var_z,cov_xy,cov_xz,cov_yz,used,rejected,height,side\n"
      << std::setprecision(9);
  FixPipeline pipeline(parameters.anchors, parameters.pipeline);
  size_t fixes = 0, dropped = 0;
  const auto start = std::chrono::steady_clock::now();
  replay(epochs, heights, &pipeline, [&](const RangeEpoch& epoch, const EpochResult& r) {
    dropped += r.dropped.count();
    if (!r.published) return;
    ++fixes;
    const Eigen::Matrix3d& c = r.covariance;
    out << epoch.t << ',' << r.position.x() << ',' << r.position.y() << ',' << r.position.z() << ','
        << c(0, 0) << ',' << c(1, 1) << ',' << c(2, 2) << ',' << c(0, 1) << ',' << c(0, 2) << ','
        << c(1, 2) << ',' << r.fix.used.size() << ',' << r.fix.rejected.size() << ','
        << (r.fix.height_used ? "used" : (r.fix.height_rejected ? "rejected" : "none")) << ','
        << toString(r.fix.side_source) << '\n';
  });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr,
               "uwb_localizer_replay: %zu epochs, %zu fixes (%.1f %%), %zu ranges dropped as bad "
               "input, %.2f s\n",
               epochs.size(), fixes, epochs.empty() ? 0.0 : 100.0 * fixes / epochs.size(), dropped,
               seconds);
  if (parameters.pipeline.estimate_range_bias) {
    const RangeBiasEstimator& b = pipeline.biases();
    for (int i = 0; i < b.size(); ++i) {
      std::fprintf(stderr, "  range bias %s: %.3f +- %.3f m%s\n", parameters.anchors[i].id.c_str(),
                   b.bias(i), b.stddev(i), b.observed(i) ? "" : " (not observed)");
    }
  }
  return out ? 0 : 1;
}
