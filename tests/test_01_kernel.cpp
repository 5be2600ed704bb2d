// Lesson 01 checks: the M4 kernel of eq. (10), its derivative, the interpolant's
// figures. (The renderer's own checks: tests/test_plot.cpp, label plot.)
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>
#include <stdexcept>
#include <string>

#include "checks.hpp"
#include "figure_check.hpp"
#include "simpson.hpp"
#include "lessons/01_kernel/kernel.hpp"
#include "sph/kernel.hpp"

// The lesson's own kernel (lessons/01_kernel/kernel.cpp), what the lessons run.
using sph::plain::dW;
using sph::plain::W;

namespace {

using sph::test::simpson;   // tests/simpson.hpp

// sum_j dx W(j dx + offset, h): the density that a uniform lattice of unit
// density gives at a particle (offset 0).
double lattice_sum(double h_over_dx, double offset = 0.0) {
    const double dx = 1.0, h = h_over_dx * dx;
    double s = 0.0;
    for (int j = -10; j <= 10; ++j) s += dx * W(j * dx + offset, h);
    return s;
}

}  // namespace

TEST_SUITE("lesson01") {

TEST_CASE("(10) W integrates to one") {
    // Simpson's rule is exact for cubics, and W is a cubic on each of
    // [-2h,-h], [-h,0], [0,h], [h,2h]; integrating piece by piece leaves only
    // round-off, so 1e-14 is the tolerance. The misprinted branch (2 - q^3)
    // would integrate to 1/3, far outside it.
    for (double h : {0.01, 1.0, 3.7}) {
        double integral = 0.0;
        for (int piece = -2; piece < 2; ++piece)
            integral += simpson([h](double r) { return W(r, h); }, piece * h, (piece + 1) * h, 2);
        CHECK_RELATIVE(integral, 1.0, 1e-14);
    }
}

TEST_CASE("(10) W is non-negative, even, continuous, and zero from 2h on") {
    const double h = 0.7;
    for (int k = 0; k <= 3000; ++k) {
        const double r = 3.0 * h * k / 3000;
        CHECK(W(r, h) >= 0.0);
        CHECK(W(r, h) == W(-r, h));   // exactly: W sees only |r|
        if (r >= 2.0 * h) CHECK(W(r, h) == 0.0);
    }
    // Continuity at the branch joins q = 1 and q = 2: across 2e-13 h the
    // value may change by slope x step, 1e-13 / h, so 1e-12 of the peak
    // 2/(3h) is the tolerance. The printed (2 - q^3) would jump by 1/h at q = 2.
    for (double q : {1.0, 2.0}) CHECK_ABSOLUTE(W((q - 1e-13) * h, h), W((q + 1e-13) * h, h), 1e-12 * 2.0 / (3.0 * h));
    CHECK_RELATIVE(W(h, h), 1.0 / (6.0 * h), 1e-14);
}

TEST_CASE("dW/dr against a centred finite difference of W") {
    // (W(r + d) - W(r - d)) / 2d has error d^2 W'''/6 ~ 1e-12 / h^2 for
    // d = 1e-6 h, and round-off ~ 1e-16 / d ~ 1e-10 / h^2: a tolerance of
    // 1e-8 / h^2 covers both with room, and any slip in a coefficient of
    // dW is larger than 1e-3 / h^2.
    for (double h : {0.02, 1.0}) {
        const double d = 1e-6 * h;
        for (int k = -260; k <= 260; ++k) {
            const double r = 2.6 * h * k / 260 + 1e-3 * h;   // off the joins
            const double fd = (W(r + d, h) - W(r - d, h)) / (2.0 * d);
            CHECK(std::abs(dW(r, h) - fd) * h * h < 1e-8);
        }
    }
    CHECK(dW(0.0, 1.0) == 0.0);
    CHECK(dW(0.5, 1.0) == -dW(-0.5, 1.0));    // odd: equal and opposite pair forces
}

TEST_CASE("uniform lattice sum at three h/dx") {
    // The M4 sum over a unit-density lattice is not exactly one: the bias of
    // the worksheet notes, +0.18 % at 1.2 dx, +0.41 % at 1.5, none at 2. The
    // reference values have five decimals: half a unit of the last, 5e-6.
    CHECK_ABSOLUTE(lattice_sum(1.2), 1.00180, 5e-6);
    CHECK_ABSOLUTE(lattice_sum(1.5), 1.00412, 5e-6);
    // At h = 2 dx the sum is one to round-off (ten terms: 1e-12), at every
    // offset, not only at the particles.
    for (double offset : {0.0, 0.1, 0.25, 0.5}) CHECK_RELATIVE(lattice_sum(2.0, offset), 1.0, 1e-12);
}

TEST_CASE("(10) the solver's branch-free M4 is the lesson's two-branch W, and its dW") {
    // src/sph/kernel.hpp writes eq. (10) without branches, from 1/h, for the
    // vectorised pair loops: the same polynomial pieces, rounded otherwise,
    // so the two agree to a few ulps of the kernel's peak 2/(3h): 1e-14 of it.
    for (double h : {0.01, 1.0, 3.7})
        for (int k = -2600; k <= 2600; ++k) {
            const double r = 2.6 * h * k / 2600;
            CHECK(std::abs(sph::M4::W(r, 1.0 / h) - W(r, h)) <= 1e-14 * 2.0 / (3.0 * h));
            CHECK(std::abs(sph::M4::dW(r, 1.0 / h) - dW(r, h)) <= 1e-14 * 2.0 / (h * h));
        }
}

TEST_CASE("a lesson run by hand writes into the build tree and leaves the committed figures alone") {
    // The book's exercises change a line and run the lesson: its figures must
    // not replace the expected ones that the figure checks compare against.
    namespace fs = std::filesystem;
    const fs::path committed = fs::path(SPH_FIGURES_DIR) / "lesson01_kernel.png";
    const auto before = fs::last_write_time(committed);
    const std::string command = "MESA_SHADER_CACHE_DISABLE=true '" + std::string(sph::test::lesson_executable) + "' > /dev/null";
    REQUIRE(std::system(command.c_str()) == 0);
    CHECK(fs::last_write_time(committed) == before);
    CHECK(fs::exists(fs::path(SPH_OUTPUT_DIR) / "lesson01_kernel.png"));
}

TEST_CASE("figures match the committed expected figures") {
    sph::test::check_lesson_figures();
}

}  // TEST_SUITE
