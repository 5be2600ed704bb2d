// Lesson 02 checks: particles, the neighbour search, summation density, the
// boundary particles.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>

#include "checks.hpp"
#include "course/plain_steps.hpp"
#include "figure_check.hpp"
#include "lessons/01_kernel/kernel.hpp"
#include "sph/density.hpp"
#include "sph/ghosts.hpp"
#include "sph/kernel.hpp"
#include "sph/kernels.hpp"
#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"

namespace {

constexpr int N = 1000;   // the lesson's

sph::Model model(double h_over_dx, sph::Boundary b) { return {.h_over_dx = h_over_dx, .boundary = b}; }

// The lesson's particles with the lesson's own density sum
// (lessons/02_density/density.cpp, as the lessons run it).
sph::Particles worksheet(double h_over_dx, sph::Boundary b, int n = N) {
    sph::Particles p = sph::make_particles(sph::worksheet_tube, n, model(h_over_dx, b));
    sph::Pairs pairs = sph::find_pairs(p.x, p.h);
    sph::plain_summation_density(p, model(h_over_dx, b), pairs);
    return p;
}

}  // namespace

TEST_SUITE("lesson02") {

TEST_CASE("(3) the worksheet's particles: evenly spaced, m = rho dx, total mass 0.625") {
    const auto p = sph::make_particles(sph::worksheet_tube, N, model(2.0, sph::Boundary::fixed));
    CHECK(p.real_count() == N);
    const double dx = 1.0 / N;
    // Positions of size 0.5 carry round-off of 1e-16, so their differences
    // are dx to about 1e-13 of dx: 1e-12.
    for (sph::Index i = 1; i < p.size(); ++i) CHECK_RELATIVE(p.x[i] - p.x[i - 1], dx, 1e-12);
    CHECK_RELATIVE(p.x[p.first], -0.5 + dx / 2, 1e-15);
    // Mass of the tube: 1 x 0.5 + 0.25 x 0.5, summed over 1000 terms: round-off 1e-13.
    CHECK_RELATIVE(p.m.segment(p.first, N).sum(), 0.625, 1e-13);
    // m = rho dx (eq. (3)), the boundary particles' too, to round-off of dx.
    for (sph::Index i = 0; i < p.size(); ++i) CHECK_RELATIVE(p.m[i], p.rho[i] * dx, 1e-15);
}

TEST_CASE("uniform lattice: rho = rho0 times the lattice sum") {
    // Both sides at rho0 = 0.8: every real particle, the ends included (the
    // boundary particles complete the lattice), has rho0 times the lattice sum
    // computed here independently; ten terms of round-off, so 1e-12.
    const sph::ShockTube uniform{-0.5, 0.5, 0.0, {0.8, 0.0, 1.0}, {0.8, 0.0, 1.0}};
    for (double h_over_dx : {1.2, 1.5, 2.0}) {
        double sum = 0.0;
        for (int j = -4; j <= 4; ++j) sum += sph::plain::W(j, h_over_dx);
        const sph::Model m = model(h_over_dx, sph::Boundary::fixed);
        auto p = sph::make_particles(uniform, 200, m);
        sph::Pairs pairs = sph::find_pairs(p.x, p.h);
        sph::plain_summation_density(p, m, pairs);
        for (sph::Index i = p.first; i < p.last; ++i) CHECK_RELATIVE(p.rho[i], 0.8 * sum, 1e-12);
    }
}

TEST_CASE("(1) the worksheet state away from the jump") {
    // At h = 2 dx the lattice sum is exactly one, so beyond 2h from the jump
    // the density is the initial state's to round-off (1e-12 relative).
    const auto p = worksheet(2.0, sph::Boundary::fixed);
    int checked = 0;
    for (sph::Index i = p.first; i < p.last; ++i) {
        if (std::abs(p.x[i]) <= 2.0 * p.h[i]) continue;
        CHECK_RELATIVE(p.rho[i], p.x[i] <= 0 ? 1.0 : 0.25, 1e-12);
        ++checked;
    }
    CHECK(checked == N - 8);   // 4 particles each side of the jump are within 2h
}

TEST_CASE("boundary particles keep the end densities near ambient") {
    const auto held = worksheet(2.0, sph::Boundary::fixed);
    CHECK(std::abs(held.rho[held.first] / 1.0 - 1.0) < 0.005);
    CHECK(std::abs(held.rho[held.last - 1] / 0.25 - 1.0) < 0.005);
    // Without them the end particle sees one side only: at h = 2 dx,
    // (dx/h)(2/3)(1 + 0.71875 + 0.25 + 0.03125) = 2/3 of ambient, far outside
    // the 0.5 %. This is what the lesson's figure shows.
    const auto bare = worksheet(2.0, sph::Boundary::none);
    CHECK_RELATIVE(bare.rho[0], 2.0 / 3.0, 1e-12);
    CHECK_RELATIVE(bare.rho[N - 1], 0.25 * 2.0 / 3.0, 1e-12);
    // With h = 1.2 dx the lattice bias is +0.18 %, still within 0.5 %.
    const auto biased = worksheet(1.2, sph::Boundary::fixed);
    CHECK(std::abs(biased.rho[biased.first] - 1.0) < 0.005);
}

TEST_CASE("summation density conserves mass: the interpolant integrates to sum m") {
    // The SPH density field rho(x) = sum_j m_j W(x - x_j, h) carries exactly
    // the particles' mass. Trapezoidal rule on a grid of dx/50 over a
    // piecewise cubic: error ~ (dx/50)^2 / h^2 x 1e-2 ~ 1e-9, so 1e-8.
    const auto p = worksheet(2.0, sph::Boundary::none, 100);
    const double a = -0.5 - 0.05, b = 0.5 + 0.05;
    const int n = 100 * 50 * 11 / 10;
    double integral = 0.0;
    for (int k = 0; k <= n; ++k) {
        const double x = a + (b - a) * k / n;
        double rho = 0.0;
        for (sph::Index j = 0; j < p.size(); ++j) rho += p.m[j] * sph::plain::W(x - p.x[j], p.h[j]);
        integral += (k == 0 || k == n ? 0.5 : 1.0) * rho * (b - a) / n;
    }
    CHECK_RELATIVE(integral, p.m.sum(), 1e-8);
}

TEST_CASE("the sorted sweep's band holds exactly the brute-force pairs") {
    // The loops visit the pairs (i, i+k) of each run and count those that
    // interact: every brute-force pair must be visited, each once, the band no
    // wider than the farthest pair needs.
    // The last trials have many blocks of 64 and h jumping tenfold at
    // x = 0.5, with now and then one particle whose h is a hundred times the
    // rest: each block's search stops at its own reach, which must still
    // take in a large h that reaches back from the blocks on its right.
    std::mt19937 rng(15);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 24; ++trial) {
        const bool stepped = trial >= 20;
        const int n = stepped ? 1500 + 250 * (trial - 20) : 50 + trial * 17;
        sph::Array x(n), h(n);
        // Odd trials: one h for all (the sweep's two-pointer path); even: each its own.
        const double h_all = 0.002 + 0.02 * u(rng);
        for (int i = 0; i < n; ++i) { x[i] = u(rng); h[i] = trial % 2 ? h_all : 0.002 + 0.02 * u(rng); }
        std::sort(x.data(), x.data() + n);
        if (stepped)
            for (int i = 0; i < n; ++i) h[i] = (x[i] < 0.5 ? 0.0003 : 0.003) * (i % 97 == 3 ? 100.0 : 1.0) * (1.0 + 0.1 * u(rng));
        if (trial == 0) x[5] = x[4];   // a tie is ordered too
        std::set<std::pair<sph::Index, sph::Index>> brute, band;
        sph::Index widest = 0;
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j)
                if (std::abs(x[i] - x[j]) < sph::kernel_support * std::max(h[i], h[j])) {
                    brute.insert({i, j});
                    widest = std::max<sph::Index>(widest, j - i);
                }
        const auto pairs = sph::find_pairs(x, h);
        for (const auto& [k, begin, end] : pairs.ranges)
            for (sph::Index i = begin; i < end; ++i)
                if (sph::interacting(x, h, i, i + k)) CHECK(band.insert({i, i + k}).second);   // each pair once
        CHECK(pairs.k_max == widest);
        CHECK(band == brute);
    }
}

TEST_CASE("a search that starts from the last one's bands finds what a search from nothing finds") {
    // A project check of a fast path: find_pairs into a Pairs that holds an
    // earlier search keeps each block's band where its two end checks hold
    // and searches the block again elsewhere; it must give the bands and
    // ranges of a search into an empty Pairs, to the last range: for h that
    // barely move (every band kept) and move a lot (many searched again),
    // particles that move, one h and many, blocks without pairs, and
    // another number of particles.
    // The reference is worked out here, not by find_pairs: a block's band is
    // the farthest offset at which one of its particles interacts, and its
    // ranges are (k, begin, min(end, n - k)) for k = 1 ... band.
    std::mt19937 rng(28);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const auto expected = [](const sph::Array& x, const sph::Array& h, const sph::Pairs& found) {
        const sph::Index n = x.size(), blocks = (n + sph::Pairs::block - 1) / sph::Pairs::block;
        const double reach = sph::kernel_support * h.maxCoeff();   // no pair interacts farther apart
        std::vector<sph::Pairs::Range> ranges;
        sph::Index k_max = 0;
        for (sph::Index b = 0; b < blocks; ++b) {
            const sph::Index begin = b * sph::Pairs::block, end = std::min(n, begin + sph::Pairs::block);
            sph::Index band = 0;
            for (sph::Index i = begin; i < end; ++i)
                for (sph::Index j = i + 1; j < n && x[j] - x[i] < reach; ++j)
                    if (sph::interacting(x, h, i, j)) band = std::max(band, j - i);
            for (sph::Index k = 1; k <= band; ++k) ranges.push_back({k, begin, std::min(end, n - k)});
            k_max = std::max(k_max, band);
        }
        bool same = found.ranges.size() == ranges.size() && found.k_max == k_max && found.one_h == (h.minCoeff() == h.maxCoeff());
        for (std::size_t r = 0; same && r < ranges.size(); ++r)
            same = found.ranges[r].k == ranges[r].k && found.ranges[r].begin == ranges[r].begin && found.ranges[r].end == ranges[r].end;
        return same;
    };
    sph::Pairs warm;   // one Pairs through every trial: each search starts from the one before
    int searches = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const int n = 300 + 97 * trial;
        sph::Array x(n), h(n);
        for (int i = 0; i < n; ++i) x[i] = u(rng);
        std::sort(x.data(), x.data() + n);
        const bool one_h_before = trial % 5 == 0;
        for (int i = 0; i < n; ++i) {   // one h, or dense and rarefied halves with sparse outliers
            const double base = one_h_before ? 2.0 / n : (x[i] < 0.5 ? 0.6 : 3.0) / n;
            h[i] = base * (one_h_before ? 1.0 : (1.0 + 0.2 * u(rng)) * (i % 89 == 7 ? 30.0 : 1.0));
        }
        if (trial % 7 == 3) h.segment(0, n / 3).setConstant(1e-9);   // blocks without a pair
        sph::find_pairs(x, h, warm);
        CHECK(expected(x, h, warm));
        for (const double change : {1e-6, 1e-3, 0.1, 0.6}) {
            CAPTURE(trial);
            CAPTURE(change);
            sph::Array h_new(n);
            for (int i = 0; i < n; ++i) h_new[i] = h[i] * (1.0 + change * (2.0 * u(rng) - 1.0));
            if (trial % 6 == 1 && change == 0.1) h_new.setConstant(h_new.maxCoeff());   // one h from here on
            if (trial % 3 == 2) {   // the particles move too, a fraction of their spacing, staying in order
                for (int i = 1; i + 1 < n; ++i) x[i] += 0.3 * change * (u(rng) - 0.5) * std::min(x[i + 1] - x[i], x[i] - x[i - 1]);
            }
            const long generation = warm.generation;
            sph::find_pairs(x, h_new, warm);
            CHECK(warm.generation == generation + 1);   // a list made from the old pairs knows it is old
            CHECK(expected(x, h_new, warm));
            h = h_new;
            ++searches;
        }
    }
    CHECK(searches == 160);
    // One particle fewer, the same blocks and bands: the last block's ranges
    // end one sooner.
    sph::Array x = sph::Array::LinSpaced(500, 0.0, 1.0), h = sph::Array::Constant(500, 0.004);
    sph::find_pairs(x, h, warm);
    const sph::Array x_fewer = x.head(499), h_fewer = h.head(499);
    sph::find_pairs(x_fewer, h_fewer, warm);
    CHECK(expected(x_fewer, h_fewer, warm));
    // Out of order is refused from a warm start as from nothing.
    sph::find_pairs(x, h, warm);
    std::swap(x[300], x[301]);
    CHECK_THROWS_WITH_AS(sph::find_pairs(x, h, warm), doctest::Contains("out of order: x[301]"), std::runtime_error);
}

TEST_CASE("the neighbour search refuses particles out of order") {
    sph::Array x(3), h = sph::Array::Constant(3, 0.1);
    x << 0.0, 0.2, 0.1;
    CHECK_THROWS_WITH_AS(sph::find_pairs(x, h), doctest::Contains("out of order: x[2]"), std::runtime_error);
}

TEST_CASE("summation density: the fast sum equals the lesson's, for each kernel, one h or many") {
    // The fast path adds the pairs offset by offset in vector loops, the
    // lesson's sum pair by pair from the neighbour list, with the kernel in
    // another form: the same terms in another order, so the densities agree
    // to round-off of a sum of ten positive terms, 1e-13. Equal spacing with
    // fixed h has one h (the fast path's one-kernel-value loop); equal masses
    // have two spacings, and so two h; lesson 06's solve gives each its own.
    for (const sph::Kernel kernel : {sph::Kernel::m4, sph::Kernel::wendland_c2})
        for (const sph::Layout layout : {sph::Layout::equal_spacing, sph::Layout::equal_mass})
            for (const sph::Boundary boundary : {sph::Boundary::none, sph::Boundary::fixed})
                for (const double h_over_dx : {1.0, 1.3, 2.0}) {
                    const sph::Model m{.h_over_dx = h_over_dx, .boundary = boundary, .kernel = kernel};
                    CAPTURE(h_over_dx);
                    CAPTURE(int(kernel));
                    CAPTURE(int(layout));
                    CAPTURE(int(boundary));
                    sph::Particles fast = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 300, layout), m);
                    // Some disorder, so that no two pairs are alike.
                    for (sph::Index i = fast.first; i < fast.last; ++i)
                        fast.x[i] += 0.1 * (fast.h[i] / h_over_dx) * std::sin(12.9898 * double(i));
                    sph::Particles plain = fast;
                    sph::Pairs pairs = sph::find_pairs(fast.x, fast.h);
                    CHECK(pairs.one_h == (layout == sph::Layout::equal_spacing));
                    sph::summation_density(fast, m, pairs);
                    sph::plain_summation_density(plain, m, pairs);
                    for (sph::Index i = 0; i < fast.size(); ++i) REQUIRE_RELATIVE(fast.rho[i], plain.rho[i], 1e-13);
                }
}

TEST_CASE("walls of ghosts: rebuilt in place when their sources stay, the same to the last bit as a new copy") {
    // A project check of a fast path: rebuild_ghosts writes the ghosts where
    // they are when each has the same source as before, and makes a new copy
    // of every particle otherwise. A copy told it has no ghosts yet (its
    // ghost_source emptied) takes the second way; both must give the same
    // particles, every array to the last bit. Then once more with a particle
    // moved into a wall's reach, where the sources change.
    for (const auto boundary : {sph::Boundary::reflecting, sph::Boundary::periodic}) {
        CAPTURE(int(boundary));
        sph::Model model;
        model.boundary = boundary;
        sph::Particles p = sph::make_particles(sph::worksheet_tube, 200, model);
        for (sph::Index i = p.first; i < p.last; ++i) {   // moving and unevenly heated, so that every array differs along the tube
            p.v[i] = 0.3 * std::sin(40.0 * p.x[i]);
            p.a[i] = std::cos(17.0 * p.x[i]);
            p.rho[i] *= 1.0 + 0.1 * std::sin(23.0 * p.x[i]);
            p.h[i] *= 1.0 + 0.05 * std::sin(29.0 * p.x[i]);
        }
        sph::rebuild_ghosts(p, boundary);
        for (const double shift : {1e-4, 0.02}) {   // the sources stay; a particle comes within reach
            auto real = [&](sph::Array& q) { return q.segment(p.first, p.real_count()); };
            real(p.x) += shift * (real(p.x) - 0.5 * (p.x_lo + p.x_hi));
            real(p.v) += 0.01;   // and what the ghosts copy from their sources changes too
            real(p.rho) *= 1.001;
            real(p.h) *= 1.0001;
            sph::Particles fresh = p;
            fresh.ghost_source.clear();
            const std::vector<sph::Index> sources_before = p.ghost_source;
            sph::rebuild_ghosts(p, boundary);
            sph::rebuild_ghosts(fresh, boundary);
            CAPTURE(shift);
            CHECK((p.ghost_source == sources_before) == (shift < 1e-3));   // both ways were taken
            REQUIRE(p.first == fresh.first);
            REQUIRE(p.last == fresh.last);
            REQUIRE(p.ghost_source == fresh.ghost_source);
            const auto a = p.arrays(), b = fresh.arrays();
            for (std::size_t k = 0; k < a.size(); ++k) {
                CAPTURE(k);
                REQUIRE(a[k]->size() == b[k]->size());
                CHECK(std::memcmp(a[k]->data(), b[k]->data(), sizeof(double) * std::size_t(a[k]->size())) == 0);
            }
        }
    }
}

TEST_CASE("figures match the committed expected figures") {
    sph::test::check_lesson_figures();
}

}  // TEST_SUITE
