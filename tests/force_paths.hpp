// What the force tests of lessons 03 and 10 share: both force paths run on
// the same particles, and how far apart their results are.
#pragma once

#include "sph/forces.hpp"
#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"

namespace sph::test {

inline double largest(const Array& a) { return a.abs().maxCoeff(); }

// The fast path (sph::compute_forces on the neighbour search's pairs) and the
// reference loop on copies of p with the model: the particles after each,
// and the largest difference in a and in deps, each over its largest value.
struct ForcePaths {
    Particles fast, reference;
    double da = 0, de = 0;
};

inline ForcePaths run_both_force_paths(const Particles& p, const Model& model) {
    ForcePaths r{p, p};
    Pairs pairs = find_pairs(r.fast.x, r.fast.h);
    compute_forces(r.fast, model, pairs, r.fast.v);
    compute_forces_reference(r.reference, model, r.reference.v);
    r.da = largest(r.fast.a - r.reference.a) / largest(r.reference.a);
    r.de = largest(r.fast.deps - r.reference.deps) / largest(r.reference.deps);
    return r;
}

}  // namespace sph::test
