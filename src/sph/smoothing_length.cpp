#include "sph/smoothing_length.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sph/kernels.hpp"

namespace sph {

namespace {

// The sums over the neighbours of i within 2h, found by walking out from i
// along the sorted positions in both directions (1D: no search structure).
template <class K>
DensityAt density_at(const Particles& p, Index i, double h) {
    const double inv_h = 1.0 / h, reach = kernel_support * h;
    const double* x = p.x.data();
    const double* m = p.m.data();
    DensityAt d;
    d.rho = m[i] * K::W(0.0, inv_h);
    d.drho_dh = m[i] * dW_dh<K>(0.0, inv_h);
    for (Index j = i - 1; j >= 0 && x[i] - x[j] < reach; --j) {
        d.rho += m[j] * K::W(x[i] - x[j], inv_h);
        d.drho_dh += m[j] * dW_dh<K>(x[i] - x[j], inv_h);
    }
    for (Index j = i + 1; j < p.size() && x[j] - x[i] < reach; ++j) {
        d.rho += m[j] * K::W(x[i] - x[j], inv_h);
        d.drho_dh += m[j] * dW_dh<K>(x[i] - x[j], inv_h);
    }
    return d;
}

}  // namespace

DensityAt density_at(const Particles& p, Kernel kernel, Index i, double h) {
    return with_kernel(kernel, [&](auto k) { return density_at<decltype(k)>(p, i, h); });
}

SmoothingStats solve_smoothing_lengths(Particles& p, const Model& model) {
    SmoothingStats stats;
    const double eta = model.h_over_dx;
    constexpr int max_iterations = 100;   // bisection alone halves the bracket 100 times: never reached
    with_kernel(model.kernel, [&](auto kernel) {
        using K = decltype(kernel);
        for (Index i = p.first; i < p.last; ++i) {
            double h = p.h[i];
            double lo = 0.0, hi = std::numeric_limits<double>::infinity();   // f(lo) > 0 > f(hi)
            for (int it = 1;; ++it) {
                if (it > max_iterations)
                    throw std::runtime_error("particle " + std::to_string(i - p.first) +
                                             ": no smoothing length satisfies h = eta m / rho");
                const DensityAt d = density_at<K>(p, i, h);
                ++stats.sums;
                const double rho_h = eta * p.m[i] / h;
                const double f = rho_h - d.rho;   // > 0: h too small
                if (std::abs(f) < h_tolerance * rho_h) {
                    p.h[i] = h;
                    p.rho[i] = d.rho;
                    p.Omega[i] = 1.0 + h / d.rho * d.drho_dh;
                    stats.most_iterations = std::max(stats.most_iterations, it);
                    break;
                }
                if (f > 0.0) lo = h;
                else hi = h;
                const double df = -rho_h / h - d.drho_dh;   // f'(h) = -(rho/h) Omega at the root
                double next = h - f / df;
                if (!(df < 0.0) || !(next > lo && next < hi)) {   // Newton would leave the bracket
                    next = std::isfinite(hi) ? (lo > 0.0 ? 0.5 * (lo + hi) : 0.5 * hi) : 2.0 * h;
                    ++stats.bisections;
                }
                h = next;
            }
        }
    });
    return stats;
}

}  // namespace sph
