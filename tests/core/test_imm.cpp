#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "uavtrack/core/imm.hpp"
#include "uavtrack/core/kf_cv.hpp"

using namespace uavtrack::core;

namespace {

struct Run {
  double rmse_m = 0.0;
  double max_m = 0.0;
  std::array<double, kImmModes> mean_mu{};  // mode probabilities averaged over the scored scans
  int refused = 0;
};

// An IMM fed at 100 Hz with the position of `truth(t)` plus 3 cm of noise, from t = 0 to `end`
// (scored from `from` on).
template <typename Truth>
Run run(Truth&& truth, double end_s, double from_s, std::uint32_t seed) {
  ImmFilter f;
  ImmFilter::State g;
  g.x << truth(0.0), (truth(0.01) - truth(0.0)) / 0.01, 0.0;
  g.P = CtCartesian::Mat::Identity() * 0.01;
  g.P(CtCartesian::kW, CtCartesian::kW) = 1.0;
  f.start(g);
  const ProcessNoise q;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.03);
  Run r;
  double sum2 = 0.0;
  int n = 0;
  for (double t = 0.01; t <= end_s + 1e-9; t += 0.01) {
    f.predict(0.01, q);
    Measurement m;
    m.z = truth(t) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    m.R = 0.03 * 0.03 * Eigen::Matrix3d::Identity();
    if (!f.update(m, 16.27).accepted) ++r.refused;  // 0.999 of chi-square, 3 dof
    if (t < from_s) continue;
    const double e = (CtCartesian::position(f.combined().x) - truth(t)).norm();
    sum2 += e * e;
    r.max_m = std::max(r.max_m, e);
    for (int j = 0; j < kImmModes; ++j) r.mean_mu[j] += f.probabilities()[j];
    ++n;
  }
  for (double& m : r.mean_mu) m /= n;
  r.rmse_m = std::sqrt(sum2 / n);
  return r;
}

// The same measurements into a plain constant-velocity Kalman filter.
template <typename Truth>
double kf_rmse(Truth&& truth, double end_s, double from_s, std::uint32_t seed) {
  Gaussian<KfCv> g;
  g.x << truth(0.0), (truth(0.01) - truth(0.0)) / 0.01;
  g.P = KfCv::Mat::Identity() * 0.01;
  const ProcessNoise q;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.03);
  double sum2 = 0.0;
  int n = 0;
  for (double t = 0.01; t <= end_s + 1e-9; t += 0.01) {
    predict(g, 0.01, q);
    Measurement m;
    m.z = truth(t) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    m.R = 0.03 * 0.03 * Eigen::Matrix3d::Identity();
    update(g, m, 16.27);
    if (t < from_s) continue;
    sum2 += (KfCv::position(g.x) - truth(t)).squaredNorm();
    ++n;
  }
  return std::sqrt(sum2 / n);
}

}  // namespace

TEST_CASE("IMM: a straight flight is the straight mode's, a steady turn the turning mode's") {
  const auto straight = [](double t) { return Eigen::Vector3d(10.0, -5.0 + 4.0 * t, 0.5); };
  const Run line = run(straight, 5.0, 1.0, 1);
  const double kf = kf_rmse(straight, 5.0, 1.0, 1);
  INFO("line: mu " << line.mean_mu[0] << " " << line.mean_mu[1] << " " << line.mean_mu[2]
                   << " rmse " << line.rmse_m << ", KF-CV " << kf);
  CHECK(line.mean_mu[0] > 0.6);
  CHECK(line.rmse_m < 1.1 * kf);  // as good as constant velocity where that is the motion
  const Run turn = run(
      [](double t) {
        return Eigen::Vector3d(10.0 + 3.0 * std::cos(1.5 * t), 3.0 * std::sin(1.5 * t), 0.5);
      },
      5.0, 1.0, 2);
  CHECK(turn.mean_mu[1] > turn.mean_mu[0]);
  CHECK(turn.rmse_m < 0.03);
}

TEST_CASE("IMM: a stop and reversal at 7 m/s^2 from 6 m/s is held") {
  // 6 m/s along +y, braking at 7 m/s^2 from 1 s to a stop and on back to -6 m/s.
  const auto v_of = [](double t) { return 6.0 - 7.0 * std::clamp(t - 1.0, 0.0, 12.0 / 7.0); };
  const auto truth = [&](double t) {
    const double b = std::clamp(t - 1.0, 0.0, 12.0 / 7.0);
    const double y = 6.0 * std::min(t, 1.0) + 6.0 * b - 3.5 * b * b +
                     v_of(t) * std::max(0.0, t - 1.0 - 12.0 / 7.0);
    return Eigen::Vector3d(12.0, -6.0 + y, 0.5);
  };
  const Run r = run(truth, 4.0, 0.5, 3);
  CHECK(r.refused == 0);
  CHECK(r.max_m < 0.08);
  CHECK(r.rmse_m < 0.04);
  INFO("max " << r.max_m << " rmse " << r.rmse_m);
}

TEST_CASE("IMM: reseeding keeps the mode probabilities, every mode takes the estimate") {
  ImmFilter f;
  ImmFilter::State g;
  g.x << 1, 2, 3, 0.5, 0, 0, 0;
  f.start(g);
  const auto mu = f.probabilities();
  CHECK(mu[0] == Approx(0.6));
  ImmFilter::State h = g;
  h.x[0] = 5.0;
  f.reseed(h);
  CHECK(f.probabilities() == mu);
  for (int j = 0; j < kImmModes; ++j) CHECK(f.mode(static_cast<ImmMode>(j)).x[0] == 5.0);
  CHECK(f.combined().x[0] == Approx(5.0));
}

TEST_CASE("IMM configuration out of range names its key") {
  ImmConfig c;
  c.turning_s = 0.0;
  c.start = {0.0, 0.0, 0.0};
  const ConfigErrors e = validate(c);
  REQUIRE(e.size() == 2);
  CHECK(e[0].parameter == "imm.turning_s");
  CHECK(e[1].parameter == "imm.start");
}
