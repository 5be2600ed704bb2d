#include "sph/forces.hpp"

#include "sph/ghosts.hpp"
#include "sph/kernel.hpp"

namespace sph {

void compute_forces(Particles& p, const Pairs& pairs, const Array& v_n, const Viscosity& visc,
                    EnergyEquation energy) {
    const bool pdv = energy == EnergyEquation::pdv;
    const bool viscous = visc.alpha > 0.0 || visc.beta > 0.0;   // only the physics that is switched on
    p.a.setZero();
    p.deps.setZero();
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const Index i = pairs.i[k], j = pairs.j[k];
        const double x_ij = p.x[i] - p.x[j];
        const double v_ij = v_n[i] - v_n[j];
        const double h_ij = 0.5 * (p.h[i] + p.h[j]);
        const double dW_ij = dW(x_ij, h_ij);
        const double c_ij = 0.5 * (p.c_s[i] + p.c_s[j]);
        const double rho_ij = 0.5 * (p.rho[i] + p.rho[j]);
        const double Pi = viscous ? Pi_ij(visc, x_ij, v_ij, h_ij, c_ij, rho_ij) : 0.0;
        const double Pi_over_rho2 = p.P[i] / (p.rho[i] * p.rho[i]), Pj_over_rho2 = p.P[j] / (p.rho[j] * p.rho[j]);
        const double bracket = Pi_over_rho2 + Pj_over_rho2 + Pi;
        p.a[i] -= p.m[j] * bracket * dW_ij;                 // (8)
        p.a[j] += p.m[i] * bracket * dW_ij;                 // (8), dW_ji = -dW_ij
        if (!pdv) {
            p.deps[i] += 0.5 * p.m[j] * bracket * v_ij * dW_ij; // (12)
            p.deps[j] += 0.5 * p.m[i] * bracket * v_ij * dW_ij; // (12), v_ji dW_ji = v_ij dW_ij
        } else {
            p.deps[i] += p.m[j] * (Pi_over_rho2 + 0.5 * Pi) * v_ij * dW_ij;
            p.deps[j] += p.m[i] * (Pj_over_rho2 + 0.5 * Pi) * v_ij * dW_ij;
        }
    }
    // Boundary particles are held fixed: they push, but nothing moves or heats them.
    p.a.head(p.first).setZero();
    p.deps.head(p.first).setZero();
    p.a.tail(p.size() - p.last).setZero();
    p.deps.tail(p.size() - p.last).setZero();
    copy_acceleration_to_ghosts(p);   // scenes' mirror and periodic ghosts follow their sources
}

}  // namespace sph
