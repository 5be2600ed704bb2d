// A correct version of lesson 05's functions, written otherwise: the step's
// bound as the smallest over a list, v^n in a loop, and the kick, eq. (11)
// and the drift in three loops. The learner's checks must pass it.
#include <algorithm>
#include <vector>

#include "lessons/05_leapfrog/leapfrog.hpp"

namespace sph::plain {

double time_step(const Particles& p, double cfl, double dt_old) {
    std::vector<double> bounds{dt_old};
    for (Index i = p.first; i < p.last; ++i) bounds.push_back(cfl * (p.h[i] / p.c_s[i]));
    return *std::min_element(bounds.begin(), bounds.end());
}

void leapfrog(Particles& p, double dt, const Sums& sums) {
    Array v_n(p.size());
    for (Index i = 0; i < p.size(); ++i) v_n[i] = p.v[i] + dt / 2.0 * p.a[i];
    sums.forces(p, v_n);
    for (Index i = p.first; i < p.last; ++i) p.eps[i] += p.deps[i] * dt;
    for (Index i = p.first; i < p.last; ++i) p.v[i] += p.a[i] * dt;
    for (Index i = p.first; i < p.last; ++i) p.x[i] += p.v[i] * dt;
    sums.density(p);
}

}  // namespace sph::plain
