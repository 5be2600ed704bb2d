// Lesson 02: summation density,
//   rho_i = sum_j m_j W(x_i - x_j, h_i),
// the SPH interpolant of lesson 01 evaluated at the particles, including the
// particle's own mass (j = i). Boundary particles keep their density.
#pragma once

#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"

namespace sph {

// The sum as written: every particle j for every particle i. The kernel
// (model.kernel) is zero beyond 2h, so the far pairs add nothing; O(N^2),
// and the definition that the fast sum below is tested against.
void summation_density_reference(Particles& p, const Model& model);

// The same sums over the pairs that the neighbour search found (lesson 02),
// in loops that vectorise; pairs lends its scratch arrays.
void summation_density(Particles& p, const Model& model, Pairs& pairs);

}  // namespace sph
