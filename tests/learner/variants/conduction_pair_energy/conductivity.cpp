// A correct version of lesson 07's function, written otherwise: the energy the
// pair moves, m_i m_j C_ij, shared out by each particle's mass, with the
// signal speed's root taken of numerator and denominator apart. The
// learner's checks must pass it.
#include <cmath>

#include "lessons/07_conductivity/conductivity.hpp"

namespace sph::plain {

void add_pair_conduction(Particles& p, Index i, Index j, double dW_ij, double alpha_u) {
    const double x_ij = p.x[i] - p.x[j];
    const double rho_ij = 0.5 * p.rho[i] + 0.5 * p.rho[j];
    const double v_sig = std::sqrt(std::fabs(p.P[i] - p.P[j])) / std::sqrt(rho_ij);
    const double rhat = x_ij > 0.0 ? 1.0 : -1.0;
    const double energy = p.m[i] * p.m[j] * alpha_u * v_sig * (p.eps[i] - p.eps[j]) * rhat * dW_ij / rho_ij;   // to i, from j
    p.deps[i] += energy / p.m[i];
    p.deps[j] -= energy / p.m[j];
}

}  // namespace sph::plain
