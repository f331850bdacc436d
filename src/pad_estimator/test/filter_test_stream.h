// Shared by the target filter's gtests: a detection of the pad at a capture time.
#pragma once

#include "pad_estimator/target_filter.h"

namespace pad_estimator {

inline PositionMeasurement measure(double t, const Eigen::Vector3d& p, double sigma = 0.02) {
  PositionMeasurement m;
  m.stamp = t;
  m.position = p;
  m.covariance = Eigen::Matrix3d::Identity() * sigma * sigma;
  return m;
}

}  // namespace pad_estimator
