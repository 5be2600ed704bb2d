// Lesson 04 checks: Monaghan's viscosity Pi_ij, what it conserves, and how
// smooth the shocked gas is with it.
#include <doctest/doctest.h>

#include <cmath>

#include "checks.hpp"
#include "course/plain_steps.hpp"
#include "figure_check.hpp"
#include "lessons/04_viscosity/viscosity.hpp"
#include "sph/conserved.hpp"
#include "sph/errors.hpp"
#include "sph/integrate.hpp"
#include "sph/model.hpp"
#include "sph/riemann.hpp"
#include "sph/viscosity.hpp"

namespace {

// Lesson 04's run: N = 1000, h = 2 dx, CFL 0.25, symplectic Euler, to t = 0.2,
// with the lessons' own functions, as the lesson runs it.
struct ViscousRun {
    sph::Particles start;
    sph::Run run;
    ViscousRun() {
        const sph::Model model{.viscosity = sph::monaghan_viscosity};
        start = sph::make_particles(sph::worksheet_tube, 1000, model);
        sph::update_density(start, model, sph::plain_steps());
        run = sph::run_symplectic_euler(start, model, sph::cfl_time_step(start, model.cfl), 0.2, sph::plain_steps());
    }
};

const ViscousRun& viscous_run() {
    static const ViscousRun r;
    return r;
}

}  // namespace

TEST_SUITE("lesson04") {

TEST_CASE("Pi_ij is zero for receding pairs and positive for approaching ones") {
    const auto& visc = sph::monaghan_viscosity;
    const double h = 0.002, c = 1.2, rho = 0.5;
    // i right of j (x_ij > 0) and faster (v_ij > 0): receding.
    CHECK(sph::plain::Pi_ij(visc, 0.001, 0.3, h, c, rho) == 0.0);
    CHECK(sph::plain::Pi_ij(visc, -0.001, -0.3, h, c, rho) == 0.0);
    CHECK(sph::plain::Pi_ij(visc, 0.001, 0.0, h, c, rho) == 0.0);   // at rest relative to each other
    // Approaching, from either side.
    CHECK(sph::plain::Pi_ij(visc, 0.001, -0.3, h, c, rho) > 0.0);
    CHECK(sph::plain::Pi_ij(visc, -0.001, 0.3, h, c, rho) > 0.0);
    // Symmetric in i and j (x_ij, v_ij -> -x_ij, -v_ij), as eq. (8) needs.
    CHECK(sph::plain::Pi_ij(visc, 0.001, -0.3, h, c, rho) == sph::plain::Pi_ij(visc, -0.001, 0.3, h, c, rho));
    // The value: mu = h v x / (x^2 + 0.01 h^2) = -0.3 x 0.002 x 0.001 / (1e-6 + 4e-8);
    // Pi = (alpha c (-mu) + beta mu^2) / rho.
    const double mu = -0.3 * h * 0.001 / (1e-6 + 0.01 * h * h);
    CHECK_RELATIVE(sph::plain::Pi_ij(visc, 0.001, -0.3, h, c, rho), (-1.0 * c * mu + 2.0 * mu * mu) / rho, 1e-14);
    // Off (lesson 03) is off.
    CHECK(sph::plain::Pi_ij(sph::no_viscosity, 0.001, -0.3, h, c, rho) == 0.0);
}

TEST_CASE("Pi_ij with one division (the pair loops') is the lesson's Pi_ij") {
    // The same formula rearranged: a few roundings apart, 1e-14 relative.
    // Pairs approaching and receding, near and far, slow and fast.
    int approaching = 0;
    for (int k = 0; k < 2000; ++k) {
        const double x = 0.004 * std::sin(1.3 * k), v = 2.0 * std::sin(0.7 * k + 1.0), h = 0.001 + 0.002 * (k % 7) / 7.0;
        const double c = 0.5 + (k % 5), rho = 0.2 + (k % 3);
        const double written = sph::plain::Pi_ij(sph::monaghan_viscosity, x, v, h, c, rho);
        const double fast = sph::Pi_ij_one_division(sph::monaghan_viscosity, x, v, h, c, rho);
        if (written == 0.0) {
            CHECK(fast == 0.0);
        } else {
            ++approaching;
            CHECK_RELATIVE(fast, written, 1e-14);
        }
    }
    CHECK(approaching > 500);
}

TEST_CASE("with viscosity the run reaches t = 0.2") {
    const auto& r = viscous_run();
    CHECK_FALSE(r.run.stopped);
    CHECK_RELATIVE(r.run.t, 0.2, 1e-12);   // steps x dt, with dt = 0.2 / steps
}

TEST_CASE("total energy is conserved within 1.5e-3") {
    // The viscosity moves kinetic energy into heat; the sum stays. Symplectic
    // Euler with eq. (12) evaluated at v^n is first order, so the sum drifts
    // in proportion to dt (at CFL 0.25, N = 1000 the book's lesson 04 page
    // quotes the drift, and the last case here holds it to the book). The
    // bound, 1.5e-3, leaves room for round-off, not for a change of scheme (a
    // wrong sign in (12) would change E by far more).
    const auto& r = viscous_run();
    const double E0 = sph::total_energy(r.start, r.start.v);
    const double E = sph::total_energy(r.run.p, r.run.p.v);
    CHECK(std::abs(E - E0) / E0 < 1.5e-3);
}

TEST_CASE("the shocked gas is smooth: density noise below 0.2 % of rho*R") {
    // Between the contact (0.1346) and the shock (0.2970), 0.16 <= x <= 0.28
    // keeps 2 h = 0.004 and more from both. The bounds, 0.2 % for the noise
    // and 0.5 % for the mean, hold the viscous run with room (the message
    // below prints its mean and largest deviation); without viscosity the
    // run does not get here at all.
    const auto& r = viscous_run();
    const auto exact = sph::exact_solution(sph::worksheet_tube, 1.4);
    const sph::Particles& end = r.run.p;
    double sum = 0.0;
    int n = 0;
    for (sph::Index i = end.first; i < end.last; ++i)
        if (end.x[i] >= 0.16 && end.x[i] <= 0.28) { sum += end.rho[i]; ++n; }
    REQUIRE(n > 100);
    const double mean = sum / n;
    double worst = 0.0;
    for (sph::Index i = end.first; i < end.last; ++i)
        if (end.x[i] >= 0.16 && end.x[i] <= 0.28) worst = std::max(worst, std::abs(end.rho[i] - mean));
    MESSAGE("post-shock plateau: mean " << mean << " (exact " << exact.rho_star_right() << "), largest deviation "
                                        << worst / exact.rho_star_right() << " of rho*R");
    CHECK(worst / exact.rho_star_right() < 0.002);
    CHECK_RELATIVE(mean, exact.rho_star_right(), 0.005);
}

TEST_CASE("the numbers the book quotes: L1 and the energy drift") {
    // Three figures each, so half a unit of the last: 5e-6 of L1 and of the drift.
    const auto& r = viscous_run();
    CHECK(r.run.steps == 474);
    CHECK_ABSOLUTE(sph::l1_density_error(r.run.p, sph::exact_solution(sph::worksheet_tube, 1.4), r.run.t, -0.4, 0.4),
                   7.00e-3, 5e-6);
    const double E0 = sph::total_energy(r.start, r.start.v);
    CHECK_ABSOLUTE((sph::total_energy(r.run.p, r.run.p.v) - E0) / E0, 1.06e-3, 5e-6);
}

TEST_CASE("figures match the committed expected figures") {
    sph::test::check_lesson_figures();
}

}  // TEST_SUITE
