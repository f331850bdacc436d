#include "uwb_localizer/localizer.h"

#include <algorithm>
#include <cmath>

#include "uwb_localizer/linear_multilateration.h"

namespace uwb_localizer {

namespace {

// Below this |normal.z| the anchors' plane is near vertical and a height cannot tell its two
// sides apart.
constexpr double kMinNormalZForHeight = 0.1;

}  // namespace

bool parseSolverMethod(const std::string& name, SolverMethod* method) {
  if (name == "paper_wls") {
    *method = SolverMethod::kPaperWls;
  } else if (name == "ml") {
    *method = SolverMethod::kMaximumLikelihood;
  } else {
    return false;
  }
  return true;
}

const char* toString(SolverMethod method) {
  return method == SolverMethod::kPaperWls ? "paper_wls" : "ml";
}

const char* toString(FixStatus status) {
  switch (status) {
    case FixStatus::kOk:
      return "ok";
    case FixStatus::kTooFewAnchors:
      return "too few anchors";
    case FixStatus::kCollinearAnchors:
      return "collinear anchors";
    case FixStatus::kAmbiguousSide:
      return "coplanar anchors, no prior to choose the side of the plane";
    case FixStatus::kInconsistent:
      return "ranges inconsistent after outlier rejection";
    case FixStatus::kInvalidInput:
      return "invalid input (non-finite or out-of-bounds value)";
    case FixStatus::kNumericalFailure:
      return "numerical failure";
  }
  return "unknown";
}

const char* toString(SideSource source) {
  switch (source) {
    case SideSource::kNotNeeded:
      return "not needed";
    case SideSource::kHeightPrior:
      return "height prior";
    case SideSource::kLastFix:
      return "last fix";
    case SideSource::kAssumedAbove:
      return "assumed above the anchor plane";
    case SideSource::kLowerResidual:
      return "lower residual (no prior)";
  }
  return "unknown";
}

double chi2Threshold(int dof, double sigma) {
  const double k = static_cast<double>(std::max(dof, 1));
  const double c = 2.0 / (9.0 * k);
  const double base = 1.0 - c + sigma * std::sqrt(c);
  return k * base * base * base;
}

Localizer::Localizer(const LocalizerOptions& options) : options_(options) {}

namespace {

// Which of two candidate positions on either side of the anchors' plane the prior favours;
// -1 when the prior cannot tell.
int sideFromPrior(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const SidePrior& prior,
                  bool height_decides, SideSource* source) {
  if (prior.height && height_decides) {
    *source = SideSource::kHeightPrior;
    return std::abs(b.z() - *prior.height) < std::abs(a.z() - *prior.height);
  }
  if (prior.last_position) {
    *source = SideSource::kLastFix;
    return (b - *prior.last_position).norm() < (a - *prior.last_position).norm();
  }
  return -1;
}

}  // namespace

MlSolution Localizer::refine(const std::vector<RangeMeasurement>& measurements,
                             const AnchorGeometry& geometry, const Eigen::Vector3d& start,
                             const SidePrior& prior, bool search_mirror, Fix* fix) const {
  const MlSolution direct = refineMaximumLikelihood(measurements, start, options_.ml);
  const bool nearly_flat = search_mirror && geometry.layout == AnchorLayout::kVolume &&
                           geometry.spread(2) < options_.mirror_check_flatness * geometry.spread(1);
  if (!nearly_flat) return direct;
  // The range cost is nearly symmetric about the anchors' best-fit plane, so the minimum
  // found may be the mirror image of the true one; the other minimum lies near the mirror
  // image of the first (the linear solution itself is often near the plane, so its mirror
  // would lead back into the same basin).
  const Eigen::Vector3d normal = geometry.axes.col(2);
  const Eigen::Vector3d mirrored_start =
      direct.position - 2.0 * normal * normal.dot(direct.position - geometry.centroid);
  MlSolution mirrored = refineMaximumLikelihood(measurements, mirrored_start, options_.ml);
  mirrored.iterations += direct.iterations;
  if ((mirrored.position - direct.position).norm() < 1e3 * options_.ml.step_tolerance) {
    return direct.chi2 <= mirrored.chi2 ? direct : mirrored;
  }
  const bool height_decides = std::abs(normal.z()) >= kMinNormalZForHeight;
  fix->mirror_ambiguous = std::abs(mirrored.chi2 - direct.chi2) < options_.mirror_ambiguity_chi2;
  // A height prior is an independent measurement: it picks the side even when the other
  // minimum fits better, because along the weak z an NLOS range can pull the fix into the
  // mirror basin and fit there (the residual test and consensus then work on the right side).
  // The last fix comes from the same kind of data, so it only settles ambiguous cases.
  const bool height_picks = prior.height && height_decides;
  if (!height_picks && !fix->mirror_ambiguous) {
    return direct.chi2 <= mirrored.chi2 ? direct : mirrored;
  }
  const int side =
      sideFromPrior(direct.position, mirrored.position, prior, height_decides, &fix->side_source);
  if (side >= 0) return side == 1 ? mirrored : direct;
  fix->side_source = SideSource::kLowerResidual;
  return direct.chi2 <= mirrored.chi2 ? direct : mirrored;
}

Fix Localizer::solveSubset(const std::vector<RangeMeasurement>& all, const std::vector<int>& subset,
                           const SidePrior& prior, bool search_mirror) const {
  Fix fix;
  fix.used = subset;
  std::vector<RangeMeasurement> measurements;
  std::vector<Eigen::Vector3d> anchors;
  measurements.reserve(subset.size());
  anchors.reserve(subset.size());
  for (int i : subset) {
    measurements.push_back(all[i]);
    anchors.push_back(all[i].anchor);
  }
  if (measurements.size() < 3) {
    fix.status = FixStatus::kTooFewAnchors;
    return fix;
  }
  const AnchorGeometry geometry = analyzeAnchorGeometry(anchors, options_.planarity_tolerance);
  fix.layout = geometry.layout;

  Eigen::Vector3d start;
  if (geometry.layout == AnchorLayout::kVolume) {
    const LinearSolution linear = solvePaperWls(measurements, geometry);
    if (!linear.valid) {
      fix.status = FixStatus::kNumericalFailure;
      return fix;
    }
    start = linear.position;
    fix.covariance = linear.covariance;  // kept by describe() for paper_wls
  } else if (geometry.layout == AnchorLayout::kCoplanar) {
    const PlanarSolution planar = solvePlanarWls(measurements, geometry);
    if (!planar.valid) {
      fix.status = FixStatus::kNumericalFailure;
      return fix;
    }
    const bool height_decides = std::abs(geometry.axes(2, 2)) >= kMinNormalZForHeight;
    int side = sideFromPrior(planar.candidates[0], planar.candidates[1], prior, height_decides,
                             &fix.side_source);
    if (side < 0) {
      if (!options_.assume_above_plane || !height_decides) {
        fix.status = FixStatus::kAmbiguousSide;
        return fix;
      }
      fix.side_source = SideSource::kAssumedAbove;  // candidates[0] is on the +z side
      side = 0;
    }
    start = planar.candidates[side];
  } else {
    fix.status = FixStatus::kCollinearAnchors;
    return fix;
  }

  fix.position = start;
  if (options_.method == SolverMethod::kMaximumLikelihood) {
    const MlSolution ml = refine(measurements, geometry, start, prior, search_mirror, &fix);
    fix.position = ml.position;
    fix.iterations = ml.iterations;
  }
  fix.chi2 = rangeChi2(measurements, fix.position);
  fix.dof = static_cast<int>(measurements.size()) - 3;
  fix.consistency_tested = fix.dof > 0;
  fix.status = fix.position.allFinite() ? FixStatus::kOk : FixStatus::kNumericalFailure;
  return fix;
}

void Localizer::describe(const std::vector<RangeMeasurement>& all, Fix* fix) const {
  std::vector<RangeMeasurement> measurements;
  std::vector<Eigen::Vector3d> anchors;
  for (int i : fix->used) {
    measurements.push_back(all[i]);
    anchors.push_back(all[i].anchor);
  }
  // The ML fix is efficient, so its covariance is the inverse Fisher information at the fix;
  // the paper's estimator keeps its own first-order covariance where it has one.
  if (options_.method == SolverMethod::kMaximumLikelihood || fix->layout != AnchorLayout::kVolume) {
    fix->covariance = cramerRaoBound(measurements, fix->position, options_.max_variance);
  }
  double sum_sq = 0.0;
  for (const auto& m : measurements) {
    const double e = (fix->position - m.anchor).norm() - m.range;
    sum_sq += e * e;
  }
  fix->residual_rms = std::sqrt(sum_sq / static_cast<double>(measurements.size()));
  fix->dop = dilutionOfPrecision(anchors, fix->position, options_.max_variance);
  if (!fix->covariance.allFinite() || !std::isfinite(fix->residual_rms) ||
      !std::isfinite(fix->dop.pdop)) {
    fix->status = FixStatus::kNumericalFailure;
  }
}

Fix Localizer::solve(const std::vector<RangeMeasurement>& measurements,
                     const SidePrior& prior) const {
  for (const auto& m : measurements) {
    if (!m.anchor.allFinite() || !(m.anchor.cwiseAbs().maxCoeff() <= kMaxCoordinate) ||
        !(std::abs(m.range) <= kMaxCoordinate) || !(m.sigma >= kMinSigma && m.sigma <= kMaxSigma)) {
      Fix invalid;
      invalid.status = FixStatus::kInvalidInput;
      return invalid;
    }
  }
  std::vector<int> subset(measurements.size());
  for (size_t i = 0; i < subset.size(); ++i) subset[i] = static_cast<int>(i);
  Fix fix = solveSubset(measurements, subset, prior, true);
  if (!options_.reject_outliers) {
    if (fix.ok()) describe(measurements, &fix);
    return fix;
  }

  const auto fails_test = [this](const Fix& f) {
    return f.consistency_tested && f.chi2 > chi2Threshold(f.dof, options_.outlier_threshold_sigma);
  };
  // Leave-one-out consensus: while the residual test fails, drop the range whose removal
  // leaves the most consistent subset. A subset must keep a redundant range (dof >= 1), or
  // it would pass any test and the choice would be arbitrary. Without a height prior,
  // candidates are ranked without the mirror search, which only the chosen subset gets.
  std::vector<int> rejected;
  while (fix.ok() && fails_test(fix) && static_cast<int>(rejected.size()) < options_.max_outliers &&
         static_cast<int>(subset.size()) - 1 - 3 >= 1) {
    Fix best;
    int best_index = -1;
    for (size_t k = 0; k < subset.size(); ++k) {
      std::vector<int> candidate = subset;
      candidate.erase(candidate.begin() + static_cast<long>(k));
      // With a height prior each candidate must be solved on the prior's side to be comparable.
      Fix f = solveSubset(measurements, candidate, prior, prior.height.has_value());
      if (f.ok() && f.dof >= 1 && (best_index < 0 || f.chi2 < best.chi2)) {
        best = std::move(f);
        best_index = subset[k];
      }
    }
    if (best_index < 0) break;
    rejected.push_back(best_index);
    subset = best.used;
    // With a height prior the best candidate was already solved with the mirror search.
    fix = prior.height ? std::move(best) : solveSubset(measurements, subset, prior, true);
  }
  fix.rejected = rejected;
  if (fix.ok()) describe(measurements, &fix);
  if (fix.ok() && fails_test(fix)) fix.status = FixStatus::kInconsistent;
  return fix;
}

}  // namespace uwb_localizer
