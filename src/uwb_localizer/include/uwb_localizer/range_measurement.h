// One range between the tag and an anchor at a known position, the input of every solver.
#pragma once

#include <Eigen/Core>

namespace uwb_localizer {

struct RangeMeasurement {
  Eigen::Vector3d anchor;  // anchor antenna position, m, frame `uwb`
  double range = 0.0;      // measured tag-anchor distance, m
  double sigma = 0.1;      // 1-sigma of `range`, m (> 0)
};

}  // namespace uwb_localizer
