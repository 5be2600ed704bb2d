// Lesson 07 checks: the conductivity moves heat from hot to cold, conserves
// energy pair by pair, and removes the pressure blip at the contact.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "figure_check.hpp"
#include "sph/errors.hpp"
#include "sph/forces.hpp"
#include "sph/integrate.hpp"
#include "scene/scene.hpp"
#include "scene/scene_run.hpp"

namespace {

double blip(const sph::SceneRun& r) {
    return sph::contact_pressure_blip(r.p, sph::exact_solution(sph::worksheet_tube), r.t);
}

}  // namespace

TEST_SUITE("lesson07") {

TEST_CASE("heat flows from the hot side to the cold one, and the total is kept") {
    // Gas at rest, one density, eps stepping up at x = 0: a pressure step, so
    // the signal speed is not zero.
    sph::ShockTube tube = sph::worksheet_tube;
    tube.left = {0.5, 0.0, 1.0};
    tube.right = {0.5, 0.0, 2.0};
    sph::Particles p = sph::make_particles(tube, 200, 2.0, sph::Boundary::fixed);
    sph::Pairs pairs = sph::update_density(p, 1.4);
    sph::compute_forces(p, pairs, p.v, sph::no_viscosity, sph::EnergyEquation::pdv);
    const sph::Array plain = p.deps;
    sph::compute_forces(p, pairs, p.v, sph::no_viscosity, sph::EnergyEquation::pdv, sph::price_conductivity);
    const sph::Array heat = p.deps - plain;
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

TEST_CASE("the pressure blip at the contact: measured 4.8 % without, 0.5 % with (N = 1000)") {
    // Bounds: without, over 3 % (the effect is there to remove); with, under
    // the 2 %, and at least five times smaller.
    sph::SceneOverrides o;
    o.n = 1000;
    o.set = sph::grad_h_options;
    const sph::SceneRun before = sph::run_scene(sph::load_scene("worksheet", o));
    o.set.push_back("physics.conductivity=1");
    const sph::SceneRun after = sph::run_scene(sph::load_scene("worksheet", o));
    REQUIRE_FALSE(before.stopped);
    REQUIRE_FALSE(after.stopped);
    CHECK(blip(before) > 0.03);
    CHECK(blip(after) < 0.02);
    CHECK(blip(after) < 0.2 * blip(before));
}

TEST_CASE("lesson 07's figure matches the expected one") {
    sph::test::check_lesson_figures(SPH_LESSON_EXECUTABLE, "lesson07", {"lesson07_conductivity.png"});
}

}  // TEST_SUITE
