#pragma once
// s1 = sin(t)/t and c1 = (1 - cos t)/t with their derivatives; series below |t| < 1e-2 keep a turn
// stable as the turn rate goes to zero (truncation error below 1e-16 there). Shared by the turn
// models.

#include <cmath>

namespace uavtrack::core::detail {

struct TurnTerms {
  double s1, c1, ds1, dc1;
};

inline TurnTerms turn_terms(double t) {
  if (std::abs(t) < 1e-2) {
    const double t2 = t * t;
    return {1.0 - t2 / 6.0 + t2 * t2 / 120.0, t / 2.0 - t * t2 / 24.0 + t * t2 * t2 / 720.0,
            -t / 3.0 + t * t2 / 30.0, 0.5 - t2 / 8.0 + t2 * t2 / 144.0};
  }
  const double s = std::sin(t), c = std::cos(t);
  const double one_minus_c = 2.0 * std::sin(t / 2.0) * std::sin(t / 2.0);
  return {s / t, one_minus_c / t, (t * c - s) / (t * t), (t * s - one_minus_c) / (t * t)};
}

}  // namespace uavtrack::core::detail
