#include "sph/godunov.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "sph/kernels.hpp"
#include "sph/vector_loops.hpp"

namespace sph {
namespace {

// The slopes' sums, per particle and per side: for the neighbours on the
// left (side 0) and on the right (side 1), a numerator for each of rho, v, P
// and their denominator sum_j m_j/rho_j (x_j - x_i) dW_ij(h_i).
struct SlopeSums {
    Array* sums;   // 8 arrays: rho, v, P, norm on the left, then the same on the right
    Array* slopes; // 3 arrays: the limited slopes of rho, v, P
    Array& num(int q, int side) const { return sums[4 * side + q]; }
    Array& norm(int side) const { return sums[4 * side + 3]; }
};

// What one range's pairs (i, j = i + k), i left of j, add to the slope
// sums: j is on i's right, i on j's left. In two loops that vectorise: i's
// sums over its right neighbours, then j's over its left ones. Each sum gets at
// most one term from a range, so each is made in the same order as pair by
// pair would make it, to the last bit. A pair that does not interact has dW = 0 on both
// sides, and adds zero.
template <class K, bool grad_h>
[[gnu::flatten]] void add_range_slopes(In x, In h, In v, In rho, In P, In m, Out rho_R, Out v_R, Out P_R, Out norm_R,
                                       Out rho_L, Out v_L, Out P_L, Out norm_L, Index k, Index begin, Index end) {
    for (Index i = begin; i < end; ++i) {   // j on i's right, through dW_ij(h_i)
        const Index j = i + k;
        const double x_ij = x[i] - x[j];
        const double dW_i = pair_dW<K, grad_h>(x_ij, 1.0 / h[i], h[i], h[j]);
        const double w_i = m[j] / rho[j] * dW_i;
        rho_R[i] += w_i * (rho[j] - rho[i]);
        v_R[i] += w_i * (v[j] - v[i]);
        P_R[i] += w_i * (P[j] - P[i]);
        norm_R[i] += w_i * (x[j] - x[i]);
    }
    for (Index i = begin; i < end; ++i) {   // i on j's left, through dW_ji(h_j) = -dW_ij(h_j)
        const Index j = i + k;
        const double x_ij = x[i] - x[j];
        const double dW_j = pair_dW<K, grad_h>(x_ij, 1.0 / h[j], h[j], h[i]);
        const double w_j = m[i] / rho[i] * dW_j;
        rho_L[j] += w_j * (rho[j] - rho[i]);
        v_L[j] += w_j * (v[j] - v[i]);
        P_L[j] += w_j * (P[j] - P[i]);
        norm_L[j] += w_j * (x[j] - x[i]);
    }
}

// Every sum of a step from zero: the slopes' (at second order) and the
// particles' a, deps and div v. (The slopes themselves are written whole by
// finish_slopes; at first order they are zero and not read.)
void zero(const SlopeSums& s, Particles& p, bool second_order) {
    const Index n = p.size();
    for (int k = 0; k < 8; ++k) {
        if (second_order) s.sums[k].setZero(n);
        else s.sums[k].resize(n);
    }
    for (int q = 0; q < 3; ++q) {
        if (second_order) s.slopes[q].resize(n);
        else s.slopes[q].setZero(n);
    }
    p.a.setZero(n);
    p.deps.setZero(n);
    p.div_v.setZero(n);
}

// Each particle's slope from the one-sided gradients g_L (from its left
// neighbours) and g_R (its right ones), by van Leer's monotonised central
// limiter: the central (g_L + g_R)/2 unless twice either side is gentler;
// 0 where the two disagree in sign (at an extremum). Next to a jump, where
// one side is flat, that leaves at most twice the flat side's slope. (Plain
// minmod of g_L and g_R, the most cautious, smears more, and the worksheet's
// L1 is higher with it.) A side with no neighbour gives no slope.
// (One loop over the particles for the three quantities, each side's
// 1/norm worked out once, and minmod_select in place of minmod's branches:
// the loop vectorises. A slope is then num * (1/norm) rather than num / norm,
// which differs in the last bit.)
void limit_slopes(In norm_L, In norm_R, In rho_L, In rho_R, In v_L, In v_R, In P_L, In P_R, Out slope_rho, Out slope_v,
                  Out slope_P, Index n) {
    for (Index i = 0; i < n; ++i) {
        const double to_L = norm_L[i] > 0.0 ? 1.0 / norm_L[i] : 0.0, to_R = norm_R[i] > 0.0 ? 1.0 / norm_R[i] : 0.0;
        auto limited = [&](double num_L, double num_R) {
            const double left = num_L * to_L, right = num_R * to_R;
            return minmod_select(minmod_select(2.0 * left, 2.0 * right), 0.5 * (left + right));
        };
        slope_rho[i] = limited(rho_L[i], rho_R[i]);
        slope_v[i] = limited(v_L[i], v_R[i]);
        slope_P[i] = limited(P_L[i], P_R[i]);
    }
}
void finish_slopes(const SlopeSums& s) {
    limit_slopes(s.norm(0).data(), s.norm(1).data(), s.num(0, 0).data(), s.num(0, 1).data(), s.num(1, 0).data(),
                 s.num(1, 1).data(), s.num(2, 0).data(), s.num(2, 1).data(), s.slopes[0].data(), s.slopes[1].data(),
                 s.slopes[2].data(), s.norm(0).size());
}

// What the pair (i, j), i left of j, does to both: (8) and (12) in their
// Godunov form (sph/godunov.hpp), or with godunov.sph_in_rarefactions, where
// the pair's Riemann problem leaves P* below both pressures, in lesson 06's.
template <class K, bool grad_h>
void add_pair_forces(Particles& p, const Model& model, const Array& v, const SlopeSums& s, Index i, Index j) {
    const double x_ij = p.x[i] - p.x[j];
    const double dW_i = pair_dW<K, grad_h>(x_ij, 1.0 / p.h[i], p.h[i], p.h[j]);
    const double dW_j = pair_dW<K, grad_h>(x_ij, 1.0 / p.h[j], p.h[j], p.h[i]);
    const Array* slope = s.slopes;
    const Side left{p.x[i], p.rho[i], v[i], p.P[i], slope[0][i], slope[1][i], slope[2][i]};
    const Side right{p.x[j], p.rho[j], v[j], p.P[j], slope[0][j], slope[1][j], slope[2][j]};
    const Star star = pair_star(model.godunov, model.gamma, left, right);   // P*_ij, v*_ij
    const double g_i = dW_i / (p.Omega[i] * p.rho[i] * p.rho[i]), g_j = dW_j / (p.Omega[j] * p.rho[j] * p.rho[j]);
    const double v_ij = v[i] - v[j];
    if (model.godunov.sph_in_rarefactions && star.p < std::min(p.P[i], p.P[j])) {
        // Two rarefactions with P* below both pressures: lesson 06's pair
        // with no viscosity, each particle its own P and its own P dV work
        // (lessons/10_godunov/godunov.hpp says why).
        const double G_i = p.P[i] * g_i, G_j = p.P[j] * g_j;
        p.a[i] -= p.m[j] * (G_i + G_j);               // (8), grad-h form
        p.a[j] += p.m[i] * (G_i + G_j);
        p.deps[i] += p.m[j] * G_i * v_ij;             // (12), P dV form
        p.deps[j] += p.m[i] * G_j * v_ij;
    } else {
        const double F_ij = star.p * (g_i + g_j);     // P*_ij G_ij
        p.a[i] -= p.m[j] * F_ij;                      // (8), Godunov form
        p.a[j] += p.m[i] * F_ij;                      // (8), G_ji = -G_ij
        p.deps[i] += p.m[j] * F_ij * (v[i] - star.u); // (12), Godunov form
        p.deps[j] += p.m[i] * F_ij * (star.u - v[j]); // (12), from j's side
    }
    // lesson 08's divergence, for a figure or a switch
    p.div_v[i] += p.m[j] * v_ij * dW_i;
    p.div_v[j] += p.m[i] * v_ij * dW_j;
}

// ---------------------------------------------------------------------------
// The same pairs with HLLC, in loops that vectorise. HLLC is a fixed
// sequence of operations (no iteration), so each pair's Riemann problem can
// be written with selections in place of branches (hllc_star does) and a
// range's pairs solved a vector at a time, as the SPH loops do
// (sph/forces.cpp): the first loop works out each pair's terms and what j
// does to i, and keeps j's side per pair; the second adds j's side. The
// pairs that do not interact are computed and their terms set to zero. The
// sums are those of add_pair_forces in another order (lesson 10's tests hold
// both to the lesson's plain sums).
// The reconstructed states of the pair (i, j): pair_star's carry, written
// with selections.
inline void carry_select(double q_l, double q_r, double s_l, double s_r, double dx, double& to_l, double& to_r) {
    const double jump = (q_r - q_l) / dx, half = 0.5 * dx;
    to_l = q_l + minmod_select(s_l, jump) * half;
    to_r = q_r - minmod_select(s_r, jump) * half;
}

template <class K, bool grad_h, bool second_order, bool sph_in_rarefactions>
[[gnu::flatten]] void add_hllc_pair_forces(In x, In h, In v, In rho, In P, In m, In Omega, In drho, In dv, In dP, Out a,
                                           Out deps, Out div_v, Out force_j, Out heat_j, Out div_v_j, double gamma, Index k,
                                           Index begin, Index end) {
    for (Index i = begin; i < end; ++i) {
        const Index j = i + k;
        const double x_ij = x[i] - x[j];
        const bool pair = interacting(x, h, i, j);
        const double dW_i = pair_dW<K, grad_h>(x_ij, 1.0 / h[i], h[i], h[j]);
        const double dW_j = pair_dW<K, grad_h>(x_ij, 1.0 / h[j], h[j], h[i]);
        Primitive L{rho[i], v[i], P[i]}, R{rho[j], v[j], P[j]};
        if constexpr (second_order) {
            const double dx = x[j] - x[i];
            carry_select(rho[i], rho[j], drho[i], drho[j], dx, L.rho, R.rho);
            carry_select(v[i], v[j], dv[i], dv[j], dx, L.u, R.u);
            carry_select(P[i], P[j], dP[i], dP[j], dx, L.p, R.p);
        }
        // A pair that does not interact has dW = 0 on both sides; its P* and
        // v* are set to zero too, so that its terms are zero whatever its
        // Riemann problem gives (the pair loops above skip it).
        const Star solved = hllc_star(gamma, L, R);
        const Star star{pair ? solved.p : 0.0, pair ? solved.u : 0.0};   // P*_ij, v*_ij
        const double g_i = dW_i / (Omega[i] * rho[i] * rho[i]), g_j = dW_j / (Omega[j] * rho[j] * rho[j]);
        const double v_ij = v[i] - v[j];
        double force = star.p * (g_i + g_j);       // P*_ij G_ij
        double heat_i = force * (v[i] - star.u);   // (12), Godunov form
        double heat_ji = force * (star.u - v[j]);
        if constexpr (sph_in_rarefactions) {       // lesson 06's pair where P* is below both P
            const bool plain = star.p < std::min(P[i], P[j]);
            const double G_i = P[i] * g_i, G_j = P[j] * g_j;
            force = plain ? G_i + G_j : force;
            heat_i = plain ? G_i * v_ij : heat_i;
            heat_ji = plain ? G_j * v_ij : heat_ji;
        }
        a[i] -= m[j] * force;                  // (8)
        deps[i] += m[j] * heat_i;              // (12)
        div_v[i] += m[j] * v_ij * dW_i;        // lesson 08's divergence
        force_j[i] = force;
        heat_j[i] = heat_ji;
        div_v_j[i] = v_ij * dW_j;
    }
    for (Index i = begin; i < end; ++i) {   // what i does to j: equal and opposite
        a[i + k] += m[i] * force_j[i];      // (8), G_ji = -G_ij
        deps[i + k] += m[i] * heat_j[i];    // (12)
        div_v[i + k] += m[i] * div_v_j[i];
    }
}

void compute_hllc_forces(Particles& p, const Model& model, Pairs& pairs, const Array& v_n, const SlopeSums& s) {
    const Index n = p.size();
    auto& scratch = pairs.scratch;
    scratch.pair_force.resize(n);
    scratch.pair_heat_j.resize(n);
    scratch.pair_div_v_j.resize(n);
    In x = p.x.data(), h = p.h.data(), v = v_n.data(), rho = p.rho.data(), P = p.P.data(), m = p.m.data();
    In Omega = p.Omega.data(), drho = s.slopes[0].data(), dv = s.slopes[1].data(), dP = s.slopes[2].data();
    Out a = p.a.data(), deps = p.deps.data(), div_v = p.div_v.data();
    Out force_j = scratch.pair_force.data(), heat_j = scratch.pair_heat_j.data(), div_v_j = scratch.pair_div_v_j.data();
    with_kernel(model.kernel, [&](auto kernel) {
        with_flag(model.grad_h(), [&](auto grad_h) {
            with_flag(model.godunov.order == 2, [&](auto second_order) {
                with_flag(model.godunov.sph_in_rarefactions, [&](auto rarefactions) {
                    pairs.for_each_range(model.threads, [&](const Pairs::Range& r) {
                        add_hllc_pair_forces<decltype(kernel), grad_h, second_order, rarefactions>(
                            x, h, v, rho, P, m, Omega, drho, dv, dP, a, deps, div_v, force_j, heat_j, div_v_j, model.gamma,
                            r.k, r.begin, r.end);
                    });
                });
            });
        });
    });
}

}  // namespace

void compute_godunov_forces(Particles& p, const Model& model, Pairs& pairs, const Array& v_n) {
    const bool grad_h = model.grad_h();
    auto& scratch = pairs.scratch;
    const SlopeSums s{scratch.slope_sums.data(), scratch.slopes.data()};
    zero(s, p, model.godunov.order == 2);
    // Pair by pair, range by range: each pair's Riemann problem is a few
    // dozen operations with branches (and the exact solver's Newton loop),
    // so these loops do not vectorise, and need not be split in two; but
    // HLLC's (compute_hllc_forces, above).
    with_kernel(model.kernel, [&](auto kernel) {
        using K = decltype(kernel);
        if (model.godunov.order == 2) {
            In x = p.x.data(), h = p.h.data(), v = v_n.data(), rho = p.rho.data(), P = p.P.data(), m = p.m.data();
            with_flag(grad_h, [&](auto one_h_each) {
                pairs.for_each_range(model.threads, [&](const Pairs::Range& r) {
                    add_range_slopes<K, one_h_each>(x, h, v, rho, P, m, s.num(0, 1).data(), s.num(1, 1).data(),
                                                    s.num(2, 1).data(), s.norm(1).data(), s.num(0, 0).data(),
                                                    s.num(1, 0).data(), s.num(2, 0).data(), s.norm(0).data(), r.k, r.begin,
                                                    r.end);
                });
            });
            finish_slopes(s);
        }
        if (model.godunov.solver == RiemannSolver::hllc) return;   // below, in loops that vectorise
        with_flag(grad_h, [&](auto one_h_each) {
            pairs.for_each_range(model.threads, [&](const Pairs::Range& r) {
                for (Index i = r.begin; i < r.end; ++i)
                    if (interacting(p.x, p.h, i, i + r.k)) add_pair_forces<K, one_h_each>(p, model, v_n, s, i, i + r.k);
            });
        });
    });
    if (model.godunov.solver == RiemannSolver::hllc) compute_hllc_forces(p, model, pairs, v_n, s);
    p.div_v = -p.div_v / (p.Omega * p.rho);
}

}  // namespace sph
