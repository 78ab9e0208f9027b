// Helpers of the convergence tests: the largest difference between two
// recorded signals, the least-squares slope of log error against log step,
// and from it the observed order of an integrator.
#pragma once

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <vector>

namespace aquasim::testing {

// max_k |a[k] − b[k]| over the shorter of the two.
inline double LargestDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    worst = std::max(worst, std::abs(a[k] - b[k]));
  }
  return worst;
}

// Least-squares slope of y against x.
inline double FittedSlope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// The observed order of a fixed-step integrator: the fitted slope of
// log(error) against log(step) for steps period/k, k in `substeps`;
// error_with(k) runs with k substeps per period and returns its error.
template <class ErrorWith>
double ObservedOrder(double period, std::initializer_list<int> substeps, ErrorWith error_with) {
  std::vector<double> log_h, log_error;
  for (const int k : substeps) {
    log_h.push_back(std::log(period / k));
    log_error.push_back(std::log(error_with(k)));
  }
  return FittedSlope(log_h, log_error);
}

}  // namespace aquasim::testing
