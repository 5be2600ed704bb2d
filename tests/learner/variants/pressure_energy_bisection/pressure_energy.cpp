// A correct version of lesson 11's functions, written otherwise: h from the
// pressure by bisection alone (after a look at the particle's own h), the
// sums at one particle by two walks from it, the summed pressure as lesson
// 02's density with x in place of m, the pair's force and heat from one
// common factor, and the levelling conduction with Price's term by
// std::signbit. The learner's checks must pass it.
#include "lessons/11_pressure_energy/pressure_energy.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace sph::plain {

PressureAt pressure_at(const Particles& p, Index i, double h, double gamma, KernelFunction W, KernelFunction dW) {
    double P = 0.0, dP = 0.0, rho = 0.0;
    const auto take = [&](Index j) {
        const double r = p.x[i] - p.x[j], x_j = (gamma - 1.0) * p.m[j] * p.eps[j];
        P += x_j * W(r, h);
        dP -= x_j * (W(r, h) + r * dW(r, h)) / h;
        rho += p.m[j] * W(r, h);
    };
    take(i);
    for (Index j = i + 1; j < p.size() && p.x[j] < p.x[i] + 2.0 * h; ++j) take(j);
    for (Index j = i - 1; j >= 0 && p.x[j] > p.x[i] - 2.0 * h; --j) take(j);
    return {P, dP, rho};
}

void summation_pressure(Particles& p, const std::vector<Pair>& pairs, double gamma, KernelFunction W) {
    p.P.setZero(p.size());
    for (Index i = 0; i < p.size(); ++i) p.P[i] += (gamma - 1.0) * p.m[i] * p.eps[i] * W(0.0, p.h[i]);
    for (const auto [i, j] : pairs) {
        const double r = p.x[j] - p.x[i];   // W is even
        p.P[i] += (gamma - 1.0) * p.eps[j] * p.m[j] * W(r, p.h[i]);
        p.P[j] += (gamma - 1.0) * p.eps[i] * p.m[i] * W(r, p.h[j]);
    }
}

SmoothingStats solve_pressure_smoothing_lengths(Particles& p, double eta, double gamma, KernelFunction W,
                                                KernelFunction dW) {
    SmoothingStats stats;
    for (Index i = p.first; i < p.last; ++i) {
        const double x_i = (gamma - 1.0) * p.m[i] * p.eps[i];
        const auto f = [&](double h, PressureAt& s) {
            s = pressure_at(p, i, h, gamma, W, dW);
            ++stats.sums;
            return eta * x_i / h - s.P;
        };
        const auto done = [&](double h, double value) { return std::abs(value) < pressure_h_tolerance * eta * x_i / h; };
        PressureAt s;
        double h = p.h[i], value = f(h, s);
        int iterations = 1;
        if (!done(h, value)) {
            double lo = h, hi = h;   // f(lo) > 0 > f(hi): f falls with h
            PressureAt t;
            while (f(lo, t) <= 0.0) lo *= 0.5;
            while (f(hi, t) >= 0.0) hi *= 2.0;
            while (true) {
                if (++iterations > 300)
                    throw std::runtime_error("particle " + std::to_string(i - p.first) + ": bisection found no h with h P = eta x");
                h = 0.5 * (lo + hi);
                value = f(h, s);
                ++stats.bisections;
                if (done(h, value)) break;
                (value > 0.0 ? lo : hi) = h;
            }
        }
        p.h[i] = h;
        p.P[i] = s.P;
        p.rho[i] = s.rho;
        p.Omega[i] = (s.P + h * s.dP_dh) / s.P;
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
    const double common = std::pow(gamma - 1.0, 2) * p.eps[i] * p.eps[j];   // q_i q_j
    const double G_i = common / p.Omega[i] / p.P[i] * dW_i, G_j = common / p.Omega[j] / p.P[j] * dW_j;
    const double visc = 0.5 * Pi_ij * (dW_i + dW_j);
    p.a[i] -= p.m[j] * (G_i + G_j + visc);
    p.a[j] += p.m[i] * (G_i + G_j + visc);
    const bool pdv = energy == EnergyEquation::pdv;
    p.deps[i] += p.m[j] * v_ij * (pdv ? G_i + 0.5 * visc : 0.5 * (G_i + G_j + visc));
    p.deps[j] += p.m[i] * v_ij * (pdv ? G_j + 0.5 * visc : 0.5 * (G_i + G_j + visc));
}

void add_pair_levelling_conduction(Particles& p, Index i, Index j, double v_ij, double dW_ij, double alpha_u,
                                   double gamma) {
    const double x_ij = p.x[i] - p.x[j];
    if (v_ij * x_ij < 0.0) return;
    const double rho_ij = 0.5 * (p.rho[i] + p.rho[j]), dP = p.P[i] - p.P[j], de = p.eps[i] - p.eps[j];
    const bool levels_too = de != 0.0 && dP != 0.0 && std::signbit(de) == std::signbit(dP);
    const double du = dP / ((gamma - 1.0) * rho_ij) + (levels_too ? de : 0.0);
    const double flow = alpha_u * std::sqrt(std::fabs(dP) / rho_ij) * du / rho_ij * (std::signbit(x_ij) ? -dW_ij : dW_ij);
    p.deps[i] += p.m[j] * flow;
    p.deps[j] -= p.m[i] * flow;
}

}  // namespace sph::plain
