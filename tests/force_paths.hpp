// What the force tests of lessons 03, 10 and 11 share: both force paths run
// on the same particles, how far apart their results are, and how far each
// is from conserving momentum and energy.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "course/plain_steps.hpp"
#include "sph/forces.hpp"
#include "sph/model.hpp"
#include "sph/model_names.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"

namespace sph::test {

inline double largest(const Array& a) { return a.abs().maxCoeff(); }

// The options of a force test's model by name, for its failure messages.
inline std::string describe(const Model& m, Layout layout) {
    std::ostringstream s;
    s << (layout == Layout::equal_mass ? "equal_mass" : "equal_spacing") << " particles, smoothing = "
      << name(m.smoothing) << ", kernel = " << name(m.kernel) << ", energy = " << name(m.energy)
      << ", alpha = " << m.viscosity.alpha << ", beta = " << m.viscosity.beta
      << ", viscosity_switch = " << (m.viscosity_switch.on ? "on" : "off") << ", conductivity = " << m.conductivity.alpha_u
      << " (" << name(m.conductivity.form) << "), formulation = " << name(m.formulation);
    if (m.scheme == Scheme::gsph)
        s << ", scheme = gsph, riemann = " << name(m.godunov.solver) << ", order = " << m.godunov.order
          << ", sph_in_rarefactions = " << (m.godunov.sph_in_rarefactions ? "true" : "false");
    return s.str();
}

// The fast path (sph::compute_forces) and the lessons' plain sums
// (sph::plain_forces, made of the lessons' own functions) on copies of p
// with the model, both over the neighbour search's pairs: the particles
// after each, and the largest difference in a and in deps, each over its
// largest value.
struct ForcePaths {
    Particles fast, plain;
    double da = 0, de = 0;
};

inline ForcePaths run_both_force_paths(const Particles& p, const Model& model) {
    ForcePaths r{p, p};
    Pairs pairs = find_pairs(r.fast.x, r.fast.h);
    compute_forces(r.fast, model, pairs, r.fast.v);
    plain_forces(r.plain, model, pairs, r.plain.v);
    r.da = largest(r.fast.a - r.plain.a) / largest(r.plain.a);
    r.de = largest(r.fast.deps - r.plain.deps) / largest(r.plain.deps);
    return r;
}

// How far one force evaluation is from conserving momentum and energy:
// |sum_i m_i a_i| over sum_i m_i |a_i|, and |sum_i m_i (v_i a_i + deps_i)|
// over sum_i m_i (|v_i a_i| + |deps_i|). Sums of pair terms that cancel
// leave round-off. Nothing accelerated at all counts as 1, a failure.
struct Imbalance {
    double momentum = 1.0, energy = 1.0;
};

inline Imbalance imbalance(const Particles& p) {
    const double momentum_scale = (p.m * p.a.abs()).sum();
    const double energy_scale = (p.m * ((p.v * p.a).abs() + p.deps.abs())).sum();
    if (!(momentum_scale > 0.0)) return {};
    return {std::abs((p.m * p.a).sum()) / momentum_scale,
            energy_scale > 0.0 ? std::abs((p.m * (p.v * p.a + p.deps)).sum()) / energy_scale : 0.0};
}

}  // namespace sph::test
