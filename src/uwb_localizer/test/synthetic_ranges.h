// Synthetic range epochs for the solver tests.
#pragma once

#include <random>
#include <vector>

#include "uwb_localizer/range_measurement.h"

namespace uwb_localizer {
namespace test {

// The paper scenario's anchors (ARCHITECTURE.md): a volume, but nearly flat in z.
inline std::vector<Eigen::Vector3d> paperAnchors() {
  return {{-10, -10, 0.2}, {10, -10, 2.5}, {10, 10, 0.2},
          {-10, 10, 2.5},  {0, -12, 1.5},  {0, 12, 1.0}};
}

// Ranges from `tag` to each anchor, plus Gaussian noise of `sigma` when `rng` is given.
inline std::vector<RangeMeasurement> rangesTo(const std::vector<Eigen::Vector3d>& anchors,
                                              const Eigen::Vector3d& tag, double sigma,
                                              std::mt19937* rng = nullptr) {
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<RangeMeasurement> out;
  for (const auto& a : anchors) {
    RangeMeasurement m;
    m.anchor = a;
    m.sigma = sigma;
    m.range = (tag - a).norm() + (rng ? noise(*rng) : 0.0);
    out.push_back(m);
  }
  return out;
}

}  // namespace test
}  // namespace uwb_localizer
