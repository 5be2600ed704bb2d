#include "sph/leapfrog.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "sph/parallel.hpp"
#include "sph/stepping.hpp"
#include "sph/viscosity_switch.hpp"

namespace sph {

double worksheet_time_step(const Particles& p, double cfl, double dt_old, int threads) {
    return std::min(dt_old, cfl_time_step(p, cfl, threads));   // (4)
}

namespace {
// One range's pairs (i, j = i + k): each pair's signal speed into s_k[i],
// and each particle's largest so far into v_sig. The arrays are distinct
// (__restrict), which the loops need to vectorise; a maximum is exact, so
// the order does not matter.
void range_signal_speeds(const double* __restrict x, const double* __restrict h, const double* __restrict c,
                         const double* __restrict u, double* __restrict v_sig, double* __restrict s_k, Index k, Index begin,
                         Index end) {
    for (Index i = begin; i < end; ++i) {
        const Index j = i + k;
        const double w_ij = u[i] - u[j];   // j is right of i: positive when i gains on j
        const bool reach = interacting(x, h, i, j);
        s_k[i] = reach ? 0.5 * (c[i] + c[j]) + 2.0 * std::max(0.0, w_ij) : 0.0;
        v_sig[i] = std::max(v_sig[i], s_k[i]);
    }
    for (Index i = begin; i < end; ++i) v_sig[i + k] = std::max(v_sig[i + k], s_k[i]);
}
}  // namespace

double signal_time_step(const Particles& p, Pairs& pairs, const Array& v, double cfl) {
    // Branch-free loops over the runs of pairs (they vectorise), as for the
    // forces: each pair's signal speed s, or 0 for a pair out of reach.
    const Index n = p.size();
    auto& s = pairs.scratch;
    s.v_sig = p.c_s;   // no allocation once sized
    s.pair_v_sig.resize(n);
    double *v_sig = s.v_sig.data(), *s_k = s.pair_v_sig.data();
    const double *x = p.x.data(), *h = p.h.data(), *c = p.c_s.data(), *u = v.data();
    for (const auto [k, begin, end] : pairs.ranges) range_signal_speeds(x, h, c, u, v_sig, s_k, k, begin, end);
    // The three limits of each particle (infinity where one does not apply),
    // then the smallest.
    s.dt_limit.resize(n);
    double* dt_i = s.dt_limit.data();
    const double *a = p.a.data(), *deps = p.deps.data(), *eps = p.eps.data();
    constexpr double none = std::numeric_limits<double>::infinity();
    for (Index i = p.first; i < p.last; ++i) {
        const double by_signal = v_sig[i] > 0.0 ? cfl * h[i] / v_sig[i] : none;
        const double by_force = a[i] != 0.0 ? cfl * std::sqrt(h[i] / std::abs(a[i])) : none;
        const double by_cooling = deps[i] < 0.0 && eps[i] > 0.0 ? cfl * eps[i] / -deps[i] : none;   // no overcooling
        dt_i[i] = std::min(by_signal, std::min(by_force, by_cooling));
    }
    return p.last > p.first ? s.dt_limit.segment(p.first, p.last - p.first).minCoeff() : none;
}

std::optional<Breakdown> leapfrog_step(Particles& p, const Model& model, Pairs& pairs, double dt,
                                       double dt_before, SmoothingStats* h_work, const Steps& steps) {
    const bool trapezoid = model.trapezoid() && dt_before > 0.0;
    Array& deps_before = pairs.scratch.deps_before;
    if (trapezoid) deps_before = p.deps;   // d eps/dt of the step before
    const Sums sums{
        .forces = [&](Particles& q, const Array& v_n) {
            steps.forces(q, model, pairs, v_n);   // (8), (12)
            if (model.switched()) steps.viscosity_switch(q, model, dt);
        },
        .density = [&](Particles& q) {
            // eps^n had the step before's rate for all of that step: now the
            // mean of the two (the real particles; eq. (11) has just added dt deps^n).
            if (trapezoid)
                for_each_piece(q.first, q.last, model.threads, [&](Index b, Index e) {
                    q.eps.segment(b, e - b) += 0.5 * dt_before * (q.deps.segment(b, e - b) - deps_before.segment(b, e - b));
                });
            drift_boundary_particles(q, model, dt);
            const SmoothingStats work = update_density(q, model, pairs, steps);
            if (h_work) *h_work += work;
        }};
    return checked_step(p, model.threads, [&] { steps.leapfrog(p, model, dt, sums); });
}

namespace {
// Steps between the copies of the state kept to fall back on if the flow
// breaks down (a copy every step would cost as much as a step).
constexpr long snapshot_interval = 32;
}  // namespace

std::optional<Breakdown> advance_to(Particles& p, const Model& model, Pairs& pairs, LeapFrog& clock, double t_out,
                                    const std::function<void(const Particles&, const LeapFrog&)>& after_step,
                                    const Steps& steps) {
    Particles last_good = p;
    double t_good = clock.t;
    while (clock.t < t_out) {
        if (clock.steps >= model.max_steps)
            return Breakdown{.kind = Breakdown::Kind::step_limit, .step = clock.steps, .t = clock.t};
        clock.dt_old = model.signal_step()
                           ? signal_time_step(p, pairs, p.v, model.cfl)
                           : steps.time_step(p, model, clock.dt_old);   // (4)
        if (!(clock.dt_old > model.dt_min))
            return Breakdown{.kind = Breakdown::Kind::step_collapsed, .t = clock.t, .dt = clock.dt_old, .dt_min = model.dt_min};
        const bool lands = clock.t + clock.dt_old >= t_out;
        const double dt = lands ? t_out - clock.t : clock.dt_old;   // the last step lands on t_out
        if (auto why = leapfrog_step(p, model, pairs, dt, clock.steps > 0 ? clock.dt_last : 0.0, &clock.h_work, steps)) {
            why->when = Breakdown::When::step_gone_back;
            why->step = clock.steps + 1;
            why->t = clock.t + dt;
            why->t_good = t_good;
            p = last_good;
            clock.t = t_good;
            find_pairs(p.x, p.h, pairs, model.threads);
            return why;
        }
        clock.t = lands ? t_out : clock.t + dt;
        clock.dt_last = dt;
        ++clock.steps;
        if (clock.steps % snapshot_interval == 0) {
            last_good = p;
            t_good = clock.t;
        }
        if (after_step) after_step(p, clock);
    }
    return std::nullopt;
}

Array velocity_at_time(const Particles& p, const LeapFrog& clock) {
    return p.v + 0.5 * clock.dt_last * p.a;
}

Run run_leapfrog(const Particles& start, const Model& model, const std::vector<double>& outputs,
                 const std::function<void(const Run&)>& at_output,
                 const std::function<void(const Particles&, double)>& after_step, const Steps& steps) {
    Run run;
    run.p = start;
    Pairs pairs;
    if (auto why = at_start([&] { update_density(run.p, model, pairs, steps); })) {   // no smoothing length, particles out of order
        run.stop(*why);
        run.v = run.p.v;
        return run;
    }
    if (model.switched()) start_viscosity_switch(run.p, model);
    LeapFrog clock;
    auto step_seen = [&](const Particles& q, const LeapFrog& c) {
        if (after_step) after_step(q, c.t);
    };
    for (double t_out : outputs) {
        const auto started = std::chrono::steady_clock::now();
        const auto why = advance_to(run.p, model, pairs, clock, t_out, step_seen, steps);
        run.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        run.t = clock.t;
        run.steps = clock.steps;
        run.h_work = clock.h_work;
        run.v = velocity_at_time(run.p, clock);
        if (why) {
            run.stop(*why);
            return run;
        }
        if (at_output) at_output(run);
    }
    return run;
}

}  // namespace sph
