// A correct version of lesson 04's Pi_ij, written otherwise: with one
// division, as the solver's fast loops take it. The learner's checks must pass it.
#include "lessons/04_viscosity/viscosity.hpp"

namespace sph::plain {

double Pi_ij(const Viscosity& visc, double x_ij, double v_ij, double h_ij, double c_ij, double rho_ij) {
    const double vx = v_ij * x_ij;
    if (vx >= 0.0) return 0.0;
    const double d = x_ij * x_ij + visc.eta2_over_h2 * h_ij * h_ij;
    return h_ij * vx * (-visc.alpha * c_ij * d + visc.beta * h_ij * vx) / (d * d * rho_ij);
}

}  // namespace sph::plain
