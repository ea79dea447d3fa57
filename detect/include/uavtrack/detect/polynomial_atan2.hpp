#pragma once
// atan2 through a polynomial, for the per-point projection of a range image: a few times cheaper
// than std::atan2 and within 1e-9 rad of it for finite arguments (a pixel of the default range
// image spans 1.4e-3 rad). atan2(0, 0) is 0.

#include <algorithm>
#include <cmath>

namespace uavtrack::detect {

inline double polynomial_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = std::max(ax, ay);
  if (hi == 0.0) return 0.0;
  const double t = std::min(ax, ay) / hi;  // atan(t) for t in [0, 1], then the octant
  const double t2 = t * t;
  // Odd polynomial fitted to atan on [0, 1] (largest error 9e-10 rad).
  double p = -0.001509297918354191;
  p = p * t2 + 0.009567315940584534;
  p = p * t2 - 0.028490728728079;
  p = p * t2 + 0.055028050694410385;
  p = p * t2 - 0.08213758521818906;
  p = p * t2 + 0.10878008720639938;
  p = p * t2 - 0.14247222408890525;
  p = p * t2 + 0.19996436780731724;
  p = p * t2 - 0.3333318037516466;
  p = p * t2 + 0.9999999805600425;
  constexpr double kHalfPi = 1.57079632679489661923, kPi = 3.14159265358979323846;
  double a = p * t;
  if (ay > ax) a = kHalfPi - a;
  if (x < 0.0) a = kPi - a;
  return std::copysign(a, y);
}

}  // namespace uavtrack::detect
