// A correct version of lesson 06's functions, written otherwise: the density
// sum in two walks from the particle, dW/dh by q; the solve by Newton on
// g(h) = h rho(h) - eta m (the same root; g rises with h, g' = rho Omega),
// bisecting its bracket where a step would leave it; the pair's heat from the
// pair's work. The learner's checks must pass it.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "lessons/06_adaptive_h/smoothing_length.hpp"

namespace sph::plain {

DensityAt density_at(const Particles& p, Index i, double h, KernelFunction W, KernelFunction dW) {
    DensityAt d;
    const auto add = [&](Index j) {
        const double r = p.x[i] - p.x[j], q = r / h, w = W(r, h);
        d.rho += p.m[j] * w;
        d.drho_dh -= p.m[j] * (w / h + q * dW(r, h));
    };
    for (Index j = i; j >= 0 && p.x[i] - p.x[j] < 2.0 * h; --j) add(j);   // i itself first
    for (Index j = i + 1; j < p.size() && p.x[j] - p.x[i] < 2.0 * h; ++j) add(j);
    return d;
}

SmoothingStats solve_smoothing_lengths(Particles& p, double eta, KernelFunction W, KernelFunction dW) {
    SmoothingStats stats;
    for (Index i = p.first; i < p.last; ++i) {
        const double target = eta * p.m[i];   // h rho(h) at the root
        double h = p.h[i], lo = 0.0, hi = std::numeric_limits<double>::infinity();   // g(lo) < 0 < g(hi)
        int n = 0;
        while (true) {
            if (++n > 100) throw std::runtime_error("particle " + std::to_string(i - p.first) + ": h = eta m / rho has no root");
            const DensityAt d = density_at(p, i, h, W, dW);
            ++stats.sums;
            const double g = h * d.rho - target;   // |g| < tol eta m is |f| < tol eta m / h
            if (std::abs(g) < h_tolerance * target) {
                p.h[i] = h;
                p.rho[i] = d.rho;
                p.Omega[i] = 1.0 + (h / d.rho) * d.drho_dh;
                if (n > stats.most_iterations) stats.most_iterations = n;
                break;
            }
            (g < 0.0 ? lo : hi) = h;
            const double slope = d.rho + h * d.drho_dh;   // rho Omega
            double next = h - g / slope;
            if (!(slope > 0.0) || !(next > lo) || !(next < hi)) {
                next = hi == std::numeric_limits<double>::infinity() ? 2.0 * h : lo == 0.0 ? 0.5 * hi : 0.5 * (lo + hi);
                ++stats.bisections;
            }
            h = next;
        }
    }
    return stats;
}

void add_grad_h_pair_forces(Particles& p, Index i, Index j, double v_ij, double dW_i, double dW_j, double Pi_ij,
                            EnergyEquation energy) {
    const double side_i = p.P[i] / (p.rho[i] * p.rho[i]) / p.Omega[i] * dW_i;
    const double side_j = p.P[j] / (p.rho[j] * p.rho[j]) / p.Omega[j] * dW_j;
    const double viscous = Pi_ij * (dW_i + dW_j) / 2.0;
    const double F_ij = side_i + side_j + viscous;
    p.a[i] += -p.m[j] * F_ij;
    p.a[j] -= -p.m[i] * F_ij;
    const double work = p.m[i] * p.m[j] * F_ij * v_ij;   // what the pair's force does, all heat
    if (energy == EnergyEquation::symmetric) {
        p.deps[i] += 0.5 * work / p.m[i];
        p.deps[j] += 0.5 * work / p.m[j];
    } else {
        p.deps[i] += p.m[j] * (side_i + viscous / 2.0) * v_ij;
        p.deps[j] += p.m[i] * (side_j + viscous / 2.0) * v_ij;
    }
}

}  // namespace sph::plain
