// Lesson 01: the smoothing kernel.
// Implements worksheet eq. (10), the M4 cubic spline in one dimension, and
// its derivative. The source prints the second branch as (2 - q^3); that is a
// typo. It matches the first branch at q = 1, but it is -1/h instead of 0
// at q = 2, negative beyond q = 1.26, and the kernel would integrate to 1/3:
// only (2 - q)^3 reaches zero at 2h and integrates to one.
#pragma once

#include <cmath>

namespace sph {

// The kernel reaches 2h: particles farther apart than this do not interact.
constexpr double kernel_support = 2.0;

// W(r, h) for a separation r = x_i - x_j (either sign).
inline double W(double r, double h) {
    const double q = std::abs(r) / h;
    const double sigma = 2.0 / (3.0 * h);                     // 1D normalisation
    if (q < 1.0) return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);  // (10)
    if (q < 2.0) return sigma * 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);  // (10)
    return 0.0;
}

// dW/dx_i for r = x_i - x_j: the gradient "nabla_i W(r_ij, h)" of eqs. (8), (12).
// It is odd in r, so dW(x_i - x_j) = -dW(x_j - x_i): pair forces are equal and
// opposite.
inline double dW(double r, double h) {
    const double q = std::abs(r) / h;
    const double sigma = 2.0 / (3.0 * h * h);                 // d/dr brings 1/h
    const double s = r < 0.0 ? -1.0 : 1.0;
    if (q < 1.0) return s * sigma * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) return s * sigma * (-0.75 * (2.0 - q) * (2.0 - q));
    return 0.0;
}

}  // namespace sph
