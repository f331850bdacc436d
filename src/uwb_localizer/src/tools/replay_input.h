// What uwb_localizer_replay and uwb_localizer_calibrate read: the anchors and parameter
// files (the node's own, through readNodeParameters) and the CSV logs of ranges, heights
// and ground truth.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "uwb_localizer/fix_pipeline.h"
#include "uwb_localizer/node_parameters.h"

namespace uwb_localizer {

// The tools' command lines: "--key value" pairs, each key one of `keys`, those of `required`
// present. Returns -1 to go on with `values` filled, else the exit code after printing
// `usage` (0 for --help, 2 for a bad or missing argument, naming it).
int parseArguments(int argc, char** argv, const char* tool, const char* usage,
                   const std::vector<std::string>& keys, const std::vector<std::string>& required,
                   std::map<std::string, std::string>* values);

// `anchors_path`: a YAML map of anchors, or a file with an `anchors:` key (a node parameter
// file, a calibrated anchors file); `params_path` (may be empty): a node parameter file such
// as config/uwb_localizer.yaml. Parameters the files do not set keep the node's defaults.
bool loadToolParameters(const std::string& anchors_path, const std::string& params_path,
                        NodeParameters* parameters, std::string* error);

struct RangeEpoch {
  double t = 0.0;  // s
  std::vector<RawRange> ranges;
};
// Header `t,anchor,range` (an optional 4th column `range_std`, m); one range per row, rows
// with the same t form one epoch; sorted by t (stable) if they are not.
bool readRangesCsv(const std::string& path, std::vector<RangeEpoch>* epochs, std::string* error);

struct TimedPoint {
  double t = 0.0;                                      // s
  double z = 0.0;                                      // heights: z, m
  double std = 0.0;                                    // heights: 1-sigma, m
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // truth: x, y, z, m
};
// Header `t,z,std`.
bool readHeightsCsv(const std::string& path, std::vector<TimedPoint>* heights, std::string* error);
// Header `t,x,y,z` (ground truth of the tag).
bool readTruthCsv(const std::string& path, std::vector<TimedPoint>* truth, std::string* error);

// Runs the epochs through `pipeline` in time order, each height handed over once its t is
// reached, calling `on_epoch` after each.
void replay(const std::vector<RangeEpoch>& epochs, const std::vector<TimedPoint>& heights,
            FixPipeline* pipeline,
            const std::function<void(const RangeEpoch&, const EpochResult&)>& on_epoch);

}  // namespace uwb_localizer
