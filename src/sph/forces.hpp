// Lesson 03: the pressure force and the energy equation, summed over pairs.
//
//   a_i      = -    sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) dW_ij          (8)
//   deps_i   =  1/2 sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) v_ij dW_ij     (12)
//
// with dW_ij = dW(x_i - x_j, h_ij) the gradient with respect to x_i. Each pair
// is visited once: the bracket is symmetric in i and j and dW_ij is odd, so
// what j pushes on i, i pushes back on j (times m_i / m_j), and momentum is
// conserved to round-off. Lesson 04 adds the viscosity Pi_ij.
//
// Later lessons add, each when the model switches it on:
//   the P dV energy (Model::energy, the hard cases): each particle of a pair
//     gets its own P dV work, P_i/rho_i^2 m_j v_ij dW_ij, and half of Pi_ij's
//     heating, instead of half of the whole bracket. The total is the same as
//     (12)'s, but a cold particle next to a hot one cannot be handed more of
//     its neighbour's cooling than it has;
//   the grad-h form (lesson 06): each side of a pair uses its own h and the
//     factor Omega (sph/smoothing_length.hpp),
//       a_i    = - sum_j m_j [P_i/(Omega_i rho_i^2) dW_ij(h_i) + P_j/(Omega_j rho_j^2) dW_ij(h_j) + Pi_ij dW_ij]
//       deps_i =   sum_j m_j [P_i/(Omega_i rho_i^2) dW_ij(h_i) + Pi_ij dW_ij / 2] v_ij        (P dV form)
//     (dW_ij without an h: the mean of the two);
//   the conductivity (lesson 07), each particle's alpha_i and the divergence
//   p.div_v that drives it (lesson 08), the kernel (lesson 09);
//   the pressure-energy form (lesson 11, Model::formulation): P_i summed, and
//   with q_i = (gamma - 1) eps_i each side's factor q_i q_j / (Omega_i P_i) in
//   place of P_i / (Omega_i rho_i^2), and the pressure-levelling conductivity.
#pragma once

#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"

namespace sph {

// The sums over the pairs the neighbour search found, in loops that
// vectorise (src/sph/forces.cpp says how): fills p.a, p.deps (and p.div_v
// where the viscosity switch is on, which needs it, and in Godunov SPH); zero a and deps
// for the boundary particles, which are held fixed. v_n is the velocity at
// the time of the force: p.v for lesson 03's integrator, the estimate of eq.
// (9) for lesson 05's leap-frog. pairs lends its scratch arrays. The plain
// sums the lessons run, pair by pair (src/course/plain_steps.hpp), are the
// definition these loops are tested against.
void compute_forces(Particles& p, const Model& model, Pairs& pairs, const Array& v_n);

// Boundary particles are held fixed: they push, but nothing moves or heats
// them (a = deps = 0). Ghosts (reflecting and periodic ends) follow their
// sources. What every force sum does last.
void hold_boundary_particles(Particles& p, const Model& model);

}  // namespace sph
