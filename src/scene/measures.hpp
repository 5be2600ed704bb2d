// Hard cases: what the hard-case report and the scenes' tests measure of a
// run against its exact solution. Spacing is each particle's own, m/rho.
#pragma once

#include <optional>

#include "scene/scene.hpp"
#include "sph/integrate.hpp"
#include "sph/riemann.hpp"

namespace sph {

struct Measures {
    // Mean |rho_i - rho_exact(x_i)| over the particles in the middle 80 % of
    // the tube (error_window), over the mean exact density there (the
    // volume-weighted mean: sum rho_exact m/rho over sum m/rho); and the same
    // over the whole tube.
    double L1_window = 0, L1_tube = 0;
    // The worst shock: (x_numerical - x_exact) / |x_exact - x0|, the error as a
    // share of the distance the shock has run. x_numerical is the outermost
    // place where rho crosses halfway between the shock's two exact
    // densities. NaN where neither wave is a shock.
    double shock_error = 0;
    // The contact's pressure blip: max |P_i / p* - 1| over the particles
    // within 6 spacings of the exact contact. NaN where the two star
    // densities agree (no contact: near vacuum, colliding flows).
    double blip = 0;
    // Heat at the centre: eps of the particle nearest the exact contact over
    // the star value, minus 1, where eps is the same on both sides of it
    // (the near-vacuum centre's overshoot, wall heating); NaN where eps jumps
    // there, since the nearest particle then sits on a smeared step.
    double eps_overshoot = 0;
    // Behind the worst shock: the median eps_i / eps_exact - 1 over the
    // particles in the middle half of the gas between the contact and the
    // shock. NaN where neither wave is a shock.
    double eps_post_shock = 0;
    // The smallest gap between neighbours over the smaller of their two
    // spacings: near 1 on a smooth lattice, near 0 where particles pair up.
    double min_gap = 0;
};

// What is measured of every run: the energy error, the smallest gap.
double energy_error(double E_start, const Run& run);   // (E(t) - E(0)) / E(0), real particles
double smallest_gap(const Run& run);

// All of Measures, for a run of a scene with an exact solution.
Measures measure(const Scene& scene, const Run& run, const ExactRiemann& exact);

}  // namespace sph
