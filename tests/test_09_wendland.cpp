// Lesson 09 checks: the Wendland C2 kernel, its derivatives, its lattice
// bias, and a run with it.
#include <doctest/doctest.h>

#include <cmath>

#include "figure_check.hpp"
#include "sph/errors.hpp"
#include "sph/kernels.hpp"
#include "scene/scene.hpp"
#include "scene/scene_run.hpp"

TEST_SUITE("lesson09") {

TEST_CASE("Wendland C2 integrates to one, vanishes at 2h, and is smooth at the origin") {
    // Midpoint rule with 4e5 cells on [-2h, 2h]: error ~ h^2 W'' / 24 per
    // unit, below 1e-10 here.
    const double h = 0.7;
    const int n = 400000;
    double sum = 0.0;
    for (int k = 0; k < n; ++k) sum += sph::W_wendland_inv(-2 * h + (k + 0.5) * 4 * h / n, 1 / h) * 4 * h / n;
    CHECK(sum == doctest::Approx(1.0).epsilon(1e-10));
    CHECK(sph::W_wendland_inv(2 * h, 1 / h) == 0.0);
    CHECK(sph::W_wendland_inv(2.5 * h, 1 / h) == 0.0);
    CHECK(sph::dW_wendland_inv(0.0, 1 / h) == 0.0);
}

TEST_CASE("dW and dW/dh agree with finite differences, for both kernels") {
    // Central differences with step 1e-6: truncation ~1e-12 W''', round-off
    // ~1e-10; checked to 1e-7 of the kernel's scale 1/h^2.
    const double h = 0.9, d = 1e-6;
    for (double r : {-1.7, -0.6, -0.2, 0.3, 0.95, 1.4}) {
        const double fd_w = (sph::W_wendland_inv(r + d, 1 / h) - sph::W_wendland_inv(r - d, 1 / h)) / (2 * d);
        CHECK(sph::dW_wendland_inv(r, 1 / h) == doctest::Approx(fd_w).epsilon(1e-7).scale(1 / (h * h)));
        const double fd_h = (sph::W_wendland_inv(r, 1 / (h + d)) - sph::W_wendland_inv(r, 1 / (h - d))) / (2 * d);
        CHECK(sph::dW_dh<sph::WendlandC2Kernel>(r, 1 / h) == doctest::Approx(fd_h).epsilon(1e-7).scale(1 / (h * h)));
        const double fd_m4 = (sph::W_inv(r, 1 / (h + d)) - sph::W_inv(r, 1 / (h - d))) / (2 * d);
        CHECK(sph::dW_dh<sph::M4Kernel>(r, 1 / h) == doctest::Approx(fd_m4).epsilon(1e-7).scale(1 / (h * h)));
    }
}

TEST_CASE("lattice bias: M4 exact at whole h/dx, Wendland C2 biased high and falling with h/dx") {
    for (double h : {1.0, 2.0, 3.0, 4.0}) CHECK(std::abs(sph::lattice_sum<sph::M4Kernel>(h) - 1.0) < 1e-14);
    CHECK(sph::lattice_sum<sph::M4Kernel>(1.2) - 1.0 == doctest::Approx(1.80e-3).epsilon(0.01));   // the notes' +0.18 %
    // Wendland: +9.77e-4 at 2, +1.93e-4 at 3, +6.1e-5 at 4 (computed here by hand too).
    CHECK(sph::lattice_sum<sph::WendlandC2Kernel>(2.0) - 1.0 == doctest::Approx(9.766e-4).epsilon(1e-3));
    CHECK(sph::lattice_sum<sph::WendlandC2Kernel>(3.0) - 1.0 == doctest::Approx(1.929e-4).epsilon(1e-2));
    CHECK(sph::lattice_sum<sph::WendlandC2Kernel>(4.0) - 1.0 < sph::lattice_sum<sph::WendlandC2Kernel>(3.0) - 1.0);
}

TEST_CASE("a run with Wendland C2 at h = 3 m/rho: stable, and below its measured error bound") {
    sph::SceneOverrides o;
    o.n = 500;
    o.set = sph::grad_h_options;
    o.set.push_back("physics.kernel=\"wendland_c2\"");
    o.set.push_back("physics.h_over_dx=3");   // in place of lesson 06's 1
    const sph::SceneRun r = sph::run_scene(sph::load_scene("worksheet", o));
    REQUIRE_FALSE(r.stopped);
    const auto exact = sph::exact_solution(sph::worksheet_tube);
    // Measured 3.9e-3 at N = 1000 and first-order convergence (bench): the
    // bound is the 1/N line through that value at N = 500, 2 x 3.9e-3.
    CHECK(sph::l1_density_error(r.p, exact, r.t, -0.4, 0.4) < 8e-3);
}

TEST_CASE("lesson 09's figure matches the expected one") {
    sph::test::check_lesson_figures(SPH_LESSON_EXECUTABLE, "lesson09", {"lesson09_wendland.png"});
}

}  // TEST_SUITE
