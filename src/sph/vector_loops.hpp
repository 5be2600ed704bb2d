// What the solver's vector loops share (sph/forces.cpp, sph/godunov.cpp).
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

}  // namespace sph
