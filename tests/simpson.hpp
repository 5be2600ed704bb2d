// Composite Simpson's rule, exact for a cubic: what lesson 01's suite and
// the learner's lesson 01 checks integrate W with, piece by piece of the
// kernel's branches (tests/test_01_kernel.cpp, tests/learner/check_01_kernel.cpp).
#pragma once

namespace sph::test {

// `panels` panels (an even number) on [a, b].
template <class F>
double simpson(F f, double a, double b, int panels) {
    const double d = (b - a) / panels;
    double s = f(a) + f(b);
    for (int k = 1; k < panels; ++k) s += (k % 2 ? 4.0 : 2.0) * f(a + k * d);
    return s * d / 3.0;
}

}  // namespace sph::test
