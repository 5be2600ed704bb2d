// Lesson 09 checks: the Wendland C2 kernel, its derivatives, its lattice
// bias, and a run with it.
#include <doctest/doctest.h>

#include <cmath>

#include "checks.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "figure_check.hpp"
#include "sph/errors.hpp"
#include "sph/kernels.hpp"
#include "sph/riemann.hpp"

TEST_SUITE("lesson09") {

TEST_CASE("Wendland C2 integrates to one, vanishes at 2h, and is smooth at the origin") {
    // Midpoint rule with 4e5 cells on [-2h, 2h]: error ~ h^2 W'' / 24 per
    // unit, below 1e-10 here.
    const double h = 0.7;
    const int n = 400000;
    double sum = 0.0;
    for (int k = 0; k < n; ++k) sum += sph::WendlandC2::W(-2 * h + (k + 0.5) * 4 * h / n, 1 / h) * 4 * h / n;
    CHECK_RELATIVE(sum, 1.0, 1e-10);
    CHECK(sph::WendlandC2::W(2 * h, 1 / h) == 0.0);
    CHECK(sph::WendlandC2::W(2.5 * h, 1 / h) == 0.0);
    CHECK(sph::WendlandC2::dW(0.0, 1 / h) == 0.0);
}

TEST_CASE("dW and dW/dh agree with finite differences, for both kernels") {
    // Central differences with step 1e-6: truncation ~1e-12 W''', round-off
    // ~1e-10; checked to 1e-7 of the kernel's scale 1/h^2, absolute.
    const double h = 0.9, d = 1e-6, scale = 1 / (h * h);
    for (double r : {-1.7, -0.6, -0.2, 0.3, 0.95, 1.4}) {
        const double fd_w = (sph::WendlandC2::W(r + d, 1 / h) - sph::WendlandC2::W(r - d, 1 / h)) / (2 * d);
        CHECK_ABSOLUTE(sph::WendlandC2::dW(r, 1 / h), fd_w, 1e-7 * scale);
        const double fd_h = (sph::WendlandC2::W(r, 1 / (h + d)) - sph::WendlandC2::W(r, 1 / (h - d))) / (2 * d);
        CHECK_ABSOLUTE(sph::dW_dh<sph::WendlandC2>(r, 1 / h), fd_h, 1e-7 * scale);
        const double fd_m4 = (sph::M4::W(r, 1 / (h + d)) - sph::M4::W(r, 1 / (h - d))) / (2 * d);
        CHECK_ABSOLUTE(sph::dW_dh<sph::M4>(r, 1 / h), fd_m4, 1e-7 * scale);
    }
}

TEST_CASE("lattice bias: M4 exact at whole h/dx, Wendland C2 biased high and falling with h/dx") {
    for (double h : {1.0, 2.0, 3.0, 4.0}) CHECK(std::abs(sph::lattice_sum<sph::M4>(h) - 1.0) < 1e-14);
    // The notes' +0.18 % at 1.2 dx (lesson 01 checks the same sum to five decimals).
    CHECK_ABSOLUTE(sph::lattice_sum<sph::M4>(1.2) - 1.0, 1.80e-3, 5e-6);
    // Wendland at 2 and at 3, to four figures (half a unit of the last; the
    // book's lesson 09 page quotes them rounded), and smaller again at 4.
    CHECK_ABSOLUTE(sph::lattice_sum<sph::WendlandC2>(2.0) - 1.0, 9.766e-4, 5e-8);
    CHECK_ABSOLUTE(sph::lattice_sum<sph::WendlandC2>(3.0) - 1.0, 1.929e-4, 5e-8);
    CHECK(sph::lattice_sum<sph::WendlandC2>(4.0) - 1.0 > 0.0);
    CHECK(sph::lattice_sum<sph::WendlandC2>(4.0) - 1.0 < sph::lattice_sum<sph::WendlandC2>(3.0) - 1.0);
}

TEST_CASE("runs with Wendland C2 and M4 at their own h: the errors the book quotes") {
    // The book (lesson 09's page), at N = 1000 (lesson 06's run with each
    // kernel): L1 with Wendland C2 at h = 3 m/rho and with M4 at h = m/rho,
    // to three figures; and M4 the more accurate.
    sph::Model wendland = sph::grad_h_model();
    wendland.kernel = sph::Kernel::wendland_c2;
    wendland.h_over_dx = 3.0;   // in place of lesson 06's 1
    const sph::Run w = sph::run_worksheet_tube(wendland, 1000, sph::Layout::equal_mass);
    const sph::Run m = sph::run_worksheet_tube(sph::grad_h_model(), 1000, sph::Layout::equal_mass);
    const auto exact = sph::exact_solution(sph::worksheet_tube, 1.4);
    const double L1_w = sph::l1_density_error(w.p, exact, w.t, -0.4, 0.4);
    const double L1_m = sph::l1_density_error(m.p, exact, m.t, -0.4, 0.4);
    CHECK(L1_m < L1_w);
    CHECK_QUOTED(L1_w, 3.87e-3, 3);
    CHECK_QUOTED(L1_m, 1.41e-3, 3);
}

TEST_CASE("worksheet_accurate: the book's numbers, and at least as accurate as the preset it replaced") {
    // The book's table (lesson 09's page): L1 at N = 1000 and 4000 and the
    // blip, each to the figures quoted. The targets (issue 13): below the
    // preset before the trapezoid update, 9.31e-4 and 2.74e-4 (the table's
    // row above it); and an order of convergence of at least 0.8 from 1000 to
    // 4000, which eq. (11) as printed in the trapezoid's place falls far short
    // of (lesson 10's page quotes the order the preset reaches).
    const auto exact = sph::exact_solution(sph::worksheet_tube, 1.4);
    const sph::Run a = sph::run_worksheet_tube(sph::accurate_model(), 1000, sph::Layout::equal_mass);
    const sph::Run b = sph::run_worksheet_tube(sph::accurate_model(), 4000, sph::Layout::equal_mass);
    const double L1_1000 = sph::l1_density_error(a.p, exact, a.t, -0.4, 0.4);
    const double L1_4000 = sph::l1_density_error(b.p, exact, b.t, -0.4, 0.4);
    CHECK_QUOTED(L1_1000, 8.70e-4, 3);
    CHECK_QUOTED(L1_4000, 2.39e-4, 3);
    CHECK_QUOTED(100 * sph::contact_pressure_blip(a.p, exact, a.t), 0.60, 2);
    CHECK(L1_1000 < 9.31e-4);
    CHECK(L1_4000 < 2.74e-4);
    CHECK(std::log(L1_1000 / L1_4000) / std::log(4.0) >= 0.8);
}

TEST_CASE("figures match the committed expected figures") {
    sph::test::check_lesson_figures();
}

}  // TEST_SUITE
