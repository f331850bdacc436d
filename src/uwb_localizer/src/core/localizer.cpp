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
    case SideSource::kLikelihood:
      return "likelihood";
    case SideSource::kRejectedHeight:
      return "the height (left out of the fit)";
    case SideSource::kPlaneSide:
      return "plane_side (a tie)";
    case SideSource::kLastFix:
      return "last fix (a tie)";
    case SideSource::kLowerResidual:
      return "lower residual (a tie, nothing else to decide)";
  }
  return "unknown";
}

bool parsePlaneSide(const std::string& name, PlaneSide* side) {
  if (name == "above") {
    *side = PlaneSide::kAbove;
  } else if (name == "below") {
    *side = PlaneSide::kBelow;
  } else if (name == "either") {
    *side = PlaneSide::kEither;
  } else {
    return false;
  }
  return true;
}

const char* toString(PlaneSide side) {
  switch (side) {
    case PlaneSide::kAbove:
      return "above";
    case PlaneSide::kBelow:
      return "below";
    case PlaneSide::kEither:
      return "either";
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

// The anchors' plane normal, oriented to +z (a vertical plane keeps its sign).
Eigen::Vector3d upwardNormal(const AnchorGeometry& geometry) {
  const Eigen::Vector3d normal = geometry.axes.col(2);
  return normal.z() < 0.0 ? Eigen::Vector3d(-normal) : normal;
}

}  // namespace

int Localizer::chooseSide(const Eigen::Vector3d& a, double chi2_a, const Eigen::Vector3d& b,
                          double chi2_b, const AnchorGeometry& geometry, const FixAiding& aiding,
                          bool height_hint, bool allow_residual, Fix* fix) const {
  const Eigen::Vector3d normal = upwardNormal(geometry);
  fix->mirror_ambiguous = std::abs(chi2_a - chi2_b) < options_.mirror_ambiguity_chi2;
  // A height the consensus left out disagrees with the ranges by decimetres (a rangefinder
  // over a box), not by the metres between two mirror sides, so it still names the side -
  // before the ranges' own likelihood, which one NLOS range can turn along the weak z.
  if (height_hint && normal.z() >= kMinNormalZForHeight) {
    fix->side_source = SideSource::kRejectedHeight;
    const double h = aiding.height->z;
    return std::abs(b.z() - h) < std::abs(a.z() - h) ? 1 : 0;
  }
  // Otherwise the likelihood: it holds the height when one is fused, so a height picks the
  // side as firmly as its sigma allows (an NLOS range that pulls the fix into the mirror
  // basin along the weak z pays the height's residual there).
  if (!fix->mirror_ambiguous) {
    fix->side_source = SideSource::kLikelihood;
    return chi2_b < chi2_a ? 1 : 0;
  }
  // A tie: the half-space the tag is known to be in, when the plane has an above and below.
  if (options_.plane_side != PlaneSide::kEither && normal.z() >= kMinNormalZForHeight) {
    fix->side_source = SideSource::kPlaneSide;
    const bool b_higher = normal.dot(b - a) > 0.0;
    return (options_.plane_side == PlaneSide::kAbove) == b_higher ? 1 : 0;
  }
  // Only then the previous fix: it comes from the same kind of ranges, so it must not
  // carry a side into epochs that can tell (a wrong side once would stick).
  if (aiding.last_position) {
    fix->side_source = SideSource::kLastFix;
    return (b - *aiding.last_position).norm() < (a - *aiding.last_position).norm() ? 1 : 0;
  }
  if (!allow_residual) return -1;
  fix->side_source = SideSource::kLowerResidual;
  return chi2_b < chi2_a ? 1 : 0;
}

Fix Localizer::solveSubset(const std::vector<RangeMeasurement>& all, const std::vector<int>& subset,
                           const FixAiding& aiding, bool use_height) const {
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
  const HeightMeasurement* height = use_height && aiding.height ? &*aiding.height : nullptr;
  fix.height_used = height != nullptr;
  if (measurements.size() < 3) {
    fix.status = FixStatus::kTooFewAnchors;
    return fix;
  }
  const AnchorGeometry geometry = analyzeAnchorGeometry(anchors, options_.planarity_tolerance);
  fix.layout = geometry.layout;

  // One start, or two mirrored ones for coplanar anchors.
  Eigen::Vector3d starts[2];
  bool mirrored_starts = false;
  if (geometry.layout == AnchorLayout::kVolume) {
    const LinearSolution linear = solvePaperWls(measurements, geometry);
    if (!linear.valid) {
      fix.status = FixStatus::kNumericalFailure;
      return fix;
    }
    starts[0] = linear.position;
    fix.covariance = linear.covariance;  // kept by describe() for paper_wls
  } else if (geometry.layout == AnchorLayout::kCoplanar) {
    const PlanarSolution planar = solvePlanarWls(measurements, geometry);
    if (!planar.valid) {
      fix.status = FixStatus::kNumericalFailure;
      return fix;
    }
    starts[0] = planar.candidates[0];
    starts[1] = planar.candidates[1];
    mirrored_starts = true;
  } else {
    fix.status = FixStatus::kCollinearAnchors;
    return fix;
  }
  const bool nearly_flat = geometry.layout == AnchorLayout::kVolume &&
                           geometry.spread(2) < options_.mirror_check_flatness * geometry.spread(1);

  Eigen::Vector3d candidates[2] = {starts[0], starts[1]};
  double chi2s[2] = {rangeChi2(measurements, starts[0], height), 0.0};
  bool two_sides = mirrored_starts;
  if (mirrored_starts) chi2s[1] = rangeChi2(measurements, starts[1], height);
  if (options_.method == SolverMethod::kMaximumLikelihood) {
    const MlSolution first = refineMaximumLikelihood(measurements, starts[0], options_.ml, height);
    candidates[0] = first.position;
    chi2s[0] = first.chi2;
    fix.iterations = first.iterations;
    if (nearly_flat) {
      // The range cost is nearly symmetric about the anchors' best-fit plane, so the minimum
      // found may be the mirror image of the true one; the other minimum lies near the mirror
      // image of the first (the linear solution itself is often near the plane, so its
      // mirror would lead back into the same basin).
      const Eigen::Vector3d normal = geometry.axes.col(2);
      starts[1] = first.position - 2.0 * normal * normal.dot(first.position - geometry.centroid);
      two_sides = true;
    }
    if (two_sides) {
      const MlSolution second =
          refineMaximumLikelihood(measurements, starts[1], options_.ml, height);
      candidates[1] = second.position;
      chi2s[1] = second.chi2;
      fix.iterations += second.iterations;
      // Both starts led to one minimum: the tag in the plane, or a height that left the
      // mirror side no minimum at all (then the likelihood decided).
      if ((second.position - first.position).norm() < 1e3 * options_.ml.step_tolerance) {
        two_sides = false;
        if (height) fix.side_source = SideSource::kLikelihood;
        if (second.chi2 < first.chi2) {
          candidates[0] = second.position;
          chi2s[0] = second.chi2;
        }
      }
    }
  }
  int side = 0;
  if (two_sides) {
    side = chooseSide(candidates[0], chi2s[0], candidates[1], chi2s[1], geometry, aiding,
                      !height && aiding.height.has_value(), nearly_flat, &fix);
    if (side < 0) {
      fix.status = FixStatus::kAmbiguousSide;
      return fix;
    }
  }
  fix.position = candidates[side];
  fix.chi2 = chi2s[side];
  fix.dof = static_cast<int>(measurements.size()) + (height ? 1 : 0) - 3;
  fix.consistency_tested = fix.dof > 0;
  fix.status = fix.position.allFinite() ? FixStatus::kOk : FixStatus::kNumericalFailure;
  return fix;
}

void Localizer::describe(const std::vector<RangeMeasurement>& all, const FixAiding& aiding,
                         Fix* fix) const {
  std::vector<RangeMeasurement> measurements;
  std::vector<Eigen::Vector3d> anchors;
  for (int i : fix->used) {
    measurements.push_back(all[i]);
    anchors.push_back(all[i].anchor);
  }
  // The ML fix is efficient, so its covariance is the inverse Fisher information at the fix
  // (the ranges' and the height's); the paper's estimator keeps its own first-order
  // covariance where it has one.
  if (options_.method == SolverMethod::kMaximumLikelihood || fix->layout != AnchorLayout::kVolume) {
    Eigen::Matrix3d information = fisherInformation(measurements, fix->position);
    if (fix->height_used) information(2, 2) += 1.0 / (aiding.height->sigma * aiding.height->sigma);
    fix->covariance = boundedInverse(information, options_.max_variance);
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
                     const FixAiding& aiding) const {
  Fix invalid;
  invalid.status = FixStatus::kInvalidInput;
  for (const auto& m : measurements) {
    if (!m.anchor.allFinite() || !(m.anchor.cwiseAbs().maxCoeff() <= kMaxCoordinate) ||
        !(std::abs(m.range) <= kMaxCoordinate) || !(m.sigma >= kMinSigma && m.sigma <= kMaxSigma)) {
      return invalid;
    }
  }
  if (aiding.height &&
      (!(std::abs(aiding.height->z) <= kMaxCoordinate) ||
       !(aiding.height->sigma >= kMinSigma && aiding.height->sigma <= kMaxSigma))) {
    return invalid;
  }
  if (aiding.last_position && !(aiding.last_position->cwiseAbs().maxCoeff() <= kMaxCoordinate)) {
    return invalid;
  }
  const bool has_height = aiding.height.has_value();
  std::vector<int> subset(measurements.size());
  for (size_t i = 0; i < subset.size(); ++i) subset[i] = static_cast<int>(i);
  Fix fix = solveSubset(measurements, subset, aiding, has_height);
  if (!options_.reject_outliers) {
    if (fix.ok()) describe(measurements, aiding, &fix);
    return fix;
  }

  const auto fails_test = [this](const Fix& f) {
    return f.consistency_tested && f.chi2 > chi2Threshold(f.dof, options_.outlier_threshold_sigma);
  };
  // Leave-one-out consensus: while the residual test fails, drop the measurement (a range,
  // or the height: a rangefinder over something other than the known ground) whose removal
  // leaves the most consistent subset. A subset must keep a redundant measurement (dof >= 1),
  // or it would pass any test and the choice would be arbitrary. Every candidate has the
  // same dof, so their chi-squares compare.
  std::vector<int> rejected;
  bool height_rejected = false;
  const auto rejections = [&] {
    return static_cast<int>(rejected.size()) + (height_rejected ? 1 : 0);
  };
  while (fix.ok() && fails_test(fix) && rejections() < options_.max_outliers && fix.dof - 1 >= 1) {
    Fix best;
    int best_index = -1;  // a range's index, or kHeight
    constexpr int kHeight = -2;
    const bool height_in = fix.height_used;
    for (size_t k = 0; k < subset.size(); ++k) {
      std::vector<int> candidate = subset;
      candidate.erase(candidate.begin() + static_cast<long>(k));
      Fix f = solveSubset(measurements, candidate, aiding, height_in);
      if (f.ok() && f.dof >= 1 && (best_index == -1 || f.chi2 < best.chi2)) {
        best = std::move(f);
        best_index = subset[k];
      }
    }
    if (height_in) {
      Fix f = solveSubset(measurements, subset, aiding, false);
      if (f.ok() && f.dof >= 1 && (best_index == -1 || f.chi2 < best.chi2)) {
        best = std::move(f);
        best_index = kHeight;
      }
    }
    if (best_index == -1) break;
    if (best_index == kHeight) {
      height_rejected = true;
    } else {
      rejected.push_back(best_index);
    }
    subset = best.used;
    fix = std::move(best);
  }
  fix.rejected = rejected;
  fix.height_rejected = height_rejected;
  if (fix.ok()) describe(measurements, aiding, &fix);
  if (fix.ok() && fails_test(fix)) fix.status = FixStatus::kInconsistent;
  return fix;
}

}  // namespace uwb_localizer
