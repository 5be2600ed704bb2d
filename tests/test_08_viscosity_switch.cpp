// Lesson 08 checks: the switch keeps alpha_i in its range, raises it at the
// shock and lets it decay elsewhere, and the solution is the better for it.
#include <doctest/doctest.h>

#include <cmath>

#include "checks.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "figure_check.hpp"
#include "lessons/08_viscosity_switch/viscosity_switch.hpp"
#include "sph/errors.hpp"
#include "sph/riemann.hpp"
#include "sph/viscosity_switch.hpp"

namespace {

sph::Run run(bool switched) {
    sph::Model model = sph::grad_h_model();
    model.viscosity_switch.on = switched;
    return sph::run_worksheet_tube(model, 1000, sph::Layout::equal_mass);
}

}  // namespace

TEST_SUITE("lesson08") {

TEST_CASE("the implicit step: alpha relaxes to alpha_min at rest and rises under compression, within its range") {
    // The lesson's step (lessons/08_viscosity_switch/viscosity_switch.cpp)
    // and the solver's (src/sph/viscosity_switch.cpp), each.
    using Update = void (*)(sph::Particles&, const sph::Model&, double);
    for (const Update update : {Update(sph::plain::update_viscosity_switch), Update(sph::update_viscosity_switch)}) {
        CAPTURE(update == Update(sph::plain::update_viscosity_switch) ? "the lesson's" : "the solver's");
        sph::Model model = sph::worksheet_model();
        model.viscosity_switch.on = true;   // alpha in [0.1, 1]
        sph::Particles p = sph::make_particles(sph::worksheet_tube, 100, model);
        p.c_s.setConstant(1.0);
        sph::start_viscosity_switch(p, model);
        CHECK(p.alpha[p.first] == 1.0);
        // At rest: after many decay times alpha is alpha_min; any dt stays in range.
        for (double dt : {1e-4, 1.0, 1e6}) {
            sph::Particles q = p;
            q.div_v.setZero();
            for (int k = 0; k < 50; ++k) update(q, model, dt);
            for (sph::Index i = q.first; i < q.last; ++i) {
                REQUIRE(q.alpha[i] >= 0.1 - 1e-15);
                REQUIRE(q.alpha[i] <= 1.0);
            }
            // With dt = 1 each step leaves (alpha - 0.1) / 6 of the excess (tau =
            // h / (sigma c) = 0.2): after 50 steps it is alpha_min to round-off.
            if (dt >= 1.0) CHECK_RELATIVE(q.alpha[q.first], 0.1, 1e-14);
        }
        // Compressed hard (div v = -1e6 / s): back up towards alpha_max.
        sph::Particles q = p;
        q.alpha.setConstant(0.1);
        q.div_v.setConstant(-1e6);
        update(q, model, 1e-5);
        CHECK(q.alpha[q.first] > 0.9);
        CHECK(q.alpha[q.first] <= 1.0);
    }
}

TEST_CASE("the solver's switch step is the lesson's") {
    // The same implicit step on particles with alpha, div v, c_s and h all
    // varying: one division and a few operations each, 1e-15 of alpha.
    sph::Model model = sph::worksheet_model();
    model.viscosity_switch.on = true;
    sph::Particles p = sph::make_particles(sph::worksheet_tube, 200, model);
    for (sph::Index i = 0; i < p.size(); ++i) {
        p.alpha[i] = 0.1 + 0.9 * (0.5 + 0.5 * std::sin(7.0 * i));
        p.div_v[i] = 300.0 * std::sin(3.1 * i);
        p.c_s[i] = 1.0 + 0.3 * std::cos(1.7 * i);
        p.h[i] *= 1.0 + 0.2 * std::sin(0.9 * i);
    }
    sph::Particles fast = p, plain = p;
    for (const double dt : {1e-4, 3e-3}) {
        sph::update_viscosity_switch(fast, model, dt);
        sph::plain::update_viscosity_switch(plain, model, dt);
    }
    for (sph::Index i = 0; i < p.size(); ++i) REQUIRE_RELATIVE(fast.alpha[i], plain.alpha[i], 1e-15);
    CHECK((fast.alpha - p.alpha).abs().maxCoeff() > 0.1);   // the steps did something
}

TEST_CASE("in the run, alpha_i is high at the shock and alpha_min on the plateaus, and the error falls") {
    const auto exact = sph::exact_solution(sph::worksheet_tube, 1.4);
    const sph::Run plain = run(false), with = run(true);
    const double shock = exact.waves().right_head * with.t;
    double at_shock = 0.0, plateau = 0.0;
    for (sph::Index i = with.p.first; i < with.p.last; ++i) {
        const double x = with.p.x[i], a = with.p.alpha[i];
        REQUIRE(a >= 0.1 - 1e-12);
        REQUIRE(a <= 1.0);
        if (std::abs(x - shock) < 0.01) at_shock = std::max(at_shock, a);
        if (x > -0.05 && x < 0.1) plateau = std::max(plateau, a);
    }
    // The claim: high at the shock, alpha_min on the plateau, and a smaller
    // error. Then the book's numbers (lesson 08's page), to the figures it
    // quotes: alpha_i at the shock and its largest on the plateau; L1 with
    // alpha = 1 and with the switch.
    CHECK(at_shock > 0.3);
    CHECK(plateau < 0.11);
    const double L1_plain = sph::l1_density_error(plain.p, exact, plain.t, -0.4, 0.4);
    const double L1_with = sph::l1_density_error(with.p, exact, with.t, -0.4, 0.4);
    CHECK(L1_with < 0.95 * L1_plain);
    CHECK_QUOTED(at_shock, 0.42, 2);
    CHECK_QUOTED(plateau, 0.102, 3);
    CHECK_QUOTED(L1_plain, 1.41e-3, 3);
    CHECK_QUOTED(L1_with, 1.26e-3, 3);
}

TEST_CASE("figures match the committed expected figures") {
    sph::test::check_lesson_figures();
}

}  // TEST_SUITE
