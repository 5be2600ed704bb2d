// Lesson 09: Wendland's C2 kernel. It integrates to one (5/8 x 2 x 4/5 = 1)
// and its Fourier transform is positive, so particles do not pair up however
// many neighbours they have; M4's is not, and they pair when h/dx grows. Its
// price: on a uniform lattice its density sum is biased high at the h/dx
// where M4 is exact (lesson 09 measures by how much).
#include "lessons/09_wendland/wendland.hpp"

#include <cmath>

#include "lessons/01_kernel/not_written.hpp"

namespace sph::plain {

double W_C2(double r, double h) {
    // BEGIN SOLUTION: W_C2(r, h), the Wendland C2 kernel
    // HINT: q = |r| / h; 0 from q = 2 on, else 5/(8h) (1 - q/2)^3 (1 + 3q/2) (the 1D Wendland C2, reach 2h).
    const double q = std::abs(r) / h;
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q;
    return 5.0 / (8.0 * h) * a * a * a * (1.0 + 1.5 * q);
    // END SOLUTION
}

double dW_C2(double r, double h) {
    // BEGIN SOLUTION: dW_C2(r, h), its derivative
    // HINT: differentiate (1 - q/2)^3 (1 + 3q/2) in q (both factors: the product rule), times 5/(8h);
    // HINT: then multiply by dq/dr = sign(r) / h; 0 from q = 2 on.
    // d/dq of (1 - q/2)^3 (1 + 3q/2) is -3 q (1 - q/2)^2: zero at q = 0 (a smooth peak) and at q = 2.
    const double q = std::abs(r) / h;
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q, sign = r < 0.0 ? -1.0 : 1.0;
    return sign * 5.0 / (8.0 * h * h) * -3.0 * q * a * a;
    // END SOLUTION
}

}  // namespace sph::plain
