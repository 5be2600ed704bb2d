// Lesson 02: summation density, the lesson's own function (density.cpp
// beside this file; the solver's vectorised sum, src/sph/density.hpp, is
// tested equal to it).
#pragma once

#include <vector>

#include "lessons/01_kernel/kernel.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"

namespace sph::plain {

// rho_i = sum_j m_j W(x_i - x_j, h_i) for every real particle i, with the
// particle's own mass (j = i) and, from the neighbour list, every particle
// within reach: each pair (i, j) of `pairs` once, i < j, adding to both.
// Boundary particles keep their density. W is lesson 01's kernel unless the
// caller passes another (lesson 09).
void summation_density(Particles& p, const std::vector<Pair>& pairs, KernelFunction W = plain::W);

}  // namespace sph::plain
