// Lesson 05: the worksheet's leap-frog and its time step, the lesson's own
// functions (leapfrog.cpp beside this file; the solver's, src/sph/steps.cpp,
// are tested equal to them).
#pragma once

#include "sph/particles.hpp"
#include "sph/steps.hpp"

namespace sph::plain {

// Eq. (4): dt = min(dt_old, CFL h / max c_s), the smallest over the real
// particles of CFL h_i / c_s,i (with one h, CFL h / max c_s), and never
// longer than the step before.
double time_step(const Particles& p, double cfl, double dt_old);

// One step of the leap-frog of length dt. Before it, p.v holds v^{n-1/2}
// and p.a the acceleration of the step before, a^{n-1} (0 at the start);
// for the real particles:
//   v^n       = v^{n-1/2} + dt/2 a^{n-1}     (9), the velocity the forces take
//   a^n, deps^n                              sums.forces(p, v^n), eqs. (8) and (12) at x^n
//   v^{n+1/2} = v^{n-1/2} + dt a^n           (7)
//   eps^{n+1} = eps^n + dt deps^n            (11)
//   x^{n+1}   = x^n + dt v^{n+1/2}           (13)
// then the density at x^{n+1} (sums.density(p)). After it, p.v holds v^{n+1/2}.
void leapfrog(Particles& p, double dt, const Sums& sums);

}  // namespace sph::plain
