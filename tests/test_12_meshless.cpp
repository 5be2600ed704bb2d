// Lesson 12 checks: meshless finite mass, its nearest faces and its kernel
// faces. The fast path against the lesson's functions (project), what every
// correct version of the lesson's equations meets (learner: conservation,
// exactness on a uniform and a linear state, a face's area on a lattice,
// the error against the exact solution), and the runs the book quotes
// (project).
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "checks.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "figure_check.hpp"
#include "force_paths.hpp"
#include "lessons/12_meshless/meshless.hpp"
#include "sph/conserved.hpp"
#include "sph/errors.hpp"
#include "sph/finite_volume.hpp"
#include "sph/meshless.hpp"
#include "sph/models.hpp"

namespace {

using sph::test::largest;

sph::Model with_faces(sph::Faces faces) {
    sph::Model m = sph::meshless_model();
    m.meshless.faces = faces;
    if (faces == sph::Faces::kernel) m.cfl = sph::kernel_faces_cfl;
    return m;
}

// Every meshless model the tests compare: each form of the faces, each
// solver, each order, each boundary a scene may have.
std::vector<sph::Model> every_meshless_model() {
    std::vector<sph::Model> models;
    for (const auto faces : {sph::Faces::nearest, sph::Faces::kernel})
        for (const auto solver : {sph::RiemannSolver::exact, sph::RiemannSolver::hllc, sph::RiemannSolver::two_rarefaction})
            for (const int order : {1, 2})
                for (const auto boundary : {sph::Boundary::fixed, sph::Boundary::reflecting, sph::Boundary::periodic}) {
                    sph::Model m = with_faces(faces);
                    m.godunov.solver = solver;
                    m.godunov.order = order;
                    m.boundary = boundary;
                    models.push_back(m);
                }
    return models;
}

std::string describe(const sph::Model& m) { return sph::test::describe(m, sph::Layout::equal_mass); }

// The worksheet's equal-mass particles at t = 0, moving and heated unevenly,
// so that every face has a Riemann problem of its own.
sph::Particles disturbed(const sph::Model& model, int n = 300) {
    sph::Particles p = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), n, sph::Layout::equal_mass), model);
    for (sph::Index i = p.first; i < p.last; ++i) {
        p.v[i] = 0.3 * std::sin(40.0 * p.x[i]) + 0.05 * std::sin(977.0 * double(i));
        p.eps[i] *= 1.0 + 0.2 * std::sin(31.0 * p.x[i]);
    }
    return p;
}

// A ring of one gas, disturbed the same way: no end takes or gives anything.
sph::Particles disturbed_ring(sph::Model& model, int n = 300) {
    model.boundary = sph::Boundary::periodic;
    const sph::GasState gas{0.8, 0.2, 1.7};
    const sph::ShockTube ring{-0.5, 0.5, 0.0, gas, gas};
    sph::Particles p = sph::make_particles(ring, n, model);
    for (sph::Index i = p.first; i < p.last; ++i) {
        p.v[i] += 0.3 * std::sin(6.0 * M_PI * p.x[i]) + 0.05 * std::sin(977.0 * double(i));
        p.eps[i] *= 1.0 + 0.2 * std::sin(4.0 * M_PI * p.x[i]);
    }
    return p;
}

double l1(const sph::Run& r) {
    const auto exact = sph::exact_solution(sph::worksheet_tube, 1.4);
    return sph::l1_density_error(r.p, exact, r.t, -0.4, 0.4);
}

sph::Run worksheet_run(const sph::Model& model, int n, const sph::MeshlessSteps& steps = sph::plain_meshless_steps()) {
    const sph::Particles start = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), n, sph::Layout::equal_mass), model);
    const sph::Run run = sph::run_meshless(start, model, sph::worksheet_times, {}, {}, steps);
    REQUIRE_FALSE(run.stopped);
    return run;
}

}  // namespace

TEST_SUITE("lesson12") {

TEST_CASE("(12.2)-(12.11): the fast path equals the lesson's functions, for every form, solver, order and boundary") {
    // A project check. At one disturbed state, each part of a step by both
    // paths from the same inputs: the kernel form's volumes, the slopes, the
    // half step and the face rates, to 1e-12 of each quantity's largest value
    // (the same terms, summed in another order, and a slope as a product with
    // 1/dx rather than a quotient: the last bits); the exact solver's Newton
    // loop stops at 1e-12 and may stop one step apart. Then a run of a dozen
    // steps both ways to t = 0.01: the same steps, and x, v, eps, rho to
    // 1e-11 of their largest values (a dozen steps of those differences).
    double worst = 0.0;
    for (const sph::Model& model : every_meshless_model()) {
        CAPTURE(describe(model));
        const sph::Particles start = disturbed(model);
        const auto parts = sph::test::run_both_meshless_paths(start, model, 2e-4);
        REQUIRE(largest(parts.plain.f.dmom) > 0.0);
        for (const double d : {parts.geometry, parts.slopes, parts.half_step, parts.momentum, parts.energy, parts.volume}) {
            REQUIRE(d <= 1e-12);
            worst = std::max(worst, d);
        }
        const sph::Run fast = sph::run_meshless(start, model, {0.01}, {}, {}, sph::fast_meshless_steps());
        const sph::Run plain = sph::run_meshless(start, model, {0.01}, {}, {}, sph::plain_meshless_steps());
        REQUIRE(fast.stopped == plain.stopped);
        REQUIRE(fast.steps == plain.steps);
        REQUIRE(fast.steps >= 5);
        REQUIRE(fast.p.size() == plain.p.size());
        for (const auto field : {&sph::Particles::x, &sph::Particles::v, &sph::Particles::eps, &sph::Particles::rho}) {
            const double d = largest(fast.p.*field - plain.p.*field) / largest(plain.p.*field);
            REQUIRE(d <= 1e-11);
            worst = std::max(worst, d);
        }
    }
    MESSAGE("largest difference between the fast path and the lesson's functions: " << worst << " of the largest value");
}

TEST_CASE("(12.5), (12.11): the faces conserve momentum and energy, face by face, to round-off") {
    // A learner check: any correct version of the face fluxes gives each
    // face's momentum P* and energy P* v* to one particle and takes them from
    // the other. On a ring nothing enters at the ends, so the real
    // particles' rates sum to zero: |sum d(m v)/dt| and |sum dE/dt| under
    // 1e-13 of the sums of their magnitudes (round-off in a few hundred
    // terms; a flux given to one side and not the other, or a face area that
    // is not odd in i <-> j, leaves a whole term). Mass never changes (its
    // sum to 1e-14: the ring turns, and the sum is made in another order). Then
    // a run on the ring to t = 0.05: the totals to 1e-12 (each step adds
    // round-off of the order of the step's terms).
    for (const auto faces : {sph::Faces::nearest, sph::Faces::kernel}) {
        sph::Model model = with_faces(faces);
        const sph::Particles start = disturbed_ring(model);
        CAPTURE(describe(model));
        const auto parts = sph::test::run_both_meshless_paths(start, model, 2e-4);
        const sph::Index a = parts.p.first, n = parts.p.real_count();
        const auto& f = parts.plain.f;
        REQUIRE(f.dmom.segment(a, n).abs().sum() > 0.0);
        CHECK(std::abs(f.dmom.segment(a, n).sum()) <= 1e-13 * f.dmom.segment(a, n).abs().sum());
        CHECK(std::abs(f.dE.segment(a, n).sum()) <= 1e-13 * f.dE.segment(a, n).abs().sum());
        const sph::Run run = sph::run_meshless(start, model, {0.05}, {}, {}, sph::plain_meshless_steps());
        REQUIRE_FALSE(run.stopped);
        REQUIRE(run.steps >= 20);
        const double M0 = start.m.segment(start.first, start.real_count()).sum();
        CHECK_RELATIVE(run.p.m.segment(run.p.first, run.p.real_count()).sum(), M0, 1e-14);   // (in another order on the ring)
        const double p0 = sph::total_momentum(start, start.v), E0 = sph::total_energy(start, start.v);
        const double scale = (start.m * start.v.abs()).segment(start.first, start.real_count()).sum();
        CHECK(std::abs(sph::total_momentum(run.p, run.v) - p0) <= 1e-12 * scale);
        CHECK_RELATIVE(sph::total_energy(run.p, run.v), E0, 1e-12);
    }
}

TEST_CASE("(12.1)-(12.11): a uniform moving gas stays uniform, on a ring, in both forms") {
    // A learner check: in one gas moving as a whole every face's P* is P and
    // v* is v, the rates vanish and every cell keeps its state (and, nearest,
    // its volume); after 60 steps or more (t = 0.25, once round the ring at
    // the sound speed) rho, v and eps to 1e-12 of their values. A
    // slope or a half step of the wrong sign does nothing here, the rates'
    // balance does.
    for (const auto faces : {sph::Faces::nearest, sph::Faces::kernel}) {
        sph::Model model = with_faces(faces);
        model.boundary = sph::Boundary::periodic;
        const sph::GasState gas{0.8, 0.5, 1.7};
        const sph::ShockTube ring{-0.5, 0.5, 0.0, gas, gas};
        const sph::Run run = sph::run_meshless(sph::make_particles(ring, 200, model), model, {0.25}, {}, {},
                                               sph::plain_meshless_steps());
        REQUIRE_FALSE(run.stopped);
        REQUIRE(run.steps >= 60);
        for (sph::Index i = run.p.first; i < run.p.last; ++i) {
            REQUIRE_RELATIVE(run.p.rho[i], gas.rho, 1e-12);
            REQUIRE_RELATIVE(run.v[i], gas.v, 1e-12);
            REQUIRE_RELATIVE(run.p.eps[i], gas.eps, 1e-12);
        }
    }
}

TEST_CASE("(12.2), (12.9): the slopes of a linear state are its gradient, in both forms") {
    // A learner check: rho, v and P linear in x on the worksheet's lattice
    // (equal spacing); the one-sided differences agree, and MC keeps them;
    // the kernel form's gradient is exact for a linear q by construction of
    // E_i. Each interior particle's slope to 1e-10 of the gradient (the
    // differences of nearby values lose a few digits), and the limiter keeps
    // it (nothing to limit where q is linear).
    sph::Model model = with_faces(sph::Faces::kernel);
    sph::Particles p = sph::make_particles(sph::worksheet_tube, 200, model);
    for (sph::Index i = 0; i < p.size(); ++i) {
        p.rho[i] = 1.0 + 0.5 * p.x[i];
        p.v[i] = 0.3 - 0.2 * p.x[i];
        p.P[i] = 2.0 + 0.7 * p.x[i];
    }
    sph::CellSlopes near;
    sph::plain::nearest_slopes(p, near);
    sph::MeshlessWork w;
    sph::Particles q = p;   // its volumes and h from its spacing, with the linear state kept
    q.rho = q.m / (q.x[1] - q.x[0]);
    sph::refresh_meshless(q, model, w, sph::plain_meshless_steps(), 0.0, true);
    sph::Particles linear = p;
    linear.h = q.h;
    sph::CellSlopes kernel;
    sph::plain::kernel_gradients(linear, sph::pair_list(w.pairs, q.x, q.h), sph::plain::W, w.g, kernel);
    for (sph::Index i = p.first + 3; i < p.last - 3; ++i) {
        CAPTURE(i);
        for (const auto& s : {near, kernel}) {
            REQUIRE_RELATIVE(s.rho[i], 0.5, 1e-10);
            REQUIRE_RELATIVE(s.v[i], -0.2, 1e-10);
            REQUIRE_RELATIVE(s.P[i], 0.7, 1e-10);
        }
    }
}

TEST_CASE("(12.8), (12.10): on an even lattice with h = m/rho the kernel's faces are the nearest faces") {
    // A learner check: at h = 1 spacing the M4 kernel reaches the two
    // neighbours (its support 2h ends at the second), V_i = 1/omega_i is the
    // spacing, and A_ij = 1 for neighbours: the nearest form's faces, to
    // 1e-12 (the lattice's positions are exact to the last bits only).
    sph::Model model = with_faces(sph::Faces::kernel);
    model.boundary = sph::Boundary::periodic;
    const sph::GasState gas{1.0, 0.0, 1.0};
    sph::Particles p = sph::make_particles(sph::ShockTube{-0.5, 0.5, 0.0, gas, gas}, 100, model);
    sph::MeshlessWork w;
    sph::refresh_meshless(p, model, w, sph::plain_meshless_steps(), 0.0, true);
    const double dx = 0.01;
    int faces = 0;
    for (const auto [i, j] : sph::pair_list(w.pairs, p.x, p.h)) {
        if (!p.is_real(i) || !p.is_real(j)) continue;
        CAPTURE(i);
        CAPTURE(j);
        const double A_ij = sph::plain::face_area(p, w.g, i, j, sph::plain::W);
        if (j == i + 1) {
            REQUIRE_RELATIVE(A_ij, 1.0, 1e-12);
            ++faces;
        } else {
            REQUIRE(std::abs(A_ij) <= 1e-12);
        }
        REQUIRE_RELATIVE(1.0 / w.g.omega[i], dx, 1e-12);
    }
    CHECK(faces == 99);
}

TEST_CASE("the worksheet at N = 1000: the error, the contact and the energy, in both forms") {
    // Learner checks, what a correct version of the lesson's functions
    // meets: L1(rho) on [-0.4, 0.4] at t = 0.2 within 10 % above the
    // reference's (nearest 4.049e-4, kernel 1.121e-3; the run at first order,
    // a slope of the wrong sign or a half step that is missing give several
    // times that, and a more cautious limiter such as minmod more, so each
    // fails); nearest faces keep the
    // contact within two particles and its pressure within 0.1 % of p*
    // (each cell keeps its mass, and no face lets any through); the ends at
    // rest do no work, so the total energy stays to 1e-13. Project checks:
    // the book's numbers, to the figures it quotes.
    const auto exact = sph::exact_solution(sph::worksheet_tube, 1.4);
    for (const auto faces : {sph::Faces::nearest, sph::Faces::kernel}) {
        const sph::Model model = with_faces(faces);
        CAPTURE(describe(model));
        const sph::Run run = worksheet_run(model, 1000);
        const bool nearest = faces == sph::Faces::nearest;
        CHECK(l1(run) <= 1.1 * (nearest ? 4.049e-4 : 1.121e-3));
        CHECK_QUOTED(l1(run), nearest ? 4.049e-4 : 1.121e-3, 4);
        CHECK(run.steps == (nearest ? 475 : 988));
        const double blip = sph::contact_pressure_blip(run.p, exact, run.t);
        if (nearest) CHECK(blip < 1e-3);
        else CHECK(blip < 0.02);
        const sph::Particles start = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 1000,
                                                                      sph::Layout::equal_mass), model);
        CHECK_RELATIVE(sph::total_energy(run.p, run.v), sph::total_energy(start, start.v), 1e-13);
    }
}

TEST_CASE("nearest faces converge at first order in N to L1 <= 1e-4 at N = 4000") {
    // A learner check (the lesson's functions) and a project check (the
    // number the book quotes, 9.585e-5, and its steps): each doubling of N
    // from 1000 halves the error within 10 % (order 0.86 to 1.14; a scheme
    // that smears the contact over more particles as N grows does not).
    const sph::Model model = with_faces(sph::Faces::nearest);
    const double e1000 = l1(worksheet_run(model, 1000)), e2000 = l1(worksheet_run(model, 2000));
    const sph::Run r4000 = worksheet_run(model, 4000);
    const double e4000 = l1(r4000);
    for (const double order : {std::log2(e1000 / e2000), std::log2(e2000 / e4000)}) {
        CHECK(order >= 0.86);
        CHECK(order <= 1.14);
    }
    CHECK(e4000 <= 1e-4);
    CHECK_QUOTED(e4000, 9.585e-5, 4);
    CHECK(r4000.steps == 1894);
}

TEST_CASE("a cell turned inside out is a breakdown, and a tube without ends is refused") {
    // A project check of the guards: a face that runs past the next one
    // leaves a cell of negative volume (rho <= 0), which the step's check
    // names; with no particle beyond an end a cell has one face, and the
    // scheme says so before it starts.
    sph::Model model = with_faces(sph::Faces::nearest);
    model.cfl = 1.0;
    const sph::ShockTube slam{-0.5, 0.5, 0.0, {1.0, 50.0, 1e-3}, {1.0, -50.0, 1e-3}};
    sph::Particles p = sph::make_particles(slam, 100, model);
    sph::MeshlessWork w;
    sph::refresh_meshless(p, model, w, sph::fast_meshless_steps(), 0.0, true);
    const auto why = sph::meshless_step(p, model, w, 1.0, sph::fast_meshless_steps());   // far longer than (12.7)'s
    REQUIRE(why);
    CHECK((why->kind == sph::Breakdown::Kind::density_not_positive || why->kind == sph::Breakdown::Kind::crossed ||
           why->kind == sph::Breakdown::Kind::energy_negative));
    sph::Model open = model;
    open.boundary = sph::Boundary::none;
    const sph::Run run = sph::run_meshless(sph::make_particles(slam, 100, open), open, {0.1});
    REQUIRE(run.stopped);
    CHECK(run.stopped->find("needs ends") != std::string::npos);
}

TEST_CASE("the reference line: Eulerian MUSCL-Hancock on a uniform grid (sph/finite_volume.hpp)") {
    // Project checks of `sph bench`'s reference. A face between equal
    // states passes that state's flux, by either solver, to 1e-14; the
    // worksheet's tube at N = 1000, whose ends stay at rest, keeps its mass
    // and energy to 1e-13 (each face's flux leaves one cell and enters the
    // next; the end faces pass no mass and no energy); its L1 and steps as
    // the book quotes them; the exact solver's fluxes no worse than HLLC's
    // and within a fifth of its L1 (the two part only where a face's edges
    // straddle a jump, where HLLC's wave speeds are estimates).
    for (const auto solver : {sph::RiemannSolver::hllc, sph::RiemannSolver::exact}) {
        const sph::Primitive q{0.7, 0.3, 1.9};
        const sph::ConservedFlux F = sph::face_flux(solver, 1.4, q, q);
        const double E = q.p / 0.4 + 0.5 * q.rho * q.u * q.u;
        CHECK_RELATIVE(F.mass, q.rho * q.u, 1e-14);
        CHECK_RELATIVE(F.momentum, q.rho * q.u * q.u + q.p, 1e-14);
        CHECK_RELATIVE(F.energy, (E + q.p) * q.u, 1e-14);
    }
    const auto regions = sph::regions(sph::worksheet_tube);
    const sph::Run hllc = sph::run_finite_volume(regions, 1000, 1.4, 0.8, sph::worksheet_times);
    const sph::Run exact = sph::run_finite_volume(regions, 1000, 1.4, 0.8, sph::worksheet_times, sph::RiemannSolver::exact);
    REQUIRE_FALSE(hllc.stopped);
    REQUIRE_FALSE(exact.stopped);
    const auto mass = [](const sph::Run& r) { return r.p.m.sum(); };
    const auto energy = [](const sph::Run& r) { return sph::total_energy(r.p, r.v); };
    const sph::Particles start = sph::make_particles(sph::worksheet_tube, 1000, sph::worksheet_model());   // the same cells
    CHECK_RELATIVE(mass(hllc), start.m.segment(start.first, start.real_count()).sum(), 1e-13);
    CHECK_RELATIVE(energy(hllc), sph::total_energy(start, start.v), 1e-13);
    CHECK_QUOTED(l1(hllc), 4.743e-4, 4);
    CHECK(hllc.steps == 457);
    CHECK(l1(exact) <= l1(hllc));
    CHECK(l1(exact) >= 0.8 * l1(hllc));
}

TEST_CASE("figures match the committed expected figures") {
    sph::test::check_lesson_figures();
}

}  // TEST_SUITE
