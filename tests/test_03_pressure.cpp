// Lesson 03 checks: the exact Riemann solver, the equation of state, the
// pressure force and energy equation of the pair loop.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "figure_check.hpp"
#include "sph/conserved.hpp"
#include "sph/eos.hpp"
#include "sph/errors.hpp"
#include "sph/forces.hpp"
#include "sph/integrate.hpp"
#include "sph/riemann.hpp"

TEST_SUITE("lesson03") {

TEST_CASE("exact Riemann solver: Toro's tests 1-5") {
    // Toro's table 4.2 gives p* and u* to five or six figures: 2e-5 relative.
    struct Case { sph::Primitive L, R; double p_star, u_star; };
    const Case cases[] = {
        {{1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.30313, 0.92745},
        {{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 0.00189, 0.0},
        {{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 460.894, 19.5975},
        {{1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 46.0950, -6.19633},
        {{5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 1691.64, 8.68975},
    };
    for (const auto& c : cases) {
        const sph::ExactRiemann r(1.4, c.L, c.R);
        CHECK(r.p_star() == doctest::Approx(c.p_star).epsilon(2e-5 * (c.p_star < 0.01 ? 10 : 1)));
        if (c.u_star == 0.0) CHECK(std::abs(r.u_star()) < 1e-12);   // symmetric: zero to round-off
        else CHECK(r.u_star() == doctest::Approx(c.u_star).epsilon(2e-5));
        CHECK(r.newton_iterations() < 10);
    }
    // Test 1's star densities (Toro's table 4.3).
    const sph::ExactRiemann sod(1.4, {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1});
    CHECK(sod.rho_star_left() == doctest::Approx(0.42632).epsilon(2e-5));
    CHECK(sod.rho_star_right() == doctest::Approx(0.26557).epsilon(2e-5));
}

TEST_CASE("exact Riemann solver: the worksheet's problem") {
    // The worksheet notes give six figures: 2e-6 relative.
    const auto r = sph::exact_solution(sph::worksheet_tube);
    CHECK(r.p_star() == doctest::Approx(0.429346).epsilon(2e-6));
    CHECK(r.u_star() == doctest::Approx(0.673103).epsilon(2e-6));
    CHECK(r.rho_star_left() == doctest::Approx(0.546663).epsilon(2e-6));
    CHECK(r.rho_star_right() == doctest::Approx(0.457328).epsilon(2e-6));
    // Wave positions at t = 0.2, to the notes' four decimals (5e-5 absolute).
    const auto w = r.waves();
    CHECK(std::abs(0.2 * w.left_head + 0.2366) < 5e-5);
    CHECK(std::abs(0.2 * w.left_tail + 0.0751) < 5e-5);
    CHECK(std::abs(0.2 * w.contact - 0.1346) < 5e-5);
    CHECK(std::abs(w.right_head - 1.4847) < 5e-5);
    // Sampling: the states on either side of each wave, and the fan's ends.
    const double t = 0.2;
    CHECK(r.sample(-0.3, t).rho == 1.0);
    CHECK(r.sample(0.0, t).rho == doctest::Approx(0.546663).epsilon(2e-6));
    CHECK(r.sample(0.2, t).rho == doctest::Approx(0.457328).epsilon(2e-6));
    CHECK(r.sample(0.35, t).rho == 0.25);
    CHECK(r.sample(0.2, t).eps == doctest::Approx(0.429346 / (0.4 * 0.457328)).epsilon(2e-6));
    // The fan joins its neighbours continuously: 1e-9 inside it, u differs
    // from the outer states by ~1e-8.
    CHECK(std::abs(r.sample(w.left_head * t + 1e-9, t).u) < 1e-7);
    CHECK(r.sample(w.left_tail * t - 1e-9, t).u == doctest::Approx(0.673103).epsilon(2e-6));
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
    CHECK(sph::pressure_from_density_energy(1.4, 1.0, 2.5) == doctest::Approx(1.0).epsilon(1e-15));
    CHECK(sph::pressure_from_density_energy(1.4, 0.25, 1.795) == doctest::Approx(0.1795).epsilon(1e-15));
    CHECK(sph::sound_speed(1.4, 1.0, 1.0) == doctest::Approx(std::sqrt(1.4)).epsilon(1e-15));
    // Eq. (5) in its long form, (gamma-1) eps + P/rho^2 (gamma-1) rho, is the same number.
    const double rho = 0.25, eps = 1.795, P = 0.4 * rho * eps;
    CHECK(sph::sound_speed(1.4, rho, P) == doctest::Approx(std::sqrt(0.4 * eps + P / (rho * rho) * 0.4 * rho)).epsilon(1e-14));
}

TEST_CASE("(8), (12) each pair's forces are equal and opposite: momentum to round-off") {
    // No boundary particles, so nothing outside the pair loop acts: sum m a is
    // a sum of +-terms that cancel, to round-off of the largest term
    // (m |a| ~ 1e-3 x 1e2): 1e-14 absolute.
    auto p = sph::make_particles(sph::worksheet_tube, 400, 2.0, sph::Boundary::none);
    auto pairs = sph::update_density(p, 1.4);
    p.v = sph::Array::LinSpaced(p.size(), -0.3, 0.2).sin();   // any velocities
    sph::compute_forces(p, pairs, p.v);
    CHECK(std::abs((p.m * p.a).sum()) < 1e-14);
    CHECK((p.m * p.a.abs()).maxCoeff() > 1e-2);   // the forces are not trivially zero
    // And over 20 symplectic Euler steps the momentum does not change.
    const double before = sph::total_momentum(p, p.v);
    const auto run = sph::run_symplectic_euler(p, 1.4, 1e-4, 2e-3);
    CHECK(run.stopped.empty());
    CHECK(std::abs(sph::total_momentum(p, p.v) - before) < 1e-14);
}

TEST_CASE("(8) a uniform state has zero interior acceleration") {
    // Uniform lattice and state with boundary particles: every pair force is
    // cancelled by its mirror image; what is left is round-off of terms
    // m P/rho^2 dW ~ 1e-3 x 1 x 1e5 = 1e2 per pair, so 1e-10 absolute.
    const sph::ShockTube uniform{-0.5, 0.5, 0.0, 1.4, {1.0, 0.0, 2.5}, {1.0, 0.0, 2.5}};
    auto p = sph::make_particles(uniform, 500, 2.0, sph::Boundary::fixed);
    auto pairs = sph::update_density(p, 1.4);
    sph::compute_forces(p, pairs, p.v);
    CHECK(p.a.abs().maxCoeff() < 1e-10);
    CHECK(p.deps.abs().maxCoeff() == 0.0);   // v = 0: no work, exactly
}

TEST_CASE("without viscosity the run stops cleanly and says why") {
    auto p = sph::make_particles(sph::worksheet_tube, 1000, 2.0, sph::Boundary::fixed);
    sph::update_density(p, 1.4);
    const auto run = sph::run_symplectic_euler(p, 1.4, sph::cfl_time_step(p, 0.25), 0.2);
    CHECK_FALSE(run.stopped.empty());
    CHECK(run.stopped.find("crossed") != std::string::npos);
    CHECK(run.t < 0.01);
    CHECK_FALSE(sph::breakdown(p).has_value());   // p is the last good state
}

TEST_CASE("breakdown() names each kind of failure, for a particle anywhere") {
    // Every kind of bad value, put in the first, a middle and the last real
    // particle in turn (the quick whole-array test must not miss the ends),
    // must be reported with its particle; the good state must not be.
    const auto good = sph::make_particles(sph::worksheet_tube, 200, 2.0, sph::Boundary::fixed);
    REQUIRE_FALSE(sph::breakdown(good).has_value());
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    struct Case { sph::Array sph::Particles::*field; double value; const char* says; };
    const Case cases[] = {{&sph::Particles::x, nan, "x = nan"},    {&sph::Particles::v, inf, "v = inf"},
                          {&sph::Particles::v, -inf, "v = -inf"},  {&sph::Particles::eps, nan, "eps = nan"},
                          {&sph::Particles::P, inf, "P = inf"},    {&sph::Particles::rho, 0.0, "rho = 0 <= 0"},
                          {&sph::Particles::rho, -1.0, "rho = -1"}, {&sph::Particles::eps, -1e-3, "eps = -0.001"}};
    for (const sph::Index i : {good.first, (good.first + good.last) / 2, good.last - 1})
        for (const auto& c : cases) {
            auto p = good;
            (p.*c.field)[i] = c.value;
            const auto why = sph::breakdown(p);
            REQUIRE(why.has_value());
            CHECK_MESSAGE(why->find(c.says) != std::string::npos, *why);
            CHECK_MESSAGE(why->find("particle " + std::to_string(i - good.first)) != std::string::npos, *why);
        }
    auto crossed = good;
    std::swap(crossed.x[good.last - 2], crossed.x[good.last - 1]);
    const auto why = sph::breakdown(crossed);
    REQUIRE(why.has_value());
    CHECK(why->find("crossed") != std::string::npos);
}

TEST_CASE("figures match the committed expected figures") {
    sph::test::check_lesson_figures(SPH_LESSON_EXECUTABLE, "lesson03", {"lesson03_no_viscosity.png"});
}

}  // TEST_SUITE
