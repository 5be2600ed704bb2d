// Lesson 02, the learner's checks: summation_density
// (lessons/02_density/density.cpp), by what every correct version of it
// satisfies: each real particle's sum over every particle within reach,
// itself included, with its own h; the boundary particles untouched; the
// same answer however often it is called; and with lesson 01's kernel, the
// worksheet's densities away from the jump. (The project's own checks are
// tests/test_02_density.cpp.)
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "judge.hpp"
#include "lessons/01_kernel/kernel.hpp"
#include "lessons/02_density/density.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"
#include "sph/shock_tube.hpp"

using sph::judge::Check;
using sph::judge::expect_near;
using sph::judge::fail;
using sph::judge::show;

namespace {

// A kernel of the checks' own, even and reaching 2h like M4, so that these
// checks test the sum and not lesson 01's W.
double W_test(double r, double h) {
    const double q = std::abs(r) / h;
    return q < 2.0 ? (1.0 - 0.5 * q) * (1.0 - 0.5 * q) / h : 0.0;
}

// The worksheet's tube on 60 particles, h = 1.3 spacings, the boundary
// particles at a density of their own (7), the real ones moved a little so
// that no two pairs are alike, and every particle given a mass and an h of
// its own: a sum that takes m_i for m_j, or h_j or the pair's mean h for
// h_i, then differs from the right one at every particle, not only where the
// worksheet's masses change.
sph::Particles particles() {
    const sph::Model model{.h_over_dx = 1.3, .boundary = sph::Boundary::fixed};
    sph::Particles p = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 60, sph::Layout::equal_mass), model);
    for (sph::Index i = p.first; i < p.last; ++i) p.x[i] += 0.1 * (p.h[i] / 1.3) * std::sin(12.9898 * double(i));
    for (sph::Index i = 0; i < p.size(); ++i) {
        p.m[i] *= 1.0 + 0.3 * std::sin(7.3 * double(i));
        p.h[i] *= 1.0 + 0.15 * std::cos(3.7 * double(i));
    }
    for (sph::Index i = 0; i < p.size(); ++i)
        if (!p.is_real(i)) p.rho[i] = 7.0;
    return p;
}

std::vector<sph::Pair> pairs_of(const sph::Particles& p) {
    std::vector<sph::Pair> list;
    sph::list_pairs(sph::find_pairs(p.x, p.h), p.x, p.h, list);
    return list;
}

// sum over every particle j of mass(i, j) W(x_i - x_j, width(i, j)), j = i
// included unless told: the sum as written, and the sums of the usual slips.
double sum_for(const sph::Particles& p, sph::Index i, const std::function<double(sph::Index, sph::Index)>& mass,
               const std::function<double(sph::Index, sph::Index)>& width, bool self = true,
               const std::function<bool(sph::Index, sph::Index)>& counted = {}) {
    double rho = 0.0;
    for (sph::Index j = 0; j < p.size(); ++j) {
        if (j == i && !self) continue;
        if (counted && j != i && !counted(i, j)) continue;
        rho += mass(i, j) * W_test(p.x[i] - p.x[j], width(i, j));
    }
    return rho;
}

bool near(double a, double b) { return std::abs(a - b) <= 1e-12 * std::abs(b); }

// Runs the learner's sum on fresh particles; fails, naming the slip, if a
// real particle's density is not the sum as written.
void check_sums(bool twice) {
    sph::Particles p = particles();
    const sph::Array before = p.rho;
    const auto pairs = pairs_of(p);
    sph::plain::summation_density(p, pairs, W_test);
    if (twice) sph::plain::summation_density(p, pairs, W_test);
    const auto m_j = [&](sph::Index, sph::Index j) { return p.m[j]; };
    const auto m_i = [&](sph::Index i, sph::Index) { return p.m[i]; };
    const auto h_i = [&](sph::Index i, sph::Index) { return p.h[i]; };
    const auto h_j = [&](sph::Index, sph::Index j) { return p.h[j]; };
    const auto h_ij = [&](sph::Index i, sph::Index j) { return 0.5 * (p.h[i] + p.h[j]); };
    for (sph::Index i = p.first; i < p.last; ++i) {
        // A sum of about ten positive terms: round-off, 1e-12 of it.
        const double want = sum_for(p, i, m_j, h_i), got = p.rho[i];
        sph::judge::margin(std::abs(got - want) / (1e-12 * want));
        if (near(got, want)) continue;
        const std::string inputs = "particle " + std::to_string(i - p.first) + " of 60 (x = " + show(p.x[i]) + ", h = " +
                                   show(p.h[i]) + ", m = " + show(p.m[i]) + "; every particle has a mass and an h of its own)" +
                                   ", with a kernel of the checks' own" + (twice ? ", the sum made twice" : "");
        const int digits = sph::judge::digits_to_tell(got, want);
        sph::judge::Wrong w{"", inputs, "rho = " + show(want, digits) + "  (sum_j m_j W(x_i - x_j, h_i), j = i included)",
                            "rho = " + show(got, digits), ""};
        if (near(got, want + before[i]) || near(got, 2.0 * want + before[i]) || near(got, 2.0 * want)) {
            w.what = "summation_density adds to the density the particle had: each sum starts afresh";
            w.hint = "set rho_i to its own term m_i W(0, h_i) first (or to zero), then add the neighbours";
        } else if (near(got, sum_for(p, i, m_j, h_i, false))) {
            w.what = "the particle's own mass is missing from its density: the sum includes j = i";
            w.hint = "rho_i starts at m_i W(0, h_i): the particle itself, at distance zero";
        } else if (near(got, sum_for(p, i, m_j, h_j))) {
            w.what = "rho_i takes W(x_i - x_j, h_j): each particle's sum uses its own h, h_i";
            w.hint = "for the pair (i, j): rho_i += m_j W(x_ij, h_i) and rho_j += m_i W(x_ij, h_j)";
        } else if (near(got, sum_for(p, i, m_j, h_ij))) {
            w.what = "rho_i takes the pair's mean h, (h_i + h_j) / 2: the density sum takes each particle's own h, h_i";
            w.hint = "with one h for all the two agree; from lesson 06 on each particle's h follows its own density, "
                     "h_i = eta m_i / rho_i, and that needs rho_i summed at h_i: rho_i += m_j W(x_ij, h_i)";
        } else if (near(got, sum_for(p, i, m_i, h_i))) {
            w.what = "rho_i adds its own mass for each neighbour: it adds the neighbour's, m_j";
            w.hint = "for the pair (i, j): rho_i += m_j W(x_ij, h_i) and rho_j += m_i W(x_ij, h_j)";
        } else if (near(got, sum_for(p, i, m_j, h_i, true, [](sph::Index a, sph::Index b) { return b > a; })) ||
                   near(got, sum_for(p, i, m_j, h_i, true, [](sph::Index a, sph::Index b) { return b < a; }))) {
            w.what = "each pair adds to one of its particles only: it adds to both";
            w.hint = "the list has each pair once, i < j: rho_i += m_j W(x_ij, h_i) and rho_j += m_i W(x_ij, h_j)";
        } else {
            w.what = "rho_i is not sum_j m_j W(x_i - x_j, h_i) over the particles within reach";
            w.hint = "the pairs list every pair within reach once (i < j), boundary particles included as neighbours";
        }
        fail(w);
    }
    for (sph::Index i = 0; i < p.size(); ++i)
        if (!p.is_real(i) && p.rho[i] != before[i])
            fail({"summation_density changed a boundary particle's density: they keep theirs",
                  "boundary particle " + std::to_string(i) + " (x = " + show(p.x[i]) + ")", "rho = " + show(before[i]),
                  "rho = " + show(p.rho[i]),
                  "sum for the real particles only, p.first <= i < p.last (p.is_real(i)); boundary particles are neighbours, not summed"});
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<Check> checks = {
        {"each real particle's density is the sum over its neighbours, itself included, with its own h",
         [] { check_sums(false); }},
        {"made twice, the sum is the same", [] { check_sums(true); }},
        {"with lesson 01's W, the worksheet's densities 1 and 0.25 away from the jump", [] {
             // h = 2 dx, where the M4 sum over a lattice is exactly one: 1e-12.
             const sph::Model model{.h_over_dx = 2.0, .boundary = sph::Boundary::fixed};
             sph::Particles p = sph::make_particles(sph::worksheet_tube, 200, model);
             sph::plain::summation_density(p, pairs_of(p), sph::plain::W);
             for (sph::Index i = p.first; i < p.last; ++i) {
                 if (std::abs(p.x[i]) < 4.0 * p.h[i]) continue;   // the jump, smoothed over 2h each side
                 const double want = p.x[i] < 0.0 ? 1.0 : 0.25;
                 expect_near("rho", p.rho[i], want, 1e-12 * want,
                             {"with lesson 01's W the density is not the worksheet's, away from the jump",
                              "particle " + std::to_string(i - p.first) + " of 200 at x = " + show(p.x[i]) + ", h = 2 dx", "", "",
                              "at h = 2 dx the M4 sum over a lattice is exactly one (lesson 01): check that W is lesson 01's, passed in"});
             }
         }},
    };
    return sph::judge::run("02", checks, argc, argv);
}
