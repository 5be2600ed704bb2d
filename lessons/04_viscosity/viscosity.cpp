// Lesson 04: artificial viscosity. Two particles that approach each other
// faster than their pressure can push them apart stream through each other
// (lesson 03's run). Pi_ij adds to the pressure terms of the pair a
// pressure-like term that grows with how fast they approach, and only then:
// it turns the kinetic energy of the collision into heat at a shock. alpha
// gives a bulk viscosity that spreads the shock over a few h; beta,
// quadratic in mu, stops particles streaming through each other in strong
// shocks; eta^2 = 0.01 h^2 keeps mu finite when two particles nearly meet.
#include "lessons/04_viscosity/viscosity.hpp"

#include "lessons/01_kernel/not_written.hpp"

namespace sph::plain {

double Pi_ij(const Viscosity& visc, double x_ij, double v_ij, double h_ij, double c_ij, double rho_ij) {
    // BEGIN SOLUTION: Pi_ij, Monaghan's viscosity of eqs. (8) and (12)
    // HINT: zero unless v_ij x_ij < 0; mu_ij = h_ij v_ij x_ij / (x_ij^2 + eta^2) with eta^2 = visc.eta2_over_h2 h_ij^2.
    if (!(v_ij * x_ij < 0.0)) return 0.0;   // receding, or passing at equal speed: no viscosity
    const double mu_ij = h_ij * v_ij * x_ij / (x_ij * x_ij + visc.eta2_over_h2 * h_ij * h_ij);
    return (-visc.alpha * c_ij * mu_ij + visc.beta * mu_ij * mu_ij) / rho_ij;
    // END SOLUTION
}

}  // namespace sph::plain
