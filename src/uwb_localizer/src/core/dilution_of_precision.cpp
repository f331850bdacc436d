#include "uwb_localizer/dilution_of_precision.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace uwb_localizer {

namespace {

// Adds u u^T / sigma^2 of one range, u the unit vector from the anchor to the position.
void addRangeInformation(const Eigen::Vector3d& position, const Eigen::Vector3d& anchor,
                         double sigma, Eigen::Matrix3d* information) {
  const Eigen::Vector3d d = position - anchor;
  const double norm = d.norm();
  // At an anchor the direction is undefined and the range carries no direction information.
  if (!(norm > 1e-9)) return;
  const Eigen::Vector3d u = d / norm;
  information->noalias() += u * u.transpose() / (sigma * sigma);
}

}  // namespace

Eigen::Matrix3d fisherInformation(const std::vector<RangeMeasurement>& measurements,
                                  const Eigen::Vector3d& position) {
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  for (const auto& m : measurements) addRangeInformation(position, m.anchor, m.sigma, &information);
  return information;
}

Eigen::Matrix3d boundedInverse(const Eigen::Matrix3d& information, double max_variance) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(information);
  const Eigen::Vector3d inverse_eigenvalues = eig.eigenvalues().unaryExpr(
      [max_variance](double l) { return 1.0 / std::max(l, 1.0 / max_variance); });
  return eig.eigenvectors() * inverse_eigenvalues.asDiagonal() * eig.eigenvectors().transpose();
}

Eigen::Matrix3d cramerRaoBound(const std::vector<RangeMeasurement>& measurements,
                               const Eigen::Vector3d& position, double max_variance) {
  return boundedInverse(fisherInformation(measurements, position), max_variance);
}

DilutionOfPrecision dilutionOfPrecision(const std::vector<Eigen::Vector3d>& anchors,
                                        const Eigen::Vector3d& position, double max_variance) {
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  for (const auto& a : anchors) addRangeInformation(position, a, 1.0, &information);
  const Eigen::Matrix3d c = boundedInverse(information, max_variance);
  DilutionOfPrecision dop;
  dop.hdop = std::sqrt(c(0, 0) + c(1, 1));
  dop.vdop = std::sqrt(c(2, 2));
  dop.pdop = std::sqrt(c.trace());
  return dop;
}

}  // namespace uwb_localizer
