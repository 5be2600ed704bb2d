// Lesson 11: pressure-energy SPH (Saitoh & Makino 2013, ApJ 768, 44; Hopkins
// 2013, MNRAS 428, 2840, section 2.2.2; SWIFT's "PressureEnergy" scheme
// closes the same equations).
//
// Lessons 03-10 find the pressure from the summed density, P = (gamma - 1)
// rho eps. At a contact the density sum of the first light particle takes
// in a heavy neighbour and jumps ahead of eps, so P jumps where the true
// pressure is level: the blip of lessons 06 and 07. Here each particle
// carries x_i = (gamma - 1) m_i eps_i, its share of the pressure, and the
// pressure itself is summed: across a contact in balance the x_j of the
// neighbours add up to the same P on both sides.
//
// The equations of motion come from the same Lagrangian as lesson 06's, with
// the particle's volume x_i / P_i in place of m_i / rho_i (Hopkins 2013,
// section 2.1): the force and heat below conserve momentum and energy pair by
// pair, and h is tied to the summed pressure, h_i P_i = eta x_i, so that the
// grad-h factor is the pressure's own.
#include "lessons/11_pressure_energy/pressure_energy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "lessons/01_kernel/not_written.hpp"

namespace sph::plain {

PressureAt pressure_at(const Particles& p, Index i, double h, double gamma, KernelFunction W, KernelFunction dW) {
    // BEGIN SOLUTION: pressure_at(p, i, h), the summed P, dP/dh and rho at one particle
    // HINT: each particle j within 2h of x_i, i itself included, adds x_j W(r, h) to P (x_j = (gamma - 1) m_j eps_j,
    // HINT: r = x_i - x_j), x_j dW/dh to dP_dh with dW/dh = -(W(r, h) + r dW(r, h)) / h, and m_j W(r, h) to rho;
    // HINT: the particles are ordered by x, so walk from i to each side while x is within 2h.
    PressureAt s;
    const auto add = [&](Index j) {   // one particle's share, with dW/dh = -(W + r dW/dr) / h
        const double r = p.x[i] - p.x[j], w = W(r, h);
        const double x_j = (gamma - 1.0) * p.m[j] * p.eps[j];
        s.P += x_j * w;                                  // (Hopkins 2013, section 2.2.2)
        s.dP_dh += x_j * (-(w + r * dW(r, h)) / h);
        s.rho += p.m[j] * w;
    };
    add(i);
    for (Index j = i - 1; j >= 0 && p.x[i] - p.x[j] < 2.0 * h; --j) add(j);
    for (Index j = i + 1; j < p.size() && p.x[j] - p.x[i] < 2.0 * h; ++j) add(j);
    return s;
    // END SOLUTION
}

void summation_pressure(Particles& p, const std::vector<Pair>& pairs, double gamma, KernelFunction W) {
    // BEGIN SOLUTION: summation_pressure, P_i summed at the current h
    // HINT: as lesson 02's density: every P_i starts at its own share x_i W(0, h_i), x = (gamma - 1) m eps; then each
    // HINT: pair (i, j) adds x_j W(x_ij, h_i) to P_i and x_i W(x_ij, h_j) to P_j.
    p.P.resize(p.size());
    for (Index i = 0; i < p.size(); ++i) p.P[i] = (gamma - 1.0) * p.m[i] * p.eps[i] * W(0.0, p.h[i]);   // self
    for (const auto [i, j] : pairs) {
        const double x_ij = p.x[i] - p.x[j];
        p.P[i] += (gamma - 1.0) * p.m[j] * p.eps[j] * W(x_ij, p.h[i]);
        p.P[j] += (gamma - 1.0) * p.m[i] * p.eps[i] * W(x_ij, p.h[j]);
    }
    // END SOLUTION
}

SmoothingStats solve_pressure_smoothing_lengths(Particles& p, double eta, double gamma, KernelFunction W,
                                                KernelFunction dW) {
    // BEGIN SOLUTION: solve_pressure_smoothing_lengths, h P = eta x by Newton-Raphson
    // HINT: for each real particle, Newton on f(h) = eta x_i / h - P(h) from h = p.h[i] (pressure_at gives P and dP/dh;
    // HINT: f'(h) = -eta x_i / h^2 - dP/dh) until |f| < pressure_h_tolerance eta x_i / h; keep the bracket f's signs give
    // HINT: and halve it (or double h) where a Newton step would leave it; then set p.h, p.P, p.rho and
    // HINT: p.Omega = 1 + (h / P) dP/dh; count the sums in the stats, and throw std::runtime_error if no root is found.
    constexpr int max_iterations = 100;   // halving alone narrows the interval 2^100 times: never reached
    SmoothingStats stats;
    for (Index i = p.first; i < p.last; ++i) {
        const double x_i = (gamma - 1.0) * p.m[i] * p.eps[i];
        double h = p.h[i];
        double lo = 0.0, hi = std::numeric_limits<double>::infinity();   // f(lo) > 0 > f(hi)
        for (int it = 1;; ++it) {
            if (it > max_iterations)
                throw std::runtime_error("particle " + std::to_string(i - p.first) +
                                         ": no smoothing length satisfies h P = eta (gamma - 1) m eps");
            const PressureAt s = pressure_at(p, i, h, gamma, W, dW);
            ++stats.sums;
            const double P_h = eta * x_i / h;   // the pressure h stands for
            const double f = P_h - s.P;          // > 0: h too small
            if (std::abs(f) < pressure_h_tolerance * P_h) {
                p.h[i] = h;
                p.P[i] = s.P;
                p.rho[i] = s.rho;
                p.Omega[i] = 1.0 + h / s.P * s.dP_dh;   // 1 / f_ij (Hopkins 2013, section 2.1)
                stats.most_iterations = std::max(stats.most_iterations, it);
                break;
            }
            if (f > 0.0) lo = h;
            else hi = h;
            const double df = -P_h / h - s.dP_dh;   // f'(h)
            double next = h - f / df;               // Newton
            if (!(df < 0.0) || !(next > lo && next < hi)) {   // it would leave [lo, hi]: halve instead
                next = std::isfinite(hi) ? (lo > 0.0 ? 0.5 * (lo + hi) : 0.5 * hi) : 2.0 * h;
                ++stats.bisections;
            }
            h = next;
        }
    }
    return stats;
    // END SOLUTION
}

void pressure_energy_state(Particles& p, double gamma) {
    p.P.resize(p.size());
    p.c_s.resize(p.size());
    for (Index i = 0; i < p.size(); ++i) {
        if (!p.is_real(i)) p.P[i] = (gamma - 1.0) * p.rho[i] * p.eps[i];   // (6): no sum reaches them
        p.c_s[i] = std::sqrt(gamma * p.P[i] / p.rho[i]);                   // (5)
    }
}

void add_pressure_energy_pair_forces(Particles& p, Index i, Index j, double v_ij, double dW_i, double dW_j,
                                     double Pi_ij, double gamma, EnergyEquation energy) {
    // BEGIN SOLUTION: add_pressure_energy_pair_forces, the pair force and heat of pressure-energy SPH
    // HINT: q = (gamma - 1) eps; G_i = q_i q_j dW_i / (Omega_i P_i), G_j = q_i q_j dW_j / (Omega_j P_j), G_Pi = Pi_ij (dW_i + dW_j)/2;
    // HINT: F_ij = G_i + G_j + G_Pi; a_i -= m_j F_ij, a_j += m_i F_ij; with pdv deps_i += m_j (G_i + G_Pi / 2) v_ij and
    // HINT: deps_j += m_i (G_j + G_Pi / 2) v_ij; with symmetric deps_i += m_j F_ij v_ij / 2 and deps_j += m_i F_ij v_ij / 2.
    const double q_i = (gamma - 1.0) * p.eps[i], q_j = (gamma - 1.0) * p.eps[j];
    const double A_i = q_i / (p.Omega[i] * p.P[i]);   // f_ij / P_i times (gamma - 1) eps_i
    const double A_j = q_j / (p.Omega[j] * p.P[j]);
    const double dW_ij = 0.5 * (dW_i + dW_j);
    const double G_i = A_i * q_j * dW_i, G_j = A_j * q_i * dW_j, G_Pi = Pi_ij * dW_ij;
    const double F_ij = G_i + G_j + G_Pi;
    p.a[i] -= p.m[j] * F_ij;                              // (Hopkins 2013, section 2.2.2), and lesson 04's Pi_ij
    p.a[j] += p.m[i] * F_ij;
    if (energy == EnergyEquation::pdv) {   // each its own P dV work, half the viscous heat (Hopkins 2013, section 2.2.2)
        p.deps[i] += p.m[j] * (G_i + 0.5 * G_Pi) * v_ij;
        p.deps[j] += p.m[i] * (G_j + 0.5 * G_Pi) * v_ij;
    } else {   // half of the pair's work each, as eq. (12)
        p.deps[i] += p.m[j] * 0.5 * F_ij * v_ij;
        p.deps[j] += p.m[i] * 0.5 * F_ij * v_ij;
    }
    // END SOLUTION
}

void add_pair_levelling_conduction(Particles& p, Index i, Index j, double v_ij, double dW_ij, double alpha_u,
                                   double gamma) {
    // BEGIN SOLUTION: add_pair_levelling_conduction, heat that levels the pressure
    // HINT: nothing if v_ij x_ij < 0 (approaching); rho_ij = (rho_i + rho_j)/2, v_sig = sqrt(|P_i - P_j| / rho_ij);
    // HINT: du_ij = (P_i - P_j) / ((gamma - 1) rho_ij), plus eps_i - eps_j where that has the sign of P_i - P_j;
    // HINT: C_ij = alpha_u v_sig du_ij / rho_ij sign(x_ij) dW_ij; deps_i += m_j C_ij, deps_j -= m_i C_ij.
    const double x_ij = p.x[i] - p.x[j];
    if (v_ij * x_ij < 0.0) return;   // approaching: a shock's, left to the viscosity
    const double rho_ij = 0.5 * (p.rho[i] + p.rho[j]);
    const double v_sig = std::sqrt(std::abs(p.P[i] - p.P[j]) / rho_ij);
    const double du_P = (p.P[i] - p.P[j]) / ((gamma - 1.0) * rho_ij);   // the pressure difference as an energy
    const double du_eps = p.eps[i] - p.eps[j];
    const double du_ij = du_P + (du_eps * du_P > 0.0 ? du_eps : 0.0);   // Price's term where it levels P too
    const double rhat_dW = std::copysign(1.0, x_ij) * dW_ij;            // <= 0
    const double C_ij = alpha_u * v_sig * du_ij / rho_ij * rhat_dW;
    p.deps[i] += p.m[j] * C_ij;
    p.deps[j] -= p.m[i] * C_ij;
    // END SOLUTION
}

}  // namespace sph::plain
