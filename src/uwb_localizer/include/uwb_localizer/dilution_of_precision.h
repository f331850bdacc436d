// Cramer-Rao bound and dilution of precision of a range fix, for planning anchor layouts and
// for reporting how well a fix is conditioned.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "uwb_localizer/range_measurement.h"

namespace uwb_localizer {

// Fisher information of the position from ranges with independent Gaussian noise:
// J = sum_i u_i u_i^T / sigma_i^2, u_i the unit vector from anchor i to `position`.
// Only the `anchor` and `sigma` fields of the measurements are used.
Eigen::Matrix3d fisherInformation(const std::vector<RangeMeasurement>& measurements,
                                  const Eigen::Vector3d& position);

// Inverse of a Fisher information matrix with its eigenvalues floored at
// 1 / max_variance, so that an unobservable direction gets a huge but finite variance.
Eigen::Matrix3d boundedInverse(const Eigen::Matrix3d& information, double max_variance);

// CRLB = J^-1 (m^2), floored as in boundedInverse.
Eigen::Matrix3d cramerRaoBound(const std::vector<RangeMeasurement>& measurements,
                               const Eigen::Vector3d& position, double max_variance = 1e6);

struct DilutionOfPrecision {
  double pdop = 0.0;  // sqrt(trace) of (H^T H)^-1, H rows u_i^T; the position GDOP
  double hdop = 0.0;  // horizontal (x, y) part
  double vdop = 0.0;  // vertical (z) part
};

// Dilution of precision with unit range noise; the 3-D `pdop` is what diagnostics call GDOP
// (a range fix has no clock unknown, so GDOP and PDOP coincide).
DilutionOfPrecision dilutionOfPrecision(const std::vector<Eigen::Vector3d>& anchors,
                                        const Eigen::Vector3d& position, double max_variance = 1e6);

}  // namespace uwb_localizer
