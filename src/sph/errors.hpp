// Lesson 03: how far the particles are from the exact solution.
#pragma once

#include <algorithm>
#include <cmath>

#include "sph/particles.hpp"
#include "sph/riemann.hpp"

namespace sph {

// The L1 density error: the mean of |rho_i - rho_exact(x_i, t)| over the real
// particles with x_lo <= x_i <= x_hi.
inline double l1_density_error(const Particles& p, const ExactRiemann& exact, double t, double x_lo, double x_hi) {
    double sum = 0.0;
    long n = 0;
    for (Index i = p.first; i < p.last; ++i) {
        if (p.x[i] < x_lo || p.x[i] > x_hi) continue;
        sum += std::abs(p.rho[i] - exact.sample(p.x[i], t).rho);
        ++n;
    }
    return n ? sum / n : 0.0;
}

// Lesson 07: the pressure "blip" at the contact, the largest |P_i / p* - 1|
// over the real particles within half_width of the contact at time t.
inline double contact_pressure_blip(const Particles& p, const ExactRiemann& exact, double t, double half_width = 0.03) {
    const double contact = exact.x0() + exact.waves().contact * t;
    double worst = 0.0;
    for (Index i = p.first; i < p.last; ++i)
        if (std::abs(p.x[i] - contact) < half_width) worst = std::max(worst, std::abs(p.P[i] / exact.p_star() - 1.0));
    return worst;
}

}  // namespace sph
