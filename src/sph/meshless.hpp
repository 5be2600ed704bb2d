// Lesson 12: meshless finite mass (Hopkins 2015, MNRAS 450, 53; in one
// dimension with nearest faces, a Lagrangian finite-volume scheme).
//
// Lesson 10 put a Riemann problem between every two particles but kept
// SPH's equations of motion around it. Here the particles are cells: each
// holds a fixed mass m_i, a momentum m_i v_i and a total energy
// E_i = m_i (eps_i + v_i^2/2), and only the fluxes through its faces change
// them. A face moves with the contact of its Riemann problem (velocity v*),
// so no mass crosses it: what does cross is momentum P* and energy P* v*.
//
//   rho_i    = m_i / V_i                                               (12.1)
//   s_i      = MC(dq_L, dq_R), q = rho, v, P                           (12.2)
//   q^_i     = q_i + dt/2 dq/dt|_i  (Hancock's half step)              (12.3)
//   P*, v*   = Riemann(q^_i + s_i V_i/2, q^_j - s_j V_j/2)  at a face  (12.4)
//   m_i v_i += -dt sum_faces P* n,   E_i += -dt sum_faces P* v* n      (12.5)
//   x_face  += dt v*  (V_i and the cell's centre x_i follow)           (12.6)
//   dt       = CFL min_i V_i / s_i,  s_i the fastest wave at its faces  (12.7)
//
// with n = +1 on a cell's right face and -1 on its left, and s_i the
// fastest of the waves that the Riemann problems at its two faces (between
// the cells' own states, HLLC's estimates of their speeds) send into the
// cell, relative to it, or its sound speed and its neighbours' approach if
// more: in uniform gas its sound speed, behind a strong shock or ahead of a
// fast expansion more. That is the
// "nearest" form (Model::meshless.faces): in one dimension each cell's
// faces are the two halfway to its neighbours, and a cell is its particle.
// Its second form, "kernel", is Hopkins's meshless finite mass proper,
// where every pair within the kernel's reach shares a face:
//
//   V_i      = 1 / omega_i,  omega_i = sum_j W(x_i - x_j, h_i),  h_i = eta V_i   (12.8)
//   psi_j(x_i) = W(x_i - x_j, h_i) / omega_i,  E_i = sum_j (x_j - x_i)^2 psi_j(x_i),
//   g_i      = E_i^-1 sum_j (q_j - q_i)(x_j - x_i) psi_j(x_i), limited  (12.9)
//   A_ij     = V_i E_i^-1 (x_j - x_i) psi_j(x_i) + V_j E_j^-1 (x_j - x_i) psi_i(x_j)  (12.10)
//   m_i v_i += -dt sum_j P*_ij A_ij,   E_i += -dt sum_j P*_ij v*_ij A_ij          (12.11)
//
// (A_ij is Hopkins's V_i psi~_j(x_i) - V_j psi~_i(x_j) with his
// matrix-corrected psi~ in one dimension; it is odd in i <-> j, so momentum
// and energy are conserved pair by pair, and where the particles are
// evenly spaced and eta = 1 it is 1 for neighbours and 0 for the rest: the
// nearest form's faces.) The kernel form's particles move with their own
// velocity and take their volume from (12.8) at their new positions; the
// nearest form's cells take theirs from their faces.
//
// Eps is carried as eps_i += dt (dE_i/dt - vbar_i d(m v)_i/dt) / m_i, with
// vbar_i the mean of the old and new velocities: the same total energy as
// E_i = m_i (eps_i + v_i^2/2) in exact arithmetic, without taking the
// difference of two large numbers where the gas moves much faster than its
// sound speed (colliding flows).
//
// The step is MUSCL-Hancock (van Leer 1984; Toro, chapter 14.4): the slopes
// at time n, each cell's primitive state carried half a step on by them
// (Lagrangian form, no advection: Drho/Dt = -rho dv/dx, Dv/Dt = -dP/dx/rho,
// DP/Dt = -gamma P dv/dx), the Riemann problems between the carried face
// states, and one update of length dt: second order in space and time. It
// is not the leap-frog (sph/leapfrog.hpp): Run::v is the velocity at the
// run's time.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "sph/godunov.hpp"
#include "sph/leapfrog.hpp"
#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"
#include "sph/riemann_solvers.hpp"

namespace sph {

// Each particle's limited slopes d/dx of rho, v and P (12.2, 12.9).
struct CellSlopes {
    Array rho, v, P;
};

// Each particle's primitive state carried half a step on (12.3).
struct HalfStep {
    Array rho, v, P;
};

// The kernel form's geometry at the particles' current positions (12.8,
// 12.9): omega_i (V_i = 1 / omega_i) and 1 / E_i.
struct KernelGeometry {
    Array omega, E_inv;
};

// What the faces do to each real particle, per unit time: d(m v)_i/dt and
// dE_i/dt (12.5, 12.11); and for the nearest form dV_i/dt = v*_right -
// v*_left and the cell centre's velocity (v*_left + v*_right)/2 (12.6).
struct FaceRates {
    Array dmom, dE, dV, u;
};

// Everything a step works out besides the particles, kept from step to
// step so that a run allocates nothing once sized.
struct MeshlessWork {
    CellSlopes s;
    HalfStep q;
    FaceRates f;
    KernelGeometry g;
    Pairs pairs;                       // the kernel form's neighbours
    Array P_star, u_star;              // the nearest form's faces: face k between particles k and k + 1
    Array S_L, S_star, S_R;            // the faces' wave speeds at the step's start, for (12.7)
    KernelGeometry boundary_g;         // fixed boundary particles: their endless lattice's geometry, held
};

// The parts of a step, as MeshlessSteps below makes them: the solver's
// loops (fast_meshless_steps()) or the lesson's plain functions
// (plain_meshless_steps(), src/course/plain_steps.hpp).
struct MeshlessSteps {
    virtual ~MeshlessSteps() = default;
    // (12.8): omega and 1/E of every particle from the pairs (found with the
    // particles' x and h), V_i = 1/omega_i; the kernel form only.
    virtual void kernel_volumes(const Particles& p, const Model& model, Pairs& pairs, KernelGeometry& g) const = 0;
    // (12.2) or (12.9): every particle's limited slopes (zero at first order).
    virtual void slopes(const Particles& p, const Model& model, MeshlessWork& w) const = 0;
    // (12.3): every particle's state half a step of dt on.
    virtual void half_step(const Particles& p, const Model& model, double dt, MeshlessWork& w) const = 0;
    // (12.4), (12.10): the Riemann problems at the faces, into w.f.
    virtual void face_fluxes(const Particles& p, const Model& model, MeshlessWork& w) const = 0;
    // (12.5), (12.6): the real particles' v, eps, x (and the nearest form's
    // rho, 12.1) one step of dt on.
    virtual void update(Particles& p, const Model& model, double dt, const MeshlessWork& w) const = 0;
    // (12.7) over the real particles.
    virtual double time_step(const Particles& p, const Model& model, MeshlessWork& w) const = 0;
};

// The solver's loops.
const MeshlessSteps& fast_meshless_steps();

// The speed at which the Riemann problems at the two faces of cell i, its
// left face's waves l and its right face's r, run into it, relative to its
// velocity v_i: the left face's right-going wave, the right face's
// left-going one, and either face's contact; at least the cell's own sound
// speed c_i and the approach of its two neighbours, max(0, v_{i-1} -
// v_{i+1}) (12.7). (The waves alone see a gas about to rush into a near
// vacuum, LeBlanc's tube; the approach keeps the step as short behind a
// strong shock as the cells' compression there needs.)
inline double cell_signal_speed(double v_i, double c_i, const HllcWaves& l, const HllcWaves& r, double approach) {
    const double into = std::max(l.S_R - v_i, v_i - r.S_L);
    const double contact = std::max(std::abs(l.S_star - v_i), std::abs(r.S_star - v_i));
    return std::max(c_i + approach, std::max(into, contact));
}

// The MC limiter (van Leer's monotonised central): the central slope
// (l + r)/2 unless twice either one-sided slope is gentler, 0 where they
// disagree in sign (lessons/10_godunov, sph/godunov.cpp take the same).
inline double mc_limited(double l, double r) { return minmod(minmod(2.0 * l, 2.0 * r), 0.5 * (l + r)); }

// The kernel form's limiter, per particle and quantity (Barth & Jespersen
// 1989, the one unstructured meshes use): the gradient g scaled down, if
// need be, until q_i + g (x_ij - x_i) lies between the least and the
// largest q of i and its neighbours at every face: phi = min(1, room / (|g|
// reach)), room the smaller distance from q_i to those bounds, reach half
// the farthest neighbour's distance.
inline double bj_limited(double g, double q_i, double q_min, double q_max, double half_reach) {
    const double change = std::abs(g) * half_reach;
    const double room = std::min(q_max - q_i, q_i - q_min);
    return change > room ? g * std::max(0.0, room) / change : g;
}

// Is (rho, P) a gas, both positive? (As min(rho, P) > 0, which a vector
// loop can select by; a P that is not a number passes, and the step's
// breakdown check, sph/breakdown.hpp, names it.)
inline bool is_gas(double rho, double P) { return std::min(rho, P) > 0.0; }

// Which neighbours bound particle i's reconstruction (bj_limited's least
// and largest q, and its reach): those whose kernel weight W(x_i - x_j, h_i)
// is at least this fraction of i's own, W(0, h_i). Not simply W > 0: on an
// even lattice at h = m/rho the second neighbour sits exactly at the edge of
// the support, where round-off alone would decide whether it counts.
inline constexpr double seen_weight = 1e-3;

// A face state that is not a gas (rho or P not positive, from the slopes
// or the half step far from smooth flow) is replaced by `fallback`: the
// particle's own state carried half a step, or its state.
inline Primitive physical_or(const Primitive& q, const Primitive& fallback) { return is_gas(q.rho, q.p) ? q : fallback; }

// The slopes at the ends, after steps.slopes: each ghost's from its
// source's (a mirror image's rho and P slopes change sign, its v slope does
// not, its v having changed sign too), and the fixed boundary particles',
// whose state is held uniform, zero. At a wall the two sides of the face
// are then mirror images, and v* = 0; on a ring a face at the ends is the
// same seen from either.
void slopes_at_the_ends(const Particles& p, const Model& model, CellSlopes& s);

// One step of dt (MUSCL-Hancock): slopes, half step, fluxes, update, then
// the state at the new positions (refresh_meshless). On breakdown returns
// the diagnosis, p left as it broke.
std::optional<Breakdown> meshless_step(Particles& p, const Model& model, MeshlessWork& w, double dt,
                                       const MeshlessSteps& steps = fast_meshless_steps());

// The state at the particles' current positions: h = h_over_dx m/rho of
// the real particles, the fixed boundary particles moved along by dt, the
// ghosts rebuilt, (12.8) for the kernel form with rho = m omega, then P,
// c_s, and the ghosts' state (and geometry) from their sources. start: the
// run's first (every particle's geometry found, three passes of h and
// volume for the kernel form, the fixed boundary particles' held).
void refresh_meshless(Particles& p, const Model& model, MeshlessWork& w, const MeshlessSteps& steps, double dt,
                      bool start = false);

// A whole run to each of the output times (ascending), as run_leapfrog
// (sph/leapfrog.hpp) does for SPH: the start's state (refresh_meshless),
// steps of (12.7)'s length, the last before each output shortened to land
// on it; at_output at each output, after_step after every step. On a
// breakdown the run goes back to the last good state kept (at most 32
// steps earlier) and stops, with Run::stopped saying when and why.
// Model::threads is not used: the scheme runs on one thread.
Run run_meshless(const Particles& start, const Model& model, const std::vector<double>& outputs,
                 const std::function<void(const Run&)>& at_output = {},
                 const std::function<void(const Particles&, double t)>& after_step = {},
                 const MeshlessSteps& steps = fast_meshless_steps());

}  // namespace sph
