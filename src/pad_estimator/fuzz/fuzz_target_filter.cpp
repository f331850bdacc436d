// libFuzzer target (built and run by scripts/fuzz, not by catkin): a fuzzed valid
// FilterConfig and a sequence of vehicle velocities, detections, expiries, predictions and
// resets with random stamps (gaps, duplicates, out of order, NaN, inf, huge), outlying
// positions and covariances that may be NaN, negative, non-symmetric or indefinite. Any
// crash, sanitizer report or broken invariant aborts:
//  - a result name exists for every result;
//  - after expire(now) (as the nodelet calls it), predict(now) for a finite now gives a
//    finite state whose covariance has a non-negative diagonal;
//  - predict() is true exactly when initialised(); confirmed() only when initialised().
// Built with -DFUZZ_TRACE (scripts/fuzz does not) it prints every call, to turn a crash
// input into a regression test.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "pad_estimator/target_filter.h"

#ifdef FUZZ_TRACE
#define TRACE(...) std::fprintf(stderr, __VA_ARGS__)
#else
#define TRACE(...) (void)0
#endif

namespace {

using pad_estimator::FilterConfig;
using pad_estimator::FilterState;
using pad_estimator::PositionMeasurement;
using pad_estimator::TargetFilter;

[[noreturn]] void fail(const char* what, double t) {
  std::fprintf(stderr, "fuzz_target_filter: invariant broken at t = %.17g: %s\n", t, what);
  std::abort();
}

double anyValue(FuzzedDataProvider& in, double scale) {
  switch (in.ConsumeIntegralInRange<int>(0, 9)) {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return in.ConsumeBool() ? INFINITY : -INFINITY;
    case 2:
      return in.ConsumeFloatingPoint<double>();
    case 3: {
      const uint64_t bits = in.ConsumeIntegral<uint64_t>();
      double v;
      std::memcpy(&v, &bits, sizeof v);
      return v;
    }
    case 4:
      return 0.0;
    default:
      return in.ConsumeFloatingPointInRange<double>(-scale, scale);
  }
}

double realistic(FuzzedDataProvider& in, double scale, bool wild) {
  return wild && in.ConsumeIntegralInRange<int>(0, 7) == 0
             ? anyValue(in, scale)
             : in.ConsumeFloatingPointInRange<double>(-scale, scale);
}

void check(const TargetFilter& filter, double now) {
  FilterState s;
  const bool have = filter.predict(now, &s);
  if (have != filter.initialised()) fail("predict() disagrees with initialised()", now);
  if (filter.confirmed() && !filter.initialised()) fail("confirmed without an estimate", now);
  if (!have) return;
  if (!s.x.allFinite()) fail("non-finite state", now);
  if (!s.P.allFinite()) fail("non-finite covariance", now);
  if (s.P.diagonal().minCoeff() < 0.0) fail("negative variance", now);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  FilterConfig config;
  config.accel_noise = in.ConsumeFloatingPointInRange<double>(1e-3, 10.0);
  config.pad_accel_std = in.ConsumeBool() ? 0.0 : in.ConsumeFloatingPointInRange<double>(0.0, 5.0);
  config.pad_accel_tau_s = in.ConsumeFloatingPointInRange<double>(0.05, 10.0);
  config.initial_velocity_std = in.ConsumeFloatingPointInRange<double>(1e-2, 10.0);
  config.gate_chi2 = in.ConsumeFloatingPointInRange<double>(0.1, 100.0);
  config.max_rejections = in.ConsumeIntegralInRange<int>(1, 10);
  config.history_s = in.ConsumeFloatingPointInRange<double>(0.01, 3.0);  // default 1.5
  config.reset_timeout_s = in.ConsumeFloatingPointInRange<double>(0.01, 10.0);
  config.pad_yaw_rate_std =
      in.ConsumeBool() ? 0.0 : in.ConsumeFloatingPointInRange<double>(0.0, 10.0);
  config.pad_yaw_rate_tau_s = in.ConsumeFloatingPointInRange<double>(0.05, 100.0);
  config.maneuver_switch_s =
      in.ConsumeBool() ? 0.0 : in.ConsumeFloatingPointInRange<double>(0.01, 100.0);
  config.steady_accel_noise = in.ConsumeFloatingPointInRange<double>(1e-4, 10.0);
  config.sway_models = in.ConsumeIntegralInRange<int>(0, 6);
  config.sway_period_min_s = in.ConsumeFloatingPointInRange<double>(0.1, 30.0);
  config.sway_period_max_s = in.ConsumeFloatingPointInRange<double>(0.1, 60.0);
  config.sway_accel_std = in.ConsumeFloatingPointInRange<double>(1e-3, 100.0);
  config.sway_damping = in.ConsumeFloatingPointInRange<double>(1e-3, 0.999);
  // 0 (no confirmation) or up to the history, so that every history_s stays reachable.
  config.confirm_window_s =
      in.ConsumeBool() ? 0.0 : in.ConsumeFloatingPointInRange<double>(0.0, config.history_s);
  if (!config.invalidReason().empty()) return 0;  // the nodelet refuses to start
  TRACE(
      "config accel_noise %.17g pad_accel_std %.17g tau %.17g v0 %.17g gate %.17g rej %d "
      "history %.17g reset %.17g yaw_rate_std %.17g tau %.17g switch %.17g sway %d %.17g-%.17g "
      "std %.17g zeta %.17g confirm %.17g\n",
      config.accel_noise, config.pad_accel_std, config.pad_accel_tau_s, config.initial_velocity_std,
      config.gate_chi2, config.max_rejections, config.history_s, config.reset_timeout_s,
      config.pad_yaw_rate_std, config.pad_yaw_rate_tau_s, config.maneuver_switch_s,
      config.sway_models, config.sway_period_min_s, config.sway_period_max_s, config.sway_accel_std,
      config.sway_damping, config.confirm_window_s);
  TargetFilter filter(config);
  const bool wild = in.ConsumeBool();  // also non-physical values

  // ROS time is ~1.7e9 s; simulated time starts at 0.
  double t = in.ConsumeBool() ? 1.7e9 + in.ConsumeFloatingPointInRange<double>(0, 1e6)
                              : in.ConsumeFloatingPointInRange<double>(0, 100);
  const int steps = in.ConsumeIntegralInRange<int>(1, 80);
  for (int k = 0; k < steps && in.remaining_bytes() > 0; ++k) {
    // The next stamp: mostly forward by a camera/IMU period, sometimes a gap, a step back
    // (out of order), a repeat, or a non-finite / absurd stamp.
    double stamp = t;
    switch (in.ConsumeIntegralInRange<int>(0, 9)) {
      case 0:
        stamp = t - in.ConsumeFloatingPointInRange<double>(0.0, 3.0);  // out of order
        break;
      case 1:
        stamp = t + in.ConsumeFloatingPointInRange<double>(0.5, 20.0);  // gap
        break;
      case 2:
        break;  // duplicate
      case 3:
        stamp = wild ? anyValue(in, 1e10) : t + 0.01;
        break;
      default:
        stamp = t + in.ConsumeFloatingPointInRange<double>(0.001, 0.2);
    }
    if (std::isfinite(stamp) && std::abs(stamp) < 1e12 && stamp > t) t = stamp;
    switch (in.ConsumeIntegralInRange<int>(0, 9)) {
      case 0:
      case 1:
      case 2: {
        const Eigen::Vector3d v(realistic(in, 10.0, wild), realistic(in, 10.0, wild),
                                realistic(in, 3.0, wild));
        TRACE("velocity %.17g  %.17g %.17g %.17g\n", stamp, v.x(), v.y(), v.z());
        filter.addVehicleVelocity(stamp, v);
        break;
      }
      case 3:
        TRACE("clearVehicleVelocity\n");
        filter.clearVehicleVelocity();
        break;
      case 4:
        if (in.ConsumeIntegralInRange<int>(0, 7) == 0) {
          TRACE("reset\n");
          filter.reset();
        }
        break;
      default: {
        PositionMeasurement m;
        m.stamp = stamp;
        m.position = Eigen::Vector3d(realistic(in, 20.0, wild), realistic(in, 20.0, wild),
                                     realistic(in, 20.0, wild));
        if (in.ConsumeIntegralInRange<int>(0, 9) == 0) m.position *= 1e3;  // outlier
        const double sigma = in.ConsumeFloatingPointInRange<double>(1e-4, 2.0);
        m.covariance = Eigen::Matrix3d::Identity() * sigma * sigma;
        switch (in.ConsumeIntegralInRange<int>(0, 5)) {
          case 0:  // any entries: NaN, negative, non-symmetric
            for (int i = 0; i < 9; ++i) m.covariance(i / 3, i % 3) = anyValue(in, 1.0);
            break;
          case 1: {  // symmetric, positive diagonal, possibly indefinite
            const double c = in.ConsumeFloatingPointInRange<double>(-3.0, 3.0) * sigma * sigma;
            m.covariance(0, 1) = m.covariance(1, 0) = c;
            m.covariance(1, 2) = m.covariance(2, 1) = -c;
            break;
          }
          case 2:  // anisotropic
            m.covariance(2, 2) *= in.ConsumeFloatingPointInRange<double>(1e-6, 1e6);
            break;
          default:
            break;
        }
        if (in.ConsumeBool()) {  // a heading, sometimes absurd
          m.has_yaw = true;
          m.yaw = realistic(in, 10.0, wild);
          m.yaw_variance = wild && in.ConsumeBool()
                               ? anyValue(in, 10.0)
                               : in.ConsumeFloatingPointInRange<double>(1e-8, 1.0);
        }
        const TargetFilter::Result r = filter.addMeasurement(m);
        TRACE("measurement %.17g  %.17g %.17g %.17g  yaw %d %.17g %.17g  cov", m.stamp,
              m.position.x(), m.position.y(), m.position.z(), m.has_yaw, m.yaw, m.yaw_variance);
        for (int i = 0; i < 9; ++i) TRACE(" %.17g", m.covariance(i / 3, i % 3));
        TRACE("  -> %s\n", TargetFilter::name(r));
        if (std::strcmp(TargetFilter::name(r), "?") == 0) fail("unnamed result", t);
      }
    }
    if (filter.expire(t)) TRACE("expired at %.17g\n", t);
    check(filter, t);
    (void)filter.lastFusedStamp();
    (void)filter.newestVehicleVelocity();
  }
  return 0;
}
