// Lesson 05: the worksheet's leap-frog. Positions and energies live at whole
// steps, velocities at half steps; each kick uses the acceleration of the
// moment between them, which makes the scheme second order in time and
// keeps the energy from drifting (lesson 05's energy figure: symplectic
// Euler gains energy all along, the leap-frog does not).
//
// Eq. (9) as printed reads "v^{n+1} = v^{n/2} + dt/2 a^n", which cannot be
// meant literally (a^n needs v^n first): the velocity at time n is the half
// step's plus half a kick of the acceleration before, a^{n-1}. At n = 0 the
// run starts from v^{-1/2} = v^0 and a^{-1} = 0, which makes it exact.
#include "lessons/05_leapfrog/leapfrog.hpp"

#include <algorithm>

#include "lessons/01_kernel/not_written.hpp"

namespace sph::plain {

double time_step(const Particles& p, double cfl, double dt_old) {
    // BEGIN SOLUTION: time_step(p, cfl, dt_old), eq. (4)
    // HINT: start from dt_old and keep the smaller of it and CFL h_i / c_s,i, for each real particle.
    double dt = dt_old;
    for (Index i = p.first; i < p.last; ++i) dt = std::min(dt, cfl * p.h[i] / p.c_s[i]);   // (4)
    return dt;
    // END SOLUTION
}

void leapfrog(Particles& p, double dt, const Sums& sums) {
    // BEGIN SOLUTION: leapfrog(p, dt, sums), eqs. (9), (7), (11), (13)
    // HINT: v_n = v + dt/2 a (eq. (9): p.a still holds a^{n-1}); sums.forces(p, v_n); then for each real particle
    // HINT: v += dt a, eps += dt deps, x += dt v (in that order); then sums.density(p).
    const Array v_n = p.v + 0.5 * dt * p.a;   // (9)
    sums.forces(p, v_n);                      // a^n, deps^n: (8), (12)
    for (Index i = p.first; i < p.last; ++i) {
        p.v[i] += dt * p.a[i];       // (7)
        p.eps[i] += dt * p.deps[i];  // (11)
        p.x[i] += dt * p.v[i];       // (13)
    }
    sums.density(p);   // rho^{n+1}, P, c_s
    // END SOLUTION
}

}  // namespace sph::plain
