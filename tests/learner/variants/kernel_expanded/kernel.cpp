// A correct version of lesson 01's functions, written otherwise: std::pow,
// the normalisation divided at the end, and the derivative from the chain
// rule with dq/dr = r / (|r| h). The learner's checks must pass it.
#include <cmath>

#include "lessons/01_kernel/kernel.hpp"

namespace sph::plain {

double W(double r, double h) {
    const double q = std::fabs(r / h);
    double f = 0.0;
    if (q < 1.0) f = 1.0 - 1.5 * std::pow(q, 2) + 0.75 * std::pow(q, 3);
    else if (q < 2.0) f = std::pow(2.0 - q, 3) / 4.0;
    return 2.0 * f / (3.0 * h);
}

double dW(double r, double h) {
    if (r == 0.0) return 0.0;
    const double q = std::fabs(r / h), dq_dr = r / (std::fabs(r) * h);
    double df = 0.0;
    if (q < 1.0) df = -3.0 * q + 2.25 * q * q;
    else if (q < 2.0) df = -0.75 * std::pow(2.0 - q, 2);
    return 2.0 * df * dq_dr / (3.0 * h);
}

double interpolate_density(double x, const std::vector<double>& x_j, const std::vector<double>& m_j, double h) {
    double rho = 0.0;
    for (std::size_t j = 0; j < x_j.size(); ++j) rho += m_j[j] * W(x - x_j[j], h);
    return rho;
}

}  // namespace sph::plain
