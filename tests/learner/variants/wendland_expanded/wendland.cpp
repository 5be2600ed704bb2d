// A correct version of lesson 09's functions, written otherwise: the
// polynomials multiplied out and evaluated by Horner's rule, and the
// derivative from the expanded polynomial. The learner's checks must pass it.
#include "lessons/09_wendland/wendland.hpp"

#include <cmath>

namespace sph::plain {

double W_C2(double r, double h) {
    const double q = std::fabs(r) / h;
    if (!(q < 2.0)) return 0.0;
    // (1 - q/2)^3 (1 + 3q/2) = 1 - 3/2 q^2 + q^3 - 3/16 q^4
    const double f = 1.0 + q * q * (-1.5 + q * (1.0 - 0.1875 * q));
    return 0.625 * f / h;
}

double dW_C2(double r, double h) {
    const double q = std::fabs(r) / h;
    if (!(q < 2.0) || r == 0.0) return 0.0;
    // d/dq (1 - 3/2 q^2 + q^3 - 3/16 q^4) = -3q + 3q^2 - 3/4 q^3
    const double df = q * (-3.0 + q * (3.0 - 0.75 * q));
    return (r > 0.0 ? 0.625 : -0.625) * df / (h * h);
}

}  // namespace sph::plain
