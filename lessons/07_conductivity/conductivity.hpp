// Lesson 07: Price's artificial conductivity, the lesson's own function
// (conductivity.cpp beside this file; the solver's pair loops, src/sph/
// forces.cpp with src/sph/conductivity.hpp, are tested equal to it).
#pragma once

#include "sph/particles.hpp"

namespace sph::plain {

// What the pair (i, j) adds to the d eps/dt of both by conduction (Price
// 2008, J. Comput. Phys. 227, 10040, eq. 28 in one dimension):
//   C_ij   = alpha_u v_sig,ij (eps_i - eps_j) / rho_ij (x_ij/|x_ij|) dW_ij,
//   v_sig,ij = sqrt(|P_i - P_j| / rho_ij),   rho_ij = (rho_i + rho_j)/2,
//   deps_i += m_j C_ij,   deps_j -= m_i C_ij,
// with dW_ij the pair's kernel gradient (the mean of the two sides').
void add_pair_conduction(Particles& p, Index i, Index j, double dW_ij, double alpha_u);

}  // namespace sph::plain
