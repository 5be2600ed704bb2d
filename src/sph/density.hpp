// Lesson 02: summation density,
//   rho_i = sum_j m_j W(x_i - x_j, h_i),
// the SPH interpolant of lesson 01 evaluated at the particles, including the
// particle's own mass (j = i). Boundary particles keep their density.
#pragma once

#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"

namespace sph {

// The sums over the pairs that the neighbour search found (lesson 02), in
// loops that vectorise, with the model's kernel; pairs lends its scratch
// arrays. The lesson's own sum, pair by pair
// (lessons/02_density/density.cpp), is the definition it is tested against.
// With model.pressure_energy() (lesson 11) it sums the pressure too
// (summation_pressure).
void summation_density(Particles& p, const Model& model, Pairs& pairs);

// Lesson 11: P_i = sum_j (gamma - 1) m_j eps_j W(x_i - x_j, h_i) of every
// particle at its current h (the boundary particles' is replaced by the
// equation of state's).
void summation_pressure(Particles& p, const Model& model, Pairs& pairs);

}  // namespace sph
