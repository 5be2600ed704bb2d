// Lesson 09: a second kernel, Wendland's C2 function, and how the solver
// picks one. Lesson 01's M4 spline (eq. (10)) stays the default.
//
// The 1D Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012, MNRAS 425,
// 1068, table 1), written with the same support 2h as M4 so that h means the
// same thing for both:
//
//   W(q, h) = 5/(8h) (1 - q/2)^3 (1 + 3q/2)   for q = |r|/h < 2, else 0.
//
// It integrates to one (5/8 x 2 x 0.8 = 1) and is positive definite in
// Fourier space, so particles do not pair up however many neighbours they
// have; M4 is not, and pairs when h/dx grows. Its price: on a uniform lattice
// its density sum is biased high at the h/dx where M4 is exact (lesson 09
// measures by how much).
#pragma once

#include <algorithm>
#include <cmath>

#include "sph/kernel.hpp"

namespace sph {

enum class Kernel { m4, wendland_c2 };

inline double W_wendland_inv(double r, double inv_h) {
    const double q = std::abs(r) * inv_h;
    const double a = std::max(0.0, 1.0 - 0.5 * q);
    return 0.625 * inv_h * a * a * a * (1.0 + 1.5 * q);
}

// dW/dx_i for r = x_i - x_j. d/dq of a^3 (1 + 3q/2) is -3 q a^2: it vanishes
// at q = 0 (smooth peak) and at q = 2.
inline double dW_wendland_inv(double r, double inv_h) {
    const double q = std::abs(r) * inv_h;
    const double a = std::max(0.0, 1.0 - 0.5 * q);
    return std::copysign(1.0, r) * -1.875 * inv_h * inv_h * q * a * a;
}

// The kernels as types, so that the pair loops are compiled once for each
// and pick the kernel outside the loop, not per pair.
struct M4Kernel {
    static double W(double r, double inv_h) { return W_inv(r, inv_h); }
    static double dW(double r, double inv_h) { return dW_inv(r, inv_h); }
};
struct WendlandC2Kernel {
    static double W(double r, double inv_h) { return W_wendland_inv(r, inv_h); }
    static double dW(double r, double inv_h) { return dW_wendland_inv(r, inv_h); }
};

// Calls f(M4Kernel{}) or f(WendlandC2Kernel{}).
template <class F>
decltype(auto) with_kernel(Kernel kernel, F&& f) {
    if (kernel == Kernel::wendland_c2) return f(WendlandC2Kernel{});
    return f(M4Kernel{});
}

// The density sum at a particle of an endless uniform lattice (spacing 1,
// unit masses) with smoothing length h = h/dx: 1 for a kernel without bias.
template <class K>
double lattice_sum(double h_over_dx) {
    double sum = 0.0;
    const int reach = int(std::ceil(kernel_support * h_over_dx));
    for (int j = -reach; j <= reach; ++j) sum += K::W(double(j), 1.0 / h_over_dx);
    return sum;
}

// dW/dh at fixed r, for lesson 06's grad-h terms. In 1D W = f(|r|/h)/h, so
//   dW/dh = -(W + r dW/dr) / h,
// whatever the kernel.
template <class K>
double dW_dh(double r, double inv_h) {
    return -(K::W(r, inv_h) + r * K::dW(r, inv_h)) * inv_h;
}

}  // namespace sph
