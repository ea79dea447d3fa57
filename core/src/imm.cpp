#include "uavtrack/core/imm.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace uavtrack::core {

namespace {
constexpr double kMinProbability = 1e-6;  // no mode is ever ruled out for good

void normalise(std::array<double, kImmModes>& mu) {
  double sum = 0.0;
  for (double& m : mu) sum += (m = std::max(m, kMinProbability));
  for (double& m : mu) m /= sum;
}
}  // namespace

ConfigErrors validate(const ImmConfig& c, const std::string& prefix) {
  ConfigErrors e;
  check_range(e, prefix + ".straight_s", c.straight_s, 0.01, 1e4);
  check_range(e, prefix + ".turning_s", c.turning_s, 0.01, 1e4);
  check_range(e, prefix + ".manoeuvring_s", c.manoeuvring_s, 0.01, 1e4);
  check_range(e, prefix + ".manoeuvre_accel", c.manoeuvre_accel, 0.0, 1e5);
  check_range(e, prefix + ".straight_turn_sigma", c.straight_turn_sigma, 1e-6, 10.0);
  double sum = 0.0;
  for (std::size_t i = 0; i < c.start.size(); ++i) {
    check_range(e, prefix + ".start[" + std::to_string(i) + "]", c.start[i], 0.0, 1.0);
    sum += c.start[i];
  }
  if (!(sum > 0.0)) e.push_back({prefix + ".start", "probabilities with a sum above 0", "0"});
  return e;
}

ImmFilter::ImmFilter(const ImmConfig& c) : c_(c) { mu_.fill(1.0 / kImmModes); }

void ImmFilter::start(const State& g) {
  modes_.fill(g);
  mu_ = c_.start;
  normalise(mu_);
}

void ImmFilter::reseed(const State& g) { modes_.fill(g); }

void ImmFilter::predict(double dt, const ProcessNoise& q) {
  // Mode switches over dt: stay with probability exp(-dt / time in mode), else one of the others.
  const double stay_time[kImmModes] = {c_.straight_s, c_.turning_s, c_.manoeuvring_s};
  double pi[kImmModes][kImmModes];
  for (int i = 0; i < kImmModes; ++i) {
    const double stay = std::exp(-dt / stay_time[i]);
    for (int j = 0; j < kImmModes; ++j) pi[i][j] = i == j ? stay : (1.0 - stay) / (kImmModes - 1);
  }
  std::array<double, kImmModes> predicted{};
  for (int j = 0; j < kImmModes; ++j)
    for (int i = 0; i < kImmModes; ++i) predicted[j] += pi[i][j] * mu_[i];
  // Mixing: each mode starts from the mixture of all, weighted by where it came from.
  std::array<State, kImmModes> mixed;
  for (int j = 0; j < kImmModes; ++j) {
    State& m = mixed[j];
    m.x.setZero();
    m.P.setZero();
    for (int i = 0; i < kImmModes; ++i) m.x += (pi[i][j] * mu_[i] / predicted[j]) * modes_[i].x;
    for (int i = 0; i < kImmModes; ++i) {
      const CtCartesian::Vec d = modes_[i].x - m.x;
      m.P += (pi[i][j] * mu_[i] / predicted[j]) * (modes_[i].P + d * d.transpose());
    }
  }
  for (int j = 0; j < kImmModes; ++j) {
    modes_[j] = mixed[j];
    CtCartesian::predict_mode(static_cast<ImmMode>(j), modes_[j].x, modes_[j].P, dt, q,
                              c_.manoeuvre_accel, c_.straight_turn_sigma);
  }
  mu_ = predicted;
  normalise(mu_);
}

UpdateOutcome ImmFilter::update(const Measurement& m, double gate) {
  // The gate sees the mixture's prediction: a measurement is taken or refused by all modes.
  double nis = 0.0;
  {
    const State all = combined();
    const auto H = measure_jacobian<CtCartesian>(all.x, m.tau_s);
    const Eigen::Vector3d y = m.z - measure<CtCartesian>(all.x, m.tau_s);
    const Eigen::LLT<Eigen::Matrix3d> llt(H * all.P * H.transpose() + m.R);
    if (llt.info() != Eigen::Success || !y.allFinite()) return {false, 0.0};
    nis = y.dot(llt.solve(y));
    if (!(nis <= gate)) return {false, nis};
  }
  double log_like[kImmModes];
  double best = -1e300;
  for (int j = 0; j < kImmModes; ++j) {
    State& g = modes_[j];
    const auto H = measure_jacobian<CtCartesian>(g.x, m.tau_s);
    const Eigen::Vector3d y = m.z - measure<CtCartesian>(g.x, m.tau_s);
    const Eigen::Matrix3d S = H * g.P * H.transpose() + m.R;
    const Eigen::LLT<Eigen::Matrix3d> llt(S);
    if (llt.info() != Eigen::Success) {
      log_like[j] = -1e300;
      continue;
    }
    const Eigen::Matrix3d L = llt.matrixL();
    const double log_det = 2.0 * L.diagonal().array().log().sum();
    log_like[j] = -0.5 * (y.dot(llt.solve(y)) + log_det);  // the (2 pi)^3 term is common
    best = std::max(best, log_like[j]);
    const Eigen::Matrix<double, CtCartesian::kDim, 3> K = llt.solve(H * g.P).transpose();
    g.x += K * y;
    const CtCartesian::Mat I_KH = CtCartesian::Mat::Identity() - K * H;
    g.P = I_KH * g.P * I_KH.transpose() + K * m.R * K.transpose();
    g.P = (0.5 * (g.P + g.P.transpose())).eval();
  }
  for (int j = 0; j < kImmModes; ++j) mu_[j] *= std::exp(log_like[j] - best);
  normalise(mu_);
  return {true, nis};
}

ImmFilter::State ImmFilter::combined() const {
  State g;
  g.x.setZero();
  g.P.setZero();
  for (int j = 0; j < kImmModes; ++j) g.x += mu_[j] * modes_[j].x;
  for (int j = 0; j < kImmModes; ++j) {
    const CtCartesian::Vec d = modes_[j].x - g.x;
    g.P += mu_[j] * (modes_[j].P + d * d.transpose());
  }
  return g;
}

}  // namespace uavtrack::core
