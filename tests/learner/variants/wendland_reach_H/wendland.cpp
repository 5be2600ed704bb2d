// A correct version of lesson 09's functions, written otherwise: in the
// kernel's whole reach H = 2h and s = |r| / H, Wendland's own form
// 5/(4H) (1 - s)^3_+ (1 + 3s) with std::pow and std::max for the cut, and
// the derivative with std::copysign. The learner's checks must pass it.
#include "lessons/09_wendland/wendland.hpp"

#include <algorithm>
#include <cmath>

namespace sph::plain {

double W_C2(double r, double h) {
    const double H = 2.0 * h, s = std::abs(r) / H;
    const double one_minus_s = std::max(0.0, 1.0 - s);
    return 5.0 / (4.0 * H) * std::pow(one_minus_s, 3) * (1.0 + 3.0 * s);
}

double dW_C2(double r, double h) {
    const double H = 2.0 * h, s = std::abs(r) / H;
    const double one_minus_s = std::max(0.0, 1.0 - s);
    // d/ds [(1 - s)^3 (1 + 3s)] = -12 s (1 - s)^2; ds/dr = sign(r) / H
    return std::copysign(15.0 * s * one_minus_s * one_minus_s / (H * H), -r);
}

}  // namespace sph::plain
