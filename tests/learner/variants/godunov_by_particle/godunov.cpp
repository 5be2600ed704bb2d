// A correct version of lesson 10's functions, written otherwise: the slopes
// particle by particle, each side's sums gathered from the pairs the
// particle is in, with the limiter written out (0 where the sides disagree
// in sign, else the smallest of 2|g_left|, 2|g_right|, |g_left + g_right|/2);
// the pair force one side's term at a time; and lesson 06's pair in the
// rarefactions written out by hand. The learner's checks must pass it.
#include "lessons/10_godunov/godunov.hpp"

#include <algorithm>
#include <cmath>

namespace sph::plain {

namespace {

double monotonised_central(double g_left, double g_right) {
    if (!(g_left * g_right > 0.0)) return 0.0;
    const double size = std::min({2.0 * std::abs(g_left), 2.0 * std::abs(g_right), 0.5 * std::abs(g_left + g_right)});
    return g_left > 0.0 ? size : -size;
}

}  // namespace

void limited_slopes(const Particles& p, const std::vector<Pair>& pairs, const Array& v_n, KernelFunction dW, bool own_h,
                    Slopes& slopes) {
    const Index n = p.size();
    slopes.rho = Array::Zero(n);
    slopes.v = Array::Zero(n);
    slopes.P = Array::Zero(n);
    // Each particle's partners, from the pair list.
    std::vector<std::vector<Index>> partners(n);
    for (const Pair& pair : pairs) {
        partners[pair.i].push_back(pair.j);
        partners[pair.j].push_back(pair.i);
    }
    for (Index i = 0; i < n; ++i) {
        double num_l[3] = {0, 0, 0}, num_r[3] = {0, 0, 0}, den_l = 0.0, den_r = 0.0;
        for (const Index j : partners[i]) {
            const double h = own_h ? p.h[i] : 0.5 * (p.h[i] + p.h[j]);
            const double weight = p.m[j] / p.rho[j] * dW(p.x[i] - p.x[j], h);
            const double dq[3] = {p.rho[j] - p.rho[i], v_n[j] - v_n[i], p.P[j] - p.P[i]};
            const bool right = p.x[j] > p.x[i];
            for (int k = 0; k < 3; ++k) (right ? num_r : num_l)[k] += weight * dq[k];
            (right ? den_r : den_l) += weight * (p.x[j] - p.x[i]);
        }
        Array* out[3] = {&slopes.rho, &slopes.v, &slopes.P};
        for (int k = 0; k < 3; ++k) {
            const double g_l = den_l != 0.0 ? num_l[k] / den_l : 0.0, g_r = den_r != 0.0 ? num_r[k] / den_r : 0.0;
            (*out[k])[i] = monotonised_central(g_l, g_r);
        }
    }
}

void add_godunov_pair_forces(Particles& p, const Array& v_n, Index i, Index j, double dW_i, double dW_j,
                             const Star& star) {
    const double term_i = star.p * dW_i / (p.Omega[i] * p.rho[i] * p.rho[i]);   // i's side of G_ij, times P*
    const double term_j = star.p * dW_j / (p.Omega[j] * p.rho[j] * p.rho[j]);
    for (const double term : {term_i, term_j}) {
        p.a[i] -= p.m[j] * term;
        p.a[j] += p.m[i] * term;
        p.deps[i] += p.m[j] * term * (v_n[i] - star.u);
        p.deps[j] -= p.m[i] * term * (v_n[j] - star.u);
    }
}

void add_godunov_pair_forces_sph_in_rarefactions(Particles& p, const Array& v_n, Index i, Index j, double dW_i,
                                                 double dW_j, const Star& star) {
    if (star.p >= p.P[i] || star.p >= p.P[j]) {
        add_godunov_pair_forces(p, v_n, i, j, dW_i, dW_j, star);
        return;
    }
    // Both expand at their own pressure: lesson 06's pair, no viscosity, P dV heat.
    const double A_i = p.P[i] / (p.Omega[i] * p.rho[i] * p.rho[i]) * dW_i;
    const double A_j = p.P[j] / (p.Omega[j] * p.rho[j] * p.rho[j]) * dW_j;
    const double v_ij = v_n[i] - v_n[j];
    p.a[i] -= p.m[j] * (A_i + A_j);
    p.a[j] += p.m[i] * (A_i + A_j);
    p.deps[i] += p.m[j] * A_i * v_ij;
    p.deps[j] += p.m[i] * A_j * v_ij;
}

}  // namespace sph::plain
