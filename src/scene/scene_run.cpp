#include "scene/scene_run.hpp"

#include <chrono>
#include <cmath>
#include <vector>

#include "sph/errors.hpp"
#include "sph/integrate.hpp"
#include "sph/viscosity_switch.hpp"

namespace sph {
namespace {

struct Region { double a, b; GasState s; };

std::vector<Region> regions(const Scene& sc) {
    if (sc.middle) return {{sc.x_min, sc.x0, sc.left}, {sc.x0, *sc.x1, *sc.middle}, {*sc.x1, sc.x_max, sc.right}};
    return {{sc.x_min, sc.x0, sc.left}, {sc.x0, sc.x_max, sc.right}};
}

const GasState& state_at(const Scene& sc, double x) {
    if (x <= sc.x0) return sc.left;
    if (sc.middle && x <= *sc.x1) return *sc.middle;
    return sc.right;
}

// A likely remedy for each kind of breakdown, for the diagnosis.
std::string remedy(const std::string& why) {
    if (why.find("crossed") != std::string::npos)
        return " (particles interpenetrated: try more viscosity, e.g. --set physics.beta=3, or a smaller --set physics.cfl)";
    if (why.find("eps") != std::string::npos)
        return " (more heat removed than there was: try a smaller --set physics.cfl)";
    if (why.find("time step") != std::string::npos)
        return " (the flow became too violent to follow: try more particles or a smaller --set physics.cfl)";
    if (why.find("step limit") != std::string::npos) return " (too many steps: try fewer particles with --n)";
    return " (try a smaller --set physics.cfl)";
}

}  // namespace

Particles make_particles(const Scene& sc) {
    Lattice lattice{sc.x_min, sc.x_max, {}, {}, {}, {}};
    auto add = [&](double x, double spacing, const GasState& s) {
        lattice.x.push_back(x);
        lattice.m.push_back(s.rho * spacing);   // (3)
        lattice.spacing.push_back(spacing);
        lattice.state.push_back(s);
    };
    if (sc.layout == Layout::equal_spacing) {
        const double dx = (sc.x_max - sc.x_min) / sc.n;
        for (int j = 0; j < sc.n; ++j) {
            const double xj = sc.x_min + (j + 0.5) * dx;
            add(xj, dx, state_at(sc, xj));
        }
    } else {
        const auto rs = regions(sc);
        double M = 0.0;
        for (const auto& r : rs) M += r.s.rho * (r.b - r.a);
        int placed = 0;
        for (std::size_t k = 0; k < rs.size(); ++k) {
            const auto& r = rs[k];
            const int n_r = k + 1 == rs.size() ? sc.n - placed
                                               : std::max(1, int(std::lround(sc.n * r.s.rho * (r.b - r.a) / M)));
            const double d = (r.b - r.a) / n_r;
            for (int j = 0; j < n_r; ++j) add(r.a + (j + 0.5) * d, d, r.s);
            placed += n_r;
        }
    }
    // Boundary particles for "fixed" walls; ghost machinery for the others.
    Particles p = make_particles(lattice, sc.physics.h_over_dx, sc.boundary == Walls::fixed ? Boundary::fixed : Boundary::none);
    if (sc.boundary != Walls::fixed) {
        p.ghosts = sc.boundary == Walls::reflecting ? Particles::Ghosts::mirror : Particles::Ghosts::periodic;
        p.wall_lo = sc.x_min;
        p.wall_hi = sc.x_max;
    }
    const Smoothing smoothing = sc.physics.smoothing;
    if (smoothing != Smoothing::fixed) p.adaptive_eta = sc.physics.h_over_dx;
    if (smoothing == Smoothing::lagged) p.h_passes = 0;
    p.grad_h = smoothing == Smoothing::grad_h;
    p.kernel = sc.physics.kernel;
    return p;
}

std::optional<ExactRiemann> exact_solution(const Scene& sc) {
    if (!sc.has_exact_solution()) return std::nullopt;
    try {
        ExactRiemann e = sph::exact_solution(sc.tube());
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

SceneRun run_scene_or_throw(const Scene& sc, const std::function<void(const SceneRun&)>& at_output) {
    SceneRun run = run_scene(sc, at_output);
    if (run.stopped) throw std::runtime_error(sc.name + ": " + *run.stopped);
    return run;
}

std::pair<double, double> error_window(const Scene& sc, double t) {
    const bool moving = sc.boundary == Walls::fixed;
    const double lo = sc.x_min + (moving ? sc.left.v * t : 0.0), hi = sc.x_max + (moving ? sc.right.v * t : 0.0);
    return {lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo)};
}

SceneRun run_scene(const Scene& sc, const std::function<void(const SceneRun&)>& at_output,
                   const std::function<void(const Particles&, double)>& after_step, int threads) {
    SceneRun run;
    run.p = make_particles(sc);
    Pairs pairs;
    pairs.threads = threads;
    update_density(run.p, sc.gamma, pairs);
    const Viscosity visc{sc.physics.alpha, sc.physics.beta, 0.01, sc.physics.viscosity_switch, sc.physics.alpha_min,
                         0.1};
    if (visc.switched) start_viscosity_switch(run.p, visc);
    LeapFrog clock;
    clock.cfl = sc.physics.cfl;
    clock.signal_step = sc.physics.timestep == TimeStep::signal;
    clock.dt_min = 1e-12 * sc.t_end;
    clock.max_steps = sc.physics.max_steps;
    clock.energy = sc.physics.pdv_energy ? EnergyEquation::pdv : EnergyEquation::symmetric;
    clock.conductivity = Conductivity{sc.physics.conductivity};
    auto step_seen = [&](const Particles& q, const LeapFrog& c) {
        if (after_step) after_step(q, c.t);
    };
    for (double t_out : sc.outputs) {
        const auto started = std::chrono::steady_clock::now();
        const auto why = advance_to(run.p, pairs, clock, t_out, sc.gamma, visc, step_seen);
        run.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        run.t = clock.t;
        run.steps = clock.steps;
        run.v = velocity_at_time(run.p, clock);
        if (why) {
            run.stopped = *why + remedy(*why);
            return run;
        }
        if (at_output) at_output(run);
    }
    return run;
}

}  // namespace sph
