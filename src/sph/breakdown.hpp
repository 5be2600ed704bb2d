// Lesson 03: when the flow breaks down, what broke, where and when, as a
// value. Every integrator reports a breakdown this way (sph/integrate.hpp,
// sph/leapfrog.hpp), and what reads one (a scene's advice, a test) asks its
// kind; message() is the one sentence people read.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "sph/particles.hpp"

namespace sph {

struct Breakdown {
    enum class Kind {
        not_finite,            // a particle's x, v, eps, rho or P is not finite
        density_not_positive,  // rho <= 0
        energy_negative,       // eps < 0: more heat taken than there was
        crossed,               // a particle overtook its neighbour (interpenetration)
        out_of_order,          // the neighbour search met positions out of order
        no_smoothing_length,   // lesson 06's solve found no h for a particle
        failed,                // a step's own error, in its own words (`detail`): the lessons' solve for h
        step_limit,            // Model::max_steps steps taken before the end time
        step_collapsed,        // the time step at or below its floor, Model::dt_min
    };
    Kind kind = Kind::failed;

    // Where. particle counts the real particles from 0 (crossed: the right
    // one of the two; out_of_order: the index in the whole arrays, which is
    // all the neighbour search knows); x its position.
    long particle = -1;
    double x = 0.0;
    const char* quantity = "";   // not_finite: "x", "v", "eps", "rho" or "P"
    double value = 0.0;          // the value that failed the test
    double x_before = 0.0;       // out_of_order: the position of the particle before it

    // When: a state as it is (the check alone, or the clock as it stands for
    // step_limit and step_collapsed, which say t and step themselves); the
    // start of a run; a step of lesson 03's integrator; a step of the
    // leap-frog, which went back to the last good state it kept (t_good).
    enum class When { now, start, step, step_gone_back };
    When when = When::now;
    long step = 0;          // the step that broke (1 for the first); step_limit: the steps taken
    double t = 0.0;         // the time that step was to reach; step_limit, step_collapsed: the clock's
    double t_good = 0.0;    // step_gone_back: the time of the state the run went back to
    double dt = 0.0, dt_min = 0.0;   // step_collapsed: the step and its floor
    std::string detail = {};   // failed: the error's text

    std::string message() const;
};

// What the solver's steps throw when they cannot go on (the neighbour search
// finding particles out of order, the solve for h finding no root),
// carrying the diagnosis; a std::runtime_error whose what() is its message.
struct BrokeDown : std::runtime_error {
    Breakdown breakdown;
    explicit BrokeDown(const Breakdown& b) : std::runtime_error(b.message()), breakdown(b) {}
};

// What went wrong, or nothing: a value that is not finite, rho <= 0,
// eps < 0, or particles out of order (one overtook another). threads: as
// for the step (sph/parallel.hpp); the answer does not depend on them.
std::optional<Breakdown> breakdown(const Particles& p, int threads = 1);

// One step of an integrator, checked: runs step() on p, then breakdown(p).
// A step that throws (BrokeDown, or a lesson's own runtime_error) leaves p
// broken; the check names what broke if it can, else the error does. Both
// integrators take their steps through this.
template <class Step>
std::optional<Breakdown> checked_step(Particles& p, int threads, Step&& step) {
    try {
        step();
    } catch (const BrokeDown& e) {
        if (auto why = breakdown(p, threads)) return why;
        return e.breakdown;
    } catch (const std::runtime_error& e) {
        if (auto why = breakdown(p, threads)) return why;
        return Breakdown{.kind = Breakdown::Kind::failed, .detail = e.what()};
    }
    return breakdown(p, threads);
}

// What a run does first (the density of its start, its pairs), unchecked
// but for what it throws: the breakdown, at t = 0, if it throws one. Both
// integrators start through this.
template <class Start>
std::optional<Breakdown> at_start(Start&& start) {
    Breakdown b;
    try {
        start();
        return std::nullopt;
    } catch (const BrokeDown& e) {
        b = e.breakdown;
    } catch (const std::runtime_error& e) {
        b = Breakdown{.kind = Breakdown::Kind::failed, .detail = e.what()};
    }
    b.when = Breakdown::When::start;
    return b;
}

}  // namespace sph
