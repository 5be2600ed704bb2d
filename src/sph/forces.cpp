#include "sph/forces.hpp"

#include "sph/kernel.hpp"

namespace sph {

void compute_forces(Particles& p, const Pairs& pairs, const Array& v_n, const Viscosity& visc) {
    p.a.setZero();
    p.deps.setZero();
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const Index i = pairs.i[k], j = pairs.j[k];
        const double x_ij = p.x[i] - p.x[j];
        const double v_ij = v_n[i] - v_n[j];
        const double h_ij = 0.5 * (p.h[i] + p.h[j]);
        const double dW_ij = dW(x_ij, h_ij);
        const double c_ij = 0.5 * (p.c_s[i] + p.c_s[j]);
        const double rho_ij = 0.5 * (p.rho[i] + p.rho[j]);
        const double Pi = Pi_ij(visc, x_ij, v_ij, h_ij, c_ij, rho_ij);
        const double bracket = p.P[i] / (p.rho[i] * p.rho[i]) + p.P[j] / (p.rho[j] * p.rho[j]) + Pi;
        p.a[i] -= p.m[j] * bracket * dW_ij;                 // (8)
        p.a[j] += p.m[i] * bracket * dW_ij;                 // (8), dW_ji = -dW_ij
        p.deps[i] += 0.5 * p.m[j] * bracket * v_ij * dW_ij; // (12)
        p.deps[j] += 0.5 * p.m[i] * bracket * v_ij * dW_ij; // (12), v_ji dW_ji = v_ij dW_ij
    }
    // Boundary particles are held fixed: they push, but nothing moves or heats them.
    p.a.head(p.first).setZero();
    p.deps.head(p.first).setZero();
    p.a.tail(p.size() - p.last).setZero();
    p.deps.tail(p.size() - p.last).setZero();
}

}  // namespace sph
