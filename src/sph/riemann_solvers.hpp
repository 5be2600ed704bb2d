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

#include <algorithm>
#include <cmath>

#include "sph/model.hpp"
#include "sph/riemann.hpp"

namespace sph {

// exact_star, lesson 03's (sph/riemann.hpp), and two cheaper ones.
//
// HLLC is one fixed sequence of operations, written here with selections
// where it has a choice, so that a loop over pairs can solve a vector of
// them at a time (sph/godunov.cpp): each choice is computed both ways and
// the one that applies kept. hllc_waves gives its wave speeds too, which
// lesson 12's time step and the finite-volume reference's fluxes take
// (sph/meshless.hpp, sph/finite_volume.hpp); hllc_star is its star state.
struct HllcWaves {
    double S_L, S_star, S_R;   // the left wave's speed, the contact's, the right wave's
    double p_star;             // the pressure between them (0 where vacuum opens)
    bool vacuum;               // 2 (c_L + c_R) / (gamma - 1) <= u_R - u_L
};
inline HllcWaves hllc_waves(double gamma, const Primitive& L, const Primitive& R) {
    const double c_L = std::sqrt(gamma * L.p / L.rho), c_R = std::sqrt(gamma * R.p / R.rho);
    const bool vacuum = 2.0 / (gamma - 1.0) * (c_L + c_R) <= R.u - L.u;
    // A first p*, the linearised one (Toro 10.67 with mean rho and c), tells
    // each wave whether it is a shock, and so how fast it runs (Toro 10.59-10.61).
    const double p_guess =
        std::max(0.0, 0.5 * (L.p + R.p) - 0.125 * (R.u - L.u) * (L.rho + R.rho) * (c_L + c_R));
    const double shock = 0.5 * (gamma + 1.0) / gamma;
    const double q_L = p_guess <= L.p || !(L.p > 0.0) ? 1.0 : std::sqrt(1.0 + shock * (p_guess / L.p - 1.0));
    const double q_R = p_guess <= R.p || !(R.p > 0.0) ? 1.0 : std::sqrt(1.0 + shock * (p_guess / R.p - 1.0));
    const double S_L = L.u - c_L * q_L, S_R = R.u + c_R * q_R;
    const double mL = L.rho * (S_L - L.u), mR = R.rho * (S_R - R.u);       // the mass fluxes through each wave
    const double S_star = (R.p - L.p + mL * L.u - mR * R.u) / (mL - mR);   // Toro 10.37
    const double p_star = std::max(0.0, L.p + mL * (S_star - L.u));        // Toro 10.36
    return {S_L, vacuum ? 0.5 * (L.u + R.u) : S_star, S_R, vacuum ? 0.0 : p_star, vacuum};   // vacuum: p* = 0
}
inline Star hllc_star(double gamma, const Primitive& L, const Primitive& R) {
    const HllcWaves w = hllc_waves(gamma, L, R);
    return {w.p_star, w.S_star};
}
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
