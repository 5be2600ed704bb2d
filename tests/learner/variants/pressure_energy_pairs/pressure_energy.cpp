// A correct version of lesson 11's functions, written otherwise: the sums at
// one particle over every particle (no use of their order), the summed
// pressure from an array of shares, Newton's iteration in ln h with a
// bracket found first by doubling and halving, the pair force one term at a
// time, and the levelling conduction with its cases spelled out. The
// learner's checks must pass it.
#include "lessons/11_pressure_energy/pressure_energy.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace sph::plain {

PressureAt pressure_at(const Particles& p, Index i, double h, double gamma, KernelFunction W, KernelFunction dW) {
    PressureAt s;
    for (Index j = 0; j < p.size(); ++j) {
        const double r = p.x[i] - p.x[j];
        if (std::abs(r) >= 2.0 * h) continue;
        const double share = (gamma - 1.0) * p.m[j] * p.eps[j];
        const double w = W(r, h), dw_dh = -(w + r * dW(r, h)) / h;
        s.P += share * w;
        s.dP_dh += share * dw_dh;
        s.rho += p.m[j] * w;
    }
    return s;
}

void summation_pressure(Particles& p, const std::vector<Pair>& pairs, double gamma, KernelFunction W) {
    const Array share = (gamma - 1.0) * p.m * p.eps;
    Array P(p.size());
    for (Index i = 0; i < p.size(); ++i) P[i] = share[i] * W(0.0, p.h[i]);
    for (const Pair& pair : pairs) {
        const double r = p.x[pair.i] - p.x[pair.j];
        P[pair.i] += share[pair.j] * W(r, p.h[pair.i]);
        P[pair.j] += share[pair.i] * W(-r, p.h[pair.j]);
    }
    p.P = P;
}

SmoothingStats solve_pressure_smoothing_lengths(Particles& p, double eta, double gamma, KernelFunction W,
                                                KernelFunction dW) {
    SmoothingStats stats;
    for (Index i = p.first; i < p.last; ++i) {
        const double x_i = (gamma - 1.0) * p.m[i] * p.eps[i];
        // g(u) = eta x_i e^-u - P(e^u) in u = ln h: decreasing, so a bracket
        // [lo, hi] with g(lo) > 0 > g(hi) holds the root.
        const auto g = [&](double h, PressureAt& s) {
            s = pressure_at(p, i, h, gamma, W, dW);
            ++stats.sums;
            return eta * x_i / h - s.P;
        };
        PressureAt s;
        double h = p.h[i], f = g(h, s);
        int iterations = 1;
        double lo = h, hi = h;
        if (!(std::abs(f) < pressure_h_tolerance * eta * x_i / h)) {
            PressureAt t;
            if (f > 0.0) {   // h too small
                while (g(hi *= 2.0, t) > 0.0) ++iterations;
            } else {
                while (g(lo *= 0.5, t) < 0.0) ++iterations;
            }
            for (;; ++iterations) {
                if (iterations > 200)
                    throw std::runtime_error("particle " + std::to_string(i - p.first) + ": h P = eta x has no root found");
                f = g(h, s);
                if (std::abs(f) < pressure_h_tolerance * eta * x_i / h) break;
                if (f > 0.0) lo = h;
                else hi = h;
                // d g / d ln h = -eta x_i / h - h dP/dh
                const double slope = -eta * x_i / h - h * s.dP_dh;
                double next = slope < 0.0 ? h * std::exp(-f / slope) : 0.0;
                if (!(next > lo && next < hi)) {
                    next = std::sqrt(lo * hi);
                    ++stats.bisections;
                }
                h = next;
            }
        }
        p.h[i] = h;
        p.P[i] = s.P;
        p.rho[i] = s.rho;
        p.Omega[i] = 1.0 + h * s.dP_dh / s.P;
        stats.most_iterations = std::max(stats.most_iterations, iterations);
    }
    return stats;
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
    const double qq = (gamma - 1.0) * p.eps[i] * (gamma - 1.0) * p.eps[j];
    const double terms[3] = {qq * dW_i / (p.Omega[i] * p.P[i]), qq * dW_j / (p.Omega[j] * p.P[j]), Pi_ij * (dW_i + dW_j) / 2.0};
    for (int k = 0; k < 3; ++k) {
        p.a[i] -= p.m[j] * terms[k];
        p.a[j] += p.m[i] * terms[k];
    }
    if (energy == EnergyEquation::symmetric) {
        const double work = (terms[0] + terms[1] + terms[2]) * v_ij / 2.0;
        p.deps[i] += p.m[j] * work;
        p.deps[j] += p.m[i] * work;
        return;
    }
    p.deps[i] += p.m[j] * v_ij * terms[0] + p.m[j] * v_ij * terms[2] / 2.0;
    p.deps[j] += p.m[i] * v_ij * terms[1] + p.m[i] * v_ij * terms[2] / 2.0;
}

void add_pair_levelling_conduction(Particles& p, Index i, Index j, double v_ij, double dW_ij, double alpha_u,
                                   double gamma) {
    const double x_ij = p.x[i] - p.x[j];
    const bool approaching = v_ij * x_ij < 0.0;
    if (approaching) return;
    const double rho_ij = (p.rho[i] + p.rho[j]) / 2.0, dP = p.P[i] - p.P[j];
    double du = dP / (gamma - 1.0) / rho_ij;
    const double deps = p.eps[i] - p.eps[j];
    if ((deps > 0.0 && dP > 0.0) || (deps < 0.0 && dP < 0.0)) du += deps;
    const double grad = x_ij > 0.0 ? dW_ij : -dW_ij;
    const double C_ij = alpha_u * std::sqrt(std::abs(dP) / rho_ij) * du * grad / rho_ij;
    p.deps[i] += p.m[j] * C_ij;
    p.deps[j] += -p.m[i] * C_ij;
}

}  // namespace sph::plain
