#include "sph/stepping.hpp"

#include <algorithm>
#include <limits>

#include "sph/ghosts.hpp"
#include "sph/parallel.hpp"

namespace sph {

Pairs update_density(Particles& p, const Model& model, const Steps& steps) {
    Pairs pairs;
    update_density(p, model, pairs, steps);
    return pairs;
}

// How many times adaptive h and the density are found from each other in a
// step: the fixed point converges fast, because rho depends weakly on h.
constexpr int adaptive_h_passes = 2;

SmoothingStats update_density(Particles& p, const Model& model, Pairs& pairs, const Steps& steps) {
    const Index f = p.first, n = p.real_count();
    const double eta = model.h_over_dx;
    // Lesson 06: h and rho solved together, particle by particle; then the
    // pairs for the forces, which need the new h. (Ghosts take their
    // sources' new h when rebuilt: their own h lags one solve behind while
    // the real particles' is solved.)
    if (model.grad_h()) {
        rebuild_ghosts(p, model.boundary);
        find_pairs(p.x, p.h, pairs, model.threads);   // with the h before the solve: its first sums
        const SmoothingStats work = steps.solve_smoothing_lengths(p, model, pairs);
        rebuild_ghosts(p, model.boundary);
        find_pairs(p.x, p.h, pairs, model.threads);
        steps.equation_of_state(p, model);
        copy_state_to_ghosts(p, model.boundary);
        return work;
    }
    // Lagged adaptive h: h from the density of the step before, and one sum.
    // Cheap, but a step behind where the density changes fast.
    if (model.smoothing == Smoothing::lagged) p.h.segment(f, n) = eta * p.m.segment(f, n) / p.rho.segment(f, n);
    rebuild_ghosts(p, model.boundary);   // reflecting or periodic ends; nothing for the lessons
    find_pairs(p.x, p.h, pairs, model.threads);
    steps.summation_density(p, model, pairs);
    // Adaptive h: h = eta m / rho and the density again.
    for (int pass = 0; pass < adaptive_h_passes && model.smoothing == Smoothing::adaptive; ++pass) {
        p.h.segment(f, n) = eta * p.m.segment(f, n) / p.rho.segment(f, n);
        rebuild_ghosts(p, model.boundary);   // ghosts take their sources' new h
        find_pairs(p.x, p.h, pairs, model.threads);
        steps.summation_density(p, model, pairs);
    }
    steps.equation_of_state(p, model);
    copy_state_to_ghosts(p, model.boundary);
    return {};
}

void drift_boundary_particles(Particles& p, const Model& model, double dt) {
    if (model.boundary != Boundary::fixed) return;   // none: there are none; ghosts are rebuilt instead
    p.x.head(p.first) += dt * p.v.head(p.first);
    const Index right = p.size() - p.last;
    p.x.tail(right) += dt * p.v.tail(right);
}

double cfl_time_step(const Particles& p, double cfl, int threads) {
    double dt = std::numeric_limits<double>::infinity();
    for_each_piece(p.first, p.last, threads, [&](Index b, Index e) {
        const double mine = cfl * (p.h.segment(b, e - b) / p.c_s.segment(b, e - b)).minCoeff();
#pragma omp critical
        dt = std::min(dt, mine);
    });
    return dt;
}

}  // namespace sph
