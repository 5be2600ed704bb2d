// Lesson 07: artificial conductivity. At a contact the density jumps but the
// pressure does not. The summation smooths the density over 2h while eps is
// carried unsmoothed, so P = (gamma - 1) rho eps is wrong there: the
// pressure "blip". A little heat flow between neighbours, in the energy
// equation only, smooths eps over the same 2h and so removes it.
//
// (x_ij/|x_ij|) dW_ij is never positive, so heat flows from the hotter
// particle to the colder one, and what one loses the other gains: the
// energy is conserved pair by pair. The signal speed is Price's choice for
// gas without gravity: zero where the pressure is level, so a contact that
// has settled is left alone, and nothing flows on the plateaus.
#include "lessons/07_conductivity/conductivity.hpp"

#include <cmath>

#include "lessons/01_kernel/not_written.hpp"

namespace sph::plain {

void add_pair_conduction(Particles& p, Index i, Index j, double dW_ij, double alpha_u) {
    // BEGIN SOLUTION: add_pair_conduction, Price's conductivity
    // HINT: rho_ij = (rho_i + rho_j)/2; v_sig = sqrt(|P_i - P_j| / rho_ij); (x_ij/|x_ij|) dW_ij, the sign of x_i - x_j
    // HINT: times dW_ij (never positive); C_ij = alpha_u v_sig (eps_i - eps_j) / rho_ij (x_ij/|x_ij|) dW_ij;
    // HINT: deps_i += m_j C_ij and deps_j -= m_i C_ij (what one gains, the other loses).
    const double rho_ij = 0.5 * (p.rho[i] + p.rho[j]);
    const double v_sig = std::sqrt(std::abs(p.P[i] - p.P[j]) / rho_ij);
    const double rhat_dW = std::copysign(1.0, p.x[i] - p.x[j]) * dW_ij;   // <= 0
    const double C_ij = alpha_u * v_sig * (p.eps[i] - p.eps[j]) / rho_ij * rhat_dW;
    p.deps[i] += p.m[j] * C_ij;
    p.deps[j] -= p.m[i] * C_ij;
    // END SOLUTION
}

}  // namespace sph::plain
