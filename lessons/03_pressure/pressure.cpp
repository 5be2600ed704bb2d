// Lesson 03: pressure. The ideal gas, eqs. (6) and (5); the pressure force
// and the energy equation,
//
//   a_i      = -     sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) dW_ij           (8)
//   deps_i   =  1/2  sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) v_ij dW_ij      (12)
//
// one pair at a time; and symplectic Euler, the simplest integrator that
// suits particles.
//
// Why a pair at a time: the bracket is the same seen from i or from j, and
// dW_ij = dW(x_i - x_j, h_ij) is odd in x_i - x_j, so what j does to i, i
// does back to j: a_i gets -m_j F_ij and a_j gets +m_i F_ij. The momentum
// the pair exchanges, m_i m_j F_ij, cancels exactly, and so the total
// momentum is conserved to round-off, whatever the particles do. The same
// holds for the energy: v_ji dW_ji = v_ij dW_ij, so both particles are
// heated by the same half of the pair's work.
#include "lessons/03_pressure/pressure.hpp"

#include <cmath>

#include "lessons/01_kernel/not_written.hpp"

namespace sph::plain {

double pressure(double gamma, double rho, double eps) {
    // BEGIN SOLUTION: pressure(gamma, rho, eps), eq. (6)
    // HINT: eq. (6), the ideal gas: P = (gamma - 1) rho eps.
    return (gamma - 1.0) * rho * eps;   // (6)
    // END SOLUTION
}

double sound_speed(double gamma, double rho, double P) {
    // BEGIN SOLUTION: sound_speed(gamma, rho, P), eq. (5)
    // HINT: eq. (5) simplifies: c_s^2 = gamma P / rho.
    // (5): c_s^2 = (gamma - 1) eps + P/rho^2 (gamma - 1) rho, and (gamma - 1) eps = P/rho.
    // (The source prints its first term as (gamma - 1) rho eps, a pressure, not a squared speed.)
    return std::sqrt(gamma * P / rho);   // (5)
    // END SOLUTION
}

void equation_of_state(Particles& p, double gamma) {
    p.P.resize(p.size());
    p.c_s.resize(p.size());
    for (Index i = 0; i < p.size(); ++i) {
        p.P[i] = pressure(gamma, p.rho[i], p.eps[i]);      // (6)
        p.c_s[i] = sound_speed(gamma, p.rho[i], p.P[i]);   // (5)
    }
}

void add_pair_forces(Particles& p, const Array& v_n, Index i, Index j, double Pi_ij, KernelFunction dW) {
    // BEGIN SOLUTION: add_pair_forces, the pair terms of eqs. (8) and (12)
    // HINT: x_ij, v_ij (from v_n), h_ij = (h_i + h_j) / 2 and dW_ij = dW(x_ij, h_ij); F_ij = (P_i/rho_i^2 +
    // HINT: P_j/rho_j^2 + Pi_ij) dW_ij; a_i -= m_j F_ij, a_j += m_i F_ij; each deps gets half of F_ij v_ij, times the other mass.
    const double x_ij = p.x[i] - p.x[j];
    const double v_ij = v_n[i] - v_n[j];
    const double h_ij = 0.5 * (p.h[i] + p.h[j]);
    const double dW_ij = dW(x_ij, h_ij);   // nabla_i W_ij
    const double F_ij = (p.P[i] / (p.rho[i] * p.rho[i]) + p.P[j] / (p.rho[j] * p.rho[j]) + Pi_ij) * dW_ij;
    p.a[i] -= p.m[j] * F_ij;                   // (8)
    p.a[j] += p.m[i] * F_ij;                   // (8), dW_ji = -dW_ij
    p.deps[i] += p.m[j] * 0.5 * F_ij * v_ij;   // (12)
    p.deps[j] += p.m[i] * 0.5 * F_ij * v_ij;   // (12), v_ji dW_ji = v_ij dW_ij
    // END SOLUTION
}

void symplectic_euler(Particles& p, double dt, const Sums& sums) {
    // BEGIN SOLUTION: symplectic_euler(p, dt, sums), lesson 03's integrator
    // HINT: sums.forces(p, p.v); then for each real particle v += dt a, x += dt v, eps += dt deps; then sums.density(p).
    sums.forces(p, p.v);   // a^n, deps^n at x^n, v^n
    for (Index i = p.first; i < p.last; ++i) {
        p.v[i] += dt * p.a[i];
        p.x[i] += dt * p.v[i];
        p.eps[i] += dt * p.deps[i];   // (11)
    }
    sums.density(p);   // rho, P, c_s at x^{n+1}
    // END SOLUTION
}

}  // namespace sph::plain
