#pragma once
// Fusion of the two trackers' estimates: Inverse Covariance Intersection (paper Eqs. 7-9), and the
// simple and covariance-weighted averages of the ablation. Inputs must be expressed so that their
// difference is meaningful (angles aligned by the caller, see DualTracker).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <boost/math/tools/minima.hpp>
#include <cstdint>

namespace uavtrack::core {

enum class FusionMethod { ici, mean, weighted };

template <int N>
struct Fused {
  Eigen::Matrix<double, N, 1> x;
  Eigen::Matrix<double, N, N> P;
  double omega = 0.5;  // ICI weight of input a; 0.5 for the averages
};

namespace detail {
template <int N>
Eigen::Matrix<double, N, N> spd_inverse(const Eigen::Matrix<double, N, N>& A) {
  return A.llt().solve(Eigen::Matrix<double, N, N>::Identity());
}
}  // namespace detail

// S(w) = (Pa^-1 + Pb^-1 - (w Pa + (1-w) Pb)^-1)^-1  (paper Eq. 7)
template <int N>
Eigen::Matrix<double, N, N> ici_covariance(const Eigen::Matrix<double, N, N>& Pa_inv,
                                           const Eigen::Matrix<double, N, N>& Pb_inv,
                                           const Eigen::Matrix<double, N, N>& Pa,
                                           const Eigen::Matrix<double, N, N>& Pb, double w) {
  const Eigen::Matrix<double, N, N> M = w * Pa + (1.0 - w) * Pb;
  return detail::spd_inverse<N>(Pa_inv + Pb_inv - detail::spd_inverse<N>(M));
}

// omega from Brent's method minimising trace S(w) on [0, 1]; then the gains
// K = S (Pa^-1 - w M^-1), L = S (Pb^-1 - (1-w) M^-1)  (Eq. 8) and x = K xa + L xb  (Eq. 9).
template <int N>
Fused<N> fuse_ici(const Eigen::Matrix<double, N, 1>& xa, const Eigen::Matrix<double, N, N>& Pa,
                  const Eigen::Matrix<double, N, 1>& xb, const Eigen::Matrix<double, N, N>& Pb) {
  using Mat = Eigen::Matrix<double, N, N>;
  const Mat Pa_inv = detail::spd_inverse<N>(Pa), Pb_inv = detail::spd_inverse<N>(Pb);
  const auto trace_at = [&](double w) {
    return ici_covariance<N>(Pa_inv, Pb_inv, Pa, Pb, w).trace();
  };
  std::uintmax_t iterations = 60;
  // 16 bits: omega to about 2e-5, well below what changes the fused estimate.
  const auto [w_inner, trace_inner] =
      boost::math::tools::brent_find_minima(trace_at, 0.0, 1.0, 16, iterations);
  // Brent stops just inside the interval; S(0) = Pa and S(1) = Pb, so the ends cost nothing.
  double w = w_inner;
  if (Pa.trace() <= trace_inner && Pa.trace() <= Pb.trace()) w = 0.0;
  if (Pb.trace() <= trace_inner && Pb.trace() < Pa.trace()) w = 1.0;
  const Mat M_inv = detail::spd_inverse<N>(Mat(w * Pa + (1.0 - w) * Pb));
  const Mat S = detail::spd_inverse<N>(Mat(Pa_inv + Pb_inv - M_inv));
  const Mat K = S * (Pa_inv - w * M_inv);
  const Mat L = S * (Pb_inv - (1.0 - w) * M_inv);
  Fused<N> f;
  f.x = K * xa + L * xb;
  f.P = 0.5 * (S + S.transpose());
  f.omega = w;
  return f;
}

// Ablation: the plain mean; its covariance is that of the mean of two independent estimates.
template <int N>
Fused<N> fuse_mean(const Eigen::Matrix<double, N, 1>& xa, const Eigen::Matrix<double, N, N>& Pa,
                   const Eigen::Matrix<double, N, 1>& xb, const Eigen::Matrix<double, N, N>& Pb) {
  return {0.5 * (xa + xb), 0.25 * (Pa + Pb), 0.5};
}

// Ablation: the covariance-weighted mean, exact only for independent errors.
template <int N>
Fused<N> fuse_weighted(const Eigen::Matrix<double, N, 1>& xa, const Eigen::Matrix<double, N, N>& Pa,
                       const Eigen::Matrix<double, N, 1>& xb,
                       const Eigen::Matrix<double, N, N>& Pb) {
  using Mat = Eigen::Matrix<double, N, N>;
  const Mat Pa_inv = detail::spd_inverse<N>(Pa), Pb_inv = detail::spd_inverse<N>(Pb);
  const Mat P = detail::spd_inverse<N>(Mat(Pa_inv + Pb_inv));
  return {P * (Pa_inv * xa + Pb_inv * xb), 0.5 * (P + P.transpose()), 0.5};
}

template <int N>
Fused<N> fuse(FusionMethod method, const Eigen::Matrix<double, N, 1>& xa,
              const Eigen::Matrix<double, N, N>& Pa, const Eigen::Matrix<double, N, 1>& xb,
              const Eigen::Matrix<double, N, N>& Pb) {
  switch (method) {
    case FusionMethod::mean:
      return fuse_mean<N>(xa, Pa, xb, Pb);
    case FusionMethod::weighted:
      return fuse_weighted<N>(xa, Pa, xb, Pb);
    case FusionMethod::ici:
      break;
  }
  return fuse_ici<N>(xa, Pa, xb, Pb);
}

}  // namespace uavtrack::core
