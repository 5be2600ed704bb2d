#include "scene/scene_run.hpp"

#include <time.h>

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
    return est;
}

namespace {

// CPU time of the calling thread, in seconds.
double thread_cpu_seconds() {
    timespec t{};
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t k = v.size() / 2;
    return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

// The pilot: half the particles, at most 250 (so that a big run's costs a
// fraction of a second), and at most 20000 steps or half a second of CPU
// time (a --t-end far beyond the scene's).
constexpr int pilot_most = 250;
constexpr long pilot_steps = 20000;
constexpr double pilot_cpu_seconds = 0.5;

// How long a run of the scene stays self-similar: until a wave reaches an
// end (a tube of two states, by the gas at the ends, as exact_solution
// judges it), or, with a middle state or periodic ends, until waves could
// meet (the closest two of the ends and interfaces over twice the fastest
// signal: a state's sound speed and speed, or an interface's outermost
// waves).
double self_similar_until(const Scene& sc) {
    const double g = sc.model.gamma;
    const auto pressure = [&](const GasState& q) { return (g - 1.0) * q.rho * q.eps; };
    const auto riemann = [&](const GasState& a, const GasState& b) {
        return ExactRiemann(g, {a.rho, a.v, pressure(a)}, {b.rho, b.v, pressure(b)});
    };
    const double never = std::numeric_limits<double>::infinity();
    if (!sc.middle && sc.model.boundary != Boundary::periodic) {
        try {
            const ExactRiemann e = riemann(sc.left, sc.right);
            if (exact_is_finite(e)) {
                const auto w = e.waves();
                const double left = sc.left.v - w.left_head, right = w.right_head - sc.right.v;
                // (0.9: a margin for the waves' width, a few h)
                return 0.9 * std::min(left > 0 ? (sc.x0 - sc.x_min) / left : never,
                                      right > 0 ? (sc.x_max - sc.x0) / right : never);
            }
        } catch (const std::exception&) {
            // vacuum between them: as below
        }
    }
    const auto rs = regions(sc);
    double fastest = 0, gap = never;
    for (const auto& r : rs) {
        fastest = std::max(fastest, std::abs(r.state.v) + std::sqrt(g * pressure(r.state) / r.state.rho));
        gap = std::min(gap, r.x_hi - r.x_lo);
    }
    for (std::size_t k = 0; k + 1 < rs.size(); ++k) {
        try {
            const ExactRiemann e = riemann(rs[k].state, rs[k + 1].state);
            if (!exact_is_finite(e)) continue;
            const auto w = e.waves();
            fastest = std::max({fastest, std::abs(w.left_head), std::abs(w.right_head)});
        } catch (const std::exception&) {
            // vacuum between them: the states' own speeds bound it
        }
    }
    return fastest > 0 ? gap / (2 * fastest) : never;
}

// Whether each state of the scene gets enough particles to be a scene.
bool enough_per_state(const Scene& sc) {
    const auto rs = regions(sc);
    const Lattice lat = lattice(rs, sc.n, sc.layout);
    for (const auto& r : rs)
        if (std::count_if(lat.x.begin(), lat.x.end(), [&](double x) { return x > r.x_lo && x <= r.x_hi; }) <
            min_particles_per_state)
            return false;
    return true;
}

}  // namespace

RunTimer::RunTimer(const Scene& sc, bool with_pilot)
    : steps_(estimate_run(sc)), n_(sc.n), t_end_(sc.t_end), max_steps_(sc.model.max_steps) {
    made_ = clock::now();
    cpu_made_ = thread_cpu_seconds();
    if (!with_pilot) return;
    Scene pilot = sc;
    pilot.n = std::clamp(sc.n / 2, 32, pilot_most);
    pilot.model.threads = 1;   // too few particles for a second thread
    if (pilot.n >= sc.n || !enough_per_state(pilot)) return;
    // A run of N particles to t is, while it is self-similar, the run of n
    // to t N / n magnified: the same steps, and the same particles between
    // the waves, where a step costs more. After that the flow is the same
    // at the same time at either N, and so the share of the particles
    // between waves. So the pilot runs to t_end N / n while it stays
    // self-similar, and to t_end at least.
    k_ = double(sc.n) / pilot.n;
    similar_ = std::min(sc.t_end * k_, self_similar_until(sc));
    pilot.t_end = std::max(sc.t_end, similar_);
    pilot.outputs = {pilot.t_end};
    double cpu_before = thread_cpu_seconds();
    struct OutOfTime {};
    try {
        run_scene(pilot, {}, [&](const Particles&, double time) {
            const double now = thread_cpu_seconds();
            pilot_cpu_.push_back(now - cpu_before);
            pilot_t_.push_back(time);
            cpu_before = now;
            if (long(pilot_t_.size()) >= pilot_steps || now - cpu_made_ > pilot_cpu_seconds) throw OutOfTime{};
        });
    } catch (const OutOfTime&) {
        // what it ran is what it tells
    } catch (const std::exception&) {
        pilot_cpu_.clear();   // a scene the pilot cannot run: none
    }
    if (pilot_cpu_.size() >= 4) pilot_n_ = pilot.n;   // else too few steps to tell anything
}

void RunTimer::start() {
    started_ = last_ = clock::now();
    cpu_last_ = thread_cpu_seconds();
    done_ = 0;
    ready_ = false;
    cpu_steps_.clear();
}

bool RunTimer::step_done() {
    if (ready_) return false;
    const double cpu = thread_cpu_seconds();
    last_ = clock::now();
    if (done_++ > 0) cpu_steps_.push_back(cpu - cpu_last_);
    cpu_last_ = cpu;
    double timed = 0;
    for (double s : cpu_steps_) timed += s;
    const double timed_steps = double(cpu_steps_.size());
    ready_ = (timed_steps >= 2 && timed >= 0.02) || (timed_steps >= 3 && timed_steps >= 0.02 * steps_.steps);
    return ready_;
}

RunTimer::Rest RunTimer::rest() const {
    Rest r{steps_.steps, 1.0};
    if (!pilot_n_) return r;
    const std::vector<double>&cpu = pilot_cpu_, &t = pilot_t_;
    // A pilot step's cost over an early one's (the median of its steps
    // after the first up to 2 %, three at least), less one: its excess, the
    // share of its particles that cost more, weighted by how much more.
    const std::size_t early = std::clamp<std::size_t>(cpu.size() / 50, 4, cpu.size());
    const double base = median(std::vector<double>(cpu.begin() + 1, cpu.begin() + long(early)));
    if (!(base > 0)) return r;
    const auto excess = [&](std::size_t s) { return s == 0 ? 0.0 : std::max(0.0, cpu[s] / base - 1.0); };
    // The run at N in steps, and in steps without excess: the pilot's steps
    // while self-similar, each one step at N with its excess shared by k
    // times the particles ...
    double steps = 0, cost = 0, t_at_n = 0;
    for (std::size_t s = 0; s < t.size() && t[s] <= similar_ * (1 + 1e-12); ++s) {
        steps += 1;
        cost += 1 + excess(s) / k_;
        t_at_n = t[s] / k_;
    }
    // ... then the flow at N is the pilot's at the same time, each pilot
    // step k steps at N with its excess; past the pilot's last time (it ran
    // out of time or broke down), estimate_run's steps with the excess of
    // its last quarter.
    if (t_at_n < t_end_) {
        double more = 0, weighted = 0;   // steps, and their excess
        for (std::size_t j = 1; j < t.size() && t_at_n < t_end_; ++j) {
            const double from = std::max(t_at_n, t[j - 1]), to = std::min(t[j], t_end_);
            if (to <= from) continue;
            const double part = k_ * (to - from) / (t[j] - t[j - 1]);   // of this pilot step, at N
            more += part;
            weighted += part * excess(j);
            t_at_n = to;
        }
        if (t_at_n < t_end_) {
            double late = 0;
            const std::size_t from = std::max<std::size_t>(1, t.size() * 3 / 4);
            for (std::size_t j = from; j < t.size(); ++j) late += excess(j);
            late /= double(t.size() - from);
            const double beyond = steps_.steps * (t_end_ - t_at_n) / t_end_;
            more += beyond;
            weighted += beyond * late;
        }
        steps += more;
        cost += more + weighted;
    }
    // The run was timed on its own first steps, whose particles between
    // waves are the pilot's steps' of the same numbers: their excess shared
    // by k times the particles.
    double timed = 0;
    const std::size_t to = std::clamp<std::size_t>(std::size_t(done_), 2, t.size());
    for (std::size_t j = 1; j < to; ++j) timed += excess(j) / k_;
    timed /= double(to - 1);
    return {steps, cost / steps / (1 + timed)};
}

RunEstimate RunTimer::estimate(bool run_over) const {
    RunEstimate e = steps_;
    const Rest r = rest();
    e.reaches_step_limit = r.steps > double(max_steps_);
    e.steps = std::min(r.steps, double(max_steps_));
    e.particle_steps = e.steps * n_;
    e.timed_steps = done_;
    e.run_over = run_over;
    e.pilot_n = pilot_n_;
    const clock::time_point now = done_ > 0 ? last_ : clock::now();
    const double so_far = std::chrono::duration<double>(now - started_).count();
    // The share of the CPU this thread had since the pilot began.
    const double wall = std::chrono::duration<double>(now - made_).count();
    const double share = wall > 0 ? std::clamp((cpu_last_ - cpu_made_) / wall, 0.05, 1.0) : 1.0;
    double step = 0;   // the wall time of a later step
    if (!cpu_steps_.empty()) step = median(cpu_steps_) * r.growth / share;
    else if (done_ > 0) step = so_far / double(done_) * r.growth;   // the first step alone: on the high side
    e.ns_per_particle_step = step / n_ * 1e9;
    e.seconds = so_far + (run_over ? 0.0 : std::max(0.0, e.steps - double(done_)) * step);
    return e;
}

std::pair<double, double> error_window(const Scene& sc, double t) {
    const bool moving = sc.model.boundary == Boundary::fixed;
    const double lo = sc.x_min + (moving ? sc.left.v * t : 0.0), hi = sc.x_max + (moving ? sc.right.v * t : 0.0);
    return {lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo)};
}

Run run_scene(const Scene& sc, const std::function<void(const Run&)>& at_output,
              const std::function<void(const Particles&, double)>& after_step) {
    return run_scene(sc, make_particles(sc), at_output, after_step);
}

Run run_scene(const Scene& sc, const Particles& start, const std::function<void(const Run&)>& at_output,
              const std::function<void(const Particles&, double)>& after_step) {
    Run run = sc.model.meshless_finite_mass() ? run_meshless(start, sc.model, sc.outputs, at_output, after_step)
                                              : run_leapfrog(start, sc.model, sc.outputs, at_output, after_step);
    if (run.why_stopped) *run.stopped += remedy(*run.why_stopped, sc.model);
    return run;
}

}  // namespace sph
