#include "run/sensors.hpp"

#include <cmath>

namespace uuvtrack::sim {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
}  // namespace

std::uint64_t splitMixHash(std::uint64_t z) {
  z = (z ^ (z >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27U)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31U);
}

std::uint64_t SplitMix64::next() {
  state_ += 0x9e3779b97f4a7c15ULL;
  return splitMixHash(state_);
}

double SplitMix64::uniform() { return static_cast<double>(next() >> 11U) * 0x1.0p-53; }

double SplitMix64::uniform(double a, double b) { return a + (b - a) * uniform(); }

double SplitMix64::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u1 = uniform();
  while (u1 <= 0) u1 = uniform();
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(kTwoPi * u2);
  has_spare_ = true;
  return r * std::cos(kTwoPi * u2);
}

SensorModel::SensorModel(const SensorParams& params, SplitMix64 noise, SplitMix64 dropout)
    : p_(params),
      noise_(noise),
      dropout_(dropout),
      noisy_(!params.noise_eta.isZero(0) || !params.noise_nu.isZero(0)),
      line_(static_cast<std::size_t>(params.delay) + 1, Vector12<double>::Zero()) {}

SensorModel SensorModel::fromSeed(const SensorParams& params) {
  const auto seed = static_cast<std::uint64_t>(params.seed);
  // Two independent streams, so that the noise does not depend on whether samples drop.
  return SensorModel(params, SplitMix64(splitMixHash(splitMixHash(seed) ^ 1U)),
                     SplitMix64(splitMixHash(splitMixHash(seed) ^ 2U)));
}

void SensorModel::apply(Vec6& eta, Vec6& nu) {
  // Delay line: slot head_ takes this sample; the oldest slot is `delay` samples back. Until
  // the line is full the first sample stands in for the ones before t = 0.
  const std::size_t n = line_.size();
  Vector12<double> now;
  now << eta, nu;
  if (samples_ == 0)
    for (Vector12<double>& slot : line_) slot = now;
  line_[head_] = now;
  head_ = (head_ + 1) % n;
  const Vector12<double>& delayed = line_[head_];  // written n - 1 = delay samples ago
  eta = delayed.head<6>() + p_.bias_eta;
  nu = delayed.tail<6>() + p_.bias_nu;
  if (noisy_)
    for (int i = 0; i < 6; ++i) {
      eta(i) += p_.noise_eta(i) * noise_.normal();
      nu(i) += p_.noise_nu(i) * noise_.normal();
    }
  const bool lost = p_.dropout > 0 && dropout_.uniform() < p_.dropout && samples_ > 0;
  ++samples_;
  if (lost) {
    ++dropped_;
    eta = held_.head<6>();
    nu = held_.tail<6>();
    return;
  }
  held_ << eta, nu;
}

}  // namespace uuvtrack::sim
