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

// Lesson 11: the pressure-energy formulation's sums at particle i with
// smoothing length h: the summed pressure P = sum_j x_j W(x_ij, h), with
// x_j = (gamma - 1) m_j eps_j, its derivative with respect to h, and the
// density.
struct PressureAt {
    double P = 0.0;
    double dP_dh = 0.0;
    double rho = 0.0;
};

template <class K>
PressureAt pressure_at(const Particles& p, const double* weight, Index i, double h) {
    const double inv_h = 1.0 / h, reach = K::reach * h;
    const double* x = p.x.data();
    const double* m = p.m.data();
    PressureAt s;
    const auto add = [&](Index j) {
        const double r = x[i] - x[j];
        const double w = K::W(r, inv_h);
        s.P += weight[j] * w;
        s.dP_dh += weight[j] * (-(w + r * K::dW(r, inv_h)) * inv_h);
        s.rho += m[j] * w;
    };
    add(i);
    for (Index j = i - 1; j >= 0 && x[i] - x[j] < reach; --j) add(j);
    for (Index j = i + 1; j < p.size() && x[j] - x[i] < reach; ++j) add(j);
    return s;
}

// Lesson 11's h: a root of f(h) = eta x_i / h - P(h) (h_i P_i = eta x_i, the
// summed pressure in place of lesson 06's density), by the same Newton
// iteration and bracket as solve_one; P, rho and Omega_i = 1 + (h/P) dP/dh
// at the root.
template <class K>
void solve_one_pressure(Particles& p, const double* weight, Index i, double eta, SmoothingStats& stats,
                        const PressureAt* first) {
    constexpr int max_iterations = 100;
    double h = p.h[i];
    double lo = 0.0, hi = std::numeric_limits<double>::infinity();   // f(lo) > 0 > f(hi)
    for (int it = 1;; ++it) {
        if (it > max_iterations)
            throw BrokeDown({.kind = Breakdown::Kind::no_smoothing_length, .particle = long(i - p.first), .x = p.x[i]});
        const PressureAt s = it == 1 && first ? *first : pressure_at<K>(p, weight, i, h);
        ++stats.sums;
        const double P_h = eta * weight[i] / h;
        const double f = P_h - s.P;   // > 0: h too small
        if (std::abs(f) < pressure_h_tolerance * P_h) {
            p.h[i] = h;
            p.P[i] = s.P;
            p.rho[i] = s.rho;
            p.Omega[i] = 1.0 + h / s.P * s.dP_dh;
            stats.most_iterations = std::max(stats.most_iterations, it);
            return;
        }
        if (f > 0.0) lo = h;
        else hi = h;
        const double df = -P_h / h - s.dP_dh;
        double next = h - f / df;
        if (!(df < 0.0) || !(next > lo && next < hi)) {
            next = std::isfinite(hi) ? (lo > 0.0 ? 0.5 * (lo + hi) : 0.5 * hi) : 2.0 * h;
            ++stats.bisections;
        }
        h = next;
    }
}

// Lesson 11: the first sums of P, dP/dh and rho at every particle's current
// h, in the pair loops (add_pair_trials with the pressure weights and with
// the masses), then Newton particle by particle.
SmoothingStats solve_pressure_smoothing_lengths(Particles& p, const Model& model, Pairs& pairs) {
    SmoothingStats stats;
    const Index n = p.size();
    auto& s = pairs.scratch;
    s.inv_h = 1.0 / p.h;
    s.pressure_weight = (model.gamma - 1.0) * p.m * p.eps;
    p.P.resize(n);
    for (Array* a : {&s.trial_rho, &s.trial_drho_dh, &s.trial_P, &s.trial_dP_dh}) a->resize(n);
    with_kernel(model.kernel, [&](auto kernel) {
        using K = decltype(kernel);
        const double *x = p.x.data(), *m = p.m.data(), *w = s.pressure_weight.data(), *inv_h = s.inv_h.data();
        double *rho = s.trial_rho.data(), *drho_dh = s.trial_drho_dh.data();
        double *P = s.trial_P.data(), *dP_dh = s.trial_dP_dh.data();
        for (Index i = 0; i < n; ++i) {   // self
            const double w0 = K::W(0.0, inv_h[i]);
            rho[i] = m[i] * w0;
            drho_dh[i] = m[i] * (-w0 * inv_h[i]);
            P[i] = w[i] * w0;
            dP_dh[i] = w[i] * (-w0 * inv_h[i]);
        }
        pairs.for_each_range(model.threads, [=](const Pairs::Range& r) {
            add_pair_trials<K>(x, m, inv_h, rho, drho_dh, r.k, r.begin, r.end);
            add_pair_trials<K>(x, w, inv_h, P, dP_dh, r.k, r.begin, r.end);
        });
        for (Index i = p.first; i < p.last; ++i) {
            const PressureAt first{P[i], dP_dh[i], rho[i]};
            solve_one_pressure<K>(p, w, i, model.h_over_dx, stats, &first);
        }
    });
    return stats;
}

}  // namespace

SmoothingStats solve_smoothing_lengths(Particles& p, const Model& model, Pairs& pairs) {
    if (model.pressure_energy()) return solve_pressure_smoothing_lengths(p, model, pairs);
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
