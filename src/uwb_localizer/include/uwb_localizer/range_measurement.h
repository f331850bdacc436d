// One range between the tag and an anchor at a known position, the input of every solver.
#pragma once

#include <Eigen/Core>

namespace uwb_localizer {

struct RangeMeasurement {
  Eigen::Vector3d anchor;  // anchor antenna position, m, frame `uwb`
  double range = 0.0;      // measured tag-anchor distance, m
  double sigma = 0.1;      // 1-sigma of `range`, m (> 0)
};

// A measured height of the tag: z in frame `uwb` (a rangefinder over known ground, a
// barometer, the known height of a pad's tag), fused in the fit as one more residual.
struct HeightMeasurement {
  double z = 0.0;       // m, frame `uwb`
  double sigma = 0.05;  // 1-sigma of `z`, m (> 0)
};

}  // namespace uwb_localizer
