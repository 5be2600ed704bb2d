#include "sph/riemann_solvers.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

Star two_rarefaction_star(double gamma, const Primitive& L, const Primitive& R) {
    const double c_L = std::sqrt(gamma * L.p / L.rho), c_R = std::sqrt(gamma * R.p / R.rho);
    const double z = 0.5 * (gamma - 1.0) / gamma;
    const double top = c_L + c_R - 0.5 * (gamma - 1.0) * (R.u - L.u);
    if (!(top > 0.0)) return {0.0, 0.5 * (L.u + R.u)};   // vacuum
    const double pL_z = std::pow(std::max(L.p, 1e-300), z), pR_z = std::pow(std::max(R.p, 1e-300), z);
    const double p_star = std::pow(top / (c_L / pL_z + c_R / pR_z), 1.0 / z);   // Toro 4.46
    // u* from either side's rarefaction, f_K(p*) = 2 c_K/(gamma - 1) ((p*/p_K)^z - 1) (Toro 4.7):
    // u* = u_L - f_L(p*) = u_R + f_R(p*); the mean of the two is Toro's 9.35 when both hold.
    const double pstar_z = std::pow(p_star, z);
    const double f_L = 2.0 * c_L / (gamma - 1.0) * (pstar_z / pL_z - 1.0);
    const double f_R = 2.0 * c_R / (gamma - 1.0) * (pstar_z / pR_z - 1.0);
    return {p_star, 0.5 * (L.u + R.u) + 0.5 * (f_R - f_L)};
}

}  // namespace sph
