// Every choice the solver makes about the physics and the numerics, in one
// struct. Each field names the lesson that introduces it, and its default is
// what the lessons before that one run with: a lesson switches on what it
// teaches and nothing else moves. Lessons set the fields in C++; a scene file
// sets them by name (src/scene/, scenes/README.md). The particles
// (sph/particles.hpp) hold only state.
#pragma once

namespace sph {

// Lesson 09: the kernel of the density and the forces (lesson 01's M4 until then).
enum class Kernel { m4, wendland_c2 };

// How each particle's smoothing length h is found.
//   fixed:    h_over_dx times its initial spacing, for ever (the worksheet's, lessons 02-05);
//   adaptive: h_i = h_over_dx m_i / rho_i, by two passes of the density sum a step (the hard cases);
//   lagged:   the same from the step before's density (one sum a step);
//   grad_h:   h and rho solved together by Newton-Raphson, with the grad-h terms in the forces (lesson 06).
enum class Smoothing { fixed, adaptive, lagged, grad_h };

// The ends of the tube.
//   none:       the particle lattice just stops (lesson 02 shows what that does);
//   fixed:      boundary particles continue the end lattices for the kernel's reach and keep
//               their initial state: the rest of a longer tube (lesson 02);
//   reflecting: closed ends, each a wall of mirror-image ghosts rebuilt every step (the hard cases);
//   periodic:   a ring: the particles near one end reappear beyond the other.
enum class Boundary { none, fixed, reflecting, periodic };

// How the energy equation shares out the work of the pair forces.
//   symmetric: eq. (12): each particle of a pair gets half of (P_i/rho_i^2 + P_j/rho_j^2) v_ij dW_ij;
//   pdv:       each gets its own P dV work, P_i/rho_i^2 m_j v_ij dW_ij, and half the viscous
//              heating (the hard cases, and lesson 06's grad-h form).
enum class EnergyEquation { symmetric, pdv };

// How long a step is.
//   sound:  eq. (4), dt = min(dt_old, CFL h / max c_s) (lesson 05);
//   signal: CFL times the time a signal takes to cross h, counting approaching
//           particles as well as sound (the hard cases; sph/leapfrog.hpp).
enum class TimeStep { sound, signal };

// How eq. (11) carries eps over a step.
//   euler:     eps^{n+1} = eps^n + dt deps^n, as printed (lesson 05): first
//              order in time, and it feeds a particle-scale mode a little every
//              step, which shows as noise in the rarefaction at large N at
//              h = m/rho (lesson 10's section measures where);
//   trapezoid: the same, and once deps^{n+1} is known the step is corrected,
//              eps^{n+1} += dt/2 (deps^{n+1} - deps^n): eps then advances by the
//              mean of the two rates, second order in time like x and v.
enum class EnergyUpdate { euler, trapezoid };

// Lesson 04: Monaghan's artificial viscosity Pi_ij (sph/viscosity.hpp).
// alpha = beta = 0 is no viscosity.
struct Viscosity {
    double alpha = 0.0;         // the linear (bulk) term
    double beta = 0.0;          // the quadratic term, against streaming through in strong shocks
    double eta2_over_h2 = 0.01; // eta^2 / h^2, keeps mu_ij finite when two particles nearly meet
    bool operator==(const Viscosity&) const = default;
};
// Off: what lesson 03 runs with (Model's default).
inline constexpr Viscosity no_viscosity{};
// The usual choice, and the worksheet's (the source does not state one).
// (Pi_ij itself, as the pair loops take it: sph/viscosity.hpp.)
inline constexpr Viscosity monaghan_viscosity{.alpha = 1.0, .beta = 2.0};

// What the conductivity's heat flow acts on (sph/conductivity.hpp).
//   price:              lesson 07, Price 2008: on eps_i - eps_j, in every pair;
//   pressure_levelling: lesson 11: on (P_i - P_j) / ((gamma - 1) rho_ij), plus
//                       Price's term where it levels the pressure too
//                       ((eps_i - eps_j)(P_i - P_j) > 0), and none between
//                       approaching particles (v_ij x_ij < 0): it levels a
//                       contact's pressure and leaves a shock alone.
enum class ConductivityForm { price, pressure_levelling };

// Lesson 07: Price's artificial conductivity (sph/conductivity.hpp). 0 is none, 1 Price's value.
struct Conductivity {
    double alpha_u = 0.0;
    ConductivityForm form = ConductivityForm::price;   // lesson 11 adds the other
    bool operator==(const Conductivity&) const = default;
};

// Lesson 08: the viscosity switch (sph/viscosity_switch.hpp): each particle's
// alpha_i between alpha_min and the viscosity's alpha.
struct ViscositySwitch {
    bool on = false;
    double alpha_min = 0.1;   // where nothing is compressed
    double sigma = 0.1;       // decay: alpha_i relaxes to alpha_min over h_i / (sigma c_i)
    bool operator==(const ViscositySwitch&) const = default;
};

// Lesson 10: Godunov SPH (Inutsuka 2002, J. Comput. Phys. 179, 238). Each
// pair's force and heating take the pressure p* and velocity v* of the
// Riemann problem between the two particles (sph/godunov.hpp), in place of
// P_i, P_j and an artificial viscosity; the viscosity, its switch, the
// conductivity and the energy equation above do not enter.
// Lesson 12: meshless finite mass (Hopkins 2015, MNRAS 450, 53): each
// particle a cell of fixed mass, its momentum and total energy changed by
// the Riemann fluxes through its faces (sph/meshless.hpp), stepped by its
// own integrator (MUSCL-Hancock), not the leap-frog; of the fields above it
// takes gamma, the boundary, cfl, h_over_dx and the kernel (the kernel
// faces'), and of Godunov below the solver and the order.
enum class Scheme { sph, gsph, mfm };

// Who solves the pair's Riemann problem (sph/riemann_solvers.hpp).
//   exact:           lesson 03's solver, Newton's method on Toro's eq. 4.5;
//   hllc:            Toro's HLLC estimate, with his pressure-based wave speeds;
//   two_rarefaction: Toro's two-rarefaction formula, eq. 4.46, exact when
//                    both waves are rarefactions.
enum class RiemannSolver { exact, hllc, two_rarefaction };

struct Godunov {
    RiemannSolver solver = RiemannSolver::exact;
    // 1: each particle's own state enters the pair's Riemann problem; 2: the
    // states reconstructed to the pair's midpoint with limited slopes.
    int order = 2;
    // In a pair whose Riemann problem is two rarefactions, P* below both
    // particles' pressures: true takes the pair's force and heat from each
    // particle's own P (lesson 06's pair with no viscosity, each its own
    // P dV work) in place of P*. At P* the work the pair does as it expands
    // is a free expansion's, and near vacuum it heats the gas (lesson 10's
    // section "Near vacuum"); both ways conserve momentum and energy.
    bool sph_in_rarefactions = false;
    bool operator==(const Godunov&) const = default;
};

// Lesson 12: the faces of meshless finite mass (sph/meshless.hpp).
//   nearest: each particle's cell reaches halfway to its neighbours, and the
//            face between two neighbours moves with its Riemann problem's v*:
//            a Lagrangian finite-volume scheme in one dimension;
//   kernel:  every pair within the kernel's reach shares a face, of the
//            effective area that the kernel's partition of unity gives it
//            (Hopkins 2015, section 2); the particles move with their
//            velocity and their volumes come from the kernel: what carries
//            to two and three dimensions.
enum class Faces { nearest, kernel };

struct Meshless {
    Faces faces = Faces::nearest;
    bool operator==(const Meshless&) const = default;
};

// Lesson 11: which pressure the forces take.
//   density_energy:  P_i = (gamma - 1) rho_i eps_i from the summed density
//                    (lessons 03-10);
//   pressure_energy: P_i = sum_j (gamma - 1) m_j eps_j W(x_ij, h_i), summed
//                    like the density (Saitoh & Makino 2013, ApJ 768, 44;
//                    Hopkins 2013, MNRAS 428, 2840, section 2.2.2), with that
//                    formulation's pair force and energy equation. With
//                    smoothing = grad_h, h follows the summed pressure,
//                    h_i P_i = h_over_dx (gamma - 1) m_i eps_i, and Omega_i is
//                    1 + (h_i / P_i) dP_i/dh_i; with the other smoothings h
//                    is theirs and Omega_i = 1. rho is summed still (the
//                    viscosity, the time step and the output use it).
enum class Formulation { density_energy, pressure_energy };

struct Model {
    // Lesson 02: h = h_over_dx times the particle spacing, and the ends.
    double h_over_dx = 2.0;
    Boundary boundary = Boundary::fixed;
    // Lesson 03: the gas, P = (gamma - 1) rho eps (eq. (6)). The worksheet
    // does not print gamma; 1.4 gives its pressures 1 and 0.1795.
    double gamma = 1.4;
    // Lesson 04.
    Viscosity viscosity{};
    // Lesson 05: the time step (lesson 03's integrator takes CFL h / max c_s once).
    TimeStep time_step = TimeStep::sound;
    double cfl = 0.25;
    EnergyUpdate energy_update = EnergyUpdate::euler;   // eq. (11) as printed
    // The hard cases, and lesson 06.
    EnergyEquation energy = EnergyEquation::symmetric;
    Smoothing smoothing = Smoothing::fixed;
    // Lessons 07, 08, 09.
    Conductivity conductivity{};
    ViscositySwitch viscosity_switch{};
    Kernel kernel = Kernel::m4;
    // Lesson 10.
    Scheme scheme = Scheme::sph;
    Godunov godunov{};   // lesson 12's meshless scheme takes its solver and order from here too
    // Lesson 11.
    Formulation formulation = Formulation::density_energy;
    // Lesson 12.
    Meshless meshless{};
    // Guards: a run stops with a diagnosis rather than crawl or run for ever.
    long max_steps = 10'000'000;
    double dt_min = 0.0;   // a step at or below this counts as collapsed
    // Not physics: the OpenMP threads of a step (sph/parallel.hpp). The
    // results are the same, to the last bit, for any number.
    int threads = 1;
    // Field by field, every field: two models are the same model.
    bool operator==(const Model&) const = default;

    // Is this option on? Each question asked here once, and every loop and
    // update that depends on the answer asks it here.
    bool viscous() const { return viscosity.alpha > 0.0 || viscosity.beta > 0.0; }   // lesson 04: alpha = beta = 0 is none
    bool grad_h() const { return smoothing == Smoothing::grad_h; }          // lesson 06: own h each side, and Omega
    bool pdv() const { return energy == EnergyEquation::pdv; }              // each its own P dV work
    bool conducts() const { return conductivity.alpha_u > 0.0; }           // lesson 07: alpha_u = 0 is none
    bool levels_pressure() const { return conductivity.form == ConductivityForm::pressure_levelling; }   // lesson 11
    bool switched() const { return viscosity_switch.on; }                  // lesson 08: alpha_i per particle
    bool godunov_sph() const { return scheme == Scheme::gsph; }            // lesson 10
    bool meshless_finite_mass() const { return scheme == Scheme::mfm; }    // lesson 12: its own integrator
    bool kernel_faces() const { return meshless.faces == Faces::kernel; }  // lesson 12's second form
    bool signal_step() const { return time_step == TimeStep::signal; }     // the hard cases' step, not eq. (4)
    bool trapezoid() const { return energy_update == EnergyUpdate::trapezoid; }
    bool pressure_energy() const { return formulation == Formulation::pressure_energy; }   // lesson 11
    bool h_follows_rho() const { return smoothing != Smoothing::fixed; }   // h = h_over_dx m/rho, not h_over_dx dx

    // Does lesson 03-05's pair loop (sph/forces.cpp's fast worksheet loop)
    // compute this model's forces? It knows one h or two, the viscosity and
    // either energy equation, with M4; everything else it does not do, and
    // the general loop of lessons 06-09 (or lesson 10's) takes over. A
    // field added to Model fails lesson 03's test "every field of Model,
    // switched on one at a time" until the test switches it on, and then
    // until this loop does it or this answer hands it over.
    bool worksheet_forces_suffice() const {
        return scheme == Scheme::sph && kernel == Kernel::m4 && !grad_h() && !conducts() && !switched() &&
               !pressure_energy();
    }
};

}  // namespace sph
