#include "sph/godunov.hpp"

#include <algorithm>
#include <array>

#include "sph/kernels.hpp"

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

// The kernel gradients of a pair on each side: with grad-h each particle's
// own h, else both at h_ij.
template <class K>
void pair_gradients(const Particles& p, bool grad_h, Index i, Index j, double& dW_i, double& dW_j) {
    const double x_ij = p.x[i] - p.x[j];
    if (grad_h) {
        dW_i = K::dW(x_ij, 1.0 / p.h[i]);
        dW_j = K::dW(x_ij, 1.0 / p.h[j]);
    } else {
        dW_i = dW_j = K::dW(x_ij, 2.0 / (p.h[i] + p.h[j]));
    }
}

// What the pair (i, j), i left of j, adds to the slope sums: j is on i's
// right, i on j's left.
template <class K>
void add_pair_slopes(const Particles& p, const Array& v, bool grad_h, Index i, Index j, const SlopeSums& s) {
    double dW_i, dW_j;
    pair_gradients<K>(p, grad_h, i, j, dW_i, dW_j);
    // i sees j through dW_ij(h_i); j sees i through dW_ji(h_j) = -dW_ij(h_j),
    // and each difference q_i - q_j changes sign with it.
    const double w_i = p.m[j] / p.rho[j] * dW_i, w_j = p.m[i] / p.rho[i] * dW_j;
    const double d[3] = {p.rho[j] - p.rho[i], v[j] - v[i], p.P[j] - p.P[i]};
    const double d_x = p.x[j] - p.x[i];
    for (int q = 0; q < 3; ++q) {
        s.num(q, 1)[i] += w_i * d[q];
        s.num(q, 0)[j] += w_j * d[q];
    }
    s.norm(1)[i] += w_i * d_x;
    s.norm(0)[j] += w_j * d_x;
}

// Every sum of a step from zero: the slopes' and the particles' a, deps and div v.
void zero(const SlopeSums& s, Particles& p) {
    const Index n = p.size();
    for (int k = 0; k < 8; ++k) s.sums[k].setZero(n);
    for (int q = 0; q < 3; ++q) s.slopes[q].setZero(n);
    p.a.setZero(n);
    p.deps.setZero(n);
    p.div_v.setZero(n);
}

// Each particle's slope from the one-sided gradients g_L (from its left
// neighbours) and g_R (its right ones), by van Leer's monotonised central
// limiter: the central (g_L + g_R)/2 unless twice either side is gentler;
// 0 where the two disagree in sign (at an extremum). Next to a jump, where
// one side is flat, that leaves at most twice the flat side's slope. (Plain
// minmod of g_L and g_R, the most cautious, smears more: on the worksheet at
// N = 1000 its L1 is a tenth higher.) A side with no neighbour gives no slope.
void finish_slopes(const SlopeSums& s) {
    const Index n = s.norm(0).size();
    for (int q = 0; q < 3; ++q)
        for (Index i = 0; i < n; ++i) {
            const double left = s.norm(0)[i] > 0.0 ? s.num(q, 0)[i] / s.norm(0)[i] : 0.0;
            const double right = s.norm(1)[i] > 0.0 ? s.num(q, 1)[i] / s.norm(1)[i] : 0.0;
            s.slopes[q][i] = minmod(minmod(2.0 * left, 2.0 * right), 0.5 * (left + right));
        }
}

// What the pair (i, j), i left of j, does to both: (8) and (12) in their
// Godunov form (sph/godunov.hpp), or with godunov.sph_in_rarefactions, where
// the pair's Riemann problem leaves P* below both pressures, in lesson 06's.
template <class K>
void add_pair_forces(Particles& p, const Model& model, const Array& v, const SlopeSums& s, bool grad_h, Index i,
                     Index j) {
    double dW_i, dW_j;
    pair_gradients<K>(p, grad_h, i, j, dW_i, dW_j);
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

}  // namespace

void compute_godunov_forces(Particles& p, const Model& model, Pairs& pairs, const Array& v_n) {
    const bool grad_h = model.grad_h();
    auto& scratch = pairs.scratch;
    const SlopeSums s{scratch.slope_sums.data(), scratch.slopes.data()};
    zero(s, p);
    // Pair by pair, range by range: each pair's Riemann problem is a few
    // dozen operations with branches (and the exact solver's Newton loop),
    // so these loops do not vectorise, and need not be split in two.
    with_kernel(model.kernel, [&](auto kernel) {
        using K = decltype(kernel);
        if (model.godunov.order == 2) {
            pairs.for_each_range(model.threads, [&](const Pairs::Range& r) {
                for (Index i = r.begin; i < r.end; ++i)
                    if (interacting(p.x, p.h, i, i + r.k)) add_pair_slopes<K>(p, v_n, grad_h, i, i + r.k, s);
            });
            finish_slopes(s);
        }
        pairs.for_each_range(model.threads, [&](const Pairs::Range& r) {
            for (Index i = r.begin; i < r.end; ++i)
                if (interacting(p.x, p.h, i, i + r.k)) add_pair_forces<K>(p, model, v_n, s, grad_h, i, i + r.k);
        });
    });
    p.div_v = -p.div_v / (p.Omega * p.rho);
}

}  // namespace sph
