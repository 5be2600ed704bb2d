#include "sph/density.hpp"

#include "sph/kernels.hpp"
#include "sph/parallel.hpp"

namespace sph {

// ---------------------------------------------------------------------------
// The fast path: lesson 02's sums, pair by pair from the neighbour search's
// ranges, in loops over contiguous arrays that the compiler vectorises. The
// lesson 02 tests hold it to the lesson's plain sum.

namespace {

// One range of pairs (i, i + k), begin <= i < end. The two halves of each
// pair's sum are separate loops, so that no iteration writes what another
// reads, and both vectorise.
template <class K>
void add_pair_densities(const double* __restrict x, const double* __restrict m, const double* __restrict inv_h,
                        double* __restrict rho, Index k, Index begin, Index end) {
    for (Index i = begin; i < end; ++i) rho[i] += m[i + k] * K::W(x[i] - x[i + k], inv_h[i]);
    for (Index i = begin; i < end; ++i) rho[i + k] += m[i] * K::W(x[i] - x[i + k], inv_h[i + k]);
}

// The same when every particle has one h (the worksheet's): W_ij = W_ji, so
// one kernel value per pair serves both.
template <class K>
void add_pair_densities_one_h(const double* __restrict x, const double* __restrict m, double inv_h,
                              double* __restrict W_k, double* __restrict rho, Index k, Index begin, Index end) {
    for (Index i = begin; i < end; ++i) {
        W_k[i] = K::W(x[i] - x[i + k], inv_h);
        rho[i] += m[i + k] * W_k[i];
    }
    for (Index i = begin; i < end; ++i) rho[i + k] += m[i] * W_k[i];
}

}  // namespace

void summation_density(Particles& p, const Model& model, Pairs& pairs) {
    // Boundary particles keep their density: remember theirs, sum for all,
    // put theirs back.
    auto& held = pairs.scratch.held_rho;
    const Index left = p.first, right = p.size() - p.last;
    held.resize(left + right);
    held.head(left) = p.rho.head(left);
    held.tail(right) = p.rho.tail(right);
    const Index n = p.size();
    const double* x = p.x.data();
    const double* m = p.m.data();
    double* rho = p.rho.data();
    with_kernel(model.kernel, [&](auto kernel) {
        using K = decltype(kernel);
        if (pairs.one_h) {
            const double inv_h = 1.0 / p.h[0];
            const double W_0 = K::W(0.0, inv_h);
            for_each_piece(0, n, model.threads, [&](Index b, Index e) {
                p.rho.segment(b, e - b) = W_0 * p.m.segment(b, e - b);   // self
            });
            pairs.scratch.pair_W.resize(n);
            double* W_k = pairs.scratch.pair_W.data();
            pairs.for_each_range(model.threads, [=](const Pairs::Range& r) {
                add_pair_densities_one_h<K>(x, m, inv_h, W_k, rho, r.k, r.begin, r.end);
            });
        } else {
            pairs.scratch.inv_h = 1.0 / p.h;   // once per particle
            const double* inv_h = pairs.scratch.inv_h.data();
            for (Index i = 0; i < n; ++i) rho[i] = m[i] * K::W(0.0, inv_h[i]);   // self
            pairs.for_each_range(model.threads, [=](const Pairs::Range& r) {
                add_pair_densities<K>(x, m, inv_h, rho, r.k, r.begin, r.end);
            });
        }
    });
    p.rho.head(left) = held.head(left);
    p.rho.tail(right) = held.tail(right);
    if (model.pressure_energy()) summation_pressure(p, model, pairs);
}

void summation_pressure(Particles& p, const Model& model, Pairs& pairs) {
    // The same sums as the density's, weighted by x_j = (gamma - 1) m_j eps_j
    // (lesson 11), at each particle's own h; the boundary particles' P is
    // the equation of state's (sph/steps.cpp).
    const Index n = p.size();
    auto& s = pairs.scratch;
    s.pressure_weight = (model.gamma - 1.0) * p.m * p.eps;
    s.inv_h = 1.0 / p.h;
    p.P.resize(n);
    const double* x = p.x.data();
    const double* w = s.pressure_weight.data();
    const double* inv_h = s.inv_h.data();
    double* P = p.P.data();
    with_kernel(model.kernel, [&](auto kernel) {
        using K = decltype(kernel);
        for (Index i = 0; i < n; ++i) P[i] = w[i] * K::W(0.0, inv_h[i]);   // self
        pairs.for_each_range(model.threads, [=](const Pairs::Range& r) {
            add_pair_densities<K>(x, w, inv_h, P, r.k, r.begin, r.end);
        });
    });
}

}  // namespace sph
