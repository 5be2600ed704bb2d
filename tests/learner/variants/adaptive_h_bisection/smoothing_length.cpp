// A correct version of lesson 06's functions, written otherwise: the density
// sum over the run of neighbours found first, the solve by bisection in ln h
// alone (no Newton step), and the pair's force and heat term by term. The
// learner's checks must pass it.
#include <cmath>
#include <stdexcept>
#include <string>

#include "lessons/06_adaptive_h/smoothing_length.hpp"

namespace sph::plain {

DensityAt density_at(const Particles& p, Index i, double h, KernelFunction W, KernelFunction dW) {
    Index lo = i, hi = i;   // the neighbours within 2h are a run of the sorted particles
    while (lo > 0 && p.x[i] - p.x[lo - 1] < 2.0 * h) --lo;
    while (hi + 1 < p.size() && p.x[hi + 1] - p.x[i] < 2.0 * h) ++hi;
    DensityAt d;
    for (Index j = lo; j <= hi; ++j) {
        const double r = p.x[i] - p.x[j];
        const double W_r = W(r, h);
        d.rho += p.m[j] * W_r;
        d.drho_dh += p.m[j] * (-(W_r + r * dW(r, h)) / h);
    }
    return d;
}

SmoothingStats solve_smoothing_lengths(Particles& p, double eta, KernelFunction W, KernelFunction dW) {
    SmoothingStats stats;
    for (Index i = p.first; i < p.last; ++i) {
        int sums = 0;
        // f(h) = eta m / h - rho(h): > 0 below the root, < 0 above it.
        const auto f_at = [&](double h, DensityAt& d) {
            if (++sums > 400) throw std::runtime_error("particle " + std::to_string(i - p.first) + ": no h with h = eta m / rho");
            ++stats.sums;
            d = density_at(p, i, h, W, dW);
            return eta * p.m[i] / h - d.rho;
        };
        bool found = false;
        const auto done = [&](double h, double f, const DensityAt& d) {
            if (!(std::abs(f) < h_tolerance * eta * p.m[i] / h)) return false;
            found = true;
            p.h[i] = h;
            p.rho[i] = d.rho;
            p.Omega[i] = 1.0 + h * d.drho_dh / d.rho;
            if (sums > stats.most_iterations) stats.most_iterations = sums;
            return true;
        };
        DensityAt d;
        double h = p.h[i], f = f_at(h, d);
        if (done(h, f, d)) continue;
        // A bracket: step away from h by a growing factor until f changes sign.
        double lo = h, hi = h, factor = 1.02;
        if (f > 0.0) {
            do {
                lo = hi;
                hi *= factor;
                factor *= factor;
                f = f_at(hi, d);
                if (done(hi, f, d)) break;
            } while (f > 0.0);
        } else {
            do {
                hi = lo;
                lo /= factor;
                factor *= factor;
                f = f_at(lo, d);
                if (done(lo, f, d)) break;
            } while (f < 0.0);
        }
        if (found) continue;
        // Then halve it in ln h until the midpoint is a root to the tolerance.
        while (true) {
            const double mid = std::sqrt(lo * hi);
            f = f_at(mid, d);
            ++stats.bisections;
            if (done(mid, f, d)) break;
            (f > 0.0 ? lo : hi) = mid;
        }
    }
    return stats;
}

void add_grad_h_pair_forces(Particles& p, Index i, Index j, double v_ij, double dW_i, double dW_j, double Pi_ij,
                            EnergyEquation energy) {
    const double dW_ij = 0.5 * (dW_i + dW_j);
    const double pressure_i = p.P[i] / (p.Omega[i] * p.rho[i] * p.rho[i]) * dW_i;   // i's side, with its own h
    const double pressure_j = p.P[j] / (p.Omega[j] * p.rho[j] * p.rho[j]) * dW_j;
    const double viscous = Pi_ij * dW_ij;
    p.a[i] -= p.m[j] * pressure_i + p.m[j] * pressure_j + p.m[j] * viscous;
    p.a[j] += p.m[i] * pressure_i + p.m[i] * pressure_j + p.m[i] * viscous;
    if (energy == EnergyEquation::pdv) {
        p.deps[i] += p.m[j] * v_ij * pressure_i + 0.5 * p.m[j] * v_ij * viscous;
        p.deps[j] += p.m[i] * v_ij * pressure_j + 0.5 * p.m[i] * v_ij * viscous;
    } else {
        const double half_work = 0.5 * (pressure_i + pressure_j + viscous) * v_ij;
        p.deps[i] += p.m[j] * half_work;
        p.deps[j] += p.m[i] * half_work;
    }
}

}  // namespace sph::plain
