#include "uavtrack/core/gating.hpp"

#include <boost/math/distributions/chi_squared.hpp>

namespace uavtrack::core {

double chi_square_gate(double probability, int dof) {
  return boost::math::quantile(boost::math::chi_squared_distribution<double>(dof), probability);
}

}  // namespace uavtrack::core
