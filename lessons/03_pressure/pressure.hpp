// Lesson 03: the equation of state, the pressure force and the energy
// equation pair by pair, and the first integrator: the lesson's own
// functions (pressure.cpp beside this file; the solver's fast loops, src/sph/
// eos.hpp, src/sph/forces.hpp and src/sph/steps.cpp, are tested equal to them).
#pragma once

#include "lessons/01_kernel/kernel.hpp"
#include "sph/particles.hpp"
#include "sph/steps.hpp"

namespace sph::plain {

// P = (gamma - 1) rho eps, eq. (6).
double pressure(double gamma, double rho, double eps);

// c_s from eq. (5): c_s^2 = dP/drho + P/rho^2 dP/deps = gamma P / rho.
double sound_speed(double gamma, double rho, double P);

// P and c_s of every particle from its rho and eps, with the two above.
void equation_of_state(Particles& p, double gamma);

// What the pair (i, j) adds to the accelerations of both, eq. (8), and to
// their d eps/dt, eq. (12), in the worksheet's form:
//   F_ij    = (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) dW(x_i - x_j, h_ij),   h_ij = (h_i + h_j)/2,
//   a_i    -= m_j F_ij,                a_j    += m_i F_ij,
//   deps_i += m_j F_ij v_ij / 2,       deps_j += m_i F_ij v_ij / 2,       v_ij = v_i - v_j,
// with the velocities v_n. Pi_ij is lesson 04's viscosity (0 in this lesson);
// dW is lesson 01's derivative unless the caller passes another (lesson 09).
void add_pair_forces(Particles& p, const Array& v_n, Index i, Index j, double Pi_ij, KernelFunction dW = plain::dW);

// One step of symplectic Euler of length dt: the forces at the current
// positions with the current velocities (sums.forces(p, p.v)), then for
// each real particle
//   v^{n+1} = v^n + dt a^n,   x^{n+1} = x^n + dt v^{n+1},   eps^{n+1} = eps^n + dt deps^n   (11),
// then the density at the new positions (sums.density(p)).
void symplectic_euler(Particles& p, double dt, const Sums& sums);

}  // namespace sph::plain
