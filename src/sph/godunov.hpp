// Lesson 10: Godunov SPH (Inutsuka 2002, J. Comput. Phys. 179, 238; in one
// dimension Cha & Whitworth 2003, MNRAS 340, 73). Lesson 03 solved the
// Riemann problem of the whole tube to draw the exact curve; here every pair
// of particles solves its own, and the forces use its answer.
//
// Between particles i and j, with i the one on the left, the two states
// (rho, v, P) meet as a Riemann problem; its star pressure P*_ij and velocity
// v*_ij (sph/riemann_solvers.hpp) replace the pair's P_i, P_j and Pi_ij:
//
//   G_ij     = dW_ij(h_i) / (Omega_i rho_i^2) + dW_ij(h_j) / (Omega_j rho_j^2)
//   a_i      = - sum_j m_j P*_ij G_ij                        (8), Godunov form
//   deps_i   =   sum_j m_j P*_ij (v_i - v*_ij) G_ij          (12), Godunov form
//
// (dW_ij(h) = dW(x_i - x_j, h); without grad-h smoothing both take h_ij and
// Omega = 1.) P*_ij and v*_ij are the same seen from i or from j and G_ij is
// odd in x_i - x_j, so momentum and energy are conserved pair by pair as in
// lesson 03. Where the two states are equal, P* = P and v* = v: the force of
// lesson 03. Where they differ, P* and v* carry what the waves between them
// do; the heat comes from v_i - v*_ij, the work of P* on the gas between the
// two particles moving at v*.
//
// Where the dissipation comes from. At first order each particle's own state
// enters: the jump from one particle to the next is a Riemann problem, and
// its solution at a shock is dissipative by itself, as a Godunov finite-volume
// scheme's is. In smooth flow that jump is also there, one spacing's worth
// of gradient, and it damps sound waves and smears a contact. At second
// order the states are first carried from each particle to the pair's
// midpoint along its slope, so that in smooth flow the two sides meet with
// nearly equal states (little dissipation), while at a shock the limiter
// (below) keeps the jump, and with it the dissipation that makes the shock.
//
// The slopes. Each particle's gradient of q = rho, v, P is estimated from
// each side separately, from its left neighbours and from its right ones,
//   g_i = sum_j m_j/rho_j (q_j - q_i) dW_ij(h_i) / sum_j m_j/rho_j (x_j - x_i) dW_ij(h_i),
// (exact for a linear q), and the two are limited to one slope s_i (van
// Leer's monotonised central limiter, sph/godunov.cpp): 0 at an extremum and
// next to a jump, where one side is flat. For the pair, s_i is limited once
// more by the pair's own difference, minmod(s_i, (q_j - q_i)/(x_j - x_i)),
// so that the value carried to the midpoint, q_i + s_i (x_j - x_i)/2, lies
// between q_i and the mean of q_i and q_j: no new extrema, and no density or
// pressure of the wrong sign.
//
// Near vacuum (Model::godunov.sph_in_rarefactions, off unless asked for).
// Where a pair's Riemann problem is two rarefactions and leaves P* below both
// particles' pressures, the pair's work done at P* is that of gas expanding
// into a lower pressure than its own, a free expansion: it heats the gas
// where the exact flow is isentropic (Toro's test 2, whose centre ends too
// hot: worksheet/10_godunov.md quotes by how much). With the option such a
// pair takes lesson 06's force and heat, each particle's own P and its own
// P dV work; it conserves momentum and energy as the Godunov pair does.
#pragma once

#include <cmath>

#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"
#include "sph/riemann_solvers.hpp"

namespace sph {

// The smaller of a and b in size when they have one sign, else 0.
inline double minmod(double a, double b) {
    if (!(a * b > 0.0)) return 0.0;
    return std::abs(a) < std::abs(b) ? a : b;
}
// The same, as selections that a vector loop can make (sph/godunov.cpp).
inline double minmod_select(double a, double b) {
    const double smaller = std::abs(a) < std::abs(b) ? a : b;
    return a * b > 0.0 ? smaller : 0.0;
}

// One side of a pair: its position, state and slopes.
struct Side {
    double x, rho, v, P;
    double drho, dv, dP;   // the slopes d/dx (second order only)
};

// The pair's Riemann problem, l the left particle and r the right, at the
// model's order and by the model's solver.
inline Star pair_star(const Godunov& g, double gamma, const Side& l, const Side& r) {
    Primitive L{l.rho, l.v, l.P}, R{r.rho, r.v, r.P};
    if (g.order == 2) {
        const double dx = r.x - l.x, half = 0.5 * dx;
        auto carry = [&](double q_l, double q_r, double s_l, double s_r, double& to_l, double& to_r) {
            const double jump = (q_r - q_l) / dx;
            to_l = q_l + minmod(s_l, jump) * half;   // between q_l and the mean
            to_r = q_r - minmod(s_r, jump) * half;   // between the mean and q_r
        };
        carry(l.rho, r.rho, l.drho, r.drho, L.rho, R.rho);
        carry(l.v, r.v, l.dv, r.dv, L.u, R.u);
        carry(l.P, r.P, l.dP, r.dP, L.p, R.p);
    }
    return star_state(g.solver, gamma, L, R);
}

// The sums of lesson 10 over the neighbour search's pairs: p.a, p.deps and
// p.div_v, with the slopes found first the same way; what compute_forces
// calls when the model's scheme is gsph. The lesson's own plain sums
// (lessons/10_godunov/godunov.cpp) are the definition it is tested against.
void compute_godunov_forces(Particles& p, const Model& model, Pairs& pairs, const Array& v_n);

}  // namespace sph
