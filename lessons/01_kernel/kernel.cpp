// Lesson 01: the M4 kernel of eq. (10), as the worksheet writes it: one
// branch for each piece of the spline.
//
// The source prints the second branch as (2 - q^3). That is a misprint: it
// matches the first branch at q = 1, but at q = 2 it is -1/h instead of 0,
// it is negative beyond q = 1.26, and the kernel would integrate to 1/3. Only
// (2 - q)^3 reaches zero at 2h, where W must end, and integrates to one.
//
// The lines between BEGIN SOLUTION and END SOLUTION are what a learner
// writes: ./learn makes their copy of this file with each such region
// replaced by a line that says it is not written yet; the HINT lines are
// what ./learn hint shows (worksheet/README.md, "Do it yourself").
#include "lessons/01_kernel/kernel.hpp"

#include <cmath>

#include "lessons/01_kernel/not_written.hpp"

namespace sph::plain {

double W(double r, double h) {
    // BEGIN SOLUTION: W(r, h), eq. (10)
    // HINT: q = |r| / h; one branch for q < 1, one for 1 <= q < 2, and 0 from q = 2 on, each times 2/(3h).
    const double q = std::abs(r) / h;
    if (q < 1.0) return 2.0 / (3.0 * h) * (1.0 - 1.5 * q * q + 0.75 * q * q * q);   // (10)
    if (q < 2.0) return 2.0 / (3.0 * h) * 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);   // (10), (2 - q)^3
    return 0.0;                                                                       // (10), beyond 2h
    // END SOLUTION
}

double dW(double r, double h) {
    // BEGIN SOLUTION: dW(r, h), the derivative of eq. (10)
    // HINT: differentiate each branch in q, then multiply by dq/dr = sign(r) / h; at r = 0 it is 0.
    // dW/dr = dW/dq dq/dr, and dq/dr = sign(r) / h.
    const double q = std::abs(r) / h;
    const double sign = r < 0.0 ? -1.0 : 1.0;
    if (q < 1.0) return 2.0 / (3.0 * h * h) * sign * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) return 2.0 / (3.0 * h * h) * sign * (-0.75 * (2.0 - q) * (2.0 - q));
    return 0.0;
    // END SOLUTION
}

double interpolate_density(double x, const std::vector<double>& x_j, const std::vector<double>& m_j, double h) {
    double rho = 0.0;
    for (std::size_t j = 0; j < x_j.size(); ++j) rho += m_j[j] * W(x - x_j[j], h);
    return rho;
}

}  // namespace sph::plain
