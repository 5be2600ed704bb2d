// A correct version of lesson 04's Pi_ij, written otherwise: mu_ij first,
// and the approach read off its sign (h_ij and x_ij^2 + eta^2 are
// positive, so mu_ij < 0 exactly when v_ij x_ij < 0). The learner's checks must pass it.
#include <cmath>

#include "lessons/04_viscosity/viscosity.hpp"

namespace sph::plain {

double Pi_ij(const Viscosity& visc, double x_ij, double v_ij, double h_ij, double c_ij, double rho_ij) {
    const double eta2 = visc.eta2_over_h2 * std::pow(h_ij, 2);
    const double mu_ij = h_ij * v_ij * x_ij / (std::pow(x_ij, 2) + eta2);
    if (!(mu_ij < 0.0)) return 0.0;
    return (visc.beta * mu_ij - visc.alpha * c_ij) * mu_ij / rho_ij;
}

}  // namespace sph::plain
