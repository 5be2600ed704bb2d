// Lesson 08: a viscosity switch (Morris & Monaghan 1997, J. Comput. Phys.
// 136, 41, with the source term limited as Rosswog et al. 2000, MNRAS 317,
// 1075, do). Lesson 04's alpha = 1 everywhere is needed only at the shock;
// elsewhere it smears whatever moves. Each particle carries its own alpha_i:
//
//   d alpha_i/dt = -(alpha_i - alpha_min) / tau_i + S_i,
//   tau_i = h_i / (sigma c_i),                  decay over a few h crossed by sound
//   S_i   = max(0, -div v_i) (alpha_max - alpha_i),   growth where the gas is compressed
//
// with alpha_max the viscosity's alpha (Model::viscosity.alpha) and alpha_min,
// sigma from Model::viscosity_switch. A pair uses alpha_ij = (alpha_i +
// alpha_j)/2 and beta alpha_ij / alpha_max (sph/viscosity.hpp). Each step
// takes this equation implicitly (S and tau from the step's start), which
// keeps alpha_i within [alpha_min, alpha_max] for any dt:
//
//   alpha^{n+1} = (alpha^n + dt (alpha_min / tau + max(0, -div v) alpha_max))
//                 / (1 + dt / tau + dt max(0, -div v)).
#pragma once

#include "sph/model.hpp"
#include "sph/particles.hpp"

namespace sph {

// alpha_i at the start: alpha_max everywhere (the membrane is a
// discontinuity; a switch starting low would let the first steps ring).
void start_viscosity_switch(Particles& p, const Model& model);

// One step of the equation above for the real particles, using p.div_v from
// the last force evaluation; ghosts follow their sources.
void update_viscosity_switch(Particles& p, const Model& model, double dt);

}  // namespace sph
