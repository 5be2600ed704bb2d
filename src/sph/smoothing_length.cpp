#include "sph/smoothing_length.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sph/breakdown.hpp"
#include "sph/kernels.hpp"

namespace sph {

namespace {

// The density sum at particle i with smoothing length h, and its derivative
// with respect to h at fixed positions (all particles, real or not, count).
struct DensityAt {
    double rho = 0.0;
    double drho_dh = 0.0;
};

// The sums over the neighbours of i within 2h, found by walking out from i
// along the sorted positions in both directions (1D: no search structure).
template <class K>
DensityAt density_at(const Particles& p, Index i, double h) {
    const double inv_h = 1.0 / h, reach = K::reach * h;
    const double* x = p.x.data();
    const double* m = p.m.data();
    DensityAt d;
    // One neighbour's share: W, and dW/dh = -(W + r dW/dr) / h from the same W.
    const auto add = [&](Index j) {
        const double r = x[i] - x[j];
        const double w = K::W(r, inv_h);
        d.rho += m[j] * w;
        d.drho_dh += m[j] * (-(w + r * K::dW(r, inv_h)) * inv_h);
    };
    add(i);
    for (Index j = i - 1; j >= 0 && x[i] - x[j] < reach; --j) add(j);
    for (Index j = i + 1; j < p.size() && x[j] - x[i] < reach; ++j) add(j);
    return d;
}


// Newton-Raphson for particle i, from its current h; `first` is the sum at
// that h where it has been made already (the fast path's pair loops).
template <class K>
void solve_one(Particles& p, Index i, double eta, SmoothingStats& stats, const DensityAt* first) {
    constexpr int max_iterations = 100;   // bisection alone halves the bracket 100 times: never reached
    double h = p.h[i];
    double lo = 0.0, hi = std::numeric_limits<double>::infinity();   // f(lo) > 0 > f(hi)
    for (int it = 1;; ++it) {
        if (it > max_iterations)
            throw BrokeDown({.kind = Breakdown::Kind::no_smoothing_length, .particle = long(i - p.first), .x = p.x[i]});
        const DensityAt d = it == 1 && first ? *first : density_at<K>(p, i, h);
        ++stats.sums;
        const double rho_h = eta * p.m[i] / h;
        const double f = rho_h - d.rho;   // > 0: h too small
        if (std::abs(f) < h_tolerance * rho_h) {
            p.h[i] = h;
            p.rho[i] = d.rho;
            p.Omega[i] = 1.0 + h / d.rho * d.drho_dh;
            stats.most_iterations = std::max(stats.most_iterations, it);
            return;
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

// The fast path's first sums: for every pair (i, i + k) of one range, each
// side's share of rho and drho/dh with its own h, in loops that vectorise.
template <class K>
void add_pair_trials(const double* __restrict x, const double* __restrict m, const double* __restrict inv_h,
                     double* __restrict rho, double* __restrict drho_dh, Index k, Index begin, Index end) {
    for (Index i = begin; i < end; ++i) {
        const double r = x[i] - x[i + k], w = K::W(r, inv_h[i]);
        rho[i] += m[i + k] * w;
        drho_dh[i] += m[i + k] * (-(w + r * K::dW(r, inv_h[i])) * inv_h[i]);
    }
    for (Index i = begin; i < end; ++i) {
        const double r = x[i + k] - x[i], w = K::W(r, inv_h[i + k]);
        rho[i + k] += m[i] * w;
        drho_dh[i + k] += m[i] * (-(w + r * K::dW(r, inv_h[i + k])) * inv_h[i + k]);
    }
}

}  // namespace

SmoothingStats solve_smoothing_lengths(Particles& p, const Model& model, Pairs& pairs) {
    SmoothingStats stats;
    const Index n = p.size();
    auto& s = pairs.scratch;
    s.inv_h = 1.0 / p.h;   // no allocation once sized
    s.trial_rho.resize(n);
    s.trial_drho_dh.resize(n);
    with_kernel(model.kernel, [&](auto kernel) {
        using K = decltype(kernel);
        const double *x = p.x.data(), *m = p.m.data(), *inv_h = s.inv_h.data();
        double *rho = s.trial_rho.data(), *drho_dh = s.trial_drho_dh.data();
        for (Index i = 0; i < n; ++i) {   // self: r = 0, where dW/dr = 0
            const double w = K::W(0.0, inv_h[i]);
            rho[i] = m[i] * w;
            drho_dh[i] = m[i] * (-w * inv_h[i]);
        }
        pairs.for_each_range(model.threads, [=](const Pairs::Range& r) {
            add_pair_trials<K>(x, m, inv_h, rho, drho_dh, r.k, r.begin, r.end);
        });
        for (Index i = p.first; i < p.last; ++i) {
            const DensityAt first{rho[i], drho_dh[i]};
            solve_one<K>(p, i, model.h_over_dx, stats, &first);
        }
    });
    return stats;
}

}  // namespace sph
