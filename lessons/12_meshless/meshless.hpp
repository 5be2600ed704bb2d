// Lesson 12: meshless finite mass, the lesson's own functions (meshless.cpp
// beside this file; the solver's, src/sph/meshless.cpp, are tested equal to
// them). The equations (12.1)-(12.11), the arrays they fill and the step
// that puts them together are the solver's: src/sph/meshless.hpp. The
// Riemann solvers are lesson 10's (src/sph/riemann_solvers.hpp).
#pragma once

#include <vector>

#include "lessons/01_kernel/kernel.hpp"
#include "sph/meshless.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"

namespace sph::plain {

// ---- The nearest form: each particle a cell between its two faces.

// (12.2): each particle's slope of q = rho, v and P from its two
// neighbours, the one-sided differences dq_L = (q_i - q_{i-1})/(x_i -
// x_{i-1}) and dq_R = (q_{i+1} - q_i)/(x_{i+1} - x_i) limited to one by
// the MC limiter, minmod(minmod(2 dq_L, 2 dq_R), (dq_L + dq_R)/2); 0 for the
// first and last particle of the arrays, which have one neighbour.
void nearest_slopes(const Particles& p, CellSlopes& s);

// (12.3): each particle's rho, v and P carried half a step of dt on along
// its slopes, the Lagrangian equations of a gas at its own motion:
//   rho^ = rho - dt/2 rho dv/dx,   v^ = v - dt/2 (dP/dx)/rho,   P^ = P - dt/2 gamma P dv/dx;
// where rho^ or P^ would not be positive, the particle's own state.
void half_step(const Particles& p, const CellSlopes& s, double gamma, double dt, HalfStep& q);

// (12.4): the face between particles l and l + 1: each side's half-step
// state carried to its cell's edge, V/2 = m/(2 rho) from its centre,
//   L = q^_l + s_l V_l/2,   R = q^_{l+1} - s_{l+1} V_{l+1}/2
// (a side that is not a gas takes its own q^), and the Riemann problem
// between them by the solver given: P* and v* of the face.
Star nearest_face(const Particles& p, const HalfStep& q, const CellSlopes& s, Index l, RiemannSolver solver,
                  double gamma);

// (12.5), (12.6): what the two faces of each real particle do to it per
// unit time, with P*, v* of its left face (i - 1, i) and of its right one
// (i, i + 1):
//   d(m v)_i/dt = -(P*_right - P*_left),   dE_i/dt = -(P*_right v*_right - P*_left v*_left),
//   dV_i/dt = v*_right - v*_left,          u_i = (v*_left + v*_right)/2 (its centre's velocity).
void nearest_face_rates(const Particles& p, const HalfStep& q, const CellSlopes& s, RiemannSolver solver, double gamma,
                        FaceRates& f);

// (12.5), (12.6), (12.1): each real particle one step of dt on: its
// momentum, its energy as
//   v' = v + dt d(m v)/dt / m,   eps' = eps + dt (dE/dt - vbar d(m v)/dt) / m,   vbar = (v + v')/2,
// its faces moved with their v* (so its centre x += dt u and its volume
// V += dt dV/dt), and its density rho' = m / V'.
void nearest_update(Particles& p, const FaceRates& f, double dt);

// (12.7): the step, the smallest over the real particles of
//   CFL V_i / s_i,   V_i = m_i / rho_i,
// s_i the fastest wave that the Riemann problems at its two faces, between
// the particles' own states, send into it (sph::cell_signal_speed, with
// HLLC's wave speeds, sph::hllc_waves), and at least c_i + max(0, v_{i-1} -
// v_{i+1}), its sound speed and the approach of its neighbours: the time
// the fastest signal takes to cross the cell.
double cell_time_step(const Particles& p, double gamma, double cfl);

// ---- The kernel form: every pair within reach shares a face.

// (12.8): omega_i = sum_j W(x_i - x_j, h_i) over i itself and its
// neighbours (V_i = 1/omega_i), and the gradient matrix's inverse 1/E_i,
//   E_i = sum_j (x_j - x_i)^2 W(x_i - x_j, h_i) / omega_i
// (0 where a particle has no neighbour), for every particle, over the pairs.
void kernel_volumes(const Particles& p, const std::vector<Pair>& pairs, KernelFunction W, KernelGeometry& g);

// (12.9): each particle's gradient of q = rho, v, P over all its neighbours,
//   g_i = (1/E_i) sum_j (q_j - q_i)(x_j - x_i) W(x_i - x_j, h_i) / omega_i
// (exact for a linear q), limited (sph::bj_limited) so that q carried to
// any of its faces lies between the least and the largest q among i and the
// neighbours it sees (W(x_i - x_j, h_i) at least sph::seen_weight of
// W(0, h_i)).
void kernel_gradients(const Particles& p, const std::vector<Pair>& pairs, KernelFunction W, const KernelGeometry& g,
                      CellSlopes& s);

// (12.10): the effective area of the face between i and j, i left of j,
//   A_ij = V_i psi~_j(x_i) - V_j psi~_i(x_j),   psi~_j(x_i) = (x_j - x_i) W(x_i - x_j, h_i) / (E_i omega_i),
// with V = 1/omega: positive, the normal pointing from i to j.
double face_area(const Particles& p, const KernelGeometry& g, Index i, Index j, KernelFunction W);

// (12.11): what every face does to its two particles per unit time,
//   d(m v)_i/dt -= P*_ij A_ij,   d(m v)_j/dt += P*_ij A_ij,
//   dE_i/dt     -= P*_ij v*_ij A_ij,   dE_j/dt += P*_ij v*_ij A_ij,
// the Riemann problem between the two half-step states carried to the
// pair's midpoint along their slopes, each limited by the pair's own
// difference (lesson 10's pair_star, src/sph/godunov.hpp).
void kernel_face_rates(const Particles& p, const std::vector<Pair>& pairs, KernelFunction W, const KernelGeometry& g,
                       const HalfStep& q, const CellSlopes& s, const Godunov& godunov, double gamma, FaceRates& f);

// (12.5) for the kernel form: v and eps as nearest_update gives them, and
// the particle moved with the gas, x += dt vbar (its density then comes
// from (12.8) at its new position).
void kernel_update(Particles& p, const FaceRates& f, double dt);

}  // namespace sph::plain
