// Lesson 01: the smoothing kernel, as the solver's fast loops evaluate it.
// Worksheet eq. (10), the M4 cubic spline in one dimension, and its
// derivative, in the two-branch form of the worksheet, are lesson 01's own
// functions (lessons/01_kernel/kernel.cpp), which the lessons run; this is
// the same function written for the vectorised pair loops (no branches,
// 1/h given), and lesson 01's tests hold the two equal.
#pragma once

#include <algorithm>
#include <cmath>

#include "sph/kernel_reach.hpp"

namespace sph {

// The M4 kernel for a separation r = x_i - x_j (either sign), given 1/h: the
// pair loops work 1/h out once, and the kernel then needs no division.
struct M4 {
    // Its reach, in h: W and dW are zero from |r| = 2h on (eq. (8)'s "nearest
    // neighbours, those within a distance of 2h"; sph/kernel_reach.hpp).
    static constexpr double reach = kernel_support;

    // W(r, h), eq. (10). Its two branches in one expression: with
    // a = max(0, 2 - q) and b = max(0, 1 - q), W = 2/(3h) (a^3/4 - b^3). For
    // q >= 1, b = 0 and it is the second branch; for q < 1, (2 - q)^3/4 -
    // (1 - q)^3 expands to the first. Without branches, the loops vectorise.
    static double W(double r, double inv_h) {
        const double q = std::abs(r) * inv_h;
        const double a = std::max(0.0, 2.0 - q), b = std::max(0.0, 1.0 - q);
        return 2.0 / 3.0 * inv_h * (0.25 * a * a * a - b * b * b);   // (10)
    }

    // dW/dx_i: the gradient "nabla_i W(r_ij, h)" of eqs. (8), (12). It is odd
    // in r, so dW(x_i - x_j) = -dW(x_j - x_i): pair forces are equal and
    // opposite. d/dq of the expression above: -3a^2/4 + 3b^2 (zero at q = 0).
    static double dW(double r, double inv_h) {
        const double q = std::abs(r) * inv_h;
        const double a = std::max(0.0, 2.0 - q), b = std::max(0.0, 1.0 - q);
        // 2/3 first, so that the compiler folds it: sign * 2.0 / 3.0 would be
        // a division in every pair (the same number: +-2, then / 3, rounds as 2/3).
        return 2.0 / 3.0 * std::copysign(1.0, r) * inv_h * inv_h * (-0.75 * a * a + 3.0 * b * b);
    }
};

}  // namespace sph
