#include "scene/scene_run.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace sph {
namespace {

std::vector<Region> regions(const Scene& sc) {
    if (sc.middle) return {{sc.x_min, sc.x0, sc.left}, {sc.x0, *sc.x1, *sc.middle}, {*sc.x1, sc.x_max, sc.right}};
    return {{sc.x_min, sc.x0, sc.left}, {sc.x0, sc.x_max, sc.right}};
}

// A likely remedy for each kind of breakdown, for the diagnosis.
std::string remedy(const std::string& why, const Model& model) {
    if (why.find("step limit") != std::string::npos) return " (too many steps: try fewer particles with --n)";   // before "eps": "steps" holds it
    if (why.find("crossed") != std::string::npos && model.scheme == Scheme::gsph)   // no viscosity to raise
        return " (particles interpenetrated: try --set physics.riemann=exact, --set physics.order=1, or a smaller "
               "--set physics.cfl)";
    if (why.find("crossed") != std::string::npos)
        return " (particles interpenetrated: try more viscosity, e.g. --set physics.beta=3, or a smaller --set physics.cfl)";
    if (why.find("eps") != std::string::npos)
        return " (try a smaller --set physics.cfl)";
    if (why.find("time step") != std::string::npos)
        return " (the flow became too violent to follow: try more particles or a smaller --set physics.cfl)";
    return " (try a smaller --set physics.cfl)";
}

}  // namespace

Particles make_particles(const Scene& sc) {
    return make_particles(lattice(regions(sc), sc.n, sc.layout), sc.model);
}

std::optional<ExactRiemann> exact_solution(const Scene& sc) {
    if (!sc.has_exact_solution()) return std::nullopt;
    try {
        ExactRiemann e = exact_solution(sc.tube(), sc.model.gamma);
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

std::pair<double, double> error_window(const Scene& sc, double t) {
    const bool moving = sc.model.boundary == Boundary::fixed;
    const double lo = sc.x_min + (moving ? sc.left.v * t : 0.0), hi = sc.x_max + (moving ? sc.right.v * t : 0.0);
    return {lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo)};
}

Run run_scene(const Scene& sc, const std::function<void(const Run&)>& at_output,
              const std::function<void(const Particles&, double)>& after_step) {
    Run run = run_leapfrog(make_particles(sc), sc.model, sc.outputs, at_output, after_step);
    if (run.stopped) *run.stopped += remedy(*run.stopped, sc.model);
    return run;
}

}  // namespace sph
