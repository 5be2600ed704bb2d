// A correct version of lesson 01's functions, written otherwise: the
// branch-free M4 of the solver's fast loops (with a = max(0, 2 - q) and
// b = max(0, 1 - q), W = 2/(3h) (a^3/4 - b^3)). The learner's checks must
// pass it (tests/learner/catalogue.cmake).
#include <algorithm>
#include <cmath>

#include "lessons/01_kernel/kernel.hpp"

namespace sph::plain {

double W(double r, double h) {
    const double q = std::abs(r) / h;
    const double a = std::max(0.0, 2.0 - q), b = std::max(0.0, 1.0 - q);
    return 2.0 / (3.0 * h) * (0.25 * a * a * a - b * b * b);
}

double dW(double r, double h) {
    const double q = std::abs(r) / h;
    const double a = std::max(0.0, 2.0 - q), b = std::max(0.0, 1.0 - q);
    return std::copysign(1.0, r) * 2.0 / (3.0 * h * h) * (-0.75 * a * a + 3.0 * b * b);
}

double interpolate_density(double x, const std::vector<double>& x_j, const std::vector<double>& m_j, double h) {
    double rho = 0.0;
    for (std::size_t j = 0; j < x_j.size(); ++j) rho += m_j[j] * W(x - x_j[j], h);
    return rho;
}

}  // namespace sph::plain
