// Lesson 11 checks: the summed pressure on a uniform lattice, the pair force's
// conservation, the energy of a run, a contact in pressure balance kept
// level where the density-energy form does not keep it, the worksheet's
// errors against the exact solution, the fast path against the lesson's
// functions, and the lesson's figure and numbers.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "checks.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "figure_check.hpp"
#include "force_paths.hpp"
#include "sph/conserved.hpp"
#include "sph/errors.hpp"
#include "sph/forces.hpp"
#include "sph/integrate.hpp"
#include "sph/leapfrog.hpp"
#include "sph/riemann.hpp"

namespace {

using sph::test::largest;

// Every pressure-energy model the fast path is held to: each way of finding
// h, both kernels, no conductivity, Price's and the pressure-levelling one,
// with and without the viscosity switch.
std::vector<sph::Model> every_pressure_energy_model(sph::Boundary boundary) {
    std::vector<sph::Model> models;
    for (const auto smoothing : {sph::Smoothing::fixed, sph::Smoothing::adaptive, sph::Smoothing::grad_h})
        for (const auto kernel : {sph::Kernel::m4, sph::Kernel::wendland_c2})
            for (const auto form : {sph::ConductivityForm::price, sph::ConductivityForm::pressure_levelling})
                for (const double alpha_u : {0.0, 0.5})
                    for (const bool switched : {false, true}) {
                        if (alpha_u == 0.0 && form != sph::ConductivityForm::price) continue;   // the same model
                        sph::Model m = sph::pressure_energy_model();
                        m.boundary = boundary;
                        m.smoothing = smoothing;
                        m.kernel = kernel;
                        m.h_over_dx = kernel == sph::Kernel::m4 ? 1.5 : 3.0;
                        m.conductivity = {.alpha_u = alpha_u, .form = form};
                        m.viscosity_switch.on = switched;
                        models.push_back(m);
                    }
    return models;
}

using sph::test::describe;

// The worksheet's particles, moving and heated unevenly (lesson 03's
// disturbed state), with the lessons' functions.
sph::Particles disturbed(const sph::Model& model, sph::Layout layout) {
    sph::Particles p = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 300, layout), model);
    for (sph::Index i = p.first; i < p.last; ++i) {
        p.v[i] = 0.3 * std::sin(40.0 * p.x[i]) + 0.05 * std::sin(977.0 * double(i));
        p.eps[i] *= 1.0 + 0.2 * std::sin(31.0 * p.x[i]);
    }
    sph::update_density(p, model, sph::plain_steps());
    p.alpha = model.viscosity.alpha * (0.1 + 0.9 * (0.5 + 0.5 * (13.0 * p.x).sin()));
    return p;
}

// A contact in pressure balance on the worksheet's lattice: rho 1 | 0.25 at
// one spacing, so the masses jump 4:1, P = 1 on both sides, at rest.
constexpr sph::ShockTube balanced_contact{-0.5, 0.5, 0.0, {1.0, 0.0, 1.0 / 0.4}, {0.25, 0.0, 4.0 / 0.4}};

// The largest |P_i - 1| of the real particles: 0 for a contact that stays level.
double pressure_departure(const sph::Particles& p) {
    return (p.P.segment(p.first, p.real_count()) - 1.0).abs().maxCoeff();
}

}  // namespace

TEST_SUITE("lesson11") {

TEST_CASE("(Hopkins 2013, section 2.2.2) on a uniform lattice the summed P is (gamma - 1) rho eps, and h = m / rho") {
    // Which kind of check: any correct implementation. Where eps is the same
    // everywhere, sum_j (gamma - 1) m_j eps_j W_ij = (gamma - 1) eps rho_i
    // term by term: equal to round-off (1e-13, a sum of ~5 terms); and with
    // h from the pressure, h P = (gamma - 1) m eps gives h = m / rho, lesson
    // 06's h at eta = 1, to the solve's tolerance (pressure_h_tolerance, 1e-9).
    sph::ShockTube uniform = sph::worksheet_tube;
    uniform.right = uniform.left;
    for (const auto smoothing : {sph::Smoothing::fixed, sph::Smoothing::grad_h}) {
        sph::Model model = sph::pressure_energy_model();
        model.smoothing = smoothing;
        CAPTURE(sph::name(smoothing));
        sph::Particles p = sph::make_particles(uniform, 200, model);
        sph::update_density(p, model, sph::plain_steps());
        for (sph::Index i = p.first; i < p.last; ++i) {
            REQUIRE_RELATIVE(p.P[i], (model.gamma - 1.0) * p.rho[i] * p.eps[i], 1e-13);
            if (model.grad_h()) REQUIRE_RELATIVE(p.h[i], p.m[i] / p.rho[i], 2.0 * sph::pressure_h_tolerance);
        }
    }
}

TEST_CASE("(Hopkins 2013, section 2.2.2) the pair force is antisymmetric: momentum and energy are conserved to round-off") {
    // Which kind of check: any correct implementation. With no boundary
    // particles (held fixed, they push without being pushed), sum_i m_i a_i
    // and sum_i m_i (v_i a_i + deps_i) are sums of pair terms that cancel:
    // zero to 1e-13 of the sum of their magnitudes, for the lesson's
    // functions and the fast path, with every conductivity (it moves heat
    // between particles: what one loses the other gains).
    for (const auto layout : {sph::Layout::equal_spacing, sph::Layout::equal_mass})
        for (const sph::Model& model : every_pressure_energy_model(sph::Boundary::none)) {
            CAPTURE(describe(model, layout));
            const auto paths = sph::test::run_both_force_paths(disturbed(model, layout), model);
            for (const auto& [path, q] : {std::pair{"fast", &paths.fast}, std::pair{"plain", &paths.plain}}) {
                CAPTURE(path);
                const auto off = sph::test::imbalance(*q);
                REQUIRE(off.momentum <= 1e-13);
                REQUIRE(off.energy <= 1e-13);
            }
        }
}

TEST_CASE("a contact in pressure balance on the 4:1 lattice stays level with the summed pressure, not with rho eps") {
    // Which kind of check: any correct implementation. The test: a
    // contact at rest, P = 1 on both sides, masses 4:1 (N = 400, to t = 0.05,
    // both with lesson 06's h and the viscosity, no conductivity). The
    // density-energy form's first light particle sums a heavy neighbour into
    // its density, so its P = (gamma - 1) rho eps jumps (the message prints
    // by how much); it must stay above 0.1. The summed pressure is level by
    // construction (on the lattice h = x/P = dx and sum_j dx W_ij = 1):
    // allowed 1e-12, round-off over the run's steps with room (the message
    // prints the departure), which a blip of any physical size exceeds.
    sph::Model pe = sph::pressure_energy_model();
    pe.conductivity.alpha_u = 0.0;
    sph::Model de = pe;
    de.formulation = sph::Formulation::density_energy;
    const auto run = [](const sph::Model& model) {
        return sph::run_leapfrog(sph::make_particles(balanced_contact, 400, model), model, {0.05}, {}, {},
                                 sph::plain_steps());
    };
    const sph::Run level = run(pe), blipped = run(de);
    REQUIRE(!level.stopped);
    REQUIRE(!blipped.stopped);
    MESSAGE("largest |P - 1|: pressure-energy " << pressure_departure(level.p) << ", density-energy "
                                                << pressure_departure(blipped.p));
    CHECK(pressure_departure(level.p) <= 1e-12);
    CHECK(pressure_departure(blipped.p) > 0.1);
}

TEST_CASE("energy is conserved over the worksheet's run, and the blip is well under the default physics'") {
    // Which kind of check: any correct implementation, with bounds from what
    // the scheme is for. The worksheet's lattice (4:1 masses), N = 1000, to
    // t = 0.2, the lessons' measures (sph/errors.hpp: the blip within 0.03 of
    // the contact, L1 on [-0.4, 0.4]). Blip: issue 25's target, 5 %, and
    // under a quarter of the default physics' (the next case holds both
    // blips to the book). L1: a little above the default physics' (the
    // formulation spreads the contact's density a little more); allowed
    // 1.7e-3, just above the value the book quotes: the spike found L1 steps
    // up by more than that margin when the first light particle ends on the
    // other side of the exact contact (alpha_u 0.22 against 0.20), which this
    // bound catches. Total energy: the pair terms conserve it, the
    // leap-frog's time error does not quite (the message prints the drift);
    // allowed 1e-4, above what the spike found on every tube but LeBlanc's
    // (figures/hard_cases.md's energy column has the presets' at their N).
    const sph::Model model = sph::pressure_energy_model();
    sph::Particles first = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 1000,
                                                            sph::Layout::equal_spacing), model);
    sph::update_density(first, model, sph::plain_steps());
    const double E0 = sph::total_energy(first, first.v);
    const sph::Run run = sph::run_worksheet_tube(model, 1000, sph::Layout::equal_spacing);
    const sph::Run before = sph::run_worksheet_tube(sph::scene_default_model(), 1000, sph::Layout::equal_spacing);
    const double drift = std::abs(sph::total_energy(run.p, run.v) / E0 - 1.0);
    MESSAGE("energy drift " << drift);
    CHECK(drift <= 1e-4);
    const auto exact = sph::exact_solution(sph::worksheet_tube, model.gamma);
    const double blip = sph::contact_pressure_blip(run.p, exact, run.t);
    const double L1 = sph::l1_density_error(run.p, exact, run.t, -0.4, 0.4);
    MESSAGE("blip " << blip << ", L1 " << L1);
    CHECK(blip <= 0.05);
    CHECK(blip < 0.25 * sph::contact_pressure_blip(before.p, exact, before.t));
    CHECK(L1 <= 1.7e-3);
}

TEST_CASE("the numbers lesson 11 prints and the book quotes") {
    // Which kind of check: a project check (this implementation's numbers,
    // to the figures printed): both blips and both L1, as the book's lesson
    // 11 page (worksheet/11_pressure_energy.md) quotes them.
    const auto exact = sph::exact_solution(sph::worksheet_tube, 1.4);
    const sph::Run before = sph::run_worksheet_tube(sph::scene_default_model(), 1000, sph::Layout::equal_spacing);
    const sph::Run after = sph::run_worksheet_tube(sph::pressure_energy_model(), 1000, sph::Layout::equal_spacing);
    CHECK_QUOTED(sph::contact_pressure_blip(before.p, exact, before.t), 0.2333, 4);
    CHECK_QUOTED(sph::contact_pressure_blip(after.p, exact, after.t), 0.0473, 3);
    CHECK_QUOTED(sph::l1_density_error(before.p, exact, before.t, -0.4, 0.4), 1.296e-3, 4);
    CHECK_QUOTED(sph::l1_density_error(after.p, exact, after.t, -0.4, 0.4), 1.618e-3, 4);
}

TEST_CASE("the fast path equals the lesson's functions: the sums, h and the forces, for every pressure-energy model") {
    // Which kind of check: a project check (the solver's loops against the
    // lesson's definition). The same pair terms summed in another order:
    // a, deps to 1e-13 of their largest value (lesson 03's tolerance); the
    // solve for h from the summed pressure stops at the same tolerance from
    // first sums made in another order, so h, P, rho and Omega agree to
    // 1e-12 (lesson 06's); and a short run (to t = 0.01) to 1e-12 of each
    // quantity's largest value.
    double worst = 0.0;
    for (const auto layout : {sph::Layout::equal_spacing, sph::Layout::equal_mass})
        for (const sph::Model& model : every_pressure_energy_model(sph::Boundary::fixed)) {
            CAPTURE(describe(model, layout));
            sph::Particles start = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 300, layout), model);
            for (sph::Index i = start.first; i < start.last; ++i) start.eps[i] *= 1.0 + 0.2 * std::sin(31.0 * start.x[i]);
            sph::Particles fast = start, plain = start;
            sph::update_density(fast, model, sph::fast_steps());
            sph::update_density(plain, model, sph::plain_steps());
            for (const auto field : {&sph::Particles::h, &sph::Particles::P, &sph::Particles::rho, &sph::Particles::Omega,
                                     &sph::Particles::c_s}) {
                const double d = largest(fast.*field - plain.*field) / largest(plain.*field);
                REQUIRE(d <= 1e-12);
                worst = std::max(worst, d);
            }
            const auto paths = sph::test::run_both_force_paths(disturbed(model, layout), model);
            REQUIRE(largest(paths.plain.a) > 0.0);
            REQUIRE(paths.da <= 1e-13);
            REQUIRE(paths.de <= 1e-13);
            worst = std::max({worst, paths.da, paths.de});
            const sph::Run f = sph::run_leapfrog(start, model, {0.01}, {}, {}, sph::fast_steps());
            const sph::Run q = sph::run_leapfrog(start, model, {0.01}, {}, {}, sph::plain_steps());
            REQUIRE(f.steps == q.steps);
            for (const auto field : {&sph::Particles::x, &sph::Particles::eps, &sph::Particles::rho, &sph::Particles::P}) {
                const double d = largest(f.p.*field - q.p.*field) / largest(q.p.*field);
                REQUIRE(d <= 1e-12);
            }
        }
    MESSAGE("largest difference between the fast path and the lesson's functions: " << worst);
}

TEST_CASE("figures match the committed expected figures") {
    sph::test::check_lesson_figures();
}

}  // TEST_SUITE
