#include "sph/forces.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "sph/ghosts.hpp"
#include "sph/kernel.hpp"
#include "sph/parallel.hpp"

namespace sph {

namespace {

// The pair loops' arrays are all distinct, and __restrict says so (otherwise
// the compiler would have to check before it vectorises).
using In = const double* __restrict;
using Out = double* __restrict;

// One run of pairs (i, j = i + k), begin <= i < end, in two plain loops.
// The first works out each pair's terms and what j does to i; it keeps, per
// pair, the two numbers that i's side does not share with j's: F, the force
// factor, and E_j, j's heating. The second adds j's side. No iteration of
// either loop writes what another reads, so both vectorise. The three
// switches are template parameters: each combination compiles to its own
// loop without branches (the vectoriser cannot choose per iteration on a
// run-time flag).
template <bool one_h, bool viscous, bool pdv>
void add_pair_forces(In x, In h, In v, In c, In rho, In m, In Pr2, Out F_k, Out Ej_k, Out a, Out deps, Index k,
                     Index begin, Index end, const Viscosity& visc) {
    const double inv_h = 1.0 / h[0];   // used only when every h is the same
    for (Index i = begin; i < end; ++i) {
        const Index j = i + k;
        const double x_ij = x[i] - x[j], v_ij = v[i] - v[j];
        const double h_ij = one_h ? h[0] : 0.5 * (h[i] + h[j]);
        const double dW = dW_inv(x_ij, one_h ? inv_h : 1.0 / h_ij);
        double Pi = 0.0;
        if constexpr (viscous) Pi = Pi_ij(visc, x_ij, v_ij, h_ij, 0.5 * (c[i] + c[j]), 0.5 * (rho[i] + rho[j]));
        const double bracket = Pr2[i] + Pr2[j] + Pi;
        const double work = v_ij * dW;
        F_k[i] = bracket * dW;
        a[i] -= m[j] * F_k[i];                                               // (8)
        deps[i] += m[j] * (pdv ? Pr2[i] + 0.5 * Pi : 0.5 * bracket) * work;   // (12)
        Ej_k[i] = (pdv ? Pr2[j] + 0.5 * Pi : 0.5 * bracket) * work;
    }
    for (Index i = begin; i < end; ++i) {   // what i does to j: equal and opposite
        a[i + k] += m[i] * F_k[i];          // (8), dW_ji = -dW_ij
        deps[i + k] += m[i] * Ej_k[i];      // (12)
    }
}

// Calls f(std::bool_constant<b>{}): a run-time flag made a compile-time one.
template <class F>
void with_flag(bool b, F f) {
    if (b) f(std::true_type{});
    else f(std::false_type{});
}

// Lessons 03-05: the worksheet's form, eqs. (8) and (12), with one dW_ij per pair.
void compute_worksheet_forces(Particles& p, Pairs& pairs, const Array& v_n, const Viscosity& visc,
                              EnergyEquation energy) {
    const Index n = p.size();
    pairs.work_a.resize(n);   // P / rho^2 of each particle
    pairs.work_b.resize(n);   // F of the pairs (i, i+k) of a run
    pairs.work_c.resize(n);   // E_j of the same pairs
    p.a.resize(n);
    p.deps.resize(n);
    for_each_piece(0, n, pairs.threads, [&](Index b, Index e) {
        const Index len = e - b;
        pairs.work_a.segment(b, len) = p.P.segment(b, len) / (p.rho.segment(b, len) * p.rho.segment(b, len));
        p.a.segment(b, len).setZero();
        p.deps.segment(b, len).setZero();
    });
    double *F_k = pairs.work_b.data(), *Ej_k = pairs.work_c.data();
    const double *x = p.x.data(), *h = p.h.data(), *c = p.c_s.data(), *rho = p.rho.data(), *m = p.m.data();
    const double *v = v_n.data(), *Pr2 = pairs.work_a.data();
    double *a = p.a.data(), *deps = p.deps.data();
    // Only the physics that is switched on; one_h was found with these h by
    // the neighbour search.
    with_flag(pairs.one_h, [&](auto one_h) {
        with_flag(visc.alpha > 0.0 || visc.beta > 0.0, [&](auto viscous) {
            with_flag(energy == EnergyEquation::pdv, [&](auto pdv) {
                pairs.for_each_run([&](const Pairs::Run& run) {
                    add_pair_forces<one_h, viscous, pdv>(x, h, v, c, rho, m, Pr2, F_k, Ej_k, a, deps, run.k,
                                                         run.begin, run.end, visc);
                });
            });
        });
    });
}

// Lessons 06-09: one run of pairs in the general form. Each side of a pair
// has its own kernel gradient, dWi with h_i and dWj with h_j (the same, with
// h_ij, when h does not follow the density), its own A = P/(Omega rho^2),
// and the pair may conduct heat. With Omega = 1, one h_ij and no
// conductivity or switch, these are add_pair_forces's sums (to round-off).
// The five switches are template parameters, as in add_pair_forces.
template <class K, bool grad_h, bool pdv, bool viscous, bool switched, bool conducting>
void general_pair_forces(const Particles& p, In v, In A, In inv_h, Out F_k, Out Ej_k, Out Sj_k, Out a, Out deps,
                         Out S, Index k, Index begin, Index end, const Viscosity& visc, const Conductivity& cond) {
    In x = p.x.data(), h = p.h.data(), c = p.c_s.data(), rho = p.rho.data(), m = p.m.data();
    In eps = p.eps.data(), P = p.P.data(), alpha = p.alpha.data();
    for (Index i = begin; i < end; ++i) {   // the pair's terms, and what j = i + k does to i
        const Index j = i + k;
        const double r = x[i] - x[j];
        double dWi, dWj;
        if constexpr (grad_h) {
            dWi = K::dW(r, inv_h[i]);
            dWj = K::dW(r, inv_h[j]);
        } else {
            dWi = dWj = K::dW(r, 2.0 / (h[i] + h[j]));   // h_ij = (h_i + h_j) / 2
        }
        const double v_ij = v[i] - v[j];
        const double h_ij = 0.5 * (h[i] + h[j]), c_ij = 0.5 * (c[i] + c[j]), rho_ij = 0.5 * (rho[i] + rho[j]);
        double Pi = 0.0;
        if constexpr (viscous && switched) Pi = Pi_ij(visc, 0.5 * (alpha[i] + alpha[j]), r, v_ij, h_ij, c_ij, rho_ij);
        else if constexpr (viscous) Pi = Pi_ij(visc, r, v_ij, h_ij, c_ij, rho_ij);
        double C = 0.0;
        if constexpr (conducting) {
            const double rhat_dW = std::copysign(1.0, r) * 0.5 * (dWi + dWj);   // <= 0
            C = cond.alpha_u * conductivity_signal_speed(P[i], P[j], rho_ij) * (eps[i] - eps[j]) / rho_ij * rhat_dW;
        }
        const double dW = 0.5 * (dWi + dWj);
        const double Gi = A[i] * dWi, Gj = A[j] * dWj, GPi = Pi * dW;
        F_k[i] = Gi + Gj + GPi;
        a[i] -= m[j] * F_k[i];                                                              // (8), grad-h form
        deps[i] += m[j] * ((pdv ? Gi + 0.5 * GPi : 0.5 * (Gi + Gj + GPi)) * v_ij + C);      // (12), grad-h form
        S[i] += m[j] * v_ij * dWi;
        Ej_k[i] = (pdv ? Gj + 0.5 * GPi : 0.5 * (Gi + Gj + GPi)) * v_ij - C;
        Sj_k[i] = v_ij * dWj;
    }
    for (Index i = begin; i < end; ++i) {   // and i back to j
        a[i + k] += m[i] * F_k[i];
        deps[i + k] += m[i] * Ej_k[i];
        S[i + k] += m[i] * Sj_k[i];
    }
}

void compute_general_forces(Particles& p, Pairs& pairs, const Array& v_n, const Viscosity& visc, EnergyEquation energy,
                            const Conductivity& cond) {
    const Index n = p.size();
    pairs.work_a = p.P / (p.Omega * p.rho * p.rho);   // A_i = P_i / (Omega_i rho_i^2)
    pairs.work_f = 1.0 / p.h;
    for (Array* w : {&pairs.work_b, &pairs.work_c, &pairs.work_d}) w->resize(n);
    p.a.setZero();
    p.deps.setZero();
    p.div_v.setZero(n);   // sum_j m_j v_ij dW_ij(h_i) first; the divergence below
    const double *v = v_n.data(), *A = pairs.work_a.data(), *inv_h = pairs.work_f.data();
    double *F_k = pairs.work_b.data(), *Ej_k = pairs.work_c.data(), *Sj_k = pairs.work_d.data();   // j's side of a run's pairs
    double *a = p.a.data(), *deps = p.deps.data(), *S = p.div_v.data();
    with_kernel(p.kernel, [&](auto kernel) {
      with_flag(p.grad_h, [&](auto grad_h) {
        with_flag(energy == EnergyEquation::pdv, [&](auto pdv) {
          with_flag(visc.alpha > 0.0 || visc.beta > 0.0, [&](auto viscous) {
            with_flag(visc.switched, [&](auto switched) {
              with_flag(cond.alpha_u > 0.0, [&](auto conducting) {
                pairs.for_each_run([&](const Pairs::Run& run) {
                    general_pair_forces<decltype(kernel), grad_h, pdv, viscous, switched, conducting>(
                        p, v, A, inv_h, F_k, Ej_k, Sj_k, a, deps, S, run.k, run.begin, run.end, visc, cond);
                });
              });
            });
          });
        });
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
