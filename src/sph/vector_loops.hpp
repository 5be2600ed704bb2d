// What the solver's pair loops share (sph/forces.cpp, sph/godunov.cpp).
#pragma once

#include <type_traits>

namespace sph {

// The loops' arrays are all distinct, and __restrict says so (without it
// GCC must assume a store may change what the next pair reads, and does
// not vectorise).
using In = const double* __restrict;
using Out = double* __restrict;

// Calls f(std::bool_constant<b>{}): a run-time flag made a compile-time one,
// so that each combination of a loop's switches is its own loop without
// branches.
template <class F>
void with_flag(bool b, F f) {
    if (b) f(std::true_type{});
    else f(std::false_type{});
}

// A pair's kernel gradient on one side, dW_ij for particle i of the pair
// (i, j): with grad-h at i's own h (inv_h_i = 1 / h_i), else at the pair's
// h_ij = (h_i + h_j) / 2, the same on both sides. (An inv_h_i not used is
// not computed.)
template <class K, bool grad_h>
inline double pair_dW(double x_ij, double inv_h_i, double h_i, double h_j) {
    if constexpr (grad_h) return K::dW(x_ij, inv_h_i);
    else return K::dW(x_ij, 2.0 / (h_i + h_j));
}

}  // namespace sph
