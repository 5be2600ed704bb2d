#include "sph/forces.hpp"

#include <algorithm>
#include <cmath>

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

// Lessons 03-05: the worksheet's form, eqs. (8) and (12), with one dW_ij per pair.
void compute_worksheet_forces(Particles& p, Pairs& pairs, const Array& v_n, const Viscosity& visc,
                              EnergyEquation energy) {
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
}

// Lessons 06-09: one run of pairs in the general form. Each side of a pair
// has its own kernel gradient, dWi with h_i and dWj with h_j (the same, with
// h_ij, when h does not follow the density), its own A = P/(Omega rho^2),
// and the pair may conduct heat. With Omega = 1, one h_ij and no
// conductivity or switch, this is exactly add_pair_forces above.
struct GeneralTerms {
    bool grad_h, pdv, viscous, switched, conducting;
};

template <class K>
void general_pair_forces(const Particles& p, In v, In A, In inv_h, Out dWi_k, Out dWj_k, Out v_k, Out Pi_k, Out C_k,
                         Out a, Out deps, Out S, Index k, Index begin, Index end, const Viscosity& visc,
                         const Conductivity& cond, const GeneralTerms& t) {
    const double *x = p.x.data(), *h = p.h.data(), *c = p.c_s.data(), *rho = p.rho.data(), *m = p.m.data();
    const double *eps = p.eps.data(), *P = p.P.data(), *alpha = p.alpha.data();
    for (Index i = begin; i < end; ++i) {
        const Index j = i + k;
        const double r = x[i] - x[j];
        if (t.grad_h) {
            dWi_k[i] = K::dW(r, inv_h[i]);
            dWj_k[i] = K::dW(r, inv_h[j]);
        } else {
            dWi_k[i] = dWj_k[i] = K::dW(r, 2.0 / (h[i] + h[j]));   // h_ij = (h_i + h_j) / 2
        }
        v_k[i] = v[i] - v[j];
        const double h_ij = 0.5 * (h[i] + h[j]), c_ij = 0.5 * (c[i] + c[j]), rho_ij = 0.5 * (rho[i] + rho[j]);
        Pi_k[i] = !t.viscous ? 0.0
                  : t.switched ? Pi_ij(visc, 0.5 * (alpha[i] + alpha[j]), r, v_k[i], h_ij, c_ij, rho_ij)
                               : Pi_ij(visc, r, v_k[i], h_ij, c_ij, rho_ij);
        if (t.conducting) {
            const double rhat_dW = std::copysign(1.0, r) * 0.5 * (dWi_k[i] + dWj_k[i]);   // <= 0
            C_k[i] = cond.alpha_u * conductivity_signal_speed(P[i], P[j], rho_ij) * (eps[i] - eps[j]) / rho_ij * rhat_dW;
        } else {
            C_k[i] = 0.0;
        }
    }
    for (Index i = begin; i < end; ++i) {   // what j = i + k does to i
        const Index j = i + k;
        const double dW = 0.5 * (dWi_k[i] + dWj_k[i]);
        const double Gi = A[i] * dWi_k[i], Gj = A[j] * dWj_k[i], GPi = Pi_k[i] * dW;
        a[i] -= m[j] * (Gi + Gj + GPi);                                           // (8), grad-h form
        deps[i] += m[j] * ((t.pdv ? Gi + 0.5 * GPi : 0.5 * (Gi + Gj + GPi)) * v_k[i] + C_k[i]);   // (12), grad-h form
        S[i] += m[j] * v_k[i] * dWi_k[i];
    }
    for (Index i = begin; i < end; ++i) {   // and i back to j
        const Index j = i + k;
        const double dW = 0.5 * (dWi_k[i] + dWj_k[i]);
        const double Gi = A[i] * dWi_k[i], Gj = A[j] * dWj_k[i], GPi = Pi_k[i] * dW;
        a[j] += m[i] * (Gi + Gj + GPi);
        deps[j] += m[i] * ((t.pdv ? Gj + 0.5 * GPi : 0.5 * (Gi + Gj + GPi)) * v_k[i] - C_k[i]);
        S[j] += m[i] * v_k[i] * dWj_k[i];
    }
}

void compute_general_forces(Particles& p, Pairs& pairs, const Array& v_n, const Viscosity& visc, EnergyEquation energy,
                            const Conductivity& cond) {
    const Index n = p.size();
    const GeneralTerms terms{p.grad_h, energy == EnergyEquation::pdv, visc.alpha > 0.0 || visc.beta > 0.0,
                             visc.switched, cond.alpha_u > 0.0};
    pairs.work_a = p.P / (p.Omega * p.rho * p.rho);   // A_i = P_i / (Omega_i rho_i^2)
    pairs.work_f = 1.0 / p.h;
    for (Array* w : {&pairs.work_b, &pairs.work_c, &pairs.work_d, &pairs.work_e, &pairs.work_g}) w->resize(n);
    p.a.setZero();
    p.deps.setZero();
    p.div_v.setZero(n);   // sum_j m_j v_ij dW_ij(h_i) first; the divergence below
    const double *v = v_n.data(), *A = pairs.work_a.data(), *inv_h = pairs.work_f.data();
    double *dWi_k = pairs.work_b.data(), *Pi_k = pairs.work_c.data(), *v_k = pairs.work_d.data();
    double *dWj_k = pairs.work_e.data(), *C_k = pairs.work_g.data();
    double *a = p.a.data(), *deps = p.deps.data(), *S = p.div_v.data();
    with_kernel(p.kernel, [&](auto kernel) {
        using K = decltype(kernel);
        pairs.for_each_run([&](const Pairs::Run& run) {
            general_pair_forces<K>(p, v, A, inv_h, dWi_k, dWj_k, v_k, Pi_k, C_k, a, deps, S, run.k, run.begin, run.end,
                                   visc, cond, terms);
        });
    });
    p.div_v = -p.div_v / (p.Omega * p.rho);   // div v_i = -1/(Omega_i rho_i) sum_j m_j v_ij dW_ij(h_i)
}

}  // namespace

void compute_forces(Particles& p, Pairs& pairs, const Array& v_n, const Viscosity& visc, EnergyEquation energy,
                    const Conductivity& cond) {
    if (p.grad_h || cond.alpha_u > 0.0 || visc.switched || p.kernel != Kernel::m4)
        compute_general_forces(p, pairs, v_n, visc, energy, cond);
    else
        compute_worksheet_forces(p, pairs, v_n, visc, energy);
    // Boundary particles are held fixed: they push, but nothing moves or heats them.
    p.a.head(p.first).setZero();
    p.deps.head(p.first).setZero();
    p.a.tail(p.size() - p.last).setZero();
    p.deps.tail(p.size() - p.last).setZero();
    copy_acceleration_to_ghosts(p);   // scenes' mirror and periodic ghosts follow their sources
}

}  // namespace sph
