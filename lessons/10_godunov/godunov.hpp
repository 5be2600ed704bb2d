// Lesson 10: Godunov SPH, the lesson's own functions (godunov.cpp beside
// this file; the solver's, src/sph/godunov.cpp, are tested equal to them).
// Each pair's Riemann problem, and the solvers that answer it, are the
// solver's: src/sph/godunov.hpp (pair_star) and src/sph/riemann_solvers.hpp.
#pragma once

#include <vector>

#include "lessons/01_kernel/kernel.hpp"
#include "lessons/06_adaptive_h/smoothing_length.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"
#include "sph/riemann_solvers.hpp"

namespace sph::plain {

// Each particle's slope d/dx of rho, v and P (second order), from its
// neighbours on each side separately,
//   g_i = sum_j m_j/rho_j (q_j - q_i) dW_ij / sum_j m_j/rho_j (x_j - x_i) dW_ij,
// left and right, limited to one slope by van Leer's monotonised central
// limiter, minmod(minmod(2 g_left, 2 g_right), (g_left + g_right)/2) (0 where
// the two disagree in sign, and for a side with no neighbour g = 0). dW_ij is
// dW(x_i - x_j, h_i) with own_h (lesson 06's grad-h form), else at h_ij.
struct Slopes {
    Array rho, v, P;
};
void limited_slopes(const Particles& p, const std::vector<Pair>& pairs, const Array& v_n, KernelFunction dW, bool own_h,
                    Slopes& slopes);

// What the pair (i, j), i left of j, adds to a and deps of both, eqs. (8)
// and (12) in Godunov form, given its Riemann problem's star state (P*, v*):
//   G_ij   = dW_i / (Omega_i rho_i^2) + dW_j / (Omega_j rho_j^2),
//   a_i   -= m_j P* G_ij,                a_j    += m_i P* G_ij,
//   deps_i += m_j P* G_ij (v_i - v*),    deps_j += m_i P* G_ij (v* - v_j),
// with the velocities v_n.
void add_godunov_pair_forces(Particles& p, const Array& v_n, Index i, Index j, double dW_i, double dW_j,
                             const Star& star);

// The same pair with the model's godunov.sph_in_rarefactions: where its
// Riemann problem is two rarefactions that leave P* below both particles'
// pressures, P* < min(P_i, P_j), lesson 06's pair with no viscosity and the
// P dV energy (add_grad_h_pair_forces: each particle its own P, and its own
// P dV work) in place of P*; elsewhere add_godunov_pair_forces. Doing an
// expanding pair's work at P* < P is a free expansion, which heats the gas
// where the flow should stay isentropic (lesson 10's section "Near vacuum").
void add_godunov_pair_forces_sph_in_rarefactions(Particles& p, const Array& v_n, Index i, Index j, double dW_i,
                                                 double dW_j, const Star& star);

}  // namespace sph::plain
