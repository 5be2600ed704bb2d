// Lesson 07: artificial conductivity (Price 2008, J. Comput. Phys. 227,
// 10040). At a contact the density jumps but the pressure does not. SPH's
// summation smooths the density over 2h while eps is carried unsmoothed, so
// P = (gamma - 1) rho eps is wrong there: the pressure "blip". Pressure
// forces then push the particles apart and leave a dent in the density.
// A little heat flow between neighbours, in the energy equation only,
//
//   deps_i += sum_j m_j alpha_u v_sig,ij (eps_i - eps_j) / rho_ij  (x_ij/|x_ij|) dW_ij
//
// smooths eps over the same 2h as rho and so removes the blip. It conserves
// energy pair by pair (what i loses, j gains). The signal speed
//
//   v_sig,ij = sqrt(|P_i - P_j| / rho_ij)
//
// is Price's choice for gas without gravity: it is zero where the pressure is
// already level, so a contact that has settled is left alone, and it never
// acts on the plateaus of the shock tube.
#pragma once

#include <cmath>

#include "sph/model.hpp"

namespace sph {

// Model::conductivity: alpha_u = 0 is none (the worksheet's), 1 Price's value.
inline constexpr Conductivity price_conductivity{.alpha_u = 1.0};

inline double conductivity_signal_speed(double P_i, double P_j, double rho_ij) {
    return std::sqrt(std::abs(P_i - P_j) / rho_ij);
}

// Lesson 11: what the pressure-levelling form conducts in place of
// eps_i - eps_j: the pressure difference as an energy difference,
// (P_i - P_j) / ((gamma - 1) rho_ij), which is zero where P is level
// whatever eps does, plus eps_i - eps_j where that heat flow levels the
// pressure too (eps and P differ in the same direction). The form conducts
// nothing between approaching particles (the caller's v_ij x_ij < 0), so
// that a shock is left to the viscosity.
inline double levelling_energy_difference(double eps_ij, double P_ij, double gamma, double rho_ij) {
    const double dP = P_ij / ((gamma - 1.0) * rho_ij);
    return (eps_ij * dP > 0.0 ? eps_ij : 0.0) + dP;
}

}  // namespace sph
