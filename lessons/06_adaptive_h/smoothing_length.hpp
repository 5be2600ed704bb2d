// Lesson 06: a smoothing length that follows the density, and the forces
// that go with it: the lesson's own functions (smoothing_length.cpp beside
// this file; the solver's fast solve, src/sph/smoothing_length.hpp, and its
// pair loops, src/sph/forces.cpp, are tested equal to them).
#pragma once

#include <stdexcept>

#include "lessons/01_kernel/kernel.hpp"
#include "sph/model.hpp"
#include "sph/particles.hpp"
#include "sph/smoothing_length.hpp"

namespace sph::plain {

// The density sum at particle i with smoothing length h, over every
// particle within 2h of it, and its derivative with respect to h:
//   rho = sum_j m_j W(x_i - x_j, h),   drho_dh = sum_j m_j dW/dh(x_i - x_j, h),
// with dW/dh = -(W + r dW/dr) / h in one dimension.
struct DensityAt {
    double rho = 0.0;
    double drho_dh = 0.0;
};
DensityAt density_at(const Particles& p, Index i, double h, KernelFunction W, KernelFunction dW);

// h_i, rho_i and Omega_i of every real particle solved together:
//   h_i = eta m_i / rho_i   and   rho_i = sum_j m_j W(x_i - x_j, h_i),
// a root of f(h) = eta m_i / h - rho(h), by Newton-Raphson from the
// particle's current h until |f| < h_tolerance eta m_i / h, and
//   Omega_i = 1 + (h_i / rho_i) drho/dh.
// Returns the work done; throws std::runtime_error naming the particle if
// no root is found.
SmoothingStats solve_smoothing_lengths(Particles& p, double eta, KernelFunction W, KernelFunction dW);

// What the pair (i, j) adds to a, eq. (8), and deps, eq. (12), of both in the
// grad-h form: each side with its own kernel gradient (dW_i = dW(x_ij, h_i),
// dW_j = dW(x_ij, h_j)) and its own factor Omega,
//   F_ij = P_i/(Omega_i rho_i^2) dW_i + P_j/(Omega_j rho_j^2) dW_j + Pi_ij dW_ij,
//   dW_ij = (dW_i + dW_j)/2,   a_i -= m_j F_ij,   a_j += m_i F_ij,
// and the heat by the model's energy equation: with `pdv` each particle its
// own P dV work and half of the viscous heating,
//   deps_i += m_j (P_i/(Omega_i rho_i^2) dW_i + Pi_ij dW_ij / 2) v_ij   (and j's mirror),
// with `symmetric` half of the pair's work each, m_j F_ij v_ij / 2, as eq. (12).
void add_grad_h_pair_forces(Particles& p, Index i, Index j, double v_ij, double dW_i, double dW_j, double Pi_ij,
                            EnergyEquation energy);

}  // namespace sph::plain
