// Lesson 04: Monaghan's artificial viscosity Pi_ij, the lesson's own function
// (viscosity.cpp beside this file; the solver's pair loops have their own,
// src/sph/viscosity.hpp, tested equal to it).
#pragma once

#include "sph/model.hpp"

namespace sph::plain {

// Pi_ij of eqs. (8) and (12) (Monaghan 1992, Annu. Rev. Astron. Astrophys.
// 30, 543, eq. 4.1), for x_ij = x_i - x_j, v_ij = v_i - v_j and the means of
// i and j of h, c_s and rho:
//   mu_ij = h_ij v_ij x_ij / (x_ij^2 + eta^2),   eta^2 = visc.eta2_over_h2 h_ij^2,
//   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij   when the pair approaches (v_ij x_ij < 0),
//   Pi_ij = 0                                             when it recedes.
double Pi_ij(const Viscosity& visc, double x_ij, double v_ij, double h_ij, double c_ij, double rho_ij);

}  // namespace sph::plain
