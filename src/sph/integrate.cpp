#include "sph/integrate.hpp"

#include <chrono>
#include <cmath>

namespace sph {

std::optional<Breakdown> symplectic_euler_step(Particles& p, const Model& model, Pairs& pairs, double dt,
                                               const Steps& steps) {
    const Sums sums{
        .forces = [&](Particles& q, const Array& v_n) { steps.forces(q, model, pairs, v_n); },
        .density = [&](Particles& q) {
            drift_boundary_particles(q, model, dt);
            update_density(q, model, pairs, steps);
        }};
    return checked_step(p, model.threads, [&] { steps.symplectic_euler(p, model, dt, sums); });
}

Run run_symplectic_euler(const Particles& start, const Model& model, double dt, double t_end, const Steps& steps) {
    const long steps_to_take = long(std::ceil(t_end / dt - 1e-9));
    dt = t_end / steps_to_take;
    Run run;
    run.p = start;
    Particles p = start;
    Pairs pairs;
    if (auto why = at_start([&] { find_pairs(p.x, p.h, pairs, model.threads); })) {   // particles out of order
        run.stop(*why);
        run.v = run.p.v;
        return run;
    }
    const auto started = std::chrono::steady_clock::now();
    for (; run.steps < steps_to_take; ++run.steps) {
        if (auto why = symplectic_euler_step(p, model, pairs, dt, steps)) {
            why->when = Breakdown::When::step;
            why->step = run.steps + 1;
            why->t = run.t + dt;
            run.stop(*why);
            break;
        }
        run.t = (run.steps + 1) * dt;
        run.p = p;
    }
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    run.v = run.p.v;
    return run;
}

}  // namespace sph
