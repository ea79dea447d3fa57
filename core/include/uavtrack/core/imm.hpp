#pragma once
// Interacting multiple models (IMM) over the three modes of CtCartesian: straight, turning and
// manoeuvring, each an EKF over the same seven states. Each scan the modes' estimates are mixed by
// a Markov chain of mode switches (mean time in a mode: *_s), each mode predicts with its own
// motion, the measurement updates all of them, and the modes' probabilities follow how well each
// predicted it. The estimate is the mixture's mean and covariance. A straight flight is then
// tracked as constant velocity (the turn rate held at zero, not wandering with noise when the
// points are few), a turn by the turning mode, and a hard stop, reversal or dash by the
// manoeuvring mode's larger acceleration, without a fixed compromise between them.

#include <array>
#include <string>

#include "uavtrack/core/config_error.hpp"
#include "uavtrack/core/ct_cartesian.hpp"
#include "uavtrack/core/gaussian_filter.hpp"

namespace uavtrack::core {

struct ImmConfig {
  double straight_s = 2.0;  // mean time in each mode before it switches to one of the others
  double turning_s = 1.0;
  double manoeuvring_s = 0.5;
  // White acceleration density of the manoeuvring mode, m^2/s^3 (about a 10 m/s^2 manoeuvre of
  // 0.2 s correlation); the other modes use the tracker's process noise.
  double manoeuvre_accel = 20.0;
  double straight_turn_sigma = 0.02;  // rad/s: the turn rate the straight mode still allows
  std::array<double, kImmModes> start{0.6, 0.2, 0.2};  // mode probabilities of a new track
};
ConfigErrors validate(const ImmConfig& c, const std::string& prefix = "imm");

class ImmFilter {
 public:
  using State = Gaussian<CtCartesian>;

  explicit ImmFilter(const ImmConfig& c = {});
  // Every mode starts from g, with the configured start probabilities.
  void start(const State& g);
  // Every mode takes g; the mode probabilities are kept (the fused estimate fed back).
  void reseed(const State& g);
  // Mixing, then each mode's prediction over dt.
  void predict(double dt, const ProcessNoise& q);
  // Gated on the mixture's prediction, then every mode updated and the probabilities weighed by
  // each mode's likelihood of the measurement.
  UpdateOutcome update(const Measurement& m, double gate);

  State combined() const;
  const std::array<double, kImmModes>& probabilities() const { return mu_; }
  const State& mode(ImmMode m) const { return modes_[static_cast<std::size_t>(m)]; }

 private:
  ImmConfig c_;
  std::array<State, kImmModes> modes_;
  std::array<double, kImmModes> mu_{};
};

// The filter interface TrackerImpl uses, for a plain Gaussian and for the IMM.
inline void predict(ImmFilter& f, double dt, const ProcessNoise& q) { f.predict(dt, q); }
inline UpdateOutcome update(ImmFilter& f, const Measurement& m, double gate) {
  return f.update(m, gate);
}

}  // namespace uavtrack::core
