// A correct version of lesson 10's functions, written otherwise: the slopes
// one quantity at a time by a lambda, the limiter with std::copysign; the
// pair's heat as the work of its acceleration relative to v*, deps_i =
// -da_i (v_i - v*); lesson 06's pair by its own function, the branch taken
// on max(P_i, P_j) and min. The learner's checks must pass it.
#include "lessons/10_godunov/godunov.hpp"

#include <algorithm>
#include <cmath>

#include "sph/godunov.hpp"

namespace sph::plain {

void limited_slopes(const Particles& p, const std::vector<Pair>& pairs, const Array& v_n, KernelFunction dW, bool own_h,
                    Slopes& slopes) {
    const Index n = p.size();
    const auto slope_of = [&](const Array& q) {
        Array up = Array::Zero(n), up_x = Array::Zero(n), down = Array::Zero(n), down_x = Array::Zero(n);
        for (const auto [i, j] : pairs) {
            const double r = p.x[i] - p.x[j], mean_h = 0.5 * (p.h[i] + p.h[j]);
            const double k_i = dW(r, own_h ? p.h[i] : mean_h), k_j = dW(r, own_h ? p.h[j] : mean_h);
            // j is on i's right: i's "up" side; i is on j's left, its "down" side.
            up[i] += p.m[j] / p.rho[j] * (q[j] - q[i]) * k_i;
            up_x[i] += p.m[j] / p.rho[j] * (p.x[j] - p.x[i]) * k_i;
            down[j] += p.m[i] / p.rho[i] * (q[i] - q[j]) * -k_j;
            down_x[j] += p.m[i] / p.rho[i] * (p.x[i] - p.x[j]) * -k_j;
        }
        Array s(n);
        for (Index i = 0; i < n; ++i) {
            const double g_r = up_x[i] > 0.0 ? up[i] / up_x[i] : 0.0, g_l = down_x[i] > 0.0 ? down[i] / down_x[i] : 0.0;
            const double central = 0.5 * (g_l + g_r);
            s[i] = g_l * g_r > 0.0
                       ? std::copysign(std::min(std::abs(central), 2.0 * std::min(std::abs(g_l), std::abs(g_r))), central)
                       : 0.0;
        }
        return s;
    };
    slopes.rho = slope_of(p.rho);
    slopes.v = slope_of(v_n);
    slopes.P = slope_of(p.P);
}

void add_godunov_pair_forces(Particles& p, const Array& v_n, Index i, Index j, double dW_i, double dW_j,
                             const Star& star) {
    const double G_ij = dW_i / p.Omega[i] / std::pow(p.rho[i], 2) + dW_j / p.Omega[j] / std::pow(p.rho[j], 2);
    const double da_i = -p.m[j] * star.p * G_ij, da_j = p.m[i] * star.p * G_ij;
    p.a[i] += da_i;
    p.a[j] += da_j;
    p.deps[i] -= da_i * (v_n[i] - star.u);   // the work P* does on i, seen from the gas at v*
    p.deps[j] -= da_j * (v_n[j] - star.u);
}

void add_godunov_pair_forces_sph_in_rarefactions(Particles& p, const Array& v_n, Index i, Index j, double dW_i,
                                                 double dW_j, const Star& star) {
    const double lower = std::min(p.P[i], p.P[j]);
    if (lower > star.p) add_grad_h_pair_forces(p, i, j, v_n[i] - v_n[j], dW_i, dW_j, 0.0, EnergyEquation::pdv);
    else add_godunov_pair_forces(p, v_n, i, j, dW_i, dW_j, star);
}

}  // namespace sph::plain
