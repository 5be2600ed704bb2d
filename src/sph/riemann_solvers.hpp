// Lesson 10: the Riemann problem between two particles. Godunov SPH needs,
// for every pair and every step, the pressure p* and velocity u* between the
// two states (the star region: Toro, "Riemann Solvers and Numerical Methods
// for Fluid Dynamics", chapter 4), not the whole solution lesson 03 draws.
// Three ways to get them, from exact to cheap (Puri & Ramachandran 2014,
// J. Comput. Phys. 270, 432, compare these and others inside Godunov SPH):
//
//   exact:           Newton's method on f_L(p) + f_R(p) + u_R - u_L = 0 (Toro 4.5),
//                    lesson 03's solver;
//   hllc:            one formula: the wave speeds S_L, S_R from a first pressure
//                    estimate (Toro 10.59-10.61), then the contact's speed
//                    S* and p* = p_L + rho_L (S_L - u_L)(S* - u_L) (Toro 10.37, 10.36);
//   two_rarefaction: the p* two rarefactions would give (Toro 4.46) and its u* (Toro 9.35):
//                    exact when neither wave is a shock.
//
// Where the two states fly apart so fast that vacuum opens between them
// (2(c_L + c_R)/(gamma - 1) <= u_R - u_L), every solver gives p* = 0.
#pragma once

#include "sph/model.hpp"
#include "sph/riemann.hpp"

namespace sph {

// exact_star, lesson 03's (sph/riemann.hpp), and two cheaper ones.
Star hllc_star(double gamma, const Primitive& L, const Primitive& R);
Star two_rarefaction_star(double gamma, const Primitive& L, const Primitive& R);

// The model's choice.
inline Star star_state(RiemannSolver solver, double gamma, const Primitive& L, const Primitive& R) {
    switch (solver) {
        case RiemannSolver::hllc: return hllc_star(gamma, L, R);
        case RiemannSolver::two_rarefaction: return two_rarefaction_star(gamma, L, R);
        case RiemannSolver::exact: break;
    }
    return exact_star(gamma, L, R);
}

}  // namespace sph
