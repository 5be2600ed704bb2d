// Lesson 06 checks: the smoothing length solved with the density, the grad-h
// factor against a finite difference, and the accuracy it buys.
#include <doctest/doctest.h>

#include <cmath>

#include "figure_check.hpp"
#include "sph/conserved.hpp"
#include "sph/errors.hpp"
#include "sph/integrate.hpp"
#include "scene/scene.hpp"
#include "scene/scene_run.hpp"
#include "sph/smoothing_length.hpp"

namespace {

sph::Scene scene(int N, const std::vector<std::string>& set) { return sph::load_scene("worksheet", {.n = N, .set = set}); }

// The worksheet's start, equal masses, h and rho solved: the particles at the
// membrane see neighbours of two spacings, so h varies there.
sph::Particles solved_start() {
    sph::Particles p = sph::make_particles(scene(400, sph::grad_h_options));
    sph::Pairs pairs;
    sph::update_density(p, 1.4, pairs);
    return p;
}

}  // namespace

TEST_SUITE("lesson06") {

TEST_CASE("every real particle ends with rho_i = eta m_i / h_i to the stated tolerance") {
    const sph::Particles p = solved_start();
    for (sph::Index i = p.first; i < p.last; ++i)
        REQUIRE(std::abs(p.rho[i] - p.m[i] / p.h[i]) <= sph::h_tolerance * p.rho[i]);   // eta = 1
    // and the density is the sum taken with that h
    for (sph::Index i = p.first; i < p.last; ++i)
        REQUIRE(sph::density_at(p, i, p.h[i]).rho == doctest::Approx(p.rho[i]).epsilon(1e-12));
}

TEST_CASE("Omega_i agrees with a finite difference of the density sum") {
    // Central difference with step 1e-4 h: truncation (1e-8 h^2 d3rho/dh3)
    // and round-off (1e-16 rho / 1e-4) both stay below 1e-6 of
    // h drho/dh; we check 1e-5 of the sum's size rho.
    const sph::Particles p = solved_start();
    int varied = 0;
    for (sph::Index i = p.first; i < p.last; ++i) {
        const double h = p.h[i], d = 1e-4 * h;
        const double fd = (sph::density_at(p, i, h + d).rho - sph::density_at(p, i, h - d).rho) / (2 * d);
        const double Omega_fd = 1.0 + h / p.rho[i] * fd;
        REQUIRE(p.Omega[i] == doctest::Approx(Omega_fd).epsilon(1e-5));
        if (std::abs(p.Omega[i] - 1.0) > 0.01) ++varied;
    }
    CHECK(varied >= 2);   // the test sees particles where Omega is not 1 (measured: 3, at the membrane)
}

TEST_CASE("from a start 30 times too large or too small, the solve finds the same root") {
    const sph::Particles good = solved_start();
    for (double factor : {30.0, 1.0 / 30.0}) {
        sph::Particles p = good;
        p.h.segment(p.first, p.real_count()) *= factor;
        const auto stats = sph::solve_smoothing_lengths(p);
        MESSAGE("h x " << factor << ": " << stats.sums << " density sums for " << p.real_count() << " particles, "
                       << stats.most_iterations << " iterations at most, " << stats.bisections << " bisection steps");
        // From 30 times too large, Newton's steps leave the bracket (measured:
        // 1603 bisection steps for 400 particles), so the fallback is exercised.
        if (factor > 1.0) CHECK(stats.bisections > 0);
        for (sph::Index i = p.first; i < p.last; ++i) REQUIRE(p.h[i] == doctest::Approx(good.h[i]).epsilon(1e-5));
    }
}

TEST_CASE("h = m/rho with grad-h terms converges where fixed h stalls, and conserves energy") {
    // Measured at N = 500: 7.85e-3 with fixed h, 2.72e-3 with grad-h. The
    // claim checked: at least twice as accurate, and below 3e-3.
    const auto exact = sph::exact_solution(sph::worksheet_tube);
    const sph::SceneRun fixed = sph::run_scene(scene(500, {}));
    const sph::Scene sc = scene(500, sph::grad_h_options);
    const sph::SceneRun run = sph::run_scene(sc);
    REQUIRE_FALSE(run.stopped);
    const double e_fixed = sph::l1_density_error(fixed.p, exact, fixed.t, -0.4, 0.4);
    const double e = sph::l1_density_error(run.p, exact, run.t, -0.4, 0.4);
    CHECK(e < 3e-3);
    CHECK(e < 0.5 * e_fixed);
    // The grad-h force and its P dV energy conserve total energy but for the
    // leap-frog's time error: measured 2.5e-5 of E0 at N = 1000; bound 1e-4.
    const sph::Particles start = sph::make_particles(sc);
    const double E0 = sph::total_energy(start, start.v);
    CHECK(std::abs(sph::total_energy(run.p, run.v) - E0) < 1e-4 * E0);
}

TEST_CASE("lesson 06's figure matches the expected one") {
    sph::test::check_lesson_figures(SPH_LESSON_EXECUTABLE, "lesson06", {"lesson06_adaptive_h.png"});
}

}  // TEST_SUITE
