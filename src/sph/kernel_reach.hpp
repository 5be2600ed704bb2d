// How far the kernel reaches, apart from the kernel itself: what needs only
// the distance beyond which particles do not interact (the neighbour search,
// the ghosts, the boundary particles) includes this and not sph/kernel.hpp,
// so that a change to the kernel's values (the perturbed copies of
// tests/perturbations.cmake) does not reach, nor rebuild, what never
// evaluates it.
#pragma once

namespace sph {

// In units of h: W and dW are zero from |r| = 2h on (eq. (8)'s "nearest
// neighbours, those within a distance of 2h"). Every kernel reaches as far
// as M4 (sph/kernels.hpp holds lesson 09's to it).
constexpr double kernel_support = 2.0;

}  // namespace sph
