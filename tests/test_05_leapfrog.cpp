// Lesson 05 checks: the worksheet's leap-frog against the exact solution at
// the figure times, its plateaus and wave positions, and what it conserves.
#include <doctest/doctest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "checks.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "figure_check.hpp"
#include "sph/conserved.hpp"
#include "sph/errors.hpp"
#include "sph/integrate.hpp"
#include "sph/leapfrog.hpp"
#include "sph/riemann.hpp"

namespace {

constexpr double figure_times[] = {0.025, 0.063, 0.127, 0.2};

// Lesson 05's run (N = 1000, h = 2 dx, CFL 0.25, alpha = 1, beta = 2),
// stopped at each figure time, with the lessons' own functions, as the
// lesson runs it.
struct Snapshot {
    sph::Particles p;
    sph::Array v;
    double t;
    long steps;
};

struct WorksheetRun {
    sph::Particles start;
    std::vector<Snapshot> snapshots;
    std::optional<sph::Breakdown> stopped;
    WorksheetRun() {
        const sph::Model model = sph::worksheet_model();
        sph::Particles p = sph::make_particles(sph::worksheet_tube, 1000, model);
        sph::Pairs pairs = sph::update_density(p, model, sph::plain_steps());
        start = p;
        sph::LeapFrog clock;
        for (double t : figure_times) {
            stopped = sph::advance_to(p, model, pairs, clock, t, {}, sph::plain_steps());
            if (stopped) return;
            snapshots.push_back({p, sph::velocity_at_time(p, clock), clock.t, clock.steps});
        }
    }
};

const WorksheetRun& worksheet_run() {
    static const WorksheetRun r;
    return r;
}

const sph::ExactRiemann& exact() {
    static const auto e = sph::exact_solution(sph::worksheet_tube, 1.4);
    return e;
}

// The first x > x_from where the density falls through `level`.
double crossing(const sph::Particles& p, double level, double x_from) {
    for (sph::Index i = p.first + 1; i < p.last; ++i)
        if (p.x[i] > x_from && p.rho[i - 1] >= level && p.rho[i] < level) return p.x[i];
    return NAN;
}

}  // namespace

TEST_SUITE("lesson05") {

TEST_CASE("(4), (7), (13) the run lands exactly on each figure time") {
    const auto& r = worksheet_run();
    REQUIRE_FALSE(r.stopped.has_value());
    REQUIRE(r.snapshots.size() == 4);
    for (int k = 0; k < 4; ++k) CHECK(r.snapshots[k].t == figure_times[k]);   // exactly, not approximately
    CHECK(r.snapshots[3].steps == 475);   // as the book says
}

TEST_CASE("L1 density error at each figure time") {
    // The book's table (lesson 05's page), to the three figures it quotes
    // (half a unit of the last: 5e-6). The error grows with time because
    // fixed h does not follow the rarefaction (see the book). Round-off and
    // the compiler move these by far less (a build for the x86-64 baseline
    // prints the same four figures); 10 % more viscosity (the viscosity
    // perturbation, whose copy of this case must fail) moves each by many
    // times that.
    const double book[] = {1.90e-3, 2.88e-3, 4.70e-3, 6.77e-3};
    const auto& r = worksheet_run();
    REQUIRE(r.snapshots.size() == 4);
    for (int k = 0; k < 4; ++k) {
        const auto& s = r.snapshots[k];
        CAPTURE(s.t);
        CHECK_ABSOLUTE(sph::l1_density_error(s.p, exact(), s.t, -0.4, 0.4), book[k], 5e-6);
    }
}

TEST_CASE("t = 0.2: the plateaus match rho*L, rho*R, p*, u*") {
    // Windows clear of the waves by more than 2h = 0.004: left star state
    // -0.03..0.11 (tail -0.075, contact 0.135), right 0.16..0.28 (shock 0.297).
    // Tolerances: 1 % on the left, where the fixed-h error of the rarefaction
    // reaches, and 0.5 % on the right; the run's largest deviations lie
    // inside both (a failing check prints its deviation).
    const auto& s = worksheet_run().snapshots.at(3);
    auto worst = [&](const sph::Array& q, double lo, double hi, double ref) {
        double w = 0.0;
        for (sph::Index i = s.p.first; i < s.p.last; ++i)
            if (s.p.x[i] >= lo && s.p.x[i] <= hi) w = std::max(w, std::abs(q[i] / ref - 1.0));
        return w;
    };
    CHECK(worst(s.p.rho, -0.03, 0.11, exact().rho_star_left()) < 0.01);
    CHECK(worst(s.p.rho, 0.16, 0.28, exact().rho_star_right()) < 0.005);
    CHECK(worst(s.p.P, -0.03, 0.11, exact().p_star()) < 0.01);
    CHECK(worst(s.p.P, 0.16, 0.28, exact().p_star()) < 0.005);
    CHECK(worst(s.v, -0.03, 0.28, exact().u_star()) < 0.005);
}

TEST_CASE("t = 0.2: shock and contact within 2h of their exact positions") {
    // Located where the density falls through the mean of the states on
    // either side. Both lie well inside 2h (h = 0.002) of the exact positions
    // (a failing check prints how far off).
    const auto& s = worksheet_run().snapshots.at(3);
    const auto w = exact().waves();
    const double h = s.p.h[s.p.first];
    const double shock = crossing(s.p, 0.5 * (exact().rho_star_right() + 0.25), 0.2);
    const double contact = crossing(s.p, 0.5 * (exact().rho_star_left() + exact().rho_star_right()), 0.05);
    CHECK(std::abs(shock - w.right_head * s.t) < 2 * h);
    CHECK(std::abs(contact - w.contact * s.t) < 2 * h);
}

TEST_CASE("momentum: the boundary's push (P_L - P_R) t, to round-off") {
    // The fixed gas beyond the ends pushes the tube with P_L = 1 on the left
    // and P_R = 0.1795 on the right; the pair loop adds nothing. The stored
    // v^{n+1/2} sum the impulses exactly (v^{-1/2} = v^0). Round-off of 1000
    // terms of size 1e-3: 1e-13.
    const auto& r = worksheet_run();
    for (const auto& s : r.snapshots)
        CHECK(std::abs(sph::total_momentum(s.p, s.p.v) - (1.0 - 0.1795) * s.t) < 1e-13);
}

TEST_CASE("energy: conserved within 1e-4 of E0") {
    // Leap-frog with eq. (9)'s estimate of v^n: its drift at t = 0.2, which the
    // book's lesson 05 page quotes beside lesson 04's first-order integrator's,
    // is well inside the bound. The boundary does no work: its particles do
    // not move.
    const auto& r = worksheet_run();
    const double E0 = sph::total_energy(r.start, r.start.v);
    for (const auto& s : r.snapshots) CHECK(std::abs(sph::total_energy(s.p, s.v) - E0) / E0 < 1e-4);
}

TEST_CASE("the particles stay ordered, with rho > 0 and eps >= 0") {
    for (const auto& s : worksheet_run().snapshots) CHECK_FALSE(sph::breakdown(s.p).has_value());
}

TEST_CASE("(11) as printed is first order in time, and the trapezoid energy update second order") {
    // A sound wave on a ring (N = 200, periodic, no viscosity), to t = 0.3 at
    // CFL 0.2, 0.1 and 0.05, each against the same run at CFL 0.0125. An
    // error e(c) = K c^p measured against a reference with its own error
    // gives ratios (c_1^p - c_ref^p)/(c_2^p - c_ref^p) on halving: 2.14 and
    // 2.33 for p = 1, 4.05 and 4.20 for p = 2. (The message below prints the
    // errors the ratios come from.) The trapezoid's first ratio falls short of
    // p = 2's: at CFL 0.2 it is not yet in its asymptotic range. Bounds:
    // within 10 % of p = 1's two ratios for (11), of p = 2's second for the
    // trapezoid and above 3 for its first; and at CFL 0.05 the trapezoid's
    // error at most a tenth of (11)'s.
    const sph::GasState gas{1.0, 0.0, 1.0};
    auto run = [&](sph::EnergyUpdate update, double cfl) {
        sph::Model m;
        m.boundary = sph::Boundary::periodic;
        m.energy_update = update;
        m.cfl = cfl;
        sph::Particles p = sph::make_particles(sph::ShockTube{0.0, 1.0, 0.5, gas, gas}, 200, m);
        for (sph::Index i = p.first; i < p.last; ++i) p.v[i] = 0.01 * std::sin(2.0 * M_PI * p.x[i]);
        const sph::Run r = sph::run_leapfrog(p, m, {0.3}, {}, {}, sph::plain_steps());
        REQUIRE_FALSE(r.stopped);
        return sph::Array(r.p.eps);
    };
    double at_005[2] = {0, 0};
    for (const auto update : {sph::EnergyUpdate::euler, sph::EnergyUpdate::trapezoid}) {
        CAPTURE(int(update));
        const sph::Array reference = run(update, 0.0125);
        std::vector<double> error;
        for (const double cfl : {0.2, 0.1, 0.05}) error.push_back((run(update, cfl) - reference).abs().maxCoeff());
        MESSAGE("eps error at CFL 0.2, 0.1, 0.05: " << error[0] << ", " << error[1] << ", " << error[2]);
        const double r1 = error[0] / error[1], r2 = error[1] / error[2];
        if (update == sph::EnergyUpdate::euler) {
            CHECK_RELATIVE(r1, 2.14, 0.10);
            CHECK_RELATIVE(r2, 2.33, 0.10);
        } else {
            CHECK(r1 > 3.0);
            CHECK_RELATIVE(r2, 4.20, 0.10);
        }
        at_005[int(update)] = error[2];
    }
    CHECK(at_005[1] <= 0.1 * at_005[0]);
}

TEST_CASE("figures match the committed expected figures") {
    sph::test::check_lesson_figures();
}

}  // TEST_SUITE
