// A correct version of lesson 03's functions, written otherwise: the sound
// speed from the long form of eq. (5), the pair's terms as each side's
// pressure term and the viscosity's, added one by one, and symplectic
// Euler with whole-array operations. The learner's checks must pass it.
#include <cmath>

#include "lessons/03_pressure/pressure.hpp"

namespace sph::plain {

double pressure(double gamma, double rho, double eps) {
    const double gm1 = gamma - 1.0;
    return gm1 * (rho * eps);
}

double sound_speed(double gamma, double rho, double P) {
    const double eps = P / ((gamma - 1.0) * rho);
    return std::sqrt((gamma - 1.0) * eps + P / (rho * rho) * (gamma - 1.0) * rho);   // (5) as written
}

void equation_of_state(Particles& p, double gamma) {
    p.P.resize(p.size());
    p.c_s.resize(p.size());
    for (Index i = 0; i < p.size(); ++i) {
        p.P[i] = pressure(gamma, p.rho[i], p.eps[i]);
        p.c_s[i] = sound_speed(gamma, p.rho[i], p.P[i]);
    }
}

void add_pair_forces(Particles& p, const Array& v_n, Index i, Index j, double Pi_ij, KernelFunction dW) {
    const double dW_ij = dW(p.x[i] - p.x[j], 0.5 * p.h[i] + 0.5 * p.h[j]);
    const double terms[3] = {p.P[i] / (p.rho[i] * p.rho[i]), p.P[j] / (p.rho[j] * p.rho[j]), Pi_ij};
    for (const double term : terms) {
        p.a[i] -= p.m[j] * term * dW_ij;
        p.a[j] += p.m[i] * term * dW_ij;
        p.deps[i] += 0.5 * p.m[j] * term * (v_n[i] - v_n[j]) * dW_ij;
        p.deps[j] += 0.5 * p.m[i] * term * (v_n[i] - v_n[j]) * dW_ij;
    }
}

void symplectic_euler(Particles& p, double dt, const Sums& sums) {
    sums.forces(p, p.v);
    const Index n = p.last - p.first;
    p.v.segment(p.first, n) += dt * p.a.segment(p.first, n);
    p.x.segment(p.first, n) += dt * p.v.segment(p.first, n);
    p.eps.segment(p.first, n) += dt * p.deps.segment(p.first, n);
    sums.density(p);
}

}  // namespace sph::plain
