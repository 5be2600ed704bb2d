#include "sph/forces.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "sph/conductivity.hpp"
#include "sph/ghosts.hpp"
#include "sph/godunov.hpp"
#include "sph/kernels.hpp"
#include "sph/parallel.hpp"
#include "sph/vector_loops.hpp"
#include "sph/viscosity.hpp"

namespace sph {

void hold_boundary_particles(Particles& p, const Model& model) {
    p.a.head(p.first).setZero();
    p.deps.head(p.first).setZero();
    p.a.tail(p.size() - p.last).setZero();
    p.deps.tail(p.size() - p.last).setZero();
    copy_acceleration_to_ghosts(p, model.boundary);
}

// ---------------------------------------------------------------------------
// The fast path: the sums of eqs. (8) and (12) as the lessons write them
// pair by pair (lessons/03_pressure/pressure.cpp and the lessons after it),
// made otherwise. The pairs come offset by offset from the neighbour search
// (lesson 02), so each of the loops below runs over contiguous arrays, and
// the compiler turns it into vector instructions: each range's pair terms
// are worked out once, then added to i and to j in two loops. What the
// model switches on or off is a template parameter, so that each
// combination compiles to its own loop without branches. The lesson 03
// tests hold every combination to the lessons' plain sums.

namespace {


// The loops vectorise only when the kernel and Pi_ij are inlined into them.
// GCC stops inlining once a file has grown by a set fraction, and this one
// holds about a hundred versions of the fast loops, so each fast loop says
// "flatten": inline everything it calls.

// Lessons 03-05, the worksheet's form: one dW_ij per pair. One range of pairs
// (i, j = i + k), begin <= i < end, in two plain loops. The first works out
// each pair's terms and what j does to i; it keeps, per pair, the two numbers
// that i's side does not share with j's: F, the force factor, and j's
// heating. The second adds j's side. No iteration of either loop writes what
// another reads, so both vectorise.
template <bool one_h, bool viscous, bool pdv>
[[gnu::flatten]] void add_pair_forces(In x, In h, In v, In c, In rho, In m, In P_over_rho2, Out F_k, Out heat_j, Out a, Out deps,
                     Index k, Index begin, Index end, const Viscosity& visc) {
    const double inv_h = 1.0 / h[0];   // used only when every h is the same
    for (Index i = begin; i < end; ++i) {
        const Index j = i + k;
        const double x_ij = x[i] - x[j], v_ij = v[i] - v[j];
        const double h_ij = one_h ? h[0] : 0.5 * (h[i] + h[j]);
        const double dW = M4::dW(x_ij, one_h ? inv_h : 1.0 / h_ij);
        double Pi = 0.0;
        if constexpr (viscous)
            Pi = Pi_ij_one_division(visc, x_ij, v_ij, h_ij, 0.5 * (c[i] + c[j]), 0.5 * (rho[i] + rho[j]));
        const double bracket = P_over_rho2[i] + P_over_rho2[j] + Pi;
        const double work = v_ij * dW;
        F_k[i] = bracket * dW;
        a[i] -= m[j] * F_k[i];                                                                 // (8)
        deps[i] += m[j] * (pdv ? P_over_rho2[i] + 0.5 * Pi : 0.5 * bracket) * work;             // (12)
        heat_j[i] = (pdv ? P_over_rho2[j] + 0.5 * Pi : 0.5 * bracket) * work;
    }
    for (Index i = begin; i < end; ++i) {   // what i does to j: equal and opposite
        a[i + k] += m[i] * F_k[i];          // (8), dW_ji = -dW_ij
        deps[i + k] += m[i] * heat_j[i];    // (12)
    }
}

// Calls f(conducting, levelling) as compile-time flags: no conduction,
// Price's (lesson 07) or the pressure-levelling form (lesson 11); the form
// counts only where the model conducts.
template <class F>
void with_conduction(const Model& model, F f) {
    if (!model.conducts()) f(std::false_type{}, std::false_type{});
    else if (model.levels_pressure()) f(std::true_type{}, std::true_type{});
    else f(std::true_type{}, std::false_type{});
}

void compute_worksheet_forces(Particles& p, const Model& model, Pairs& pairs, const Array& v_n) {
    const Index n = p.size();
    auto& s = pairs.scratch;
    s.P_over_rho2.resize(n);
    s.pair_force.resize(n);
    s.pair_heat_j.resize(n);
    p.a.resize(n);
    p.deps.resize(n);
    for_each_piece(0, n, model.threads, [&](Index b, Index e) {
        const Index len = e - b;
        s.P_over_rho2.segment(b, len) = p.P.segment(b, len) / (p.rho.segment(b, len) * p.rho.segment(b, len));
        p.a.segment(b, len).setZero();
        p.deps.segment(b, len).setZero();
    });
    double *F_k = s.pair_force.data(), *heat_j = s.pair_heat_j.data();
    const double *x = p.x.data(), *h = p.h.data(), *c = p.c_s.data(), *rho = p.rho.data(), *m = p.m.data();
    const double *v = v_n.data(), *P_over_rho2 = s.P_over_rho2.data();
    double *a = p.a.data(), *deps = p.deps.data();
    const Viscosity& visc = model.viscosity;
    // Only the physics that is switched on; one_h was found with these h by
    // the neighbour search.
    with_flag(pairs.one_h, [&](auto one_h) {
        with_flag(model.viscous(), [&](auto viscous) {
            with_flag(model.pdv(), [&](auto pdv) {
                pairs.for_each_range(model.threads, [&](const Pairs::Range& r) {
                    add_pair_forces<one_h, viscous, pdv>(x, h, v, c, rho, m, P_over_rho2, F_k, heat_j, a, deps, r.k,
                                                         r.begin, r.end, visc);
                });
            });
        });
    });
}

// Lessons 06-09: one range of pairs in the general form. Each side of a pair
// has its own kernel gradient, dWi with h_i and dWj with h_j (the same, with
// h_ij, when h does not follow the density), its own A = P/(Omega rho^2),
// and the pair may conduct heat. With the switch it also keeps j's part of
// the divergence.
// The five switches are template parameters, as in add_pair_forces.
//
// Lesson 11 adds one, levelling, the pressure-levelling form of the
// conductivity (only with conducting), and the factor q: in the
// pressure-energy formulation each side's A_i = (gamma - 1) eps_i /
// (Omega_i P_i) times the other's q_j = (gamma - 1) eps_j, in the
// density-energy one q = 1 (a product by 1 is exact: the same bits). As an
// array rather than a switch, it does not double the loop's versions, and
// the file's compile time with them.
template <class K, bool grad_h, bool pdv, bool viscous, bool switched, bool conducting, bool levelling>
[[gnu::flatten]] void general_pair_forces(const Particles& p, In v, In A, In q, In inv_h, Out F_k, Out heat_j, Out div_v_j, Out a,
                         Out deps, Out div_v_sum, Index k, Index begin, Index end, const Viscosity& visc, double alpha_u,
                         double gamma) {
    In x = p.x.data(), h = p.h.data(), c = p.c_s.data(), rho = p.rho.data(), m = p.m.data();
    In eps = p.eps.data(), P = p.P.data(), alpha = p.alpha.data();
    for (Index i = begin; i < end; ++i) {   // the pair's terms, and what j = i + k does to i
        const Index j = i + k;
        const double r = x[i] - x[j];
        const double dWi = pair_dW<K, grad_h>(r, inv_h[i], h[i], h[j]), dWj = pair_dW<K, grad_h>(r, inv_h[j], h[j], h[i]);
        const double v_ij = v[i] - v[j];
        const double h_ij = 0.5 * (h[i] + h[j]), c_ij = 0.5 * (c[i] + c[j]), rho_ij = 0.5 * (rho[i] + rho[j]);
        double Pi = 0.0;
        if constexpr (viscous && switched)
            Pi = Pi_ij_one_division(switched_pair(visc, 0.5 * (alpha[i] + alpha[j])), r, v_ij, h_ij, c_ij, rho_ij);
        else if constexpr (viscous)
            Pi = Pi_ij_one_division(visc, r, v_ij, h_ij, c_ij, rho_ij);
        double C = 0.0;
        if constexpr (conducting && levelling) {
            const double rhat_dW = std::copysign(1.0, r) * 0.5 * (dWi + dWj);   // <= 0
            const double du = levelling_energy_difference(eps[i] - eps[j], P[i] - P[j], gamma, rho_ij);
            const double alpha_ij = v_ij * r < 0.0 ? 0.0 : alpha_u;   // none between approaching particles
            C = alpha_ij * conductivity_signal_speed(P[i], P[j], rho_ij) * du / rho_ij * rhat_dW;
        } else if constexpr (conducting) {
            const double rhat_dW = std::copysign(1.0, r) * 0.5 * (dWi + dWj);   // <= 0
            C = alpha_u * conductivity_signal_speed(P[i], P[j], rho_ij) * (eps[i] - eps[j]) / rho_ij * rhat_dW;
        }
        const double dW = 0.5 * (dWi + dWj);
        const double Gi = A[i] * q[j] * dWi, Gj = A[j] * q[i] * dWj;
        const double GPi = Pi * dW;
        F_k[i] = Gi + Gj + GPi;
        a[i] -= m[j] * F_k[i];                                                              // (8), grad-h form
        deps[i] += m[j] * ((pdv ? Gi + 0.5 * GPi : 0.5 * (Gi + Gj + GPi)) * v_ij + C);      // (12), grad-h form
        heat_j[i] = (pdv ? Gj + 0.5 * GPi : 0.5 * (Gi + Gj + GPi)) * v_ij - C;
        if constexpr (switched) {   // the divergence only the switch reads
            div_v_sum[i] += m[j] * v_ij * dWi;
            div_v_j[i] = v_ij * dWj;
        }
    }
    for (Index i = begin; i < end; ++i) {   // and i back to j
        a[i + k] += m[i] * F_k[i];
        deps[i + k] += m[i] * heat_j[i];
        if constexpr (switched) div_v_sum[i + k] += m[i] * div_v_j[i];
    }
}

void compute_general_forces(Particles& p, const Model& model, Pairs& pairs, const Array& v_n) {
    const Index n = p.size();
    auto& s = pairs.scratch;
    if (model.pressure_energy()) {   // lesson 11: A_i = (gamma - 1) eps_i / (Omega_i P_i), and q_i = (gamma - 1) eps_i
        s.gamma1_eps = (model.gamma - 1.0) * p.eps;
        s.P_over_rho2 = s.gamma1_eps / (p.Omega * p.P);
    } else {
        s.gamma1_eps.setOnes(n);                            // q_i = 1
        s.P_over_rho2 = p.P / (p.Omega * p.rho * p.rho);   // A_i = P_i / (Omega_i rho_i^2)
    }
    s.inv_h = 1.0 / p.h;
    for (Array* w : {&s.pair_force, &s.pair_heat_j, &s.pair_div_v_j}) w->resize(n);
    p.a.setZero();
    p.deps.setZero();
    if (model.switched()) p.div_v.setZero(n);   // sum_j m_j v_ij dW_ij(h_i) first; the divergence below
    const double *v = v_n.data(), *A = s.P_over_rho2.data(), *inv_h = s.inv_h.data();
    const double* q = s.gamma1_eps.data();
    double *F_k = s.pair_force.data(), *heat_j = s.pair_heat_j.data(), *div_v_j = s.pair_div_v_j.data();
    double *a = p.a.data(), *deps = p.deps.data(), *div_v_sum = p.div_v.data();
    const Viscosity& visc = model.viscosity;
    const double alpha_u = model.conductivity.alpha_u;
    with_kernel(model.kernel, [&](auto kernel) {
      with_flag(model.grad_h(), [&](auto grad_h) {
        with_flag(model.pdv(), [&](auto pdv) {
          with_flag(model.viscous(), [&](auto viscous) {
            with_flag(model.switched(), [&](auto switched) {
              with_conduction(model, [&](auto conducting, auto levelling) {
                pairs.for_each_range(model.threads, [&](const Pairs::Range& r) {
                    general_pair_forces<decltype(kernel), grad_h, pdv, viscous, switched, conducting, levelling>(
                        p, v, A, q, inv_h, F_k, heat_j, div_v_j, a, deps, div_v_sum, r.k, r.begin, r.end, visc, alpha_u,
                        model.gamma);
                });
              });
            });
          });
        });
      });
    });
    if (model.switched()) p.div_v = -p.div_v / (p.Omega * p.rho);   // div v_i = -1/(Omega_i rho_i) sum_j m_j v_ij dW_ij(h_i)
}

}  // namespace

void compute_forces(Particles& p, const Model& model, Pairs& pairs, const Array& v_n) {
    if (model.godunov_sph())
        compute_godunov_forces(p, model, pairs, v_n);
    else if (model.worksheet_forces_suffice())
        compute_worksheet_forces(p, model, pairs, v_n);
    else
        compute_general_forces(p, model, pairs, v_n);
    hold_boundary_particles(p, model);
}

}  // namespace sph
