// Lesson 07 checks: the conductivity moves heat from hot to cold, conserves
// energy pair by pair, and removes the pressure blip at the contact.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "checks.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "figure_check.hpp"
#include "sph/conductivity.hpp"
#include "sph/errors.hpp"
#include "sph/forces.hpp"
#include "sph/integrate.hpp"
#include "sph/riemann.hpp"

namespace {

double blip(const sph::Run& r) {
    return sph::contact_pressure_blip(r.p, sph::exact_solution(sph::worksheet_tube, 1.4), r.t);
}

}  // namespace

TEST_SUITE("lesson07") {

TEST_CASE("heat flows from the hot side to the cold one, and the total is kept") {
    // Gas at rest, one density, eps stepping up at x = 0: a pressure step, so
    // the signal speed is not zero.
    sph::ShockTube tube = sph::worksheet_tube;
    tube.left = {0.5, 0.0, 1.0};
    tube.right = {0.5, 0.0, 2.0};
    sph::Model model{.energy = sph::EnergyEquation::pdv};
    sph::Particles p = sph::make_particles(tube, 200, model);
    // The lessons' own functions, as lesson 07 runs them.
    sph::Pairs pairs = sph::update_density(p, model, sph::plain_steps());
    sph::plain_forces(p, model, pairs, p.v);
    const sph::Array without = p.deps;
    model.conductivity = sph::price_conductivity;
    sph::plain_forces(p, model, pairs, p.v);
    const sph::Array heat = p.deps - without;
    double total = 0.0, scale = 0.0;
    for (sph::Index i = p.first; i < p.last; ++i) {
        if (p.x[i] < -0.01) CHECK(heat[i] >= 0.0);   // the cold side gains
        if (p.x[i] > 0.01) CHECK(heat[i] <= 0.0);    // the hot side loses
        total += p.m[i] * heat[i];
        scale += p.m[i] * std::abs(heat[i]);
    }
    CHECK(scale > 0.0);
    // Pairs with boundary particles are not counted by them (they are held),
    // but none is within reach of the step: the sum is round-off.
    CHECK(std::abs(total) < 1e-12 * scale);
}

TEST_CASE("the pressure blip at the contact, without and with conductivity, and L1 hardly moves") {
    // The claim: without, over 3 % (the effect is there to remove); with,
    // under 2 %, and at least five times smaller. Then the book's table
    // (lesson 07's page), to the figures it quotes: both blips and both L1.
    sph::Model conducting = sph::grad_h_model();
    conducting.conductivity = sph::price_conductivity;
    const sph::Run before = sph::run_worksheet_tube(sph::grad_h_model(), 1000, sph::Layout::equal_mass);
    const sph::Run after = sph::run_worksheet_tube(conducting, 1000, sph::Layout::equal_mass);
    CHECK(blip(before) > 0.03);
    CHECK(blip(after) < 0.02);
    CHECK(blip(after) < 0.2 * blip(before));
    CHECK_QUOTED(blip(before), 0.048, 2);
    CHECK_QUOTED(blip(after), 0.0050, 2);
    const auto exact = sph::exact_solution(sph::worksheet_tube, 1.4);
    CHECK_QUOTED(sph::l1_density_error(before.p, exact, before.t, -0.4, 0.4), 1.41e-3, 3);
    CHECK_QUOTED(sph::l1_density_error(after.p, exact, after.t, -0.4, 0.4), 1.42e-3, 3);
}

TEST_CASE("figures match the committed expected figures") {
    sph::test::check_lesson_figures();
}

}  // TEST_SUITE
