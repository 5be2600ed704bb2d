// Lesson 04: Monaghan's artificial viscosity Pi_ij (Monaghan 1992, Annu. Rev.
// Astron. Astrophys. 30, 543, eq. 4.1), as the solver's pair loops take it:
// the term of eqs. (8) and (12) that turns the kinetic energy of colliding
// particles into heat at a shock:
//
//   mu_ij = h_ij v_ij x_ij / (x_ij^2 + eta^2)
//   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij   when v_ij x_ij < 0,
//   Pi_ij = 0                                             when they recede,
//
// with x_ij = x_i - x_j, v_ij = v_i - v_j, and bars (means of i and j) on h,
// c and rho. alpha gives a bulk viscosity that spreads the shock over a few h;
// beta, quadratic in mu, stops particles streaming through each other in
// strong shocks; eta^2 = 0.01 h^2 keeps mu finite when particles nearly meet.
#pragma once

#include "sph/model.hpp"

namespace sph {

// Pi_ij as written above is lesson 04's own function
// (lessons/04_viscosity/viscosity.cpp), what the lessons run. The pair loops
// of the solver take the same number with one division instead of two (a
// division costs several multiplications, and those loops are limited by
// them); lesson 04's tests hold the two equal. With d = x_ij^2 + eta^2,
// mu_ij = h_ij vx / d (vx = v_ij x_ij), so
//   Pi_ij = mu_ij (-alpha c_ij + beta mu_ij) / rho_ij
//         = h_ij vx (-alpha c_ij d + beta h_ij vx) / (d^2 rho_ij).
// Branch-free, so that the loops vectorise.
inline double Pi_ij_one_division(const Viscosity& visc, double x_ij, double v_ij, double h_ij, double c_ij,
                                 double rho_ij) {
    const double vx = v_ij * x_ij;
    const double d = x_ij * x_ij + visc.eta2_over_h2 * h_ij * h_ij;
    const double h_vx = h_ij * vx;   // mu_ij d
    const double Pi = h_vx * (-visc.alpha * c_ij * d + visc.beta * h_vx) / (d * d * rho_ij);
    return vx < 0.0 ? Pi : 0.0;
}

// Lesson 08: the viscosity of a pair with its own alpha_ij (the viscosity
// switch): alpha_ij in place of alpha, and beta scaled with it, beta
// alpha_ij / alpha.
inline Viscosity switched_pair(const Viscosity& visc, double alpha_ij) {
    Viscosity pair = visc;
    pair.alpha = alpha_ij;
    pair.beta = visc.alpha > 0.0 ? visc.beta * alpha_ij / visc.alpha : visc.beta;
    return pair;
}

}  // namespace sph
