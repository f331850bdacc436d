#include "uwb_localizer/fix_pipeline.h"

#include <cmath>
#include <set>

#include "uwb_localizer/anchor_geometry.h"

namespace uwb_localizer {

namespace {

Eigen::VectorXd calibratedBiases(const std::vector<Anchor>& anchors) {
  Eigen::VectorXd b(anchors.size());
  for (size_t i = 0; i < anchors.size(); ++i) b(static_cast<long>(i)) = anchors[i].bias;
  return b;
}

}  // namespace

std::string validateAnchors(const std::vector<Anchor>& anchors, double planarity_tolerance,
                            const std::string& source) {
  const std::string in = " in " + source;
  std::set<std::string> ids;
  std::vector<Eigen::Vector3d> positions;
  for (const auto& a : anchors) {
    if (a.id.empty()) return "an anchor" + in + " has an empty id";
    if (!ids.insert(a.id).second) return "anchor '" + a.id + "'" + in + " is listed twice";
    if (!a.position.allFinite() || !(a.position.cwiseAbs().maxCoeff() <= kMaxCoordinate)) {
      return "anchor '" + a.id + "'" + in + " has a non-finite or absurd position";
    }
    if (!std::isfinite(a.bias) || std::abs(a.bias) > kMaxCoordinate) {
      return "anchor '" + a.id + "'" + in + " has a non-finite or absurd bias";
    }
    positions.push_back(a.position);
  }
  const AnchorGeometry geometry = analyzeAnchorGeometry(positions, planarity_tolerance);
  if (anchors.size() < 3 || geometry.layout == AnchorLayout::kCollinear ||
      geometry.layout == AnchorLayout::kSinglePoint) {
    return "the " + std::to_string(anchors.size()) + " anchors" + in + " are " +
           (anchors.size() < 3 ? "too few" : toString(geometry.layout)) +
           ": a tag position cannot be determined (need >= 3 anchors not on one line, >= 4 "
           "not in one plane for a full fix)";
  }
  return "";
}

FixPipeline::FixPipeline(std::vector<Anchor> anchors, const PipelineOptions& options)
    : anchors_(std::move(anchors)),
      options_(options),
      localizer_(options.localizer),
      biases_(calibratedBiases(anchors_), options.bias),
      smoother_(options.smoother) {
  for (size_t i = 0; i < anchors_.size(); ++i) index_[anchors_[i].id] = static_cast<int>(i);
}

void FixPipeline::reset() {
  last_fix_.reset();
  height_.reset();
  smoother_.reset();
  biases_.reset();
  noise_chi2_ = noise_dof_ = 0.0;
  noise_timed_ = false;
}

void FixPipeline::setHeight(double stamp, const HeightMeasurement& height) {
  height_ = height;
  height_stamp_ = stamp;
}

double FixPipeline::noiseFactor() const {
  if (!options_.adapt_range_noise || noise_dof_ < options_.noise_min_dof) return 1.0;
  // Only ever inflated: the residuals do not see the part of the error the position absorbs,
  // nor multipath that varies slowly along the path (on the trolley data the fix error is
  // mostly such, 0.11 m of 1 s means against 0.03 m within each second), so residuals
  // quieter than the configured sigma do not make the fix better than it.
  return std::max(1.0, noise_chi2_ / noise_dof_);
}

WhitenedEpoch FixPipeline::whiten(const std::vector<RangeMeasurement>& measurements,
                                  const std::vector<double>& range_sigmas,
                                  const std::vector<int>& anchor_of, const FixAiding& aiding,
                                  const Fix& fix) const {
  const int rows = static_cast<int>(fix.used.size()) + (fix.height_used ? 1 : 0);
  WhitenedEpoch epoch;
  epoch.jacobian = Eigen::MatrixXd::Zero(rows, 3);
  epoch.residuals = Eigen::VectorXd::Zero(rows);
  int k = 0;
  for (int i : fix.used) {
    const RangeMeasurement& m = measurements[i];
    const double sigma = range_sigmas[i];  // the range's own noise, without the bias' share
    const Eigen::Vector3d d = fix.position - m.anchor;
    const double norm = d.norm();
    if (norm > 1e-9) epoch.jacobian.row(k) = d.transpose() / (norm * sigma);
    epoch.residuals(k) = (m.range - norm) / sigma;
    epoch.anchors.push_back(anchor_of[i]);
    epoch.sigmas.push_back(sigma);
    ++k;
  }
  if (fix.height_used) {
    const HeightMeasurement& h = *aiding.height;
    epoch.jacobian(k, 2) = 1.0 / h.sigma;
    epoch.residuals(k) = (h.z - fix.position.z()) / h.sigma;
    epoch.anchors.push_back(-1);
    epoch.sigmas.push_back(h.sigma);
  }
  return epoch;
}

EpochResult FixPipeline::process(double stamp, const std::vector<RawRange>& ranges) {
  EpochResult out;
  std::map<std::string, int> occurrences;
  for (const auto& r : ranges) ++occurrences[r.anchor_id];
  std::vector<RangeMeasurement> measurements;
  std::vector<double> range_sigmas;
  std::vector<int> anchor_of;
  std::vector<std::string> ids;
  for (const auto& r : ranges) {
    const auto anchor = index_.find(r.anchor_id);
    const char* reason = nullptr;
    const RangeCheck check = checkRange(r.range, r.range_std, options_.max_range);
    if (anchor == index_.end()) {
      reason = "unknown anchor id";
    } else if (occurrences[r.anchor_id] > 1) {
      // Which of the copies is right cannot be told: none is used.
      reason = "duplicate anchor id";
    } else if (check != RangeCheck::kOk) {
      reason = toString(check);
    }
    if (reason) {
      out.dropped.add(reason, r.anchor_id, r.range);
      continue;
    }
    RangeMeasurement m;
    m.anchor = anchors_[anchor->second].position;
    // The bias the estimator holds (the calibrated one when estimation is off).
    m.range = r.range - biases_.bias(anchor->second);
    const double sigma = r.range_std > 0.0 ? r.range_std : options_.default_range_std;
    // The fit weighs a range by its noise and what is not yet known of its bias: before
    // the biases are learnt, ranges 0.1-0.3 m long must not outvote a height measurement
    // (the outlier test would drop the height and the fix would climb off the anchors'
    // plane), and as the biases are learnt the weights return to the noise alone.
    const double bias_variance =
        options_.estimate_range_bias ? std::pow(biases_.stddev(anchor->second), 2) : 0.0;
    m.sigma = std::sqrt(sigma * sigma + bias_variance);
    measurements.push_back(m);
    range_sigmas.push_back(sigma);
    anchor_of.push_back(anchor->second);
    ids.push_back(r.anchor_id);
  }
  out.usable = measurements.size();

  FixAiding aiding;
  if (height_ && std::abs(stamp - height_stamp_) <= options_.height_timeout) {
    aiding.height = height_;
  } else if (options_.static_height) {
    aiding.height = options_.static_height;
  }
  if (last_fix_ && stamp - last_fix_stamp_ <= options_.last_fix_timeout) {
    aiding.last_position = last_fix_;
  }
  out.fix = localizer_.solve(measurements, aiding);
  for (int i : out.fix.used) out.used_ids.push_back(ids[i]);
  for (int i : out.fix.rejected) out.rejected_ids.push_back(ids[i]);
  if (!out.fix.ok()) return out;

  const WhitenedEpoch epoch = whiten(measurements, range_sigmas, anchor_of, aiding, out.fix);
  if (options_.adapt_range_noise && out.fix.dof > 0) {
    // Exponential average of chi2 and dof: their ratio is the variance factor the residuals
    // show against the configured sigmas.
    const double decay = noise_timed_ && stamp > noise_stamp_
                             ? std::exp(-(stamp - noise_stamp_) / options_.noise_time_constant)
                             : 1.0;
    noise_chi2_ = decay * noise_chi2_ + out.fix.chi2;
    noise_dof_ = decay * noise_dof_ + out.fix.dof;
    noise_stamp_ = stamp;
    noise_timed_ = true;
  }
  // With the biases estimated, the fix's covariance holds their uncertainty through the
  // ranges' weights above.
  const Eigen::Matrix3d covariance = noiseFactor() * out.fix.covariance;
  if (options_.estimate_range_bias) {
    biases_.predict(stamp);
    biases_.update(epoch);
  }
  out.position = out.fix.position;
  out.covariance = covariance;
  if (options_.smoothing && smoother_.update(stamp, out.position, out.covariance)) {
    out.position = smoother_.position();
    out.covariance = smoother_.positionCovariance();
  }
  out.published = true;
  last_fix_ = out.fix.position;
  last_fix_stamp_ = stamp;
  return out;
}

}  // namespace uwb_localizer
