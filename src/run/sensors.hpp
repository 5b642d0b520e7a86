#pragma once
/// \file
/// What the controller measures: the one sensor model of `uuvsim run` (a scenario's
/// `sensors:` section) and `uuvsim montecarlo` (its measurement noise). Host-only.
///
/// Per control sample, in this order: the true state is delayed by `delay` whole samples,
/// the bias is added, then Gaussian noise, and with probability `dropout` the sample is lost
/// and the controller is given the last measurement that did arrive (sample and hold; the
/// controller still runs on its clock). docs/simulator.md, "Sensors".
#include <cstdint>
#include <vector>

#include "config/scenario.hpp"

namespace uuvtrack::sim {

/// SplitMix64 (Steele, Lea, Flood 2014): small, fast, and fully specified, so the draws are
/// the same with every compiler and standard library (std:: distributions are not).
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  double uniform();  ///< [0, 1), 53 bits
  double uniform(double a, double b);
  double normal();  ///< standard normal (Box-Muller, both values used)

 private:
  std::uint64_t state_;
  bool has_spare_ = false;
  double spare_ = 0;
};

/// The finaliser of SplitMix64: a bijective 64-bit mix, to derive seeds of streams.
std::uint64_t splitMixHash(std::uint64_t z);

/// A measurement chain that changes the state the controller is given per sample: one
/// SensorModel per run, apply() called once per control sample, in time order.
class SensorModel {
 public:
  /// `noise` draws the Gaussian noise (12 normals per sample, eta_i then nu_i for
  /// i = 0..5, only when some sigma is non-zero), `dropout` the losses (one uniform per
  /// sample, only when the probability is non-zero).
  SensorModel(const SensorParams& params, SplitMix64 noise, SplitMix64 dropout);

  /// The generators of a scenario's `sensors.seed`: the same for every controller, so that
  /// the controllers of one scenario see the same noise, bias, delay and losses.
  static SensorModel fromSeed(const SensorParams& params);

  /// Replaces (eta, nu), the true state at this sample, by what the controller measures.
  void apply(Vec6& eta, Vec6& nu);

  /// Samples lost so far.
  std::uint64_t dropped() const { return dropped_; }

 private:
  SensorParams p_;
  SplitMix64 noise_, dropout_;
  bool noisy_ = false;
  std::vector<Vector12<double>> line_;  ///< delay line of the true states, circular
  std::size_t head_ = 0;                ///< next slot of line_
  std::uint64_t samples_ = 0, dropped_ = 0;
  Vector12<double> held_ = Vector12<double>::Zero();  ///< the last measurement delivered
};

}  // namespace uuvtrack::sim
