// Lesson 04: Monaghan's artificial viscosity Pi_ij (Monaghan 1992, Annu. Rev.
// Astron. Astrophys. 30, 543, eq. 4.1), the term of eqs. (8) and (12) that
// turns the kinetic energy of colliding particles into heat at a shock:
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

namespace sph {

struct Viscosity {
    double alpha = 0.0;
    double beta = 0.0;
    double eta2_over_h2 = 0.01;
    // Lesson 08: the viscosity switch. When on, each particle carries its own
    // alpha_i between alpha_min and alpha (above), and a pair uses
    // alpha_ij = (alpha_i + alpha_j)/2 and beta alpha_ij / alpha in place of
    // alpha and beta: full strength at a shock, little elsewhere.
    bool switched = false;
    double alpha_min = 0.1;   // where nothing is compressed
    double sigma = 0.1;       // decay: alpha_i relaxes to alpha_min over h_i / (sigma c_i)
};

// Off: what lesson 03 runs with.
inline constexpr Viscosity no_viscosity{0.0, 0.0, 0.01};
// The usual choice, and the worksheet's (the source does not state one).
inline constexpr Viscosity monaghan_viscosity{1.0, 2.0, 0.01};
// Lesson 08: the same with the switch.
inline constexpr Viscosity switched_viscosity{1.0, 2.0, 0.01, true, 0.1, 0.1};

inline double Pi_ij(const Viscosity& visc, double x_ij, double v_ij, double h_ij, double c_ij, double rho_ij) {
    const double vx = v_ij * x_ij;
    // mu_ij = h_ij vx / d with d = x_ij^2 + eta^2, so
    //   Pi_ij = mu_ij (-alpha c_ij + beta mu_ij) / rho_ij
    //         = h_ij vx (-alpha c_ij d + beta h_ij vx) / (d^2 rho_ij):
    // the same number with one division instead of two (a division costs
    // several multiplications, and the pair loops are limited by them).
    const double d = x_ij * x_ij + visc.eta2_over_h2 * h_ij * h_ij;
    const double h_vx = h_ij * vx;   // mu_ij d
    const double Pi = h_vx * (-visc.alpha * c_ij * d + visc.beta * h_vx) / (d * d * rho_ij);
    return vx < 0.0 ? Pi : 0.0;   // receding (or passing at equal speed): no viscosity
}

// Lesson 08: the same with the pair's own alpha_ij, and beta scaled with it.
inline double Pi_ij(const Viscosity& visc, double alpha_ij, double x_ij, double v_ij, double h_ij, double c_ij,
                    double rho_ij) {
    Viscosity pair = visc;
    pair.alpha = alpha_ij;
    pair.beta = visc.alpha > 0.0 ? visc.beta * alpha_ij / visc.alpha : visc.beta;
    return Pi_ij(pair, x_ij, v_ij, h_ij, c_ij, rho_ij);
}

}  // namespace sph
