// Lesson 01: the SPH interpolant. A field sampled on particles becomes smooth
// everywhere by spreading each particle's mass with the kernel:
//   rho(x) = sum_j m_j W(x - x_j, h).
// Lesson 02 evaluates the same sum at the particles themselves (summation
// density); here it is evaluated anywhere, particle by particle, to look at.
#pragma once

#include <vector>

#include "sph/kernel.hpp"

namespace sph {

inline double interpolate_density(double x, const std::vector<double>& x_j, const std::vector<double>& m_j,
                                  double h) {
    double rho = 0.0;
    for (std::size_t j = 0; j < x_j.size(); ++j) rho += m_j[j] * W(x - x_j[j], h);
    return rho;
}

}  // namespace sph
