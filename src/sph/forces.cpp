#include "sph/forces.hpp"

#include <algorithm>

#include "sph/ghosts.hpp"
#include "sph/kernel.hpp"

namespace sph {

namespace {

// One run of pairs (i, j = i + k), begin <= i < end, in plain loops over
// plain arrays, which the compiler vectorises. The arrays are all distinct,
// and __restrict says so (otherwise the compiler would have to check).
using In = const double* __restrict;
using Out = double* __restrict;

void pair_terms(In x, In h, In v, In c, In rho, Out dW_k, Out v_k, Out Pi_k, Index k, Index begin, Index end,
                const Viscosity& visc, bool viscous, bool one_h) {
    if (one_h) {   // every h_ij is h: no division
        const double inv_h = 1.0 / h[0];
        for (Index i = begin; i < end; ++i) dW_k[i] = dW_inv(x[i] - x[i + k], inv_h);
    } else {
        for (Index i = begin; i < end; ++i) dW_k[i] = dW_inv(x[i] - x[i + k], 2.0 / (h[i] + h[i + k]));   // h_ij = (h_i + h_j) / 2
    }
    for (Index i = begin; i < end; ++i) v_k[i] = v[i] - v[i + k];
    if (!viscous) {
        std::fill(Pi_k + begin, Pi_k + end, 0.0);
        return;
    }
    for (Index i = begin; i < end; ++i)
        Pi_k[i] = Pi_ij(visc, x[i] - x[i + k], v_k[i], 0.5 * (h[i] + h[i + k]), 0.5 * (c[i] + c[i + k]),
                        0.5 * (rho[i] + rho[i + k]));
}

// What j = i + k does to i, then what i does to j: equal and opposite.
void add_pair_forces(In m, In Pr2, In dW_k, In Pi_k, In v_k, Out a, Out deps, Index k, Index begin, Index end,
                     bool pdv) {
    for (Index i = begin; i < end; ++i) {
        const double bracket = Pr2[i] + Pr2[i + k] + Pi_k[i];
        a[i] -= m[i + k] * bracket * dW_k[i];                                                   // (8)
        deps[i] += m[i + k] * (pdv ? Pr2[i] + 0.5 * Pi_k[i] : 0.5 * bracket) * v_k[i] * dW_k[i];   // (12)
    }
    for (Index i = begin; i < end; ++i) {
        const double bracket = Pr2[i] + Pr2[i + k] + Pi_k[i];
        a[i + k] += m[i] * bracket * dW_k[i];                                                   // (8), dW_ji = -dW_ij
        deps[i + k] += m[i] * (pdv ? Pr2[i + k] + 0.5 * Pi_k[i] : 0.5 * bracket) * v_k[i] * dW_k[i];   // (12)
    }
}

}  // namespace

void compute_forces(Particles& p, Pairs& pairs, const Array& v_n, const Viscosity& visc, EnergyEquation energy) {
    const bool pdv = energy == EnergyEquation::pdv;
    const bool viscous = visc.alpha > 0.0 || visc.beta > 0.0;   // only the physics that is switched on
    const Index n = p.size();
    pairs.work_a = p.P / (p.rho * p.rho);   // P / rho^2 of each particle
    pairs.work_b.resize(n);                 // dW_ij of the pairs (i, i+k) of a run
    pairs.work_c.resize(n);                 // Pi_ij of the same pairs
    pairs.work_d.resize(n);                 // v_ij of the same pairs
    p.a.setZero();
    p.deps.setZero();
    double *dW_k = pairs.work_b.data(), *Pi_k = pairs.work_c.data(), *v_k = pairs.work_d.data();
    const bool one_h = pairs.one_h;   // found with these h by the neighbour search
    const double *x = p.x.data(), *h = p.h.data(), *c = p.c_s.data(), *rho = p.rho.data(), *m = p.m.data();
    const double *v = v_n.data(), *Pr2 = pairs.work_a.data();
    double *a = p.a.data(), *deps = p.deps.data();
    pairs.for_each_run([=, &visc](const Pairs::Run& run) {
        pair_terms(x, h, v, c, rho, dW_k, v_k, Pi_k, run.k, run.begin, run.end, visc, viscous, one_h);
        add_pair_forces(m, Pr2, dW_k, Pi_k, v_k, a, deps, run.k, run.begin, run.end, pdv);
    });
    // Boundary particles are held fixed: they push, but nothing moves or heats them.
    p.a.head(p.first).setZero();
    p.deps.head(p.first).setZero();
    p.a.tail(p.size() - p.last).setZero();
    p.deps.tail(p.size() - p.last).setZero();
    copy_acceleration_to_ghosts(p);   // scenes' mirror and periodic ghosts follow their sources
}

}  // namespace sph
