// Lesson 09, the learner's checks: W_C2(r, h) and dW_C2(r, h), the Wendland
// C2 kernel in one dimension with reach 2h (lessons/09_wendland/wendland.cpp),
// by what every correct version of them satisfies: its peak, its closed form
// on dense points of q that no one can predict (drawn afresh each run, from
// a seed the messages print), its symmetry, its reach, its normalisation by
// a rule fine enough to see 1e-4 of the peak, its derivative against its
// closed form and against a finite difference of W_C2 itself; and the
// lesson's run with it against the exact solution. These are checks of a
// learner's code; the project's own are tests/test_09_wendland.cpp.
//
// The closed form (lessons/09_wendland/wendland.hpp), q = |r| / h:
//   W_C2  = 5/(8h) (1 - q/2)^3 (1 + 3q/2)           for q < 2, else 0,
//   dW_C2 = -15/(8h^2) q (1 - q/2)^2 sign(r)        for q < 2, else 0.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "judge.hpp"
#include "simpson.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "lessons/09_wendland/wendland.hpp"
#include "sph/errors.hpp"
#include "sph/leapfrog.hpp"
#include "sph/riemann.hpp"
#include "sph/shock_tube.hpp"

using sph::judge::Check;
using sph::judge::fail;
using sph::judge::show;
using sph::judge::Wrong;
using sph::plain::dW_C2;
using sph::plain::W_C2;

namespace {

// Helpers of this file's own (common.hpp is shared by every lesson's checks).

// value with n significant figures.
std::string figures(double value, int n) {
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", n, value);
    return text;
}
// The fewest figures, from 6 up, at which a and b read differently: what a
// message needs to show the difference (six can hide it).
int figures_to_tell(double a, double b) {
    for (int n = 6; n <= 17; ++n)
        if (figures(a, n) != figures(b, n)) return n;
    return 6;   // the same to the last figure
}

// |got - want| <= tolerance, else fail with `expected` and `got` written to
// the figures that tell them apart (formula: how `want` was made).
void expect(const std::string& name, double got, double want, double tolerance, Wrong w, const std::string& formula = "") {
    const double error = std::abs(got - want);
    sph::judge::margin(error / tolerance);
    if (error <= tolerance) return;
    const int n = figures_to_tell(want, got);
    if (w.expected.empty()) w.expected = name + " = " + figures(want, n) + (formula.empty() ? "" : "  (" + formula + ")");
    if (w.got.empty()) w.got = name + " = " + figures(got, n);
    fail(std::move(w));
}

// a and b equal to round-off (1e-11: far above it, far below any slip's
// size): how the checks recognise the form of a usual mistake.
bool same(double a, double b) { return std::abs(a - b) <= 1e-11 * std::max(std::abs(a), std::abs(b)); }

// The random points: a seed drawn each run unless SPH_JUDGE_SEED gives one,
// so that no set of points can be learned, and any failure repeated.
unsigned long long the_seed() {
    static const unsigned long long seed = [] {
        if (const char* s = std::getenv("SPH_JUDGE_SEED")) return std::strtoull(s, nullptr, 10);
        return (static_cast<unsigned long long>(std::random_device{}()) << 32) ^ std::random_device{}();
    }();
    return seed;
}
std::string seed_note() {
    return "random points, seed " + std::to_string(the_seed()) + " (SPH_JUDGE_SEED=" + std::to_string(the_seed()) +
           " draws them again)";
}
// n values of q uniform on [lo, hi), drawn from the seed (each check its own
// stream, so that one check's points do not depend on another's).
std::vector<double> random_q(int stream, int n, double lo, double hi) {
    std::mt19937_64 gen(the_seed() + 0x9E3779B97F4A7C15ull * static_cast<unsigned long long>(stream));
    std::uniform_real_distribution<double> u(lo, hi);
    std::vector<double> q(n);
    for (double& x : q) x = u(gen);
    return q;
}

// Smoothing lengths unlike one another and unlike 1, so that h enters as the
// closed form says (a missing or extra 1/h shows).
const double hs[] = {0.37, 1.0, 2.6};

std::string at(double r, double h) {
    return "r = " + figures(r, 17) + ", h = " + show(h) + " (q = " + figures(std::abs(r) / h, 17) + ")";
}

// The closed forms, and the forms of the usual mistakes, of the shape in q.
double shape(double q) { return q < 2.0 ? std::pow(1.0 - 0.5 * q, 3) * (1.0 + 1.5 * q) : 0.0; }
double d_shape(double q) { return q < 2.0 ? -3.0 * q * std::pow(1.0 - 0.5 * q, 2) : 0.0; }
double W_want(double r, double h) { return 5.0 / (8.0 * h) * shape(std::abs(r) / h); }
double dW_want(double r, double h) { return (r < 0.0 ? -1.0 : 1.0) * 5.0 / (8.0 * h * h) * d_shape(std::abs(r) / h); }
double shape_3d(double q) { return q < 2.0 ? std::pow(1.0 - 0.5 * q, 4) * (1.0 + 2.0 * q) : 0.0; }   // 2D/3D's
double shape_reach_h(double q) { return q < 1.0 ? std::pow(1.0 - q, 3) * (1.0 + 3.0 * q) : 0.0; }   // reach h
double shape_3q(double q) { return q < 2.0 ? std::pow(1.0 - 0.5 * q, 3) * (1.0 + 3.0 * q) : 0.0; }   // 3q for 3q/2

const double peak_scale = 5.0 / 8.0;   // W_C2(0, h) h

// What a wrong W_C2(r, h) looks like, if it is a usual mistake: "" if none.
void name_W_fault(double r, double h, double got, Wrong& w) {
    const double q = std::abs(r) / h, c = 5.0 / (8.0 * h);
    if (q < 2.0 && same(got, c * shape_3d(q))) {
        w.what = "W_C2 is the 2D/3D Wendland C2, (1 - q/2)^4 (1 + 2q): in one dimension it is (1 - q/2)^3 (1 + 3q/2)";
        w.hint = "Wendland's functions depend on the dimension; lesson 09's is the 1D one, with the factor 5/(8h)";
    } else if (same(got, c * shape_reach_h(q))) {
        w.what = "W_C2 reaches only h, (1 - q)^3 (1 + 3q): this lesson's reaches 2h, like M4, so its polynomial is in q/2";
        w.hint = "W_C2 = 5/(8h) (1 - q/2)^3 (1 + 3q/2) for q = |r|/h < 2";
    } else if (q < 2.0 && same(got, c * shape_3q(q))) {
        w.what = "W_C2's second factor is (1 + 3q): it is (1 + 3q/2), with q = |r| / h";
        w.hint = "(1 - q/2)^3 (1 + 3q/2): in the variable q/2 it is Wendland's (1 - s)^3 (1 + 3s)";
    } else {
        w.what = "W_C2(r, h) is not 5/(8h) (1 - q/2)^3 (1 + 3q/2)";
        w.hint = "q = |r| / h; (1 - q/2)^3 (1 + 3q/2) for q < 2, times 5/(8h); 0 from q = 2 on";
    }
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<Check> checks = {
        {"W_C2 at its peak, r = 0: 5/(8h)", [] {
             // Two roundings: 1e-14 of the value.
             for (const double h : hs) {
                 const double want = peak_scale / h, got = W_C2(0.0, h);
                 Wrong w{"", "r = 0, h = " + show(h), "", "", ""};
                 const double k = got * h;
                 if (std::abs(k - 2.0 / 3.0) < 1e-12) {
                     w.what = "W_C2(0, h) is 2/(3h), M4's peak: Wendland C2's factor in front is 5/(8h)";
                     w.hint = "each kernel has its own factor, the one that makes it integrate to one: 5/8 x 2 x 4/5 = 1";
                 } else if (std::abs(k - 1.25) < 1e-12) {
                     w.what = "W_C2(0, h) is 5/(4h), twice the peak: 5/4 is the factor over the whole reach H = 2h, 5/(4H) = 5/(8h)";
                     w.hint = "with q = |r| / h the factor is 5/(8h)";
                 } else if (std::abs(k - 1.0) < 1e-12) {
                     w.what = "W_C2(0, h) is 1/h, not 5/(8h): the factor in front is 5/(8h)";
                     w.hint = "5/(8h) makes the kernel integrate to one";
                 } else if (h != 1.0 && std::abs(got - peak_scale) < 1e-12) {
                     w.what = "W_C2(0, h) is 5/8 whatever h: the factor is 5/(8h), a kernel has the units of 1/length";
                     w.hint = "divide by h: W_C2 = 5/(8h) (...)";
                 } else {
                     w.what = "W_C2(0, h) is not the peak of the Wendland C2 kernel, 5/(8h)";
                     w.hint = "at q = 0 both factors of (1 - q/2)^3 (1 + 3q/2) are 1";
                 }
                 expect("W_C2(0, h)", got, want, 1e-14 * want, w, "5/(8h)");
             }
         }},
        {"W_C2 is its closed form at dense random q in [0, 2)", [] {
             // The closed form evaluated twice in different orders differs by
             // round-off of its terms; a form that expands the polynomial,
             // 1 - 3/2 q^2 + q^3 - 3/16 q^4, adds terms up to 18 times the
             // peak near q = 2 (1 + 6 + 8 + 3): 1e-13 of the peak covers that
             // many times over, and a band wrong by 1e-4 of the peak fails.
             // 4000 points on [0, 2): a band of q wider than 1e-3 holds one on
             // average.
             for (const double h : hs)
                 for (const double q : random_q(1, 4000, 0.0, 2.0)) {
                     const double r = q * h, want = W_want(r, h), got = W_C2(r, h);
                     if (std::abs(got - want) <= 1e-13 * peak_scale / h) {
                         sph::judge::margin(std::abs(got - want) / (1e-13 * peak_scale / h));
                         continue;
                     }
                     Wrong w{"", at(r, h) + "; " + seed_note(), "", "", ""};
                     name_W_fault(r, h, got, w);
                     expect("W_C2", got, want, 1e-13 * peak_scale / h, w, "5/(8h) (1 - q/2)^3 (1 + 3q/2)");
                 }
         }},
        {"W_C2 is even: W_C2(-r, h) = W_C2(r, h)", [] {
             // Both take the same |r|: equal to the last bit in the closed
             // form; 1e-15 of the peak allows a form that rounds by sign.
             for (const double h : hs)
                 for (const double q : random_q(2, 1000, 0.0, 2.6)) {
                     const double r = q * h, got = W_C2(-r, h), want = W_C2(r, h);
                     Wrong w{"W_C2(-r, h) differs from W_C2(r, h): the kernel sees only the distance", at(-r, h) + "; " + seed_note(),
                             "", "", "q = |r| / h, with the absolute value"};
                     // Negative q put into the polynomial: a learner's q = r / h.
                     if (q < 2.0 && same(got, 5.0 / (8.0 * h) * std::pow(1.0 + 0.5 * q, 3) * (1.0 - 1.5 * q)))
                         w.what = "W_C2(-r, h) is the polynomial at negative q: q = r / h lost the absolute value";
                     expect("W_C2(-r, h)", got, want, 1e-15 * peak_scale / h, w, "W_C2(r, h)");
                 }
         }},
        {"W_C2 is zero from 2h on", [] {
             // Exactly 0 there; 1e-15 of the peak allows a form that rounds to
             // a tiny number instead.
             std::vector<double> qs = random_q(3, 1000, 2.0, 6.0);
             qs.push_back(2.0);
             qs.push_back(1e3);
             for (const double h : hs)
                 for (const double q : qs)
                     for (const double r : {q * h, -q * h}) {
                         const double got = W_C2(r, h);
                         Wrong w{"W_C2(r, h) is not zero at 2h and beyond: the kernel reaches only 2h", at(r, h) + "; " + seed_note(),
                                 "", "", "W_C2 = 0 for q >= 2"};
                         if (got < 0.0)
                             w.what = "W_C2(r, h) is negative beyond 2h: the polynomial goes on past its reach, where (1 - q/2)^3 < 0";
                         expect("W_C2", got, 0.0, 1e-15 * peak_scale / h, w, "0 for q >= 2");
                     }
         }},
        {"W_C2 integrates to one, by a rule that sees 1e-4 of the peak", [] {
             // Composite Simpson on 4000 panels of [-2.2h, 2.2h]: on the
             // kernel's pieces, polynomials of degree 4, its error is below
             // 1e-12 (the panel's width to the 4th power times W's 4th
             // derivative), and round-off of 4000 terms is ~1e-13: 1e-10.
             // A W_C2 wrong by 1e-4 of the peak over one panel (1e-3 h) moves
             // the integral by 2e-8 or more: it shows.
             for (const double h : hs) {
                 const double integral = sph::test::simpson([h](double r) { return W_C2(r, h); }, -2.2 * h, 2.2 * h, 4000);
                 expect("the integral of W_C2 over r", integral, 1.0, 1e-10,
                        {"W_C2(r, h) does not integrate to one: a particle's mass would not be what it is", "h = " + show(h) +
                             ", composite Simpson on 4000 panels of [-2.2h, 2.2h]", "", "",
                         "5/(8h) and (1 - q/2)^3 (1 + 3q/2) together integrate to one: 5/8 x 2 x 4/5 = 1"});
             }
         }},
        {"dW_C2(0, h) = 0 and dW_C2 is odd", [] {
             // 0 at r = 0 exactly in the closed form (q = 0); dW_C2(-r) and
             // -dW_C2(r) take the same |r|: a few roundings of values up to
             // 15/(8h^2), so 1e-14 / h^2; 1e-15 / h^2 allows a rounded zero.
             for (const double h : hs) {
                 const double at_0 = dW_C2(0.0, h);
                 Wrong w0{"dW_C2(0, h) is not zero: W_C2 has a smooth peak at r = 0", "r = 0, h = " + show(h), "", "",
                          "dW_C2/dq = -3q (1 - q/2)^2 times 5/(8h^2) is 0 at q = 0"};
                 if (same(std::abs(at_0), 1.5 * 5.0 / (8.0 * h * h)) || same(std::abs(at_0), 1.5 * 5.0 / (8.0 * h))) {
                     w0.what = "dW_C2(0, h) is not zero: it has only one of the product rule's two terms";
                     w0.hint = "d/dq [(1 - q/2)^3 (1 + 3q/2)] = -3/2 (1 - q/2)^2 (1 + 3q/2) + 3/2 (1 - q/2)^3 = -3q (1 - q/2)^2";
                 }
                 expect("dW_C2(0, h)", at_0, 0.0, 1e-15 / (h * h), w0);
                 for (const double q : random_q(4, 1000, 0.0, 2.0)) {
                     const double r = q * h, got = dW_C2(-r, h), want = -dW_C2(r, h);
                     Wrong w{"dW_C2(-r, h) is not -dW_C2(r, h): the derivative of an even function is odd", at(-r, h) + "; " + seed_note(),
                             "", "", "dW/dr = dW/dq dq/dr, and dq/dr = sign(r) / h"};
                     if (std::abs(got + want) <= 1e-14 * std::abs(want) && want != 0.0)
                         w.what = "dW_C2 is even, the same at -r as at r: dq/dr = sign(r) / h, so it changes sign with r";
                     expect("dW_C2(-r, h)", got, want, 1e-14 / (h * h), w, "-dW_C2(r, h)");
                 }
             }
         }},
        {"dW_C2 is its closed form at dense random q in [0, 2)", [] {
             // -15/(8h^2) q (1 - q/2)^2, in any order or expanded (terms up to
             // 8 times the largest value): 1e-13 of 15/(8h^2), as for W_C2.
             for (const double h : hs)
                 for (const double q : random_q(5, 4000, 0.0, 2.0))
                     for (const double r : {q * h, -q * h}) {
                         const double want = dW_want(r, h), got = dW_C2(r, h), tol = 1e-13 * 15.0 / (8.0 * h * h);
                         if (std::abs(got - want) <= tol) {
                             sph::judge::margin(std::abs(got - want) / tol);
                             continue;
                         }
                         const double s = r < 0.0 ? -1.0 : 1.0, c = 5.0 / (8.0 * h * h), a = 1.0 - 0.5 * q;
                         Wrong w{"dW_C2(r, h) is not the closed form -15/(8h^2) q (1 - q/2)^2 sign(r)", at(r, h) + "; " + seed_note(), "",
                                 "", "d/dq of (1 - q/2)^3 (1 + 3q/2) is -3q (1 - q/2)^2; times 5/(8h) and dq/dr = sign(r)/h"};
                         if (same(got, -want)) {
                             w.what = "dW_C2 has the wrong sign: W_C2 falls away from r = 0, so dW_C2 < 0 for r > 0";
                             w.hint = "d/dq of (1 - q/2)^3 (1 + 3q/2) is -3q (1 - q/2)^2: negative";
                         } else if (same(got, want * h)) {
                             w.what = "dW_C2 is dW/dq: the chain rule's dq/dr = 1/h is missing";
                             w.hint = "dW/dr = dW/dq dq/dr, with dq/dr = sign(r) / h: the factor in front is 5/(8h^2)";
                         } else if (same(got, want / h)) {
                             w.what = "dW_C2 has one 1/h too many: the factor in front is 5/(8h^2)";
                             w.hint = "5/(8h) from W_C2 and 1/h from dq/dr";
                         } else if (same(got, s * c * -1.5 * a * a * (1.0 + 1.5 * q)) || same(got, s * c * 1.5 * a * a * a)) {
                             w.what = "dW_C2 has only one of the product rule's two terms";
                             w.hint = "d/dq [(1 - q/2)^3 (1 + 3q/2)] = -3/2 (1 - q/2)^2 (1 + 3q/2) + 3/2 (1 - q/2)^3 = -3q (1 - q/2)^2";
                         }
                         expect("dW_C2", got, want, tol, w, "-15/(8h^2) q (1 - q/2)^2 sign(r)");
                     }
         }},
        {"dW_C2 against a centred difference of your W_C2", [] {
             // (W(r + d) - W(r - d)) / 2d is off by d^2 W'''/6 ~ 1e-12 / h^2
             // at d = 1e-6 h, plus round-off ~1e-16 / d ~ 1e-10 / h^2: 1e-8 /
             // h^2 covers both; a slip in a coefficient is 1e-3 / h^2 or more.
             for (const double h : hs)
                 for (const double q : random_q(6, 1000, -2.0, 2.0)) {
                     const double r = q * h, d = 1e-6 * h;
                     if (std::abs(q) > 2.0 - 2e-6) continue;   // the difference would straddle the reach (the next check's)
                     const double fd = (W_C2(r + d, h) - W_C2(r - d, h)) / (2.0 * d);
                     expect("dW_C2", dW_C2(r, h), fd, 1e-8 / (h * h),
                            {"dW_C2(r, h) is not the derivative of your W_C2(r, h)", at(r, h) + "; " + seed_note(), "", "",
                             "dW_C2 and W_C2 must agree: the forces take dW_C2, the density W_C2"},
                            "(W_C2(r + d) - W_C2(r - d)) / 2d, d = 1e-6 h");
                 }
         }},
        {"dW_C2 is zero from 2h on", [] {
             // Exactly 0 there; 1e-15 / h^2 allows a form that rounds to a
             // tiny number instead.
             std::vector<double> qs = random_q(7, 1000, 2.0, 6.0);
             qs.push_back(2.0);
             for (const double h : hs)
                 for (const double q : qs)
                     for (const double r : {q * h, -q * h})
                         expect("dW_C2", dW_C2(r, h), 0.0, 1e-15 / (h * h),
                                {"dW_C2(r, h) is not zero at 2h and beyond: the kernel reaches only 2h", at(r, h) + "; " + seed_note(),
                                 "", "", "dW_C2 = 0 for q >= 2"},
                                "0 for q >= 2");
         }},
        {"lesson 09's run with Wendland C2 at h = 3 m/rho: its error against the exact solution, as the solver's", [] {
             // The lesson's run (lesson 06's grad-h model, Wendland C2 at
             // h = 3 m/rho, N = 1000 equal masses, to t = 0.2) with every
             // lesson's functions as they are linked, and the same run with
             // the solver's own loops (sph::fast_steps(), its own Wendland
             // kernel, src/sph/kernels.hpp), which the lesson's tests hold
             // equal to the lesson's functions. A correct W_C2 changes the
             // run by round-off only, which the solve for h and the steps
             // carry on; 1e-3 of the solver's L1 is far above that and below
             // what a wrong kernel does to it.
             sph::Model model = sph::grad_h_model();
             model.kernel = sph::Kernel::wendland_c2;
             model.h_over_dx = 3.0;
             const sph::Particles start =
                 sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 1000, sph::Layout::equal_mass), model);
             const auto exact = sph::exact_solution(sph::worksheet_tube, model.gamma);
             const sph::Run solver = sph::run_leapfrog(start, model, sph::worksheet_times, {}, {}, sph::fast_steps());
             if (solver.stopped) throw std::runtime_error("the solver's own run stopped: " + *solver.stopped);
             model.max_steps = 10 * solver.steps;   // a run whose step has collapsed stops
             const sph::Run run = sph::run_leapfrog(start, model, sph::worksheet_times, {}, {}, sph::plain_steps());
             const std::string what = "lesson 06's grad-h model with Wendland C2, h = 3 m/rho, N = 1000 equal masses, to t = 0.2";
             if (run.stopped)
                 fail({"lesson 09's run with your Wendland C2 breaks down", what, "t = 0.2 in " + std::to_string(solver.steps) + " steps",
                       *run.stopped, "the checks of W_C2 and dW_C2 above passed: look at how h is solved with them (lesson 06)"});
             const double want = sph::l1_density_error(solver.p, exact, solver.t, -0.4, 0.4);
             const double got = sph::l1_density_error(run.p, exact, run.t, -0.4, 0.4);
             expect("L1(rho) on [-0.4, 0.4]", got, want, 1e-3 * want,
                    {"lesson 09's run with your Wendland C2 is not as close to the exact solution as the solver's", what, "", "",
                     "the kernel checks above passed: look at what else lesson 09's run takes from lessons 01-08"},
                    "the solver's own loops");
         }},
    };
    return sph::judge::run("09", checks, argc, argv);
}
