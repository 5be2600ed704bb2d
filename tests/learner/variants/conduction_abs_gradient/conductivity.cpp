// A correct version of lesson 07's function, written otherwise: the flow from
// i to j with -|dW_ij| for (x_ij/|x_ij|) dW_ij (a kernel that falls with r
// makes it so on either side), taken from i and given to j. The learner's
// checks must pass it.
#include <cmath>

#include "lessons/07_conductivity/conductivity.hpp"

namespace sph::plain {

void add_pair_conduction(Particles& p, Index i, Index j, double dW_ij, double alpha_u) {
    const double rho_ij = (p.rho[i] + p.rho[j]) / 2.0;
    const double v_sig = std::sqrt(std::abs(p.P[j] - p.P[i]) / rho_ij);
    const double flow = alpha_u * v_sig * (p.eps[i] - p.eps[j]) / rho_ij * std::abs(dW_ij);   // > 0 when i is hotter
    p.deps[i] -= p.m[j] * flow;
    p.deps[j] += p.m[i] * flow;
}

}  // namespace sph::plain
