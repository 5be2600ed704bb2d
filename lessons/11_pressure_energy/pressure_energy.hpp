// Lesson 11: pressure-energy SPH, the lesson's own functions
// (pressure_energy.cpp beside this file; the solver's, src/sph/
// smoothing_length.cpp, src/sph/density.cpp and src/sph/forces.cpp, are
// tested equal to them).
//
// The pressure is summed over the neighbours like the density,
//   P_i = sum_j x_j W(x_i - x_j, h_i),   x_j = (gamma - 1) m_j eps_j,
// in place of (gamma - 1) rho_i eps_i (Saitoh & Makino 2013, ApJ 768, 44;
// Hopkins 2013, MNRAS 428, 2840, section 2.2.2). A particle's x_j is its
// share of the pressure, its "internal energy times (gamma - 1)": across a
// contact in pressure balance the sum stays level whatever the masses do.
#pragma once

#include <vector>

#include "lessons/01_kernel/kernel.hpp"
#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"
#include "sph/smoothing_length.hpp"

namespace sph::plain {

// The sums at particle i with smoothing length h, over every particle
// within 2h of it: the summed pressure, its derivative with respect to h
// (dW/dh = -(W + r dW/dr) / h in one dimension), and the density.
struct PressureAt {
    double P = 0.0;
    double dP_dh = 0.0;
    double rho = 0.0;
};
PressureAt pressure_at(const Particles& p, Index i, double h, double gamma, KernelFunction W, KernelFunction dW);

// P_i of every particle at its current h, over the pairs (for the
// smoothings whose h is not the pressure's; boundary particles' P is then
// the equation of state's).
void summation_pressure(Particles& p, const std::vector<Pair>& pairs, double gamma, KernelFunction W);

// h_i, P_i, rho_i and Omega_i of every real particle solved together, h from
// the summed pressure:
//   h_i P_i = eta x_i   and   P_i = sum_j x_j W(x_i - x_j, h_i),
// a root of f(h) = eta x_i / h - P(h) by Newton-Raphson from the particle's
// current h until |f| < pressure_h_tolerance eta x_i / h (lesson 06's iteration with
// P for rho and x_i for m_i), and the grad-h factor
//   Omega_i = 1 + (h_i / P_i) dP_i/dh_i   (Hopkins's f_ij = 1 / Omega_i).
// Throws std::runtime_error naming the particle if no root is found.
SmoothingStats solve_pressure_smoothing_lengths(Particles& p, double eta, double gamma, KernelFunction W,
                                                KernelFunction dW);

// c_s of every particle from its P; the boundary particles' and ghosts' P
// is (gamma - 1) rho eps (no sum reaches them).
void pressure_energy_state(Particles& p, double gamma);

// What the pair (i, j) adds to a and deps of both in the pressure-energy
// form (Hopkins 2013, section 2.2.2, with his grad-h terms), with
// q_i = (gamma - 1) eps_i and each side's own kernel gradient dW_i, dW_j:
//   F_ij = q_i q_j [dW_i / (Omega_i P_i) + dW_j / (Omega_j P_j)] + Pi_ij dW_ij,
//   a_i -= m_j F_ij,   a_j += m_i F_ij,
//   deps_i += m_j (q_i q_j dW_i / (Omega_i P_i) + Pi_ij dW_ij / 2) v_ij   (and j's mirror),
// dW_ij = (dW_i + dW_j) / 2: with `pdv` (the formulation's own energy
// equation) each particle its own P dV work and half of the viscous heating;
// with `symmetric` half of the pair's work each, m_j F_ij v_ij / 2, as eq. (12).
void add_pressure_energy_pair_forces(Particles& p, Index i, Index j, double v_ij, double dW_i, double dW_j,
                                     double Pi_ij, double gamma, EnergyEquation energy);

// The pressure-levelling conductivity of the pair (i, j): lesson 07's heat
// flow, but on
//   du_ij = (P_i - P_j) / ((gamma - 1) rho_ij) + [eps_i - eps_j where it has the sign of P_i - P_j, else 0]
// in place of eps_i - eps_j, and none between approaching particles
// (v_ij x_ij < 0):
//   C_ij = alpha_u v_sig,ij du_ij / rho_ij (x_ij/|x_ij|) dW_ij,   v_sig,ij = sqrt(|P_i - P_j| / rho_ij),
//   deps_i += m_j C_ij,   deps_j -= m_i C_ij.
void add_pair_levelling_conduction(Particles& p, Index i, Index j, double v_ij, double dW_ij, double alpha_u,
                                   double gamma);

}  // namespace sph::plain
