// What the force tests of lessons 03, 10 and 11 share: both force paths run
// on the same particles, how far apart their results are, and how far each
// is from conserving momentum and energy.
#pragma once

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "course/plain_steps.hpp"
#include "sph/forces.hpp"
#include "sph/meshless.hpp"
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
    if (m.scheme == Scheme::mfm)
        s << ", scheme = mfm, faces = " << name(m.meshless.faces) << ", riemann = " << name(m.godunov.solver)
          << ", order = " << m.godunov.order << ", h_over_dx = " << m.h_over_dx << ", boundary = " << name(m.boundary);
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

// Lesson 12: the parts of one meshless step (sph/meshless.hpp) by the
// solver's loops and by the lesson's functions (plain_meshless_steps()), at
// the same state: start made ready for the scheme (refresh_meshless), then
// both paths' geometry (the kernel form's omega and 1/E), slopes (with the
// ends' as the step takes them), half step and face rates, each from the
// same inputs; and the largest difference of
// each, over its largest value (0 where both are zero).
struct MeshlessPaths {
    Particles p;                // the state both took
    MeshlessWork fast, plain;
    double geometry = 0, slopes = 0, half_step = 0, momentum = 0, energy = 0, volume = 0;
};

inline double relative_difference(const Array& a, const Array& b) {
    const double scale = std::max(a.abs().maxCoeff(), b.abs().maxCoeff());
    return scale > 0.0 ? (a - b).abs().maxCoeff() / scale : 0.0;
}

inline MeshlessPaths run_both_meshless_paths(const Particles& start, const Model& model, double dt) {
    MeshlessPaths r;
    r.p = start;
    refresh_meshless(r.p, model, r.fast, fast_meshless_steps(), 0.0, true);
    r.plain = r.fast;
    const auto parts = [&](const MeshlessSteps& steps, MeshlessWork& w) {
        if (model.kernel_faces()) steps.kernel_volumes(r.p, model, w.pairs, w.g);
        steps.slopes(r.p, model, w);
        slopes_at_the_ends(r.p, model, w.s);
        steps.half_step(r.p, model, dt, w);
        steps.face_fluxes(r.p, model, w);
    };
    parts(fast_meshless_steps(), r.fast);
    parts(plain_meshless_steps(), r.plain);
    const MeshlessWork &f = r.fast, &q = r.plain;
    if (model.kernel_faces())
        r.geometry = std::max(relative_difference(f.g.omega, q.g.omega), relative_difference(f.g.E_inv, q.g.E_inv));
    r.slopes = std::max({relative_difference(f.s.rho, q.s.rho), relative_difference(f.s.v, q.s.v),
                         relative_difference(f.s.P, q.s.P)});
    r.half_step = std::max({relative_difference(f.q.rho, q.q.rho), relative_difference(f.q.v, q.q.v),
                            relative_difference(f.q.P, q.q.P)});
    const Index a = r.p.first, n = r.p.real_count();   // the rates of the real particles
    r.momentum = relative_difference(f.f.dmom.segment(a, n), q.f.dmom.segment(a, n));
    r.energy = relative_difference(f.f.dE.segment(a, n), q.f.dE.segment(a, n));
    if (!model.kernel_faces()) r.volume = relative_difference(f.f.dV.segment(a, n), q.f.dV.segment(a, n));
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
