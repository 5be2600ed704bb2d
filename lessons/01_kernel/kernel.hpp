// Lesson 01: the smoothing kernel, and the SPH interpolant it makes.
// The functions the lessons run (kernel.cpp beside this file; the solver's
// fast loops have their own copy of W, src/sph/kernel.hpp, tested equal).
#pragma once

#include <vector>

namespace sph::plain {

// A kernel as the sums of the later lessons take it: W(r, h), or its
// derivative dW/dr, for r = x_i - x_j (either sign) and smoothing length h.
// Lesson 01 writes M4; lesson 09 a second kernel.
using KernelFunction = double (*)(double r, double h);

// W(r, h), eq. (10), the M4 cubic spline in one dimension, q = |r| / h:
//   W = 2/(3h) (1 - 3/2 q^2 + 3/4 q^3)   for 0 <= q < 1,
//   W = 2/(3h) 1/4 (2 - q)^3             for 1 <= q < 2,
//   W = 0                                for q >= 2.
// (The source prints the second branch as (2 - q^3): a misprint, see kernel.cpp.)
double W(double r, double h);

// dW/dr, the gradient nabla_i W_ij of eqs. (8) and (12) when r = x_i - x_j.
// It is odd in r: dW(-r, h) = -dW(r, h).
double dW(double r, double h);

// The SPH interpolant of a density sampled on particles, anywhere:
//   rho(x) = sum_j m_j W(x - x_j, h).
double interpolate_density(double x, const std::vector<double>& x_j, const std::vector<double>& m_j, double h);

}  // namespace sph::plain
