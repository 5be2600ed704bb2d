// The named models: each one written here and nowhere else. The lessons,
// the scenes (src/scene/), the report and the bench refer to these, and the
// presets that mean one of them (scenes/worksheet*.toml) are tested equal to
// it (tests/test_scenes.cpp).
//
//   Model{}                   lesson 03's defaults (sph/model.hpp), no viscosity
//   worksheet_model()         the worksheet's scheme: lessons 04 and 05
//   grad_h_model()            lesson 06's, which lessons 07-09 build on
//   accurate_model()          the most accurate SPH of lessons 06-09 on the worksheet's tube
//   godunov_model()           lesson 10's Godunov SPH on the worksheet's tube
//   scene_default_model()     what a scene runs where its [physics] table is silent
//   godunov_default_model(m)  what physics.scheme = "gsph" runs where the table says no more
//   pressure_energy_model()   lesson 11's pressure-energy SPH on the scenes' defaults
//   meshless_default_model(m) what physics.scheme = "mfm" runs where the table says no more
//   meshless_model()          lesson 12's meshless finite mass on the worksheet's tube
#pragma once

#include "sph/model.hpp"

namespace sph {

// Lessons 04 and 05, the worksheet's scheme: lesson 03's defaults (M4,
// h = 2 dx fixed, eq. (12), fixed boundary particles, eq. (4) with CFL
// 0.25) and lesson 04's viscosity.
constexpr Model worksheet_model() {
    Model m;
    m.viscosity = monaghan_viscosity;   // alpha = 1, beta = 2
    return m;
}

// Lesson 06's, which lessons 07-09 build on: lesson 05's with h that
// follows the density, on equal-mass particles (sph::equal_mass_lattice: with
// the worksheet's 4:1 mass jump at the contact the grad-h form breaks down).
constexpr Model grad_h_model() {
    Model m = worksheet_model();
    m.smoothing = Smoothing::grad_h;        // h and rho solved together, with the grad-h terms in the forces
    m.h_over_dx = 1.0;                      // h = 1 x m/rho: M4 is exact on a lattice at whole h/dx; 1 is the narrowest
    m.energy = EnergyEquation::pdv;         // the energy equation that goes with the grad-h force
    m.time_step = TimeStep::signal;         // a step that also sees approaching particles
    return m;
}

// The most accurate SPH of lessons 06-09 on the worksheet's tube, the
// worksheet_accurate preset's: lesson 06's particles with h = m/rho from the
// density sum, the switch, Price's conductivity at 0.5, and eps advanced by
// the mean of the step's two rates (eq. (11) as printed stops converging
// at large N; worksheet/10_godunov.md measures where).
constexpr Model accurate_model() {
    Model m = grad_h_model();
    m.smoothing = Smoothing::adaptive;
    m.viscosity_switch.on = true;
    m.conductivity.alpha_u = 0.5;
    m.energy_update = EnergyUpdate::trapezoid;
    return m;
}

// What a scene runs with where its [physics] table is silent: lesson 06's
// model with Price's conductivity (lesson 07; Price 2008, J. Comput. Phys.
// 227, 10040) at 0.3. One set for every scene: no preset carries a crutch.
//   h = m/rho with its grad-h terms (Springel & Hernquist 2002, MNRAS 333,
//   649; Price 2012, J. Comput. Phys. 231, 759): at h_over_dx 1 an M4
//   particle sees two neighbours a side, and the grad-h terms keep the force
//   conservative as h follows the density. At 2 the hot side of a strong
//   shock pairs up.
//   The conductivity at 0.3 smooths the pressure blip a contact leaves
//   while it spreads the contact's density less than 1.0 does.
// (scenes/README.md, "The default physics", gives the measures.)
constexpr Model scene_default_model() {
    Model m = grad_h_model();
    m.conductivity.alpha_u = 0.3;
    return m;
}

// Lesson 10: what physics.scheme = "gsph" runs with where the table says no
// more: m (its h, step, boundary and gas) with no viscosity and no
// conductivity, the exact Riemann solver at second order. On a scene's
// defaults that is grad-h smoothing at h = m/rho and CFL 0.25: the robust
// choice (lesson 06's adaptive h, without the solve, is more accurate on the
// worksheet, godunov_model() below, but lets LeBlanc's shock lag: its light
// particle next to the 1000:1 mass jump gets an h far below its spacing).
constexpr Model godunov_default_model(Model m) {
    m.scheme = Scheme::gsph;
    m.viscosity = no_viscosity;   // the Riemann problem's own dissipation instead
    m.conductivity.alpha_u = 0.0;
    m.viscosity_switch.on = false;
    m.godunov = {};   // the exact solver, second order
    return m;
}

// Lesson 10's: Godunov SPH (sph/godunov.hpp) on lesson 06's particles, the
// worksheet_godunov preset's. h comes from the density sum (lesson 06's
// adaptive h, without the grad-h terms), as in accurate_model(), and the step
// factor 0.15 (at CFL 0.25 the leap-frog's time error shows in the L1 error
// at N = 1000: worksheet/10_godunov.md quotes the run at 0.25 beside it).
constexpr Model godunov_model() {
    Model m = godunov_default_model(grad_h_model());
    m.smoothing = Smoothing::adaptive;
    m.cfl = 0.15;
    return m;
}

// Lesson 11's: the scene default (lesson 06's h, step and P dV energy, the
// viscosity at alpha 1, beta 2) in the pressure-energy formulation, h from
// the summed pressure, and the pressure-levelling conductivity at 0.2. The
// spike of issue 25 found one narrow window for alpha_u where the worksheet's
// blip (<= 5 %, L1 <= 2.7e-3), the strong shock's blip and Sod's L1 all meet
// their targets; 0.2 is its upper end (worksheet/11_pressure_energy.md
// gives the window).
constexpr Model pressure_energy_model() {
    Model m = scene_default_model();
    m.formulation = Formulation::pressure_energy;
    m.conductivity = {.alpha_u = 0.2, .form = ConductivityForm::pressure_levelling};
    return m;
}

// Lesson 12: what physics.scheme = "mfm" runs with where the table says no
// more: m's gas, boundary and h_over_dx, no viscosity, conductivity or
// switch (the Riemann problems at the faces do their work), HLLC at second
// order (as good as the exact solver between neighbouring cells, and a
// fixed sequence of operations that vectorises), the nearest faces, and
// CFL 0.8 (MUSCL-Hancock is stable up to 1 on the signal speed; 0.8 keeps
// a margin where the approach of the neighbours changes within a step).
constexpr Model meshless_default_model(Model m) {
    m.scheme = Scheme::mfm;
    m.viscosity = no_viscosity;
    m.conductivity.alpha_u = 0.0;
    m.viscosity_switch.on = false;
    m.godunov = {.solver = RiemannSolver::hllc, .order = 2};
    m.meshless = {};
    m.cfl = 0.8;
    return m;
}

// Lesson 12's kernel faces, what physics.faces = "kernel" sets cfl to where
// the table does not: above about 0.5 the particles' volumes, which follow
// their positions, feed a disturbance that grows from step to step
// (worksheet/12_meshless.md measures it).
inline constexpr double kernel_faces_cfl = 0.4;

// Lesson 12's: meshless finite mass with its
// defaults on lesson 06's equal-mass particles (h = m/rho, which only the
// kernel faces use).
constexpr Model meshless_model() { return meshless_default_model(grad_h_model()); }

}  // namespace sph
