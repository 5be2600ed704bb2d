// Lesson 03: the exact solution of the shock tube, an ideal-gas Riemann
// problem, after Toro, "Riemann Solvers and Numerical Methods for Fluid
// Dynamics", chapter 4. The star pressure p* solves f_L(p) + f_R(p) + (u_R -
// u_L) = 0 (Toro's eq. 4.5), found by Newton's method; the solution at (x, t)
// depends only on the speed S = (x - x0) / t (Toro section 4.5).
#pragma once

#include "sph/shock_tube.hpp"

namespace sph {

struct Primitive {
    double rho;   // density
    double u;     // velocity
    double p;     // pressure
};

struct ExactSample {
    double rho, u, p, eps;
};

// The star region alone: p* and u*, what lesson 10's pairs need.
struct Star {
    double p;   // p*, the pressure on both sides of the contact
    double u;   // u*, the contact's velocity
};

// Newton's method to a relative change of 1e-12, from the two-rarefaction
// guess; iterations, if given, receives how many it took. ExactRiemann
// starts from it; lesson 10 calls it for every pair (sph/riemann_solvers.hpp).
Star exact_star(double gamma, const Primitive& L, const Primitive& R, int* iterations = nullptr);

class ExactRiemann {
public:
    // Throws std::invalid_argument for states that are not physical, and
    // std::domain_error when they generate vacuum (Toro's eq. 4.82: the two
    // rarefactions cannot meet).
    ExactRiemann(double gamma, Primitive left, Primitive right, double x0 = 0.0);

    double p_star() const { return p_star_; }
    double u_star() const { return u_star_; }
    double rho_star_left() const { return rho_star_L_; }
    double rho_star_right() const { return rho_star_R_; }
    double x0() const { return x0_; }   // where the two states met at t = 0
    int newton_iterations() const { return iterations_; }

    // The state at position x and time t > 0 (t = 0 gives the initial step).
    ExactSample sample(double x, double t) const;

    // Wave speeds: the rarefaction's head and tail or a shock's speed, on each side.
    struct Waves { double left_head, left_tail, contact, right_tail, right_head; };
    Waves waves() const;

private:
    ExactSample at_speed(double S) const;

    double gamma_, x0_;
    Primitive L_, R_;
    double cL_, cR_;
    double p_star_ = 0, u_star_ = 0, rho_star_L_ = 0, rho_star_R_ = 0;
    int iterations_ = 0;
};

// The exact solution of a tube's two initial states, for an ideal gas with this gamma.
inline ExactRiemann exact_solution(const ShockTube& tube, double gamma) {
    auto primitive = [&](const GasState& s) { return Primitive{s.rho, s.v, (gamma - 1.0) * s.rho * s.eps}; };
    return ExactRiemann(gamma, primitive(tube.left), primitive(tube.right), tube.x0);
}

}  // namespace sph
