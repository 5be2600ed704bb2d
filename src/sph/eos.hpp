// Lesson 03: the ideal-gas equation of state.
#pragma once

#include <cmath>

#include "sph/particles.hpp"

namespace sph {

inline double pressure_from_density_energy(double gamma, double rho, double eps) {
    return (gamma - 1.0) * rho * eps;   // (6)
}

// c_s^2 = dP/drho at constant eps + P/rho^2 dP/deps at constant rho
//       = (gamma - 1) eps + P/rho^2 (gamma - 1) rho = gamma P / rho.      (5)
// The source prints the first term as (gamma - 1) rho eps, which is a
// pressure, not a squared speed: a typo, since dP/drho = (gamma - 1) eps.
inline double sound_speed(double gamma, double rho, double P) {
    return std::sqrt(gamma * P / rho);   // (5)
}

// P and c_s of particles begin ... end - 1 from their rho and eps: the two
// functions above, particle by particle. The compiler vectorises the loop,
// with the exact square root. (Not Eigen's .sqrt(): for AVX-512 its default
// "fast math" takes an estimate and two Newton steps, not correctly rounded.)
inline void apply_equation_of_state(Particles& p, double gamma, Index begin, Index end) {
    const double* __restrict rho = p.rho.data();
    const double* __restrict eps = p.eps.data();
    double* __restrict P = p.P.data();
    double* __restrict c_s = p.c_s.data();
    for (Index i = begin; i < end; ++i) {
        P[i] = pressure_from_density_energy(gamma, rho[i], eps[i]);   // (6)
        c_s[i] = sound_speed(gamma, rho[i], P[i]);                      // (5)
    }
}

// Lesson 11, the pressure-energy formulation: the real particles' P is the
// summed one (sph/smoothing_length.hpp, sph/density.hpp), and only c_s comes
// from it; the boundary particles and ghosts, which no sum reaches, keep
// P = (gamma - 1) rho eps (ghosts then take their sources').
inline void apply_pressure_energy_state(Particles& p, double gamma, Index begin, Index end) {
    const double* __restrict rho = p.rho.data();
    const double* __restrict eps = p.eps.data();
    double* __restrict P = p.P.data();
    double* __restrict c_s = p.c_s.data();
    for (Index i = begin; i < end; ++i) {
        if (!p.is_real(i)) P[i] = pressure_from_density_energy(gamma, rho[i], eps[i]);   // (6)
        c_s[i] = sound_speed(gamma, rho[i], P[i]);                                         // (5)
    }
}

// The same for every particle.
inline void apply_equation_of_state(Particles& p, double gamma) {
    p.P.resize(p.size());
    p.c_s.resize(p.size());
    apply_equation_of_state(p, gamma, 0, p.size());
}

}  // namespace sph
