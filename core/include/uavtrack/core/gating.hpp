#pragma once
// Mahalanobis gating of a measurement against the filter's innovation covariance.

namespace uavtrack::core {

// Squared-Mahalanobis threshold: the chi-square quantile for probability p with dof degrees.
double chi_square_gate(double probability, int dof);

}  // namespace uavtrack::core
