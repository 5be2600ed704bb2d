// A correct version of lesson 03's functions, written otherwise: the
// equation of state with its factors in another order; the pair's force on
// j from j's side (dW_ji = dW(x_j - x_i)) instead of by the mirror; the
// heating from the pair's work; symplectic Euler in three loops. The
// learner's checks must pass it.
#include <cmath>

#include "lessons/03_pressure/pressure.hpp"

namespace sph::plain {

double pressure(double gamma, double rho, double eps) { return rho * eps * (gamma - 1.0); }

double sound_speed(double gamma, double rho, double P) { return std::sqrt(gamma * P) / std::sqrt(rho); }

void equation_of_state(Particles& p, double gamma) {
    p.P.resize(p.size());
    p.c_s.resize(p.size());
    for (Index i = 0; i < p.size(); ++i) {
        p.P[i] = pressure(gamma, p.rho[i], p.eps[i]);
        p.c_s[i] = sound_speed(gamma, p.rho[i], p.P[i]);
    }
}

void add_pair_forces(Particles& p, const Array& v_n, Index i, Index j, double Pi_ij, KernelFunction dW) {
    const double h_ij = (p.h[i] + p.h[j]) / 2.0;
    const double bracket = p.P[i] / p.rho[i] / p.rho[i] + p.P[j] / p.rho[j] / p.rho[j] + Pi_ij;
    const double dW_ij = dW(p.x[i] - p.x[j], h_ij), dW_ji = dW(p.x[j] - p.x[i], h_ij);
    p.a[i] += -p.m[j] * bracket * dW_ij;
    p.a[j] += -p.m[i] * bracket * dW_ji;
    const double work = bracket * dW_ij * (v_n[i] - v_n[j]);   // = bracket dW_ji (v_j - v_i)
    p.deps[i] += 0.5 * p.m[j] * work;
    p.deps[j] += 0.5 * p.m[i] * work;
}

void symplectic_euler(Particles& p, double dt, const Sums& sums) {
    sums.forces(p, p.v);
    for (Index i = p.first; i < p.last; ++i) p.v[i] = p.v[i] + p.a[i] * dt;
    for (Index i = p.first; i < p.last; ++i) p.eps[i] = p.eps[i] + p.deps[i] * dt;
    for (Index i = p.first; i < p.last; ++i) p.x[i] = p.x[i] + p.v[i] * dt;
    sums.density(p);
}

}  // namespace sph::plain
