// A correct version of lesson 05's functions, written otherwise: eq. (4) as
// CFL over the largest c_s / h, and the step as whole-array operations on
// the real particles' segment. The learner's checks must pass it.
#include <algorithm>

#include "lessons/05_leapfrog/leapfrog.hpp"

namespace sph::plain {

double time_step(const Particles& p, double cfl, double dt_old) {
    const Index n = p.last - p.first;
    const double fastest = (p.c_s.segment(p.first, n) / p.h.segment(p.first, n)).maxCoeff();
    return std::min(dt_old, cfl / fastest);
}

void leapfrog(Particles& p, double dt, const Sums& sums) {
    sums.forces(p, p.v + 0.5 * dt * p.a);
    const Index f = p.first, n = p.last - p.first;
    p.v.segment(f, n) += dt * p.a.segment(f, n);
    p.eps.segment(f, n) += dt * p.deps.segment(f, n);
    p.x.segment(f, n) += dt * p.v.segment(f, n);
    sums.density(p);
}

}  // namespace sph::plain
