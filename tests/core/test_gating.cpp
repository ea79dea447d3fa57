#include <catch2/catch.hpp>
#include <cmath>

#include "uavtrack/core/gating.hpp"

using namespace uavtrack::core;

TEST_CASE("chi_square_gate for 3 degrees of freedom matches the tables") {
  // Standard chi-square table values for 3 dof.
  CHECK(chi_square_gate(0.95, 3) == Approx(7.8147).margin(1e-3));
  CHECK(chi_square_gate(0.99, 3) == Approx(11.3449).margin(1e-3));
  CHECK(chi_square_gate(0.9999, 3) == Approx(21.1075).margin(1e-3));
  CHECK(chi_square_gate(0.5, 3) == Approx(2.3660).margin(1e-3));  // the median
}

TEST_CASE("chi_square_gate for 1 and 2 degrees of freedom has closed forms") {
  // 1 dof: the square of the two-sided normal quantile, 1.959964^2 = 3.841459
  CHECK(chi_square_gate(0.95, 1) == Approx(1.959963984540054 * 1.959963984540054));
  // 2 dof: the CDF is 1 - exp(-x/2), so the quantile is -2 ln(1 - p): -2 ln(0.01) = 9.210340
  CHECK(chi_square_gate(0.99, 2) == Approx(-2.0 * std::log(0.01)));
  CHECK(chi_square_gate(0.9999, 2) == Approx(-2.0 * std::log(1e-4)));  // 18.420681
}

TEST_CASE("chi_square_gate grows with probability and degrees of freedom") {
  double previous = 0.0;
  for (const double p : {0.5, 0.9, 0.95, 0.99, 0.999, 0.9999}) {
    const double g = chi_square_gate(p, 3);
    CHECK(g > previous);
    previous = g;
  }
  CHECK(chi_square_gate(0.99, 6) > chi_square_gate(0.99, 3));
}
