// Lesson 09: a second kernel, Wendland's C2 function, and how the solver
// picks one (Model::kernel). Lesson 01's M4 spline (eq. (10)) stays the default.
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
#include "sph/model.hpp"

namespace sph {

// Like M4 (sph/kernel.hpp): r = x_i - x_j, given 1/h.
struct WendlandC2 {
    static constexpr double reach = 2.0;   // in h: W and dW are zero from |r| = 2h on

    static double W(double r, double inv_h) {
        const double q = std::abs(r) * inv_h;
        const double a = std::max(0.0, 1.0 - 0.5 * q);
        return 0.625 * inv_h * a * a * a * (1.0 + 1.5 * q);
    }

    // dW/dx_i. d/dq of a^3 (1 + 3q/2) is -3 q a^2: it vanishes at q = 0
    // (smooth peak) and at q = 2.
    static double dW(double r, double inv_h) {
        const double q = std::abs(r) * inv_h;
        const double a = std::max(0.0, 1.0 - 0.5 * q);
        return std::copysign(1.0, r) * -1.875 * inv_h * inv_h * q * a * a;
    }
};

// The same reach as M4's, so that h means the same for both and the
// neighbour search, the ghosts and the boundary particles, which take
// kernel_support, serve both.
static_assert(WendlandC2::reach == M4::reach && kernel_support == M4::reach);

// Calls f(M4{}) or f(WendlandC2{}): the pair loops are compiled once for
// each kernel, which is chosen outside the loop, not per pair.
template <class F>
decltype(auto) with_kernel(Kernel kernel, F&& f) {
    if (kernel == Kernel::wendland_c2) return f(WendlandC2{});
    return f(M4{});
}

// The density sum at a particle of an endless uniform lattice (spacing 1,
// unit masses) with smoothing length h = h/dx: 1 for a kernel without bias.
template <class K>
double lattice_sum(double h_over_dx) {
    double sum = 0.0;
    const int reach = int(std::ceil(K::reach * h_over_dx));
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
