// Lesson 08: the viscosity switch, the lesson's own functions
// (viscosity_switch.cpp beside this file; the solver's, src/sph/
// viscosity_switch.hpp and the divergence of src/sph/forces.cpp, are tested
// equal to them).
#pragma once

#include "sph/model.hpp"
#include "sph/particles.hpp"

namespace sph::plain {

// What the pair (i, j) adds to the velocity divergence of both,
//   div v_i = -1/(Omega_i rho_i) sum_j m_j v_ij dW_ij(h_i),
// with dW_i = dW(x_ij, h_i) and dW_j = dW(x_ij, h_j) (both at h_ij when h does
// not follow the density): p.div_v holds the sums, sum_j m_j v_ij dW_ij(h_i),
// until finish_divergence.
void add_pair_divergence(Particles& p, Index i, Index j, double v_ij, double dW_i, double dW_j);

// div v_i = -sum_i / (Omega_i rho_i) for every particle, from those sums.
void finish_divergence(Particles& p);

// Each real particle's alpha_i one step of dt on (Morris & Monaghan 1997,
// J. Comput. Phys. 136, 41; the source limited as Rosswog et al. 2000, MNRAS
// 317, 1075):
//   d alpha_i/dt = -(alpha_i - alpha_min) / tau_i + max(0, -div v_i) (alpha_max - alpha_i),
//   tau_i = h_i / (sigma c_i),
// with alpha_max = model.viscosity.alpha, and alpha_min and sigma from
// model.viscosity_switch, taken implicitly over the step (tau and div v from
// its start):
//   alpha^{n+1} = (alpha^n + dt (alpha_min / tau + max(0, -div v) alpha_max))
//                 / (1 + dt / tau + dt max(0, -div v)).
void update_viscosity_switch(Particles& p, const Model& model, double dt);

}  // namespace sph::plain
