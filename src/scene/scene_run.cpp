#include "scene/scene_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/meshless.hpp"

namespace sph {
namespace {

// A likely remedy for each kind of breakdown, for the diagnosis.
std::string remedy(const Breakdown& why, const Model& model) {
    switch (why.kind) {
        case Breakdown::Kind::step_limit: return " (too many steps: try fewer particles with --n)";
        case Breakdown::Kind::crossed:
            if (model.meshless_finite_mass())   // a cell turned inside out
                return " (a cell's faces crossed: try --set physics.order=1, --set physics.riemann=exact, or a smaller "
                       "--set physics.cfl)";
            if (model.godunov_sph())   // no viscosity to raise
                return " (particles interpenetrated: try --set physics.riemann=exact, --set physics.order=1, or a smaller "
                       "--set physics.cfl)";
            return " (particles interpenetrated: try more viscosity, e.g. --set physics.beta=3, or a smaller --set "
                   "physics.cfl)";
        case Breakdown::Kind::step_collapsed:
            return " (the flow became too violent to follow: try more particles or a smaller --set physics.cfl)";
        case Breakdown::Kind::not_finite:           // a step too long for the flow: values run away,
        case Breakdown::Kind::density_not_positive: // or more heat is taken than there was
        case Breakdown::Kind::energy_negative:
        case Breakdown::Kind::out_of_order:
        case Breakdown::Kind::no_smoothing_length:
        case Breakdown::Kind::failed: break;
    }
    return " (try a smaller --set physics.cfl)";
}

}  // namespace

std::vector<Region> regions(const Scene& sc) {
    if (sc.middle) return {{sc.x_min, sc.x0, sc.left}, {sc.x0, *sc.x1, *sc.middle}, {*sc.x1, sc.x_max, sc.right}};
    return {{sc.x_min, sc.x0, sc.left}, {sc.x0, sc.x_max, sc.right}};
}

Particles make_particles(const Scene& sc) {
    return make_particles(lattice(regions(sc), sc.n, sc.layout), sc.model);
}

std::optional<ExactRiemann> exact_solution(const Scene& sc) {
    if (!sc.has_exact_solution()) return std::nullopt;
    try {
        ExactRiemann e = exact_solution(sc.tube(), sc.model.gamma);
        if (!exact_is_finite(e)) return std::nullopt;   // all but vacuum: treated as vacuum
        const auto w = e.waves();
        // Valid while the boundary's undisturbed gas is really undisturbed: no
        // wave may reach the gas that started at the ends.
        if (sc.x0 + (w.left_head - sc.left.v) * sc.t_end < sc.x_min ||
            sc.x0 + (w.right_head - sc.right.v) * sc.t_end > sc.x_max)
            return std::nullopt;
        return e;
    } catch (const std::domain_error&) {
        return std::nullopt;   // vacuum: the solver does not treat it
    }
}

bool exact_is_finite(const ExactRiemann& e) {
    const auto w = e.waves();
    const double speeds[] = {w.left_head, w.left_tail, w.contact, w.right_tail, w.right_head};
    for (const double s : speeds)
        if (!std::isfinite(s)) return false;
    if (!(e.p_star() > 0.0 && std::isfinite(e.p_star()) && std::isfinite(e.u_star()))) return false;
    // Each region's state at and just beside each wave: the fans between
    // them are monotone, so finite ends make them finite throughout.
    const double span = std::max(1.0, std::max(std::abs(w.left_head), std::abs(w.right_head)));
    for (const double s : speeds)
        for (const double d : {-1e-9, 0.0, 1e-9}) {
            const ExactSample q = e.sample(e.x0() + s + d * span, 1.0);
            if (!(q.rho >= std::numeric_limits<double>::min() && std::isfinite(q.rho) && std::isfinite(q.u) &&
                  q.p > 0.0 && std::isfinite(q.p) && std::isfinite(q.eps)))
                return false;
        }
    return true;
}

namespace {

// The cost of a particle-step on one thread, in ns, at or above the speed
// report's (figures/speed_vs_error.md, column ns / particle-step, from the
// slow 2-core machine of README's speed section): SPH's grows with the
// neighbours, so with h in spacings; Godunov SPH's is larger, most with the
// exact solver. Rounded up: the estimate should not promise a shorter run
// than it will be.
double ns_per_particle_step(const Model& m) {
    if (m.godunov_sph()) return m.godunov.solver == RiemannSolver::exact ? 800.0 : 300.0;
    return 150.0 * std::max(1.0, m.h_over_dx / 1.5);
}

}  // namespace

RunEstimate estimate_run(const Scene& sc) {
    const Model& model = sc.model;
    const auto rs = regions(sc);
    const Lattice lat = lattice(rs, sc.n, sc.layout);
    // Each region's particle mass and spacing, from its first particle.
    struct Gas { GasState state; double m, dx; };
    std::vector<Gas> gases;
    for (const auto& r : rs)
        for (std::size_t k = 0; k < lat.x.size(); ++k)
            if (lat.x[k] > r.x_lo && lat.x[k] <= r.x_hi) {
                gases.push_back({r.state, lat.m[k], lat.spacing[k]});
                break;
            }
    const double g = model.gamma;
    const auto pressure = [&](const GasState& q) { return (g - 1.0) * q.rho * q.eps; };
    double dt = std::numeric_limits<double>::infinity();
    // The step one gas allows at density rho and sound speed c, behind a
    // velocity jump (0 where there is no shock).
    const auto step = [&](const Gas& gas, double rho, double c, double jump) {
        // Lesson 12's step is (12.7): CFL V / (c + the approach of the neighbours).
        const bool cells = model.meshless_finite_mass();
        const double h = cells ? gas.m / rho : model.h_over_dx * (model.h_follows_rho() ? gas.m / rho : gas.dx);
        const double v_sig = cells ? c + jump : model.signal_step() ? c + 2.0 * jump : c;
        if (v_sig > 0.0) dt = std::min(dt, model.cfl * h / v_sig);
    };
    for (const auto& gas : gases) step(gas, gas.state.rho, std::sqrt(g * pressure(gas.state) / gas.state.rho), 0.0);
    for (std::size_t k = 0; k + 1 < gases.size(); ++k) {
        const Gas &a = gases[k], &b = gases[k + 1];
        try {
            const ExactRiemann e(g, {a.state.rho, a.state.v, pressure(a.state)}, {b.state.rho, b.state.v, pressure(b.state)});
            if (!exact_is_finite(e)) continue;
            const double p = e.p_star();
            step(a, e.rho_star_left(), std::sqrt(g * p / e.rho_star_left()), p > pressure(a.state) ? std::abs(e.u_star() - a.state.v) : 0.0);
            step(b, e.rho_star_right(), std::sqrt(g * p / e.rho_star_right()), p > pressure(b.state) ? std::abs(e.u_star() - b.state.v) : 0.0);
        } catch (const std::exception&) {
            // vacuum between them: no star state, no faster signal
        }
    }
    RunEstimate est;
    const double steps = std::isfinite(dt) && dt > 0.0 ? std::ceil(sc.t_end / dt) + double(sc.outputs.size()) : 1.0;
    est.reaches_step_limit = steps > double(model.max_steps);
    est.steps = std::min(steps, double(model.max_steps));
    est.particle_steps = est.steps * sc.n;
    est.ns_per_particle_step = ns_per_particle_step(model);
    est.seconds = est.particle_steps * est.ns_per_particle_step * 1e-9;
    return est;
}

std::pair<double, double> error_window(const Scene& sc, double t) {
    const bool moving = sc.model.boundary == Boundary::fixed;
    const double lo = sc.x_min + (moving ? sc.left.v * t : 0.0), hi = sc.x_max + (moving ? sc.right.v * t : 0.0);
    return {lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo)};
}

Run run_scene(const Scene& sc, const std::function<void(const Run&)>& at_output,
              const std::function<void(const Particles&, double)>& after_step) {
    Run run = sc.model.meshless_finite_mass() ? run_meshless(make_particles(sc), sc.model, sc.outputs, at_output, after_step)
                                              : run_leapfrog(make_particles(sc), sc.model, sc.outputs, at_output, after_step);
    if (run.why_stopped) *run.stopped += remedy(*run.why_stopped, sc.model);
    return run;
}

}  // namespace sph
