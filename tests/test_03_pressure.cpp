// Lesson 03 checks: the exact Riemann solver, the equation of state, the
// pressure force and energy equation of the pair loop.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "checks.hpp"
#include "course/worksheet_runs.hpp"
#include "figure_check.hpp"
#include "force_paths.hpp"
#include "lessons/03_pressure/pressure.hpp"
#include "sph/conserved.hpp"
#include "sph/eos.hpp"
#include "sph/errors.hpp"
#include "sph/forces.hpp"
#include "sph/integrate.hpp"
#include "sph/leapfrog.hpp"
#include "sph/model.hpp"
#include "sph/model_names.hpp"
#include "sph/particles.hpp"
#include "sph/riemann.hpp"
#include "sph/viscosity.hpp"

TEST_SUITE("lesson03") {

TEST_CASE("exact Riemann solver: Toro's tests 1-5") {
    // Toro's table 4.2 prints p* and u* with a fixed number of decimals; the
    // exact values lie within half a unit of the last printed one.
    struct Printed { double value, half_unit; };
    struct Case { sph::Primitive L, R; Printed p_star, u_star; };
    const Case cases[] = {
        {{1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, {0.30313, 5e-6}, {0.92745, 5e-6}},
        {{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, {0.00189, 5e-6}, {0.0, 0.0}},
        {{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, {460.894, 5e-4}, {19.5975, 5e-5}},
        {{1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, {46.0950, 5e-5}, {-6.19633, 5e-6}},
        {{5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, {1691.64, 5e-3}, {8.68975, 5e-6}},
    };
    for (const auto& c : cases) {
        const sph::ExactRiemann r(1.4, c.L, c.R);
        // Test 5's states are tests 3 and 4's star states, themselves printed
        // to six figures: their rounding moves the answer too. By how much is
        // measured here: each of the six inputs moved by half its last printed
        // unit, the changes of p* and u* added up.
        double p_slack = 0.0, u_slack = 0.0;
        if (&c == &cases[4]) {
            const double half_units[] = {5e-6, 5e-5, 5e-4, 5e-6, 5e-6, 5e-5};   // rho, u, p of each side
            for (int k = 0; k < 6; ++k) {
                sph::Primitive L = c.L, R = c.R;
                double* input[] = {&L.rho, &L.u, &L.p, &R.rho, &R.u, &R.p};
                *input[k] += half_units[k];
                const sph::ExactRiemann moved(1.4, L, R);
                p_slack += std::abs(moved.p_star() - r.p_star());
                u_slack += std::abs(moved.u_star() - r.u_star());
            }
            MESSAGE("test 5: the inputs' rounding moves p* by up to " << p_slack << " and u* by " << u_slack);
        }
        CHECK_ABSOLUTE(r.p_star(), c.p_star.value, c.p_star.half_unit + p_slack);
        if (c.u_star.value == 0.0) CHECK(std::abs(r.u_star()) < 1e-12);   // symmetric: zero to round-off
        else CHECK_ABSOLUTE(r.u_star(), c.u_star.value, c.u_star.half_unit + u_slack);
        CHECK(r.newton_iterations() < 10);
    }
    // Test 1's star densities (Toro's table 4.3, five decimals).
    const sph::ExactRiemann sod(1.4, {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1});
    CHECK_ABSOLUTE(sod.rho_star_left(), 0.42632, 5e-6);
    CHECK_ABSOLUTE(sod.rho_star_right(), 0.26557, 5e-6);
}

TEST_CASE("exact Riemann solver: the worksheet's problem") {
    // The worksheet notes give six decimals: half a unit of the last, 5e-7.
    const auto r = sph::exact_solution(sph::worksheet_tube, 1.4);
    CHECK_ABSOLUTE(r.p_star(), 0.429346, 5e-7);
    CHECK_ABSOLUTE(r.u_star(), 0.673103, 5e-7);
    CHECK_ABSOLUTE(r.rho_star_left(), 0.546663, 5e-7);
    CHECK_ABSOLUTE(r.rho_star_right(), 0.457328, 5e-7);
    // Wave positions at t = 0.2, to the notes' four decimals (5e-5 absolute).
    const auto w = r.waves();
    CHECK_ABSOLUTE(0.2 * w.left_head, -0.2366, 5e-5);
    CHECK_ABSOLUTE(0.2 * w.left_tail, -0.0751, 5e-5);
    CHECK_ABSOLUTE(0.2 * w.contact, 0.1346, 5e-5);
    CHECK_ABSOLUTE(w.right_head, 1.4847, 5e-5);
    // Sampling: the states on either side of each wave, and the fan's ends:
    // the star states exactly as the solver has them.
    const double t = 0.2;
    CHECK(r.sample(-0.3, t).rho == 1.0);
    CHECK(r.sample(0.0, t).rho == r.rho_star_left());
    CHECK(r.sample(0.2, t).rho == r.rho_star_right());
    CHECK(r.sample(0.35, t).rho == 0.25);
    CHECK_RELATIVE(r.sample(0.2, t).eps, r.p_star() / (0.4 * r.rho_star_right()), 1e-15);
    // The fan joins its neighbours continuously: 1e-9 inside it, u differs
    // from the outer states by the fan's slope times 1e-9 / t, ~1e-8.
    CHECK(std::abs(r.sample(w.left_head * t + 1e-9, t).u) < 1e-7);
    CHECK_ABSOLUTE(r.sample(w.left_tail * t - 1e-9, t).u, r.u_star(), 1e-7);
    // The interface position is a parameter: shifting it shifts the solution.
    const sph::ExactRiemann shifted(1.4, {1.0, 0.0, 1.0}, {0.25, 0.0, 0.1795}, 0.1);
    CHECK(shifted.sample(0.3, t).rho == r.sample(0.2, t).rho);
    // t = 0 is the initial step.
    CHECK(r.sample(-1e-9, 0.0).rho == 1.0);
    CHECK(r.sample(1e-9, 0.0).rho == 0.25);
}

TEST_CASE("exact Riemann solver: vacuum and bad states give clear errors") {
    CHECK_THROWS_WITH_AS(sph::ExactRiemann(1.4, {1.0, -10.0, 0.4}, {1.0, 10.0, 0.4}),
                         doctest::Contains("generate vacuum"), std::domain_error);
    CHECK_THROWS_AS(sph::ExactRiemann(1.4, {-1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}), std::invalid_argument);
    CHECK_THROWS_AS(sph::ExactRiemann(1.0, {1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}), std::invalid_argument);
}

TEST_CASE("(6), (5) pressure and sound speed of known states") {
    // The lesson's own functions; two or three roundings each: 1e-15 relative.
    CHECK_RELATIVE(sph::plain::pressure(1.4, 1.0, 2.5), 1.0, 1e-15);
    CHECK_RELATIVE(sph::plain::pressure(1.4, 0.25, 1.795), 0.1795, 1e-15);
    CHECK_RELATIVE(sph::plain::sound_speed(1.4, 1.0, 1.0), std::sqrt(1.4), 1e-15);
    // Eq. (5) in its long form, (gamma-1) eps + P/rho^2 (gamma-1) rho, is the same number.
    const double rho = 0.25, eps = 1.795, P = 0.4 * rho * eps;
    CHECK_RELATIVE(sph::plain::sound_speed(1.4, rho, P), std::sqrt(0.4 * eps + P / (rho * rho) * 0.4 * rho), 1e-15);
    // The solver's (src/sph/eos.hpp, for its vector loops) are the same numbers.
    for (const double r : {0.01, 0.25, 1.0, 7.5})
        for (const double e : {0.1, 1.795, 2500.0}) {
            CHECK(sph::pressure_from_density_energy(1.4, r, e) == sph::plain::pressure(1.4, r, e));
            const double p = sph::plain::pressure(1.4, r, e);
            CHECK(sph::sound_speed(1.4, r, p) == sph::plain::sound_speed(1.4, r, p));
        }
}

TEST_CASE("(8), (12) each pair's forces are equal and opposite: momentum to round-off") {
    // The lesson's own functions (lessons/03_pressure/pressure.cpp), as the
    // lesson runs them. No boundary particles, so nothing outside the pair
    // loop acts: sum m a is a sum of +-terms that cancel, to round-off of the
    // largest term (m |a| ~ 1e-3 x 1e2): 1e-14 absolute.
    const sph::Model model{.boundary = sph::Boundary::none};
    const sph::Steps& steps = sph::plain_steps();
    auto p = sph::make_particles(sph::worksheet_tube, 400, model);
    auto pairs = sph::update_density(p, model, steps);
    p.v = sph::Array::LinSpaced(p.size(), -0.3, 0.2).sin();   // any velocities
    sph::plain_forces(p, model, pairs, p.v);
    CHECK(std::abs((p.m * p.a).sum()) < 1e-14);
    CHECK((p.m * p.a.abs()).maxCoeff() > 1e-2);   // the forces are not trivially zero
    // And over 20 symplectic Euler steps the momentum does not change.
    const double before = sph::total_momentum(p, p.v);
    const auto run = sph::run_symplectic_euler(p, model, 1e-4, 2e-3, steps);
    CHECK_FALSE(run.stopped);
    CHECK(run.steps == 20);
    CHECK(std::abs(sph::total_momentum(run.p, run.p.v) - before) < 1e-14);
}

TEST_CASE("(8) a uniform state has zero interior acceleration") {
    // Uniform lattice and state with boundary particles: every pair force is
    // cancelled by its mirror image; what is left is round-off of terms
    // m P/rho^2 dW ~ 1e-3 x 1 x 1e5 = 1e2 per pair, so 1e-10 absolute.
    const sph::ShockTube uniform{-0.5, 0.5, 0.0, {1.0, 0.0, 2.5}, {1.0, 0.0, 2.5}};
    const sph::Model model;
    auto p = sph::make_particles(uniform, 500, model);
    auto pairs = sph::update_density(p, model, sph::plain_steps());
    sph::plain_forces(p, model, pairs, p.v);
    CHECK(p.a.abs().maxCoeff() < 1e-10);
    CHECK(p.deps.abs().maxCoeff() == 0.0);   // v = 0: no work, exactly
}

TEST_CASE("without viscosity the run stops cleanly and says why") {
    const sph::Model model;   // lesson 03's: no viscosity
    const sph::Steps& steps = sph::plain_steps();   // as the lesson runs it
    auto p = sph::make_particles(sph::worksheet_tube, 1000, model);
    sph::update_density(p, model, steps);
    const auto run = sph::run_symplectic_euler(p, model, sph::cfl_time_step(p, model.cfl), 0.2, steps);
    REQUIRE(run.stopped);
    CHECK(run.stopped->find("crossed") != std::string::npos);
    CHECK(run.t < 0.01);
    CHECK_FALSE(sph::breakdown(run.p).has_value());   // the run ends in the last good state
    // Where and when it breaks (the pair that crosses, the step), and the L1
    // on [-0.4, 0.4] of the last good state, as the lesson's run gives them:
    // a project guard (the L1 to three figures: half a unit of the last, 5e-7).
    CHECK(run.steps == 7);
    CHECK(run.stopped->find("step 8") != std::string::npos);
    CHECK(run.stopped->find("particles 501 and 502") != std::string::npos);
    REQUIRE(run.why_stopped);   // the same, as the typed value
    CHECK(run.why_stopped->kind == sph::Breakdown::Kind::crossed);
    CHECK(run.why_stopped->particle == 502);
    CHECK(run.why_stopped->step == 8);
    CHECK(*run.stopped == run.why_stopped->message());
    CHECK_ABSOLUTE(sph::l1_density_error(run.p, sph::exact_solution(sph::worksheet_tube, 1.4), run.t, -0.4, 0.4),
                   7.41e-4, 5e-7);
}

TEST_CASE("breakdown() names each kind of failure, for a particle anywhere") {
    // Every kind of bad value, put in the first, a middle and the last real
    // particle in turn (the quick whole-array test must not miss the ends),
    // must be reported with its particle; the good state must not be.
    const auto good = sph::make_particles(sph::worksheet_tube, 200, sph::Model{});
    REQUIRE_FALSE(sph::breakdown(good).has_value());
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    using Kind = sph::Breakdown::Kind;
    struct Case { sph::Array sph::Particles::*field; double value; const char* says; Kind kind; };
    const Case cases[] = {{&sph::Particles::x, nan, "x = nan", Kind::not_finite},
                          {&sph::Particles::v, inf, "v = inf", Kind::not_finite},
                          {&sph::Particles::v, -inf, "v = -inf", Kind::not_finite},
                          {&sph::Particles::eps, nan, "eps = nan", Kind::not_finite},
                          {&sph::Particles::P, inf, "P = inf", Kind::not_finite},
                          {&sph::Particles::rho, 0.0, "rho = 0 <= 0", Kind::density_not_positive},
                          {&sph::Particles::rho, -1.0, "rho = -1", Kind::density_not_positive},
                          {&sph::Particles::eps, -1e-3, "eps = -0.001", Kind::energy_negative}};
    for (const sph::Index i : {good.first, (good.first + good.last) / 2, good.last - 1})
        for (const auto& c : cases) {
            auto p = good;
            (p.*c.field)[i] = c.value;
            const auto why = sph::breakdown(p);
            REQUIRE(why.has_value());
            const std::string says = why->message();
            CHECK_MESSAGE(says.find(c.says) != std::string::npos, says);
            CHECK_MESSAGE(says.find("particle " + std::to_string(i - good.first)) != std::string::npos, says);
            CHECK(why->kind == c.kind);
            CHECK(why->particle == long(i - good.first));
        }
    auto crossed = good;
    std::swap(crossed.x[good.last - 2], crossed.x[good.last - 1]);
    const auto why = sph::breakdown(crossed);
    REQUIRE(why.has_value());
    CHECK(why->message().find("crossed") != std::string::npos);
    CHECK(why->kind == Kind::crossed);
    CHECK(why->particle == long(good.last - 1 - good.first));
}

TEST_CASE("a breakdown's message says each kind, where and when, as it always has") {
    // A project check: the sentences as the runs, the book and the scenes'
    // advice have printed them, character for character, made from the
    // typed value (what broke, where, when).
    using sph::Breakdown;
    using Kind = Breakdown::Kind;
    using When = Breakdown::When;
    const auto says = [](Breakdown b) { return b.message(); };
    CHECK(says({.kind = Kind::not_finite, .particle = 3, .quantity = "v", .value = -INFINITY}) ==
          "particle 3: v = -inf is not finite");
    CHECK(says({.kind = Kind::density_not_positive, .particle = 0, .value = -1.0}) == "particle 0: rho = -1 <= 0");
    CHECK(says({.kind = Kind::energy_negative, .particle = 7, .x = 0.25, .value = -1e-3}) ==
          "particle 7 at x = 0.2500: eps = -0.001 < 0 (more heat taken than there was)");
    CHECK(says({.kind = Kind::crossed, .particle = 502, .x = 0.0012345}) ==
          "particles 501 and 502 at x = 0.0012 crossed (interpenetration)");
    CHECK(says({.kind = Kind::out_of_order, .particle = 2, .x = 0.5, .x_before = 1.0}) ==
          "particles out of order: x[2] = 0.500000 < x[1] = 1.000000");
    CHECK(says({.kind = Kind::no_smoothing_length, .particle = 4}) ==
          "particle 4: no smoothing length satisfies h = eta m / rho");
    CHECK(says({.kind = Kind::failed, .detail = "its own words"}) == "its own words");
    CHECK(says({.kind = Kind::step_limit, .step = 475, .t = 0.125}) == "stopped at t = 0.125 after 475 steps (the step limit)");
    CHECK(says({.kind = Kind::step_collapsed, .t = 0.5, .dt = 1e-5, .dt_min = 1e-4}) ==
          "at t = 0.5 the time step fell to 1e-05, below its floor 0.0001");
    const Breakdown crossed{.kind = Kind::crossed, .particle = 502, .x = 0.0012345};
    Breakdown b = crossed;
    b.when = When::start;
    CHECK(says(b) == "at t = 0: particles 501 and 502 at x = 0.0012 crossed (interpenetration)");
    b.when = When::step;
    b.step = 8;
    b.t = 0.0034;
    CHECK(says(b) == "broke down in step 8, at t = 0.0034: particles 501 and 502 at x = 0.0012 crossed (interpenetration)");
    b.when = When::step_gone_back;
    b.t_good = 0.003;
    CHECK(says(b) == "broke down in step 8, at t = 0.0034 (last good state: t = 0.003): particles 501 and 502 at x = "
                     "0.0012 crossed (interpenetration)");
}

// Every combination of the model's switches that the force loops know:
// the particle layout (one h, or two), how h is found, the kernel, the energy
// equation, the viscosity, the switch and the conductivity.
std::vector<sph::Model> every_force_model(sph::Boundary boundary) {
    std::vector<sph::Model> models;
    for (const auto smoothing : {sph::Smoothing::fixed, sph::Smoothing::adaptive, sph::Smoothing::grad_h})
        for (const auto kernel : {sph::Kernel::m4, sph::Kernel::wendland_c2})
            for (const auto energy : {sph::EnergyEquation::symmetric, sph::EnergyEquation::pdv})
                for (const bool viscous : {false, true})
                    for (const bool switched : {false, true})
                        for (const double alpha_u : {0.0, 1.0}) {
                            sph::Model m;
                            m.boundary = boundary;
                            m.smoothing = smoothing;
                            m.kernel = kernel;
                            m.h_over_dx = kernel == sph::Kernel::m4 ? 1.5 : 3.0;
                            m.energy = energy;
                            if (viscous) m.viscosity = sph::monaghan_viscosity;
                            m.viscosity_switch.on = switched;
                            m.conductivity.alpha_u = alpha_u;
                            models.push_back(m);
                        }
    return models;
}

// The worksheet's particles (either layout) at t = 0 with the model's h and
// density, moving and heated unevenly so that pairs approach and recede and
// conduct, and each particle its own alpha_i.
sph::Particles disturbed(const sph::Model& model, sph::Layout layout) {
    sph::Particles p = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 300, layout), model);
    for (sph::Index i = p.first; i < p.last; ++i) {
        p.v[i] = 0.3 * std::sin(40.0 * p.x[i]) + 0.05 * std::sin(977.0 * double(i));
        p.eps[i] *= 1.0 + 0.2 * std::sin(31.0 * p.x[i]);
    }
    sph::update_density(p, model);
    // alpha_i anywhere in the switch's range [alpha_min, alpha] (all zero
    // without viscosity).
    p.alpha = model.viscosity.alpha * (0.1 + 0.9 * (0.5 + 0.5 * (13.0 * p.x).sin()));
    return p;
}

using sph::test::largest;

TEST_CASE("(8), (12) every fast force path equals the lessons' plain sums, for every combination of the model's switches") {
    // The fast paths add the same pair terms as the lessons' functions put
    // together (sph::plain_forces), offset by offset instead of pair by
    // pair, the kernel without branches and Pi_ij with one division instead
    // of two: a, deps and div v agree to round-off, 1e-13 of the largest
    // value of each (a single term is ~1e-16 of itself off; a particle sums
    // ~10 of them, each at most ~100 times the result where forces cancel).
    int compared = 0;
    double worst = 0.0;   // the largest difference seen, as a fraction of its tolerance's scale
    for (const auto layout : {sph::Layout::equal_spacing, sph::Layout::equal_mass})
        for (const sph::Model& model : every_force_model(sph::Boundary::fixed)) {
            CAPTURE(sph::test::describe(model, layout));
            const auto paths = sph::test::run_both_force_paths(disturbed(model, layout), model);
            const sph::Particles& fast = paths.fast;
            const sph::Particles& plain = paths.plain;
            REQUIRE(largest(plain.a) > 0.0);
            REQUIRE(paths.da <= 1e-13);
            REQUIRE(paths.de <= 1e-13);
            worst = std::max({worst, paths.da, paths.de});
            // The divergence is what the switch needs, and the paths for
            // lessons 06-09 give it.
            if (model.viscosity_switch.on) {
                const auto real = [&](const sph::Array& q) { return q.segment(fast.first, fast.real_count()); };
                const double dd = largest(real(fast.div_v) - real(plain.div_v)) / largest(real(plain.div_v));
                REQUIRE(dd <= 1e-13);
                worst = std::max(worst, dd);
            }
            ++compared;
        }
    CHECK(compared == 2 * 96);
    MESSAGE("largest difference between the fast paths and the lessons' sums: " << worst << " of the largest value");
}

TEST_CASE("(8), (12) the pair sums conserve energy: sum_i m_i (v_i a_i + deps_i/dt) = 0, for every force variant") {
    // Without boundary particles (held fixed, they would do work that is
    // not counted), the rate of change of the total energy is a sum over
    // pairs of terms that cancel exactly: zero to round-off, 1e-13 of the
    // sum of the magnitudes of the terms. Both the fast path and the
    // lessons' plain sums. (A one-sided heating or a misplaced factor 1/2
    // breaks it by the size of the terms.)
    double worst = 0.0;
    for (const auto layout : {sph::Layout::equal_spacing, sph::Layout::equal_mass})
        for (const sph::Model& model : every_force_model(sph::Boundary::none)) {
            CAPTURE(sph::test::describe(model, layout));
            sph::Particles p = disturbed(model, layout);
            sph::Pairs pairs = sph::find_pairs(p.x, p.h);
            for (const bool plain : {false, true}) {
                if (plain) sph::plain_forces(p, model, pairs, p.v);
                else sph::compute_forces(p, model, pairs, p.v);
                const sph::Array power = p.m * (p.v * p.a + p.deps);
                const double scale = (p.m * ((p.v * p.a).abs() + p.deps.abs())).sum();
                REQUIRE(scale > 0.0);
                CAPTURE(plain);
                REQUIRE(std::abs(power.sum()) <= 1e-13 * scale);
                worst = std::max(worst, std::abs(power.sum()) / scale);
            }
        }
    MESSAGE("largest energy rate: " << worst << " of the sum of its terms' magnitudes");
}

// ---------------------------------------------------------------------------
// Every field of Model, one at a time. A project check that guards the
// project rather than the physics: an option added to Model and forgotten by
// a fast path (the choice of force loop in sph/forces.cpp, Model::
// worksheet_forces_suffice) makes that path ignore it; the lessons' plain
// sums, which do it, then differ from it. The list of options below is held
// to Model itself, so that a field added later fails the check until it is
// switched on here.

// A switch without a default names every enumerator; made an error here, an
// enumerator added to one of Model's enums stops this file compiling until
// it is named below. every_value() lists the enumerators from the switch.
#pragma GCC diagnostic push
#pragma GCC diagnostic error "-Wswitch"
bool named(sph::Kernel e) {
    switch (e) { case sph::Kernel::m4: case sph::Kernel::wendland_c2: return true; }
    return false;
}
bool named(sph::Smoothing e) {
    switch (e) {
        case sph::Smoothing::fixed: case sph::Smoothing::adaptive: case sph::Smoothing::lagged: case sph::Smoothing::grad_h:
            return true;
    }
    return false;
}
bool named(sph::Boundary e) {
    switch (e) {
        case sph::Boundary::none: case sph::Boundary::fixed: case sph::Boundary::reflecting: case sph::Boundary::periodic:
            return true;
    }
    return false;
}
bool named(sph::EnergyEquation e) {
    switch (e) { case sph::EnergyEquation::symmetric: case sph::EnergyEquation::pdv: return true; }
    return false;
}
bool named(sph::TimeStep e) {
    switch (e) { case sph::TimeStep::sound: case sph::TimeStep::signal: return true; }
    return false;
}
bool named(sph::EnergyUpdate e) {
    switch (e) { case sph::EnergyUpdate::euler: case sph::EnergyUpdate::trapezoid: return true; }
    return false;
}
bool named(sph::Scheme e) {
    switch (e) { case sph::Scheme::sph: case sph::Scheme::gsph: case sph::Scheme::mfm: return true; }
    return false;
}
bool named(sph::Faces e) {
    switch (e) { case sph::Faces::nearest: case sph::Faces::kernel: return true; }
    return false;
}
bool named(sph::Formulation e) {
    switch (e) { case sph::Formulation::density_energy: case sph::Formulation::pressure_energy: return true; }
    return false;
}
bool named(sph::ConductivityForm e) {
    switch (e) { case sph::ConductivityForm::price: case sph::ConductivityForm::pressure_levelling: return true; }
    return false;
}
bool named(sph::RiemannSolver e) {
    switch (e) {
        case sph::RiemannSolver::exact: case sph::RiemannSolver::hllc: case sph::RiemannSolver::two_rarefaction: return true;
    }
    return false;
}
#pragma GCC diagnostic pop

// The enumerators of E as text (their numbers): Model's enums number theirs
// from 0 without gaps, far fewer than 64.
template <class E>
std::set<std::string> every_value() {
    std::set<std::string> values;
    for (int k = 0; k < 64; ++k)
        if (named(E(k))) values.insert(std::to_string(k));
    return values;
}

// Calls f(name, value) for every field of m, the parts' fields one by one.
// A structured binding must name every field of its struct: a field added
// to Model or to one of its parts stops this compiling until it is named
// here (and then the test fails until an option below changes it).
#define SPH_FIELD_(prefix, x) f(prefix #x, x)
template <class F>
void for_each_field(const sph::Model& m, F f) {
    const auto& [h_over_dx, boundary, gamma, viscosity, time_step, cfl, energy_update, energy, smoothing, conductivity,
                 viscosity_switch, kernel, scheme, godunov, formulation, meshless, max_steps, dt_min, threads] = m;
    const auto& [alpha, beta, eta2_over_h2] = viscosity;
    const auto& [alpha_u, form] = conductivity;
    const auto& [on, alpha_min, sigma] = viscosity_switch;
    const auto& [solver, order, sph_in_rarefactions] = godunov;
    const auto& [faces] = meshless;
    SPH_FIELD_("", h_over_dx), SPH_FIELD_("", boundary), SPH_FIELD_("", gamma), SPH_FIELD_("viscosity.", alpha),
        SPH_FIELD_("viscosity.", beta), SPH_FIELD_("viscosity.", eta2_over_h2), SPH_FIELD_("", time_step),
        SPH_FIELD_("", cfl), SPH_FIELD_("", energy_update), SPH_FIELD_("", energy), SPH_FIELD_("", smoothing),
        SPH_FIELD_("conductivity.", alpha_u), SPH_FIELD_("conductivity.", form), SPH_FIELD_("viscosity_switch.", on),
        SPH_FIELD_("viscosity_switch.", alpha_min), SPH_FIELD_("viscosity_switch.", sigma), SPH_FIELD_("", kernel),
        SPH_FIELD_("", scheme), SPH_FIELD_("godunov.", solver), SPH_FIELD_("godunov.", order),
        SPH_FIELD_("godunov.", sph_in_rarefactions), SPH_FIELD_("", formulation), SPH_FIELD_("meshless.", faces),
        SPH_FIELD_("", max_steps), SPH_FIELD_("", dt_min),
        SPH_FIELD_("", threads);
}
#undef SPH_FIELD_

// Every field's value as text (an enum's by its number, a double to the last bit).
std::map<std::string, std::string> field_values(const sph::Model& m) {
    std::map<std::string, std::string> values;
    for_each_field(m, [&](const char* name, const auto& value) {
        using T = std::decay_t<decltype(value)>;
        std::ostringstream s;
        s.precision(17);
        if constexpr (std::is_enum_v<T>) s << int(value);
        else s << value;
        values[name] = s.str();
    });
    return values;
}

// The enumerators each enum field can take, by field name.
std::map<std::string, std::set<std::string>> enum_fields() {
    std::map<std::string, std::set<std::string>> fields;
    for_each_field(sph::Model{}, [&](const char* name, const auto& value) {
        using T = std::decay_t<decltype(value)>;
        if constexpr (std::is_enum_v<T>) fields[name] = every_value<T>();
    });
    return fields;
}

// One option switched on: `change` from `base` (the worksheet's model, or
// it with what the option needs first: the switch needs the switch on to
// have an alpha_min, a Riemann solver needs Godunov SPH), one field.
struct Option {
    const char* what;
    std::function<void(sph::Model&)> change;
    std::function<void(sph::Model&)> base = [](sph::Model&) {};
};

std::vector<Option> every_option() {
    using namespace sph;
    const auto switch_on = [](Model& m) { m.viscosity_switch.on = true; };
    const auto gsph = [](Model& m) { m.scheme = Scheme::gsph; };
    const auto mfm = [](Model& m) { m.scheme = Scheme::mfm; };
    return {
        {"h = 1.5 dx", [](Model& m) { m.h_over_dx = 1.5; }},
        {"no boundary particles", [](Model& m) { m.boundary = Boundary::none; }},
        {"reflecting ends", [](Model& m) { m.boundary = Boundary::reflecting; }},
        {"periodic ends", [](Model& m) { m.boundary = Boundary::periodic; }},
        {"gamma = 5/3", [](Model& m) { m.gamma = 5.0 / 3.0; }},
        {"alpha = 0.5", [](Model& m) { m.viscosity.alpha = 0.5; }},
        {"beta = 1", [](Model& m) { m.viscosity.beta = 1.0; }},
        {"no viscosity (beta = 0 after alpha = 0)", [](Model& m) { m.viscosity.beta = 0.0; },
         [](Model& m) { m.viscosity.alpha = 0.0; }},
        {"eta^2/h^2 = 0.04", [](Model& m) { m.viscosity.eta2_over_h2 = 0.04; }},
        {"the signal time step", [](Model& m) { m.time_step = TimeStep::signal; }},
        {"CFL 0.1", [](Model& m) { m.cfl = 0.1; }},
        {"the trapezoid energy update", [](Model& m) { m.energy_update = EnergyUpdate::trapezoid; }},
        {"the P dV energy", [](Model& m) { m.energy = EnergyEquation::pdv; }},
        {"adaptive h", [](Model& m) { m.smoothing = Smoothing::adaptive; }},
        {"lagged adaptive h", [](Model& m) { m.smoothing = Smoothing::lagged; }},
        {"grad-h", [](Model& m) { m.smoothing = Smoothing::grad_h; }},
        {"conductivity", [](Model& m) { m.conductivity.alpha_u = 1.0; }},
        {"the viscosity switch", switch_on},
        {"the switch's alpha_min = 0.3", [](Model& m) { m.viscosity_switch.alpha_min = 0.3; }, switch_on},
        {"the switch's sigma = 0.2", [](Model& m) { m.viscosity_switch.sigma = 0.2; }, switch_on},
        {"Wendland C2", [](Model& m) { m.kernel = Kernel::wendland_c2; }},
        {"Godunov SPH", gsph},
        {"Godunov SPH, HLLC", [](Model& m) { m.godunov.solver = RiemannSolver::hllc; }, gsph},
        {"Godunov SPH, two rarefactions", [](Model& m) { m.godunov.solver = RiemannSolver::two_rarefaction; }, gsph},
        {"Godunov SPH, first order", [](Model& m) { m.godunov.order = 1; }, gsph},
        {"Godunov SPH, lesson 06's pair in two rarefactions",
         [](Model& m) { m.godunov.sph_in_rarefactions = true; }, gsph},
        {"meshless finite mass (lesson 12)", mfm},
        {"meshless finite mass, kernel faces", [](Model& m) { m.meshless.faces = Faces::kernel; }, mfm},
        {"pressure-energy (lesson 11)", [](Model& m) { m.formulation = Formulation::pressure_energy; }},
        {"pressure-energy with h from the pressure", [](Model& m) { m.formulation = Formulation::pressure_energy; },
         [](Model& m) { m.smoothing = Smoothing::grad_h; m.energy = EnergyEquation::pdv; }},
        {"the pressure-levelling conductivity", [](Model& m) { m.conductivity.form = ConductivityForm::pressure_levelling; },
         [](Model& m) { m.conductivity.alpha_u = 1.0; }},
        {"a step limit of 3", [](Model& m) { m.max_steps = 3; }},
        {"a floor under the time step above it", [](Model& m) { m.dt_min = 0.01; }},
        {"two threads", [](Model& m) { m.threads = 2; }},
    };
}

TEST_CASE("every field of Model, switched on one at a time from the worksheet's model: the fast path does it as the lessons' sums do") {
    // Which kind of check: a project check, a guard for the code rather
    // than the physics. For each option, the forces at a disturbed state
    // (fast path against the lessons' plain sums, the tolerances of the
    // tests above: 1e-13, and 1e-12 for Godunov SPH, whose exact solver
    // stops its Newton loop at 1e-12) and a short run, fast steps against
    // plain steps, to t = 0.01 (a few steps at N = 300).
    const sph::Model worksheet = sph::worksheet_model();
    const auto worksheet_values = field_values(worksheet);
    std::map<std::string, std::set<std::string>> seen;   // the values each field took
    for (const auto& [name, value] : worksheet_values) seen[name].insert(value);
    double worst_forces = 0.0, worst_run = 0.0;
    for (const Option& option : every_option()) {
        CAPTURE(std::string(option.what));
        sph::Model base = worksheet;
        option.base(base);
        sph::Model model = base;
        option.change(model);
        // One field at a time: the option changes one field of its base.
        const auto before = field_values(base), after = field_values(model);
        std::vector<std::string> changed;
        for (const auto& [name, value] : after)
            if (before.at(name) != value) changed.push_back(name);
        REQUIRE(changed.size() == 1);
        for (const auto& [name, value] : after) seen[name].insert(value);
        CAPTURE(model.worksheet_forces_suffice());   // which loop the fast path ran
        if (model.meshless_finite_mass()) {
            // Lesson 12's scheme has its own step (sph/meshless.hpp): its
            // parts at one state, and the same short run both ways, held as
            // tests/test_12_meshless.cpp holds them (1e-12 of each quantity's
            // largest value: the same terms summed in another order, and
            // HLLC's, which both take, differ in the last bits only).
            const sph::Particles start = sph::make_particles(sph::worksheet_tube, 300, model);
            const auto parts = sph::test::run_both_meshless_paths(start, model, 1e-4);
            for (const double d : {parts.geometry, parts.slopes, parts.half_step, parts.momentum, parts.energy, parts.volume})
                REQUIRE(d <= 1e-12);
            const sph::Run fast = sph::run_meshless(start, model, {0.01}, {}, {}, sph::fast_meshless_steps());
            const sph::Run plain = sph::run_meshless(start, model, {0.01}, {}, {}, sph::plain_meshless_steps());
            REQUIRE_FALSE(fast.stopped);
            REQUIRE(fast.steps == plain.steps);
            for (const auto field : {&sph::Particles::x, &sph::Particles::v, &sph::Particles::eps, &sph::Particles::rho})
                REQUIRE(largest(fast.p.*field - plain.p.*field) <= 1e-12 * largest(plain.p.*field));
            continue;
        }

        const double force_tolerance = model.godunov_sph() ? 1e-12 : 1e-13;
        const auto paths = sph::test::run_both_force_paths(disturbed(model, sph::Layout::equal_spacing), model);
        REQUIRE(largest(paths.plain.a) > 0.0);
        REQUIRE(paths.da <= force_tolerance);
        REQUIRE(paths.de <= force_tolerance);
        worst_forces = std::max({worst_forces, paths.da / force_tolerance, paths.de / force_tolerance});

        // The whole step: density and h, forces, the switch, the time step,
        // the energy update and the guards. Each step's parts agree as
        // above, and lesson 06's solve to 1e-12 (tests/test_06_adaptive_h.cpp);
        // the few steps add dt times those differences: 1e-12 of each
        // quantity's largest value (the closing message prints how close the
        // runs come, as a fraction of their tolerance).
        // Lesson 11's pressure-levelling conductivity switches: its eps
        // term only where eps_i - eps_j and P_i - P_j agree in sign, with
        // the signal speed sqrt(|P_i - P_j| / rho_ij), and all of it off
        // between approaching particles. Where P is level a round-off
        // difference d in P_i - P_j flips the first and moves the pair's
        // heat by ~sqrt(d), not ~d, so its runs part further than the others'
        // (the closing message prints the largest), though its forces at one
        // state agree to 1e-13, as above; allowed 1e-11, ten times the others'.
        const double run_tolerance = model.conducts() && model.levels_pressure() ? 1e-11 : 1e-12;
        const sph::Particles start = sph::make_particles(sph::worksheet_tube, 300, model);
        const sph::Run fast = sph::run_leapfrog(start, model, {0.01}, {}, {}, sph::fast_steps());
        const sph::Run plain = sph::run_leapfrog(start, model, {0.01}, {}, {}, sph::plain_steps());
        REQUIRE(fast.stopped == plain.stopped);
        REQUIRE(fast.steps == plain.steps);
        REQUIRE(fast.p.size() == plain.p.size());
        for (const auto field : {&sph::Particles::x, &sph::Particles::v, &sph::Particles::eps, &sph::Particles::rho,
                                 &sph::Particles::h}) {
            const double scale = largest(plain.p.*field);   // 0 for v where a run stops before its first step
            const double d = largest(fast.p.*field - plain.p.*field) / (scale > 0.0 ? scale : 1.0);
            REQUIRE(d <= run_tolerance);
            worst_run = std::max(worst_run, d / run_tolerance);
        }
    }
    // The options cover the model: every field changed by one of them, and
    // every enumerator of every enum taken.
    const auto enums = enum_fields();
    for (const auto& [name, values] : seen) {
        CAPTURE(name);
        CHECK(values.size() >= 2);
        if (enums.count(name)) CHECK(values == enums.at(name));
    }
    MESSAGE("largest difference, as a fraction of its tolerance: forces " << worst_forces << ", runs " << worst_run);
}

TEST_CASE("every enumerator of Model has a name of its own (sph/model_names.hpp)") {
    // Guards the project: the names a scene file chooses by and messages
    // print. The switches above name every enumerator (an added one stops
    // this file compiling until it is named there); one without a name in
    // model_names.hpp, or two with the same, fail here.
    for_each_field(sph::Model{}, [&](const char* field, const auto& value) {
        using T = std::decay_t<decltype(value)>;
        if constexpr (std::is_enum_v<T>) {
            CAPTURE(field);
            std::set<std::string> seen;
            for (int k = 0; k < 64; ++k)
                if (named(T(k))) {
                    CAPTURE(k);
                    const std::string n = sph::name(T(k));
                    CHECK(n != "?");
                    CHECK(seen.insert(n).second);
                }
            CHECK(seen.size() == sph::names(T{}).size());
        }
    });
}

TEST_CASE("figures match the committed expected figures") {
    sph::test::check_lesson_figures();
}

}  // TEST_SUITE
