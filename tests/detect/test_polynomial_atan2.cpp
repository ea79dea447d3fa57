// The polynomial atan2 of the range image's projection against std::atan2, in all quadrants.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "uavtrack/detect/polynomial_atan2.hpp"

TEST_CASE("polynomial_atan2 stays within 1e-9 rad of std::atan2 in every quadrant") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-50.0, 50.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double y = coord(rng), x = coord(rng);
    worst = std::max(worst, std::abs(uavtrack::detect::polynomial_atan2(y, x) - std::atan2(y, x)));
  }
  CHECK(worst < 1e-9);
  // The axes and the diagonals.
  for (const double x : {-2.0, 0.0, 2.0})
    for (const double y : {-2.0, 0.0, 2.0}) {
      if (x == 0.0 && y == 0.0) continue;
      INFO("x " << x << " y " << y);
      CHECK(uavtrack::detect::polynomial_atan2(y, x) == Approx(std::atan2(y, x)).margin(1e-9));
    }
  CHECK(uavtrack::detect::polynomial_atan2(0.0, 0.0) == 0.0);
}
