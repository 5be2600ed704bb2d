// Lesson 01, the learner's checks: W(r, h) and dW(r, h) of eq. (10)
// (lessons/01_kernel/kernel.cpp), by what every correct version of them
// satisfies: the kernel's value on each branch, its peak, its reach, its
// symmetry, continuity and normalisation, and its derivative against a
// finite difference of W itself. (The project's own checks are
// tests/test_01_kernel.cpp.)
#include <cmath>
#include <random>

#include "judge.hpp"
#include "simpson.hpp"
#include "lessons/01_kernel/kernel.hpp"

using sph::judge::Check;
using sph::judge::expect_near;
using sph::judge::fail;
using sph::judge::show;
using sph::plain::dW;
using sph::plain::W;

namespace {

const double hs[] = {0.5, 1.0, 2.5};   // a few smoothing lengths: h must enter as eq. (10) says

std::string at(double r, double h) { return "r = " + show(r) + ", h = " + show(h) + " (q = " + show(std::abs(r) / h) + ")"; }

using sph::test::simpson;   // tests/simpson.hpp

}  // namespace

int main(int argc, char** argv) {
    const std::vector<Check> checks = {
        {"W at its peak, r = 0: 2/(3h)", [] {
             // Two roundings: 1e-14 of the value.
             for (const double h : hs) {
                 const double want = 2.0 / (3.0 * h), got = W(0.0, h);
                 const bool one_over_h = std::abs(got * h - 1.0) < 1e-12;
                 expect_near("W(0, h)", got, want, 1e-14 * want,
                             {one_over_h ? "W(0, h) is 1/h, not 2/(3h): eq. (10)'s factor in front is 2/(3h)"
                                         : "W(0, h) is not the peak of eq. (10), 2/(3h)",
                              at(0.0, h), "", "",
                              one_over_h ? "with 1/h the kernel would hold 3/2 of each particle's mass; 2/(3h) makes it integrate to one"
                                         : "at q = 0 the first branch is 2/(3h) (1 - 0 + 0)"});
             }
         }},
        {"W on the first branch, q = 0.5", [] {
             for (const double h : hs) {
                 const double q = 0.5, want = 2.0 / (3.0 * h) * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
                 expect_near("W", W(q * h, h), want, 1e-14 * want,
                             {"W(r, h) does not follow eq. (10)'s first branch, for q < 1", at(q * h, h),
                              "W = " + show(want) + "  (2/(3h) (1 - 3/2 q^2 + 3/4 q^3))", "",
                              "q = |r| / h, and the branch is 1 - (3/2) q^2 + (3/4) q^3, times 2/(3h)"});
             }
         }},
        {"W on the second branch, q = 1.5", [] {
             for (const double h : hs) {
                 const double q = 1.5, want = 2.0 / (3.0 * h) * 0.25 * std::pow(2.0 - q, 3), got = W(q * h, h);
                 if (got < 0.0)
                     fail({"W(r, h) is negative at q = 1.5: eq. (10)'s second branch is (2 - q)^3 / 4", at(q * h, h),
                           "W = " + show(want) + "  (2/(3h) (2 - q)^3 / 4)", "W = " + show(got),
                           "the worksheet prints (2 - q^3): a misprint (lesson 01's text says why: only (2 - q)^3 ends at zero at 2h)"});
                 expect_near("W", got, want, 1e-14 * want,
                             {"W(r, h) does not follow eq. (10)'s second branch, for 1 <= q < 2", at(q * h, h),
                              "W = " + show(want) + "  (2/(3h) (2 - q)^3 / 4)", "", "the branch is (1/4)(2 - q)^3, times 2/(3h)"});
             }
         }},
        {"W against eq. (10) at random points of q", [] {
             // Points a learner cannot aim at: a value right at a few
             // chosen q and wrong in a band between them fails here. 20000
             // points on [0, 2.5) put about 8 in any band of width 1e-3.
             // Two roundings of a few terms: 1e-13 of the peak.
             std::mt19937_64 random(sph::judge::seed());
             std::uniform_real_distribution<double> uniform(0.0, 2.5);
             for (int k = 0; k < 20000; ++k) {
                 const double h = hs[k % 3], q = uniform(random), r = q * h;   // (r < 0: the next check)
                 const double want = q < 1.0   ? 2.0 / (3.0 * h) * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
                                     : q < 2.0 ? 2.0 / (3.0 * h) * 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q)
                                               : 0.0;
                 expect_near("W", W(r, h), want, 1e-13 * 2.0 / (3.0 * h),
                             {std::string("W(r, h) does not follow eq. (10) at q = ") + show(q, 10) +
                                  (q < 1.0 ? ", on its first branch" : q < 2.0 ? ", on its second branch" : ", beyond its reach 2h"),
                              at(r, h) + "; " + sph::judge::seed_line(),
                              "", "", "each branch of eq. (10) holds on the whole of its range of q, not only at the points checked above"});
             }
         }},
        {"W is even: W(-r, h) = W(r, h)", [] {
             std::mt19937_64 random(sph::judge::seed() + 1);
             std::uniform_real_distribution<double> uniform(0.0, 2.5);
             for (const double h : hs)
                 for (int k = 1; k < 2000; ++k) {
                     const double r = (k < 40 ? 0.05 * k : uniform(random)) * h;
                     expect_near("W(-r, h)", W(-r, h), W(r, h), 1e-15 * 2.0 / (3.0 * h),
                                 {"W(-r, h) differs from W(r, h): the kernel sees only the distance, q = |r| / h", at(-r, h),
                                  "W(-r, h) = W(r, h) = " + show(W(r, h)), "",
                                  "q = |r| / h, with the absolute value: for r < 0, r / h is negative and no branch of eq. (10) is meant for it"});
                 }
         }},
        {"W is zero from 2h on", [] {
             // W is exactly 0 there; 1e-15 of the peak allows a form that
             // rounds to a tiny number instead.
             for (const double h : hs)
                 for (const double q : {2.0, 2.2, 3.0, 50.0})
                     for (const double r : {q * h, -q * h})
                         expect_near("W", W(r, h), 0.0, 1e-15 / h,
                                     {"W(r, h) is not zero at 2h and beyond: the kernel reaches only 2h", at(r, h), "", "",
                                      "eq. (10): W = 0 for q >= 2"});
         }},
        {"W is continuous at q = 1 and q = 2, and never negative", [] {
             // Across 2e-13 h the value may change by slope x step, so 1e-12
             // of the peak.
             for (const double h : hs) {
                 for (const double q : {1.0, 2.0})
                     expect_near("W just above", W((q + 1e-13) * h, h), W((q - 1e-13) * h, h), 1e-12 * 2.0 / (3.0 * h),
                                 {"W(r, h) jumps at q = " + show(q) + ": eq. (10)'s branches meet there", at(q * h, h),
                                  "W just below = " + show(W((q - 1e-13) * h, h)), "", "each branch must give the same value where they meet"});
                 for (int k = 0; k <= 300; ++k)
                     if (W(0.01 * k * h, h) < 0.0)
                         fail({"W(r, h) is negative", at(0.01 * k * h, h), "W >= 0", "W = " + show(W(0.01 * k * h, h)),
                               "every branch of eq. (10) is >= 0 for q < 2"});
             }
         }},
        {"W integrates to one", [] {
             // Simpson's rule is exact on each cubic piece, and on 2000
             // intervals a piece it sees a departure of W anywhere: a bump of
             // 1e-4 of the peak over 1e-3 h moves the integral by 1e-7, far
             // above the round-off of the sum, 1e-12.
             for (const double h : hs) {
                 double integral = 0.0;
                 for (int piece = -2; piece < 2; ++piece)
                     integral += simpson([h](double r) { return W(r, h); }, piece * h, (piece + 1) * h, 2000);
                 expect_near("the integral of W over r", integral, 1.0, 1e-12,
                             {"W(r, h) does not integrate to one: a particle's mass would not be what it is", "h = " + show(h), "", "",
                              "the factor 2/(3h) and the branches of eq. (10) together make the integral one"});
             }
         }},
        {"dW(0, h) = 0 and dW is odd", [] {
             for (const double h : hs) {
                 expect_near("dW(0, h)", dW(0.0, h), 0.0, 1e-15 / (h * h),
                             {"dW(0, h) is not zero: W has its peak at r = 0", at(0.0, h), "", "", "at q = 0 the first branch's slope is 0"});
                 for (int k = 1; k < 40; ++k) {
                     const double r = 0.05 * k * h;
                     if (std::abs(dW(-r, h) - dW(r, h)) <= 1e-14 / (h * h) && dW(r, h) != 0.0)
                         fail({"dW(r, h) is even where it must be odd: the factor sign(r) of dq/dr = sign(r) / h is missing", at(-r, h),
                               "dW(-r, h) = " + show(-dW(r, h)) + "  (-dW(r, h))", "dW(-r, h) = " + show(dW(-r, h)) + ", the same as dW(r, h)",
                               "W falls on both sides of r = 0, so its slope is negative for r > 0 and positive for r < 0"});
                     expect_near("dW(-r, h)", dW(-r, h), -dW(r, h), 1e-14 / (h * h),
                                 {"dW(-r, h) is not -dW(r, h): the derivative of an even function is odd", at(-r, h), "", "",
                                  "dW/dr = dW/dq dq/dr, and dq/dr = sign(r) / h"});
                 }
             }
         }},
        {"dW(r, h) against a centred difference of your W", [] {
             // (W(r + d) - W(r - d)) / 2d is off by d^2 W'''/6 ~ 1e-12 / h^2
             // at d = 1e-6 h, plus round-off ~1e-16 / d ~ 1e-10 / h^2: 1e-8 /
             // h^2 covers both; a slip in a coefficient of dW is 1e-3 / h^2 or more.
             // Each point at a random place in its 1/260 of the range: dense,
             // and not where a learner could aim.
             std::mt19937_64 random(sph::judge::seed() + 2);
             std::uniform_real_distribution<double> uniform(0.0, 1.0);
             for (const double h : hs)
                 for (int k = -259; k <= 259; ++k) {
                     const double d = 1e-6 * h;
                     double r = 2.6 * h * (k + uniform(random)) / 260;
                     for (const double join : {1.0, 2.0})   // off the joins at q = 1 and 2, where W has no second derivative
                         if (std::abs(std::abs(r) / h - join) < 1e-5) r += 2e-5 * h;
                     const double fd = (W(r + d, h) - W(r - d, h)) / (2.0 * d), got = dW(r, h);
                     // The usual slips, each a factor of the whole derivative.
                     const bool off = std::abs(got - fd) > 1e-8 / (h * h);
                     const auto is = [&](double factor) { return off && std::abs(got - factor * fd) <= 1e-8 / (h * h); };
                     if (h != 1.0 && is(-1.0))
                         fail({"dW(r, h) has the wrong sign: W falls as |r| grows, so dW < 0 for r > 0", at(r, h),
                               "dW = " + show(fd), "dW = " + show(got), "differentiate each branch in q, then multiply by dq/dr = sign(r) / h"});
                     if (h != 1.0 && is(h))
                         fail({"dW(r, h) is dW/dq: the factor dq/dr = 1/h is missing", at(r, h), "dW = " + show(fd) + "  (dW/dq / h)",
                               "dW = " + show(got) + ", h times that", "dW/dr = dW/dq dq/dr, and q = |r| / h"});
                     if (h != 1.0 && is(1.0 / h))
                         fail({"dW(r, h) is divided by h once too often: dW/dr = dW/dq / h, with W's own 1/h inside dW/dq", at(r, h),
                               "dW = " + show(fd), "dW = " + show(got) + ", 1/h times that", "W carries 2/(3h) and dq/dr another 1/h: 1/h^2 in all"});
                     expect_near("dW", got, fd, 1e-8 / (h * h),
                                 {"dW(r, h) is not the derivative of your W(r, h)", at(r, h) + "; " + sph::judge::seed_line(),
                                  "dW = " + show(fd) + "  ((W(r + d) - W(r - d)) / 2d, d = 1e-6 h)", "",
                                  "differentiate each branch in q, then multiply by dq/dr = sign(r) / h"});
                 }
         }},
    };
    return sph::judge::run("01", checks, argc, argv);
}
