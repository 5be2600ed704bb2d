// Lesson 10 checks: the approximate Riemann solvers against the exact one,
// the Godunov pair force (conservation, its limit for equal states, the fast
// path against the reference), a uniform state, and the runs the book quotes.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "checks.hpp"
#include "course/worksheet_runs.hpp"
#include "figure_check.hpp"
#include "force_paths.hpp"
#include "sph/density.hpp"
#include "sph/errors.hpp"
#include "sph/forces.hpp"
#include "sph/godunov.hpp"
#include "sph/leapfrog.hpp"
#include "sph/riemann_solvers.hpp"

namespace {

// Toro's tests 1-5 (his Table 4.1, gamma 1.4) and his p* (Table 4.2, to the
// figures he prints).
struct ToroTest { sph::Primitive L, R; double p_star; int figures; };
const ToroTest toro[5] = {
    {{1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.30313, 5},
    {{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 0.00189, 3},
    {{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 460.894, 6},
    {{1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 46.0950, 6},
    // Test 5's states are themselves rounded to six figures (they are tests
    // 3's and 4's star states): its p* agrees to five.
    {{5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 1691.64, 5},
};

const sph::RiemannSolver solvers[3] = {sph::RiemannSolver::exact, sph::RiemannSolver::hllc,
                                        sph::RiemannSolver::two_rarefaction};

// Every Godunov model the tests compare: each solver, each order, each way of
// finding h, both kernels, with and without lesson 06's pair in two
// rarefactions.
std::vector<sph::Model> every_godunov_model(sph::Boundary boundary) {
    std::vector<sph::Model> models;
    for (const auto smoothing : {sph::Smoothing::fixed, sph::Smoothing::adaptive, sph::Smoothing::grad_h})
        for (const auto kernel : {sph::Kernel::m4, sph::Kernel::wendland_c2})
            for (const auto solver : solvers)
                for (const int order : {1, 2})
                    for (const bool sph_in_rarefactions : {false, true}) {
                        sph::Model m = sph::godunov_model();
                        m.boundary = boundary;
                        m.smoothing = smoothing;
                        m.kernel = kernel;
                        m.h_over_dx = kernel == sph::Kernel::m4 ? 1.5 : 3.0;
                        m.godunov = {.solver = solver, .order = order, .sph_in_rarefactions = sph_in_rarefactions};
                        models.push_back(m);
                    }
    return models;
}

std::string describe(const sph::Model& m) { return sph::test::describe(m, sph::Layout::equal_mass); }

// The worksheet's particles at t = 0, moving and heated unevenly, so that
// every pair has a Riemann problem of its own: some approach (a shock
// between them), some recede.
sph::Particles disturbed(const sph::Model& model) {
    sph::Particles p = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 300, sph::Layout::equal_mass), model);
    for (sph::Index i = p.first; i < p.last; ++i) {
        p.v[i] = 0.3 * std::sin(40.0 * p.x[i]) + 0.05 * std::sin(977.0 * double(i));
        p.eps[i] *= 1.0 + 0.2 * std::sin(31.0 * p.x[i]);
    }
    sph::update_density(p, model, sph::plain_steps());
    return p;
}

using sph::test::largest;

}  // namespace

TEST_SUITE("lesson10") {

TEST_CASE("the exact solver's p* on Toro's tests 1-5, to the figures Toro prints") {
    for (const auto& t : toro) {
        CAPTURE(t.p_star);
        int iterations = 0;
        const sph::Star s = sph::exact_star(1.4, t.L, t.R, &iterations);
        CHECK_QUOTED(s.p, t.p_star, t.figures);
        CHECK(iterations <= 10);   // Newton from the two-rarefaction guess: a few here
        // The same p* and u* as lesson 03's solver, which uses this one.
        const sph::ExactRiemann whole(1.4, t.L, t.R);
        CHECK(s.p == whole.p_star());
        CHECK(s.u == whole.u_star());
    }
}

TEST_CASE("the approximate solvers' p* on Toro's tests 1-5, against the exact one, within their stated bounds") {
    // HLLC's p* comes from its wave-speed estimates, and is low on every test
    // with a shock, most on test 5; where two rarefactions nearly open a
    // vacuum (test 2, p* = 0.0019) it gives 0. Bound: 30 %, and 0.002
    // absolute on test 2. The two-rarefaction formula is exact for test 2
    // (both waves rarefactions: 1e-12, round-off in the powers), a little high
    // on test 1 (one shock, weak), and knows nothing of strong shocks: far
    // too high on tests 3-5, though less than twice. Bounds: 2 % on test 1, a
    // factor 2 on 3-5. (The book's lesson 10 page quotes each solver's p* and
    // its error; a failing check prints both values.) A sign or a factor
    // wrong in either formula moves p* by more than these.
    for (int k = 0; k < 5; ++k) {
        CAPTURE(k + 1);
        const ToroTest& t = toro[k];
        const double exact = sph::exact_star(1.4, t.L, t.R).p;
        const double hllc = sph::hllc_star(1.4, t.L, t.R).p, trrs = sph::two_rarefaction_star(1.4, t.L, t.R).p;
        if (k == 1) {
            CHECK_ABSOLUTE(hllc, exact, 0.002);
            CHECK_RELATIVE(trrs, exact, 1e-12);
        } else {
            CHECK_RELATIVE(hllc, exact, 0.30);
            if (k == 0) CHECK_RELATIVE(trrs, exact, 0.02);
            else {
                CHECK(trrs > exact);
                CHECK(trrs < 2.0 * exact);
            }
        }
    }
}

TEST_CASE("every solver: equal states give P* = P and v* = v, a contact gives P* = P, and vacuum gives P* = 0") {
    // For equal states no wave moves and the star state is the state; at a
    // contact (the same P and v, another density) the same. Exact to
    // round-off, 1e-13.
    for (const auto solver : solvers) {
        CAPTURE(int(solver));
        for (const sph::Primitive& R : {sph::Primitive{1.0, 0.3, 0.7}, sph::Primitive{0.01, 0.3, 0.7}}) {
            const sph::Star s = sph::star_state(solver, 1.4, {1.0, 0.3, 0.7}, R);
            CHECK_RELATIVE(s.p, 0.7, 1e-13);
            CHECK_RELATIVE(s.u, 0.3, 1e-13);
        }
        // Flying apart faster than 2(c_L + c_R)/(gamma - 1) = 2 x 2 x 1 / 0.4 = 10.
        const double c = 1.0, rho = 1.0, p = c * c * rho / 1.4;
        const sph::Star vacuum = sph::star_state(solver, 1.4, {rho, -6.0, p}, {rho, 6.0, p});
        CHECK(vacuum.p == 0.0);
    }
}

TEST_CASE("(8), (12) Godunov form: the fast path equals the lesson's plain sums, for every solver, order, h and kernel") {
    // The same pair terms and slopes as the lesson's own functions (put
    // together by sph::plain_forces), summed in another order: 1e-12 of the
    // largest value (a pair's P* moves by round-off when its slopes do, and
    // the exact solver's Newton iteration may then stop one step apart,
    // both far below 1e-12 once it has converged). With sph_in_rarefactions
    // the disturbed state has pairs of both kinds: the option must move a,
    // by 1e-2 of its largest value or more (the message below prints by how
    // much), or this would not test its branch.
    double worst = 0.0, least_moved = 1e300, most_moved = 0.0;
    for (const sph::Model& model : every_godunov_model(sph::Boundary::fixed)) {
        CAPTURE(describe(model));
        const auto paths = sph::test::run_both_force_paths(disturbed(model), model);
        REQUIRE(largest(paths.plain.a) > 0.0);
        REQUIRE(paths.da <= 1e-12);
        REQUIRE(paths.de <= 1e-12);
        worst = std::max({worst, paths.da, paths.de});
        if (model.godunov.sph_in_rarefactions) {
            sph::Model without = model;
            without.godunov.sph_in_rarefactions = false;
            const auto other = sph::test::run_both_force_paths(disturbed(without), without);
            const double moved = largest(paths.plain.a - other.plain.a) / largest(other.plain.a);
            CHECK(moved >= 1e-2);
            least_moved = std::min(least_moved, moved);
            most_moved = std::max(most_moved, moved);
        }
    }
    MESSAGE("sph_in_rarefactions moves a by " << least_moved << " to " << most_moved << " of its largest value");
    MESSAGE("largest difference between the fast path and the lesson's sums: " << worst << " of the largest value");
}

TEST_CASE("(8), (12) Godunov form: momentum and energy are conserved pair by pair, to round-off") {
    // With no boundary particles (held fixed, they would push without being
    // pushed), sum_i m_i a_i and sum_i m_i (v_i a_i + deps_i) are sums of
    // pair terms that cancel: zero to 1e-13 of the sum of their magnitudes.
    // (A P* that depended on which particle asks, or heating from v_j in
    // place of v_i, breaks this by the size of the terms.)
    for (const sph::Model& model : every_godunov_model(sph::Boundary::none)) {
        CAPTURE(describe(model));
        const auto paths = sph::test::run_both_force_paths(disturbed(model), model);
        for (const auto& [path, q] : {std::pair{"fast", &paths.fast}, std::pair{"plain", &paths.plain}}) {
            CAPTURE(path);
            const auto off = sph::test::imbalance(*q);
            REQUIRE(off.momentum <= 1e-13);
            REQUIRE(off.energy <= 1e-13);
        }
    }
}

TEST_CASE("(8) Godunov form: where P and v are the same everywhere, it is lesson 03's pressure force") {
    // Density varies (the worksheet's lattice, heated unevenly) but P and v
    // do not: every pair's Riemann problem is a contact, P* = P, v* = v, and
    // a_i = -sum_j m_j P (dW_ij(h_i)/(Omega_i rho_i^2) + dW_ij(h_j)/(Omega_j rho_j^2)),
    // the force of lessons 03 and 06 with no viscosity: equal to 1e-12 of the
    // largest a; no heating (v_i - v* = 0).
    for (const sph::Model& model : every_godunov_model(sph::Boundary::fixed)) {
        CAPTURE(describe(model));
        sph::Particles p = disturbed(model);
        p.v.setConstant(0.2);
        const double P0 = 0.6;
        p.eps = P0 / ((model.gamma - 1.0) * p.rho);
        p.P.setConstant(P0);
        sph::Model plain = model;
        plain.scheme = sph::Scheme::sph;
        plain.viscosity = sph::no_viscosity;
        plain.energy = sph::EnergyEquation::pdv;
        sph::Particles q = p;
        sph::Pairs pairs = sph::find_pairs(p.x, p.h);
        sph::compute_forces(p, model, pairs, p.v);
        sph::plain_forces(q, plain, pairs, q.v);
        REQUIRE(largest(q.a) > 0.0);
        CHECK(largest(p.a - q.a) <= 1e-12 * largest(q.a));
        CHECK(largest(p.deps) <= 1e-12 * largest(p.a) * 0.2);
    }
}

TEST_CASE("Godunov SPH keeps a uniform moving state uniform, on a ring") {
    // Equal particles in equal gas (periodic ends): every pair's P* is P and
    // v* is v, the forces cancel, and the state after its steps to t = 0.1
    // is the state at the start: rho, v and eps to 1e-12 of their values.
    sph::Model model = sph::godunov_model();
    model.boundary = sph::Boundary::periodic;
    const sph::GasState gas{0.8, 0.5, 1.7};
    const sph::ShockTube ring{-0.5, 0.5, 0.0, gas, gas};
    const sph::Run run = sph::run_leapfrog(sph::make_particles(ring, 200, model), model, {0.1}, {}, {}, sph::plain_steps());
    REQUIRE_FALSE(run.stopped);
    REQUIRE(run.steps >= 70);
    for (sph::Index i = run.p.first; i < run.p.last; ++i) {
        REQUIRE_RELATIVE(run.p.rho[i], gas.rho, 1e-12);
        REQUIRE_RELATIVE(run.v[i], gas.v, 1e-12);
        REQUIRE_RELATIVE(run.p.eps[i], gas.eps, 1e-12);
    }
}

TEST_CASE("the runs the book quotes: the worksheet, first and second order, and the strong shock") {
    // The book's numbers to the figures it prints them (lesson 10's output),
    // and the targets: a contact blip under 2 % on the worksheet, under 10 %
    // of p* on the strong shock (N = 500, as the lesson runs it), where
    // lesson 06's SPH leaves a far larger one (the same table of the book).
    const auto exact = sph::exact_solution(sph::worksheet_tube, 1.4);
    const sph::Run second = sph::run_worksheet_tube(sph::godunov_model(), 1000, sph::Layout::equal_mass);
    sph::Model first_order = sph::godunov_model();
    first_order.godunov.order = 1;
    const sph::Run first = sph::run_worksheet_tube(first_order, 1000, sph::Layout::equal_mass);
    const double L1_2 = sph::l1_density_error(second.p, exact, second.t, -0.4, 0.4);
    const double L1_1 = sph::l1_density_error(first.p, exact, first.t, -0.4, 0.4);
    CHECK_QUOTED(L1_2, 8.935e-4, 4);
    CHECK_QUOTED(L1_1, 2.976e-3, 4);
    CHECK(sph::contact_pressure_blip(second.p, exact, second.t) < 0.02);
    CHECK_QUOTED(100 * sph::contact_pressure_blip(second.p, exact, second.t), 0.62, 2);

    const double e_L = 1000.0 / 0.4, e_R = 0.01 / 0.4;   // P / ((gamma - 1) rho), rho = 1
    const sph::ShockTube strong{-0.5, 0.5, 0.0, {1.0, 0.0, e_L}, {1.0, 0.0, e_R}};
    const sph::Model model = sph::godunov_model();
    const sph::Run run = sph::run_leapfrog(sph::make_particles(strong, 500, model), model, {0.012}, {}, {},
                                           sph::plain_steps());
    REQUIRE_FALSE(run.stopped);
    const auto exact_strong = sph::exact_solution(strong, 1.4);
    const double blip = sph::contact_pressure_blip(run.p, exact_strong, run.t, 0.01);
    CHECK(blip < 0.10);
    CHECK_QUOTED(100 * blip, 9.7, 2);
    CHECK_QUOTED(sph::l1_density_error(run.p, exact_strong, run.t, -0.4, 0.4), 3.439e-2, 4);
}

TEST_CASE("figures match the committed expected figures") {
    sph::test::check_lesson_figures();
}

}  // TEST_SUITE
