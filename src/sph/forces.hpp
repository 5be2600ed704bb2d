// Lesson 03: the pressure force and the energy equation, summed over pairs.
//
//   a_i      = -    sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) dW_ij          (8)
//   deps_i   =  1/2 sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) v_ij dW_ij     (12)
//
// with dW_ij = dW(x_i - x_j, h_ij) the gradient with respect to x_i. Each pair
// is visited once: the bracket is symmetric in i and j and dW_ij is odd, so
// what j pushes on i, i pushes back on j (times m_i / m_j), and momentum is
// conserved to round-off. Lesson 04 adds the viscosity Pi_ij (default off).
// The pairs come offset by offset (lesson 02): each pair's terms are worked
// out once, then added to i and to j in two loops that vectorise.
#pragma once

#include "sph/conductivity.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"
#include "sph/viscosity.hpp"

namespace sph {

// How the work of the pair forces is shared out in the energy equation.
//   symmetric: eq. (12), each particle gets half of (P_i/rho_i^2 + P_j/rho_j^2) v_ij dW_ij.
//   pdv:       each its own P dV work, P_i/rho_i^2 sum_j m_j v_ij dW_ij (plus half of
//              Pi_ij's heating): the first law for summation density. Same total
//              energy as (12), but a particle next to much higher pressure
//              cannot be cooled below zero by its neighbour's share (scenes'
//              strong shocks need this).
enum class EnergyEquation { symmetric, pdv };

// Fills p.a and p.deps for every particle; zero for the boundary particles,
// which are held fixed. v_n is the velocity at the time of the force: p.v for lesson
// 03's integrator, the estimate of eq. (9) for lesson 05's leap-frog.
// pairs lends its work arrays to the loops.
//
// Lessons 06-09 add, each when switched on: the grad-h form (p.grad_h), in
// which each particle's side of a pair uses its own h and Omega,
//   a_i    = - sum_j m_j [P_i/(Omega_i rho_i^2) dW_ij(h_i) + P_j/(Omega_j rho_j^2) dW_ij(h_j) + Pi_ij dW_ij]
//   deps_i =   sum_j m_j [P_i/(Omega_i rho_i^2) dW_ij(h_i) + Pi_ij dW_ij / 2] v_ij        (pdv form)
// (dW_ij without an h: the mean of the two); the conductivity cond (lesson
// 07); each particle's alpha_i and the divergence p.div_v that drives it
// (lesson 08); the kernel p.kernel (lesson 09).
void compute_forces(Particles& p, Pairs& pairs, const Array& v_n, const Viscosity& visc = no_viscosity,
                    EnergyEquation energy = EnergyEquation::symmetric, const Conductivity& cond = no_conductivity);

}  // namespace sph
