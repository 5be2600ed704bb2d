// Lesson 03: moving the particles. The simplest integrator that works for
// SPH, symplectic Euler with one fixed step:
//
//   v^{n+1}   = v^n   + dt a^n
//   x^{n+1}   = x^n   + dt v^{n+1}
//   eps^{n+1} = eps^n + dt deps^n                                           (11)
//
// then rho, P and c_s at the new positions. Lesson 05 replaces it with the
// worksheet's leap-frog. Both stop cleanly when the flow breaks down.
#pragma once

#include <optional>
#include <string>

#include "sph/neighbours.hpp"
#include "sph/particles.hpp"
#include "sph/viscosity.hpp"

namespace sph {

// rho (summation), P and c_s at the current positions; returns the pairs.
Pairs update_density(Particles& p, double gamma);
// The same into an existing pair list (no allocation per step).
void update_density(Particles& p, double gamma, Pairs& pairs);

// Boundary particles keep their state, and so their velocity: they move with
// it as the undisturbed gas beyond the ends would (at rest in the lessons).
void drift_boundary_particles(Particles& p, double dt);

// What went wrong, or nothing: a value that is not finite, rho <= 0,
// eps < 0, or particles out of order (one overtook another). threads: as
// for the step (sph/parallel.hpp); the answer does not depend on them.
std::optional<std::string> breakdown(const Particles& p, int threads = 1);

// One step; on breakdown returns the diagnosis, and p holds the broken state.
std::optional<std::string> symplectic_euler_step(Particles& p, Pairs& pairs, double dt, double gamma,
                                                 const Viscosity& visc = no_viscosity);

// The outcome of a run: how far it got and, if it stopped early, why.
struct Run {
    double t = 0.0;
    long steps = 0;
    std::string stopped;   // empty when the run reached its end time
};

// Steps of symplectic Euler from p at t = 0 (rho, P, c_s up to date) until
// t_end, with dt shortened so that a whole number of steps lands on t_end. If
// the flow breaks down, p is left in the last good state and Run::stopped
// says when and why.
Run run_symplectic_euler(Particles& p, double gamma, double dt, double t_end, const Viscosity& visc = no_viscosity);

// The largest stable step for sound waves: CFL h / max c_s (eq. (4) without
// dt_old), over the real particles.
double cfl_time_step(const Particles& p, double cfl, int threads = 1);

}  // namespace sph
