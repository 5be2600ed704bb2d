#include "sph/density.hpp"

#include "sph/kernels.hpp"
#include "sph/parallel.hpp"

namespace sph {

namespace {

// One run of pairs (i, i + k), begin <= i < end. The two halves of each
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

void summation_density(Particles& p, Pairs& pairs) {
    // Boundary particles keep their density: remember theirs (in a work
    // array: no allocation), sum for all, put theirs back.
    const Index left = p.first, right = p.size() - p.last;
    pairs.work_e.resize(left + right);
    pairs.work_e.head(left) = p.rho.head(left);
    pairs.work_e.tail(right) = p.rho.tail(right);
    const Index n = p.size();
    const double* x = p.x.data();
    const double* m = p.m.data();
    double* rho = p.rho.data();
    // Lesson 09: with either kernel, chosen here once for all pairs.
    with_kernel(p.kernel, [&](auto kernel) {
        using K = decltype(kernel);
        // Pair (i, j = i + k), run by run (lesson 02's neighbour search).
        if (pairs.one_h) {
            const double inv_h = 1.0 / p.h[0];
            const double W_0 = K::W(0.0, inv_h);
            for_each_piece(0, n, pairs.threads, [&](Index b, Index e) {
                p.rho.segment(b, e - b) = W_0 * p.m.segment(b, e - b);   // self
            });
            pairs.work_b.resize(n);
            double* W_k = pairs.work_b.data();
            pairs.for_each_run([=](const Pairs::Run& run) {
                add_pair_densities_one_h<K>(x, m, inv_h, W_k, rho, run.k, run.begin, run.end);
            });
        } else {
            pairs.work_a = 1.0 / p.h;   // 1/h, once per particle
            const double* inv_h = pairs.work_a.data();
            for (Index i = 0; i < n; ++i) rho[i] = m[i] * K::W(0.0, inv_h[i]);   // self
            pairs.for_each_run(
                [=](const Pairs::Run& run) { add_pair_densities<K>(x, m, inv_h, rho, run.k, run.begin, run.end); });
        }
    });
    p.rho.head(left) = pairs.work_e.head(left);
    p.rho.tail(right) = pairs.work_e.tail(right);
}

}  // namespace sph
