// Lesson 06: h = eta m / rho, solved with rho, and the grad-h forces.
//
// With h tied to the particle's own density the summation of lesson 02
// becomes an equation for h: the density the sum gives at h must be the
// density that h stands for, eta m / h. One Newton-Raphson step per sum; it
// starts from the h of the step before, which is already close, and
// converges quadratically (the lesson's book page quotes the sums a particle
// takes a step). Where a Newton step would leave the interval that the signs
// of f have shown to hold the root, it halves that interval instead.
//
// The factor Omega_i says how much of a change of rho_i the change of h_i
// takes back; the forces divide each side's pressure term by it, which keeps
// the momentum and energy exact although h varies (Price 2012, J. Comput.
// Phys. 231, 759, section 2.5).
#include "lessons/06_adaptive_h/smoothing_length.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "lessons/01_kernel/not_written.hpp"

namespace sph::plain {

DensityAt density_at(const Particles& p, Index i, double h, KernelFunction W, KernelFunction dW) {
    // BEGIN SOLUTION: density_at(p, i, h), rho and drho/dh at one particle
    // HINT: the particle itself (j = i, r = 0), then walk out from i both ways while |x_i - x_j| < 2h (the particles are
    // HINT: sorted by x), with the h given: each j adds m_j W(r, h) to rho and m_j dW/dh to drho_dh, where
    // HINT: dW/dh = -(W(r, h) + r dW(r, h)) / h and r = x_i - x_j.
    DensityAt d;
    const auto add = [&](Index j) {   // one particle's share, with dW/dh = -(W + r dW/dr) / h
        const double r = p.x[i] - p.x[j], w = W(r, h);
        d.rho += p.m[j] * w;
        d.drho_dh += p.m[j] * (-(w + r * dW(r, h)) / h);
    };
    add(i);
    // The particles stay sorted by x: walk out from i until out of reach.
    for (Index j = i - 1; j >= 0 && p.x[i] - p.x[j] < 2.0 * h; --j) add(j);
    for (Index j = i + 1; j < p.size() && p.x[j] - p.x[i] < 2.0 * h; ++j) add(j);
    return d;
    // END SOLUTION
}

SmoothingStats solve_smoothing_lengths(Particles& p, double eta, KernelFunction W, KernelFunction dW) {
    // BEGIN SOLUTION: solve_smoothing_lengths, h = eta m / rho by Newton-Raphson
    // HINT: for each real particle, from its h: d = density_at(p, i, h, W, dW), f = eta m_i / h - d.rho; once |f| <
    // HINT: h_tolerance eta m_i / h store h, rho = d.rho and Omega = 1 + h / d.rho * d.drho_dh; else a Newton step,
    // HINT: h -= f / f' with f' = -eta m_i / h^2 - d.drho_dh, but halve the bracket [lo, hi] (f(lo) > 0 > f(hi)) where
    // HINT: Newton would leave it; throw std::runtime_error after 100 steps; count sums, most iterations, halvings.
    constexpr int max_iterations = 100;   // halving alone narrows the interval 2^100 times: never reached
    SmoothingStats stats;
    for (Index i = p.first; i < p.last; ++i) {
        double h = p.h[i];
        double lo = 0.0, hi = std::numeric_limits<double>::infinity();   // f(lo) > 0 > f(hi)
        for (int it = 1;; ++it) {
            if (it > max_iterations)
                throw std::runtime_error("particle " + std::to_string(i - p.first) +
                                         ": no smoothing length satisfies h = eta m / rho");
            const DensityAt d = density_at(p, i, h, W, dW);
            ++stats.sums;
            const double rho_h = eta * p.m[i] / h;   // the density h stands for
            const double f = rho_h - d.rho;          // > 0: h too small
            if (std::abs(f) < h_tolerance * rho_h) {
                p.h[i] = h;
                p.rho[i] = d.rho;
                p.Omega[i] = 1.0 + h / d.rho * d.drho_dh;
                stats.most_iterations = std::max(stats.most_iterations, it);
                break;
            }
            if (f > 0.0) lo = h;
            else hi = h;
            const double df = -rho_h / h - d.drho_dh;   // f'(h)
            double next = h - f / df;                   // Newton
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

void add_grad_h_pair_forces(Particles& p, Index i, Index j, double v_ij, double dW_i, double dW_j, double Pi_ij,
                            EnergyEquation energy) {
    // BEGIN SOLUTION: add_grad_h_pair_forces, eqs. (8) and (12) in the grad-h form
    // HINT: A_k = P_k / (Omega_k rho_k^2); F_ij = A_i dW_i + A_j dW_j + Pi_ij dW_ij, dW_ij = (dW_i + dW_j)/2;
    // HINT: a_i -= m_j F_ij, a_j += m_i F_ij; energy pdv: deps_i += m_j (A_i dW_i + Pi_ij dW_ij / 2) v_ij and j's
    // HINT: mirror (m_i, A_j dW_j); symmetric: deps_i += m_j F_ij v_ij / 2 and deps_j += m_i F_ij v_ij / 2.
    const double A_i = p.P[i] / (p.Omega[i] * p.rho[i] * p.rho[i]);
    const double A_j = p.P[j] / (p.Omega[j] * p.rho[j] * p.rho[j]);
    const double dW_ij = 0.5 * (dW_i + dW_j);
    const double G_i = A_i * dW_i, G_j = A_j * dW_j, G_Pi = Pi_ij * dW_ij;
    const double F_ij = G_i + G_j + G_Pi;
    p.a[i] -= p.m[j] * F_ij;   // (8), grad-h form
    p.a[j] += p.m[i] * F_ij;
    if (energy == EnergyEquation::pdv) {   // each its own P dV, half the viscous heat
        p.deps[i] += p.m[j] * (G_i + 0.5 * G_Pi) * v_ij;   // (12), P dV form
        p.deps[j] += p.m[i] * (G_j + 0.5 * G_Pi) * v_ij;
    } else {
        p.deps[i] += p.m[j] * 0.5 * F_ij * v_ij;   // (12)
        p.deps[j] += p.m[i] * 0.5 * F_ij * v_ij;
    }
    // END SOLUTION
}

}  // namespace sph::plain
