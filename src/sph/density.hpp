// Lesson 02: summation density,
//   rho_i = sum_j m_j W(x_i - x_j, h_i),
// the SPH interpolant of lesson 01 evaluated at the particles, including the
// particle's own mass (j = i). Boundary particles keep their density.
#pragma once

#include "sph/neighbours.hpp"
#include "sph/particles.hpp"

namespace sph {

// pairs lends its work arrays to the loops.
void summation_density(Particles& p, Pairs& pairs);

}  // namespace sph
