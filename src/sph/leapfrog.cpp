#include "sph/leapfrog.hpp"

#include <algorithm>
#include <cstdio>

#include "sph/forces.hpp"
#include "sph/integrate.hpp"

namespace sph {

double worksheet_time_step(const Particles& p, double cfl, double dt_old) {
    return std::min(dt_old, cfl_time_step(p, cfl));   // (4)
}

std::optional<std::string> leapfrog_step(Particles& p, Pairs& pairs, double dt, double gamma, const Viscosity& visc) {
    const Index f = p.first, n = p.real_count();
    const Array v_n = p.v + 0.5 * dt * p.a;                  // (9)
    compute_forces(p, pairs, v_n, visc);                     // (8), (12)
    p.v.segment(f, n) += dt * p.a.segment(f, n);             // (7)
    p.eps.segment(f, n) += dt * p.deps.segment(f, n);        // (11)
    p.x.segment(f, n) += dt * p.v.segment(f, n);             // (13)
    if (auto why = breakdown(p)) return why;
    pairs = update_density(p, gamma);
    return breakdown(p);
}

std::optional<std::string> advance_to(Particles& p, Pairs& pairs, LeapFrog& clock, double t_out, double gamma,
                                      const Viscosity& visc) {
    Particles last_good = p;
    while (clock.t < t_out) {
        if (clock.steps >= clock.max_steps) return "stopped after " + std::to_string(clock.steps) + " steps (the step limit)";
        clock.dt_old = worksheet_time_step(p, clock.cfl, clock.dt_old);
        const bool lands = clock.t + clock.dt_old >= t_out;
        const double dt = lands ? t_out - clock.t : clock.dt_old;   // the last step lands on t_out
        if (auto why = leapfrog_step(p, pairs, dt, gamma, visc)) {
            char when[80];
            std::snprintf(when, sizeof when, "broke down in step %ld, at t = %.5f: ", clock.steps + 1, clock.t + dt);
            p = last_good;
            pairs = find_pairs(p.x, p.h);
            return when + *why;
        }
        clock.t = lands ? t_out : clock.t + dt;
        clock.dt_last = dt;
        ++clock.steps;
        last_good = p;
    }
    return std::nullopt;
}

Array velocity_at_time(const Particles& p, const LeapFrog& clock) {
    return p.v + 0.5 * clock.dt_last * p.a;
}

}  // namespace sph
