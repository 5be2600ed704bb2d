// The models the lessons run (sph/model.hpp), for the lessons that build on
// an earlier one's and for the tests that check them. (Their runs of the
// worksheet's tube: run_worksheet_tube, course/plain_steps.hpp.)
#pragma once

#include <vector>

#include "sph/model.hpp"
#include "sph/viscosity.hpp"

namespace sph {

// Lesson 05's, the worksheet's scheme: lesson 03's defaults (M4, h = 2 dx
// fixed, eq. (12), fixed boundary particles, eq. (4) with CFL 0.25) and
// lesson 04's viscosity.
inline Model worksheet_model() {
    Model m;
    m.viscosity = monaghan_viscosity;   // alpha = 1, beta = 2
    return m;
}

// The times of the worksheet's Figures 2-5: lesson 05 stops at each, and so
// do the runs of lessons 06-09 that are compared with it.
inline const std::vector<double> worksheet_times = {0.025, 0.063, 0.127, 0.2};

// Lesson 06's, which lessons 07-09 build on: lesson 05's with h that
// follows the density, on equal-mass particles (sph::equal_mass_lattice: with
// the worksheet's 4:1 mass jump at the contact the grad-h form breaks down).
inline Model grad_h_model() {
    Model m = worksheet_model();
    m.smoothing = Smoothing::grad_h;        // h and rho solved together, with the grad-h terms in the forces
    m.h_over_dx = 1.0;                      // h = 1 x m/rho: M4 is exact on a lattice at whole h/dx; 1 is the narrowest
    m.energy = EnergyEquation::pdv;         // the energy equation that goes with the grad-h force
    m.time_step = TimeStep::signal;         // a step that also sees approaching particles
    return m;
}

// The most accurate SPH of lessons 06-09 on this tube, the worksheet_accurate
// preset's (scenes/worksheet_accurate.toml; tests/test_scenes.cpp holds the
// two equal): lesson 06's particles with h = m/rho from the density sum,
// the switch, Price's conductivity at 0.5, and eps advanced by the mean of
// the step's two rates (eq. (11) as printed stops converging beyond N ~ 8000;
// worksheet/10_godunov.md).
inline Model accurate_model() {
    Model m = grad_h_model();
    m.smoothing = Smoothing::adaptive;
    m.viscosity_switch.on = true;
    m.conductivity.alpha_u = 0.5;
    m.energy_update = EnergyUpdate::trapezoid;
    return m;
}

// Lesson 10's: Godunov SPH (sph/godunov.hpp) on lesson 06's particles and
// h = m/rho, with no viscosity (the pair's Riemann problem dissipates) and
// lesson 03's exact solver at second order. h comes from the density sum
// (lesson 06's adaptive h, without the grad-h terms), as in worksheet_accurate,
// and the step factor 0.15. (At CFL 0.25 the leap-frog's time error is a
// tenth of the L1 error at N = 1000.)
inline Model godunov_model() {
    Model m = grad_h_model();
    m.scheme = Scheme::gsph;
    m.viscosity = no_viscosity;
    m.smoothing = Smoothing::adaptive;
    m.cfl = 0.15;
    m.godunov = {.solver = RiemannSolver::exact, .order = 2};
    return m;
}

}  // namespace sph
