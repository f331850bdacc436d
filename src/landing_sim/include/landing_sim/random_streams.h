// One independent pseudo-random stream per noise source, all derived from the
// scenario seed, so that a trial is reproducible and changing one source (e.g. more
// UWB anchors) does not shift the noise of another.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace landing_sim {

enum class RngStream : std::uint32_t {
  kWind = 1,
  kUwbVehicleTag,
  kUwbPadTag,
  kDrift,
  kVelocityNoise,
  kRangefinder,
  kCameraNoise,
};

template <typename Engine = std::mt19937_64>
Engine makeRng(std::uint64_t seed, RngStream stream) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(stream)};
  return Engine(seq);
}

// Exact discretisation of a first-order Gauss-Markov process with steady standard
// deviation sigma and correlation time tau: x' = -x / tau + white noise.
class GaussMarkov {
 public:
  GaussMarkov(double sigma, double tau) : sigma_(sigma), tau_(tau) {}
  template <typename Rng>
  double step(double dt, Rng& rng) {
    const double phi = std::exp(-dt / tau_);
    value_ = phi * value_ + sigma_ * std::sqrt(1.0 - phi * phi) * normal_(rng);
    return value_;
  }
  double value() const { return value_; }

 private:
  double sigma_;
  double tau_;
  double value_ = 0.0;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace landing_sim
