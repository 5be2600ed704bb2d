// Lesson 06 checks: the smoothing length solved with the density, the grad-h
// factor against a finite difference, and the accuracy it buys.
#include <doctest/doctest.h>

#include <cmath>

#include "checks.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "figure_check.hpp"
#include "lessons/01_kernel/kernel.hpp"
#include "lessons/06_adaptive_h/smoothing_length.hpp"
#include "sph/conserved.hpp"
#include "sph/errors.hpp"
#include "sph/integrate.hpp"
#include "sph/neighbours.hpp"
#include "sph/riemann.hpp"
#include "sph/smoothing_length.hpp"

namespace {

// The worksheet's start, equal masses, h and rho solved by the lesson's own
// solve: the particles at the membrane see neighbours of two spacings, so h
// varies there.
sph::Particles solved_start() {
    const sph::Model model = sph::grad_h_model();
    sph::Particles p = sph::make_particles(sph::equal_mass_lattice(sph::regions(sph::worksheet_tube), 400), model);
    sph::update_density(p, model, sph::plain_steps());
    return p;
}

// The lesson's sum at particle i with h, M4.
double rho_at(const sph::Particles& p, sph::Index i, double h) {
    return sph::plain::density_at(p, i, h, sph::plain::W, sph::plain::dW).rho;
}

// The lesson's solve, M4 and eta = 1 (lesson 06's model).
sph::SmoothingStats plain_solve(sph::Particles& p) {
    return sph::plain::solve_smoothing_lengths(p, sph::grad_h_model().h_over_dx, sph::plain::W, sph::plain::dW);
}

}  // namespace

TEST_SUITE("lesson06") {

TEST_CASE("every real particle ends with rho_i = eta m_i / h_i to the stated tolerance") {
    const sph::Particles p = solved_start();
    for (sph::Index i = p.first; i < p.last; ++i)
        REQUIRE(std::abs(p.rho[i] - p.m[i] / p.h[i]) <= sph::h_tolerance * p.rho[i]);   // eta = 1
    // and the density is the sum taken with that h, to round-off of ten terms
    for (sph::Index i = p.first; i < p.last; ++i)
        REQUIRE_RELATIVE(rho_at(p, i, p.h[i]), p.rho[i], 1e-12);
}

TEST_CASE("Omega_i agrees with a finite difference of the density sum") {
    // Central difference with step 1e-4 h: truncation (1e-8 h^2 d3rho/dh3)
    // and round-off (1e-16 rho / 1e-4) both stay below 1e-6 of the sum's
    // size rho, so (h / rho) drho/dh, and Omega with it, is checked to 1e-5.
    const sph::Particles p = solved_start();
    int varied = 0;
    for (sph::Index i = p.first; i < p.last; ++i) {
        const double h = p.h[i], d = 1e-4 * h;
        const double fd = (rho_at(p, i, h + d) - rho_at(p, i, h - d)) / (2 * d);
        const double Omega_fd = 1.0 + h / p.rho[i] * fd;
        REQUIRE_RELATIVE(p.Omega[i], Omega_fd, 1e-5);
        if (std::abs(p.Omega[i] - 1.0) > 0.01) ++varied;
    }
    CHECK(varied >= 2);   // the test sees particles where Omega is not 1 (at the membrane)
}

TEST_CASE("from a start 30 times too large or too small, the solve finds the same root") {
    const sph::Particles good = solved_start();
    for (double factor : {30.0, 1.0 / 30.0}) {
        sph::Particles p = good;
        p.h.segment(p.first, p.real_count()) *= factor;
        const auto stats = plain_solve(p);
        MESSAGE("h x " << factor << ": " << stats.sums << " density sums for " << p.real_count() << " particles, "
                       << stats.most_iterations << " iterations at most, " << stats.bisections << " bisection steps");
        // From 30 times too large, Newton's steps leave the bracket (the message
        // above prints how many bisection steps), so the fallback is exercised.
        if (factor > 1.0) CHECK(stats.bisections > 0);
        // Each solve stops within h_tolerance = 1e-6 of the root in rho, so
        // within about 1e-6 / Omega in h; two solves from different starts
        // agree to twice that, and Omega is at least 0.5 here: 1e-5.
        for (sph::Index i = p.first; i < p.last; ++i) REQUIRE_RELATIVE(p.h[i], good.h[i], 1e-5);
    }
}

TEST_CASE("the fast solve (first sums in the pair loops) finds the lesson's h, rho and Omega") {
    // From the solved state with every h 30 % off, up and down, so that each
    // particle needs Newton steps after its first sum. The two make the same
    // sums in another order, so they agree to round-off: 1e-12 of each value
    // (a wrong pair, or a wrong drho/dh, would be off by 1e-3 or more).
    const sph::Particles good = solved_start();
    for (double factor : {1.3, 1.0 / 1.3}) {
        sph::Particles plain = good;
        plain.h.segment(plain.first, plain.real_count()) *= factor;
        sph::Particles fast = plain;
        const auto s_plain = plain_solve(plain);
        sph::Pairs pairs;
        sph::find_pairs(fast.x, fast.h, pairs, 1);
        const auto s_fast = sph::solve_smoothing_lengths(fast, sph::grad_h_model(), pairs);
        CHECK(s_fast.sums == s_plain.sums);
        CHECK(s_plain.sums > 2 * plain.real_count());   // Newton steps were needed
        for (sph::Index i = plain.first; i < plain.last; ++i) {
            REQUIRE_RELATIVE(fast.h[i], plain.h[i], 1e-12);
            REQUIRE_RELATIVE(fast.rho[i], plain.rho[i], 1e-12);
            REQUIRE_RELATIVE(fast.Omega[i], plain.Omega[i], 1e-12);
        }
    }
}

TEST_CASE("h = m/rho with grad-h terms converges where fixed h stalls, and conserves energy") {
    // At N = 500 (the book's lesson 06 page quotes both errors). The claim
    // checked: at least twice as accurate, and below 3e-3.
    const auto exact = sph::exact_solution(sph::worksheet_tube, 1.4);
    const sph::Run fixed = sph::run_worksheet_tube(sph::worksheet_model(), 500, sph::Layout::equal_spacing);
    const sph::Run run = sph::run_worksheet_tube(sph::grad_h_model(), 500, sph::Layout::equal_mass);
    const double e_fixed = sph::l1_density_error(fixed.p, exact, fixed.t, -0.4, 0.4);
    const double e = sph::l1_density_error(run.p, exact, run.t, -0.4, 0.4);
    CHECK(e < 3e-3);
    CHECK(e < 0.5 * e_fixed);
    // The grad-h force and its P dV energy conserve total energy but for the
    // leap-frog's time error (lesson 06 prints it at N = 1000, and its book
    // page quotes it); bound 1e-4.
    const sph::Particles start =
        sph::make_particles(sph::equal_mass_lattice(sph::regions(sph::worksheet_tube), 500), sph::grad_h_model());
    const double E0 = sph::total_energy(start, start.v);
    CHECK(std::abs(sph::total_energy(run.p, run.v) - E0) < 1e-4 * E0);
    // The run counts the solve's work (Run::h_work): at least one density sum
    // a particle a step, and, Newton starting from the step before's h, under
    // two on average (lesson 06 prints the mean at N = 1000, and its book page
    // quotes it); fixed h makes none.
    const double per_step = double(run.h_work.sums) / (double(run.p.real_count()) * double(run.steps));
    CHECK(per_step >= 1.0);
    CHECK(per_step < 2.0);
    CHECK(run.h_work.most_iterations >= 2);
    CHECK(fixed.h_work.sums == 0);
}

TEST_CASE("the book's table: L1 against N, fixed h and grad-h") {
    // What lesson 06 prints and the book's table quotes, to three figures.
    const auto exact = sph::exact_solution(sph::worksheet_tube, 1.4);
    struct Row { int N; double fixed, grad_h; };
    const Row rows[] = {{250, 1.00e-2, 5.40e-3}, {500, 7.85e-3, 2.72e-3}, {1000, 6.77e-3, 1.41e-3}, {2000, 6.25e-3, 7.64e-4}};
    for (const auto& row : rows) {
        CAPTURE(row.N);
        const sph::Run f = sph::run_worksheet_tube(sph::worksheet_model(), row.N, sph::Layout::equal_spacing);
        const sph::Run g = sph::run_worksheet_tube(sph::grad_h_model(), row.N, sph::Layout::equal_mass);
        CHECK_QUOTED(sph::l1_density_error(f.p, exact, f.t, -0.4, 0.4), row.fixed, 3);
        CHECK_QUOTED(sph::l1_density_error(g.p, exact, g.t, -0.4, 0.4), row.grad_h, 3);
        if (row.N == 1000) CHECK(g.steps == 1588);
    }
}

TEST_CASE("figures match the committed expected figures") {
    sph::test::check_lesson_figures();
}

}  // TEST_SUITE
