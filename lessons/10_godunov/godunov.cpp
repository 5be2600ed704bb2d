// Lesson 10: Godunov SPH (Inutsuka 2002, J. Comput. Phys. 179, 238; in one
// dimension Cha & Whitworth 2003, MNRAS 340, 73). Between particles i and j
// the two states meet as a Riemann problem; its star pressure P* and
// velocity v* replace the pair's P_i, P_j and Pi_ij. P* and v* are the same
// seen from i or from j and G_ij is odd in x_i - x_j, so momentum and energy
// are conserved pair by pair, as in lesson 03; the heat comes from v_i - v*,
// the work of P* on the gas between the two particles moving at v*.
//
// At second order each state is first carried from its particle to the
// pair's midpoint along its slope (src/sph/godunov.hpp, pair_star), so that
// in smooth flow the two sides meet nearly equal (little dissipation), while
// at a shock the limiter keeps the jump, and the dissipation that makes it.
#include "lessons/10_godunov/godunov.hpp"

#include <algorithm>
#include <array>

#include "lessons/01_kernel/not_written.hpp"
#include "sph/godunov.hpp"

namespace sph::plain {

void limited_slopes(const Particles& p, const std::vector<Pair>& pairs, const Array& v_n, KernelFunction dW, bool own_h,
                    Slopes& slopes) {
    // BEGIN SOLUTION: limited_slopes, each particle's slopes of rho, v and P
    // HINT: each pair (i left of j) adds to i's right side w_i (q_j - q_i) and w_i (x_j - x_i), w_i = m_j/rho_j dW_i, and to
    // HINT: j's left side w_j (q_j - q_i) and w_j (x_j - x_i), w_j = m_i/rho_i dW_j (dW_ji = -dW_ij: both signs flip), with
    // HINT: dW_i = dW(x_i - x_j, h_i) and dW_j = dW(x_i - x_j, h_j) if own_h, else both at h_ij; q is rho, v_n and P.
    // HINT: each side's g = its first sum / its second (0 for a side with no neighbour); the slope is
    // HINT: minmod(minmod(2 g_left, 2 g_right), (g_left + g_right) / 2), with sph::minmod; one for every particle.
    const Index n = p.size();
    // Each side's sums: a numerator for each of rho, v, P and their denominator.
    std::array<Array, 3> left_num, right_num;
    for (auto* a : {&left_num, &right_num})
        for (Array& s : *a) s.setZero(n);
    Array left_norm = Array::Zero(n), right_norm = Array::Zero(n);
    for (const auto [i, j] : pairs) {   // j is on i's right, i on j's left
        const double x_ij = p.x[i] - p.x[j], h_ij = 0.5 * (p.h[i] + p.h[j]);
        const double dW_i = dW(x_ij, own_h ? p.h[i] : h_ij), dW_j = dW(x_ij, own_h ? p.h[j] : h_ij);
        // i sees j through dW_ij(h_i), j sees i through dW_ji(h_j) = -dW_ij(h_j),
        // and each difference q_i - q_j changes sign with it.
        const double w_i = p.m[j] / p.rho[j] * dW_i, w_j = p.m[i] / p.rho[i] * dW_j;
        const double d[3] = {p.rho[j] - p.rho[i], v_n[j] - v_n[i], p.P[j] - p.P[i]};
        for (int q = 0; q < 3; ++q) {
            right_num[q][i] += w_i * d[q];
            left_num[q][j] += w_j * d[q];
        }
        right_norm[i] += w_i * (p.x[j] - p.x[i]);
        left_norm[j] += w_j * (p.x[j] - p.x[i]);
    }
    Array* out[3] = {&slopes.rho, &slopes.v, &slopes.P};
    for (int q = 0; q < 3; ++q) {
        out[q]->resize(n);
        for (Index i = 0; i < n; ++i) {
            const double g_left = left_norm[i] > 0.0 ? left_num[q][i] / left_norm[i] : 0.0;
            const double g_right = right_norm[i] > 0.0 ? right_num[q][i] / right_norm[i] : 0.0;
            (*out[q])[i] = minmod(minmod(2.0 * g_left, 2.0 * g_right), 0.5 * (g_left + g_right));
        }
    }
    // END SOLUTION
}

void add_godunov_pair_forces(Particles& p, const Array& v_n, Index i, Index j, double dW_i, double dW_j,
                             const Star& star) {
    // BEGIN SOLUTION: add_godunov_pair_forces, eqs. (8) and (12) in Godunov form
    // HINT: G_ij = dW_i/(Omega_i rho_i^2) + dW_j/(Omega_j rho_j^2) and F_ij = P* G_ij (P* = star.p, v* = star.u);
    // HINT: a_i -= m_j F_ij, a_j += m_i F_ij; deps_i += m_j F_ij (v_n[i] - v*), deps_j += m_i F_ij (v* - v_n[j]).
    const double G_ij = dW_i / (p.Omega[i] * p.rho[i] * p.rho[i]) + dW_j / (p.Omega[j] * p.rho[j] * p.rho[j]);
    const double F_ij = star.p * G_ij;
    p.a[i] -= p.m[j] * F_ij;                          // (8), Godunov form
    p.a[j] += p.m[i] * F_ij;                          // (8), G_ji = -G_ij
    p.deps[i] += p.m[j] * F_ij * (v_n[i] - star.u);   // (12), Godunov form
    p.deps[j] += p.m[i] * F_ij * (star.u - v_n[j]);   // (12), from j's side
    // END SOLUTION
}

void add_godunov_pair_forces_sph_in_rarefactions(Particles& p, const Array& v_n, Index i, Index j, double dW_i,
                                                 double dW_j, const Star& star) {
    // BEGIN SOLUTION: add_godunov_pair_forces_sph_in_rarefactions, lesson 06's pair where P* is below both P
    // HINT: if star.p < min(P_i, P_j): lesson 06's add_grad_h_pair_forces(p, i, j, v_n[i] - v_n[j], dW_i, dW_j, 0.0,
    // HINT: EnergyEquation::pdv) (no viscosity, each its own P dV work); otherwise add_godunov_pair_forces.
    const bool two_rarefactions = star.p < std::min(p.P[i], p.P[j]);   // P* below both particles' own P
    if (!two_rarefactions) return add_godunov_pair_forces(p, v_n, i, j, dW_i, dW_j, star);   // (8), (12), Godunov form
    const double v_ij = v_n[i] - v_n[j];
    add_grad_h_pair_forces(p, i, j, v_ij, dW_i, dW_j, 0.0, EnergyEquation::pdv);   // (8), (12), each its own P
    // END SOLUTION
}

}  // namespace sph::plain
