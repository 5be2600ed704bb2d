#include "sph/smoothing_length.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sph/breakdown.hpp"
#include "sph/kernels.hpp"

namespace sph {

namespace {

// The sums a smoothing length is solved from, at particle i with smoothing
// length h: sum_j w_j W(x_ij, h) and its derivative with respect to h at
// fixed positions (all particles, real or not, count). With the masses for
// w this is the density (lesson 06); with lesson 11's pressure weights
// x_j = (gamma - 1) m_j eps_j it is the summed pressure, and the density
// comes with it (rho, the masses' sum).
struct SumAt {
    double value = 0.0;   // rho, or P
    double d_dh = 0.0;    // drho/dh, or dP/dh
    double rho = 0.0;     // the density, when value is P
};

// The sums over the neighbours of i within 2h, found by walking out from i
// along the sorted positions in both directions (1D: no search structure).
// `with_rho`: the weights are not the masses, and the density is summed
// beside them.
template <class K, bool with_rho>
SumAt sum_at(const Particles& p, const double* weight, Index i, double h) {
    const double inv_h = 1.0 / h, reach = K::reach * h;
    const double* x = p.x.data();
    const double* m = p.m.data();
    SumAt s;
    // One neighbour's share: W, and dW/dh = -(W + r dW/dr) / h from the same W.
    const auto add = [&](Index j) {
        const double r = x[i] - x[j];
        const double w = K::W(r, inv_h);
        s.value += weight[j] * w;
        s.d_dh += weight[j] * (-(w + r * K::dW(r, inv_h)) * inv_h);
        if constexpr (with_rho) s.rho += m[j] * w;
    };
    add(i);
    for (Index j = i - 1; j >= 0 && x[i] - x[j] < reach; --j) add(j);
    for (Index j = i + 1; j < p.size() && x[j] - x[i] < reach; ++j) add(j);
    if constexpr (!with_rho) s.rho = s.value;
    return s;
}

// Newton-Raphson for particle i, from its current h: a root of
// f(h) = eta w_i / h - value(h) (lesson 06's h rho = eta m with the
// masses, lesson 11's h P = eta x with the pressure weights), within
// `tolerance` of eta w_i / h; Newton's step where it stays inside the
// bracket of h known too small and too large, bisection where it would
// not. `first` is the sum at the current h where it has been made already
// (the fast path's pair loops). Sets h, rho and Omega_i = 1 + (h/value)
// d value/dh at the root, and returns the sum there.
template <class K, bool with_rho>
SumAt solve_one(Particles& p, const double* weight, Index i, double eta, double tolerance, SmoothingStats& stats,
                const SumAt* first) {
    constexpr int max_iterations = 100;   // bisection alone halves the bracket 100 times: never reached
    double h = p.h[i];
    double lo = 0.0, hi = std::numeric_limits<double>::infinity();   // f(lo) > 0 > f(hi)
    for (int it = 1;; ++it) {
        if (it > max_iterations)
            throw BrokeDown({.kind = Breakdown::Kind::no_smoothing_length, .particle = long(i - p.first), .x = p.x[i]});
        const SumAt s = it == 1 && first ? *first : sum_at<K, with_rho>(p, weight, i, h);
        ++stats.sums;
        const double target = eta * weight[i] / h;
        const double f = target - s.value;   // > 0: h too small
        if (std::abs(f) < tolerance * target) {
            p.h[i] = h;
            p.rho[i] = s.rho;
            p.Omega[i] = 1.0 + h / s.value * s.d_dh;
            stats.most_iterations = std::max(stats.most_iterations, it);
            return s;
        }
        if (f > 0.0) lo = h;
        else hi = h;
        const double df = -target / h - s.d_dh;   // f'(h) = -(value/h) Omega at the root
        double next = h - f / df;
        if (!(df < 0.0) || !(next > lo && next < hi)) {   // Newton would leave the bracket
            next = std::isfinite(hi) ? (lo > 0.0 ? 0.5 * (lo + hi) : 0.5 * hi) : 2.0 * h;
            ++stats.bisections;
        }
        h = next;
    }
}

// The first iteration of solve_one for every real particle at once, in a
// loop that vectorises: where the first sums (value, d_dh, rho_first at
// the current h) are already within the tolerance, solve_one would stop
// there; those particles are settled here, with the same operations (h
// stays, rho, Omega and, with_value, the root value are set), and marked.
// The others (settled = 0) go on to solve_one. Returns how many settled.
template <bool with_value>
Index settle_first(const double* __restrict h, double* __restrict rho, double* __restrict Omega,
                   double* __restrict root_value, double* __restrict settled, const double* __restrict weight,
                   const double* __restrict value, const double* __restrict d_dh, const double* __restrict rho_first,
                   double eta, double tolerance, Index begin, Index end) {
    Index count = 0;
    for (Index i = begin; i < end; ++i) {
        const double target = eta * weight[i] / h[i];
        const double f = target - value[i];
        const bool ok = std::abs(f) < tolerance * target;
        settled[i] = ok ? 1.0 : 0.0;
        count += ok;
        rho[i] = ok ? rho_first[i] : rho[i];
        Omega[i] = ok ? 1.0 + h[i] / value[i] * d_dh[i] : Omega[i];
        if constexpr (with_value) root_value[i] = ok ? value[i] : root_value[i];
    }
    return count;
}

// settle_first, then solve_one for each particle it leaves, in order.
template <class K, bool with_rho>
void solve_all(Particles& p, const double* weight, double eta, double tolerance, SmoothingStats& stats, Array& settled,
               const double* value, const double* d_dh, const double* rho_first) {
    settled.resize(p.size());
    const Index done = settle_first<with_rho>(p.h.data(), p.rho.data(), p.Omega.data(), with_rho ? p.P.data() : nullptr,
                                              settled.data(), weight, value, d_dh, rho_first, eta, tolerance, p.first, p.last);
    stats.sums += done;
    if (done > 0) stats.most_iterations = std::max(stats.most_iterations, 1);
    for (Index i = p.first; i < p.last; ++i) {
        if (settled[i] != 0.0) continue;
        const SumAt first{value[i], d_dh[i], rho_first[i]};
        const SumAt root = solve_one<K, with_rho>(p, weight, i, eta, tolerance, stats, &first);
        if constexpr (with_rho) p.P[i] = root.value;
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

// Lesson 11: the first sums of P, dP/dh and rho at every particle's current
// h, in the pair loops (add_pair_trials with the pressure weights and with
// the masses), then Newton (solve_all with the pressure weights and lesson
// 11's tolerance).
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
        solve_all<K, true>(p, w, model.h_over_dx, pressure_h_tolerance, stats, s.settled, P, dP_dh, rho);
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
        solve_all<K, false>(p, m, model.h_over_dx, h_tolerance, stats, s.settled, rho, drho_dh, rho);
    });
    return stats;
}

}  // namespace sph
