// Lesson 11, the learner's checks: pressure_at, summation_pressure,
// solve_pressure_smoothing_lengths, add_pressure_energy_pair_forces and
// add_pair_levelling_conduction (lessons/11_pressure_energy/pressure_energy.cpp),
// by what every correct version satisfies: the summed pressure and density
// at one particle, on hand-built particles whose masses, energies and h all
// differ, and its dP/dh against a centred difference of that sum; the sum
// over the pairs at each particle's own h; h from the pressure, h P = eta x,
// with P, rho and Omega at that h; one pair's force and heat against the
// formulation's equations and what they conserve; the levelling conduction's
// sign, its formula and when it acts; a contact in pressure balance, which
// the summed pressure keeps level; and the lesson's run against the exact
// solution. These are checks of a learner's code; the project's own are
// tests/test_11_pressure_energy.cpp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "lessons/11_pressure_energy/pressure_energy.hpp"
#include "sph/errors.hpp"
#include "sph/leapfrog.hpp"
#include "sph/neighbours.hpp"
#include "sph/riemann.hpp"
#include "sph/shock_tube.hpp"
#include "sph/smoothing_length.hpp"

using sph::Array;
using sph::Index;
using sph::judge::Check;
using sph::judge::fail;
using sph::judge::show;
using sph::judge::Wrong;

namespace {

// Helpers of this file's own (common.hpp is shared by every lesson's checks).

// value with n significant figures.
std::string figures(double value, int n) {
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", n, value);
    return text;
}
// The fewest figures, from 6 up, at which a and b read differently (6 if
// they do not).
int figures_to_tell(double a, double b) {
    for (int n = 6; n <= 17; ++n)
        if (figures(a, n) != figures(b, n)) return n;
    return 6;
}
std::string two(const std::string& name_a, double want_a, double got_a, const std::string& name_b, double want_b,
                 double got_b, bool want) {
    const int na = figures_to_tell(want_a, got_a), nb = figures_to_tell(want_b, got_b);
    return name_a + " = " + figures(want ? want_a : got_a, na) + ", " + name_b + " = " + figures(want ? want_b : got_b, nb);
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

// A kernel of the checks' own, smooth, even and reaching 2h like M4, so that
// these checks test the sums and not lesson 01's kernel:
// W = 15/(32h) (1 - q^2/4)^2, which integrates to one, and its dW/dr.
double W_test(double r, double h) {
    const double q = std::abs(r) / h, s = 1.0 - 0.25 * q * q;
    return q < 2.0 ? 15.0 / (32.0 * h) * s * s : 0.0;
}
double dW_test(double r, double h) {
    const double q = std::abs(r) / h;
    return q < 2.0 ? -15.0 * r * (1.0 - 0.25 * q * q) / (32.0 * h * h * h) : 0.0;
}
const std::string kernel_note = "W(r, h) = 15/(32h) (1 - q^2/4)^2 of the checks' own";

const double gamma_ = 5.0 / 3.0;   // not the worksheet's 1.4: gamma - 1 must come from gamma

// Fourteen particles, unevenly spaced, two boundary particles at each end:
// masses that jump 4:1 in the middle (as at the worksheet's contact) and vary
// besides, eps hot on the light side, h unlike each other's; rho and P hold
// values that are not the sums (a sum must not read them).
sph::Particles particles() {
    const Index n = 14;
    sph::Particles p = sph::judge::blank(n, 2, 12);
    for (Index k = 0; k < n; ++k) {
        const bool light = k >= 7;
        p.x[k] = 0.1 * double(k) + 0.025 * std::sin(5.3 * double(k));
        p.m[k] = (light ? 0.025 : 0.1) * (1.0 + 0.3 * std::sin(2.9 * double(k)));
        p.eps[k] = (light ? 4.0 : 1.0) * (1.0 + 0.25 * std::cos(3.7 * double(k)));
        p.h[k] = 0.12 + 0.06 * (0.5 + 0.5 * std::sin(1.3 * double(k)));
        p.rho[k] = 7.0;
        p.P[k] = 3.0;
    }
    return p;
}
std::string who(const sph::Particles& p, Index i) {
    return std::string(p.is_real(i) ? "particle " : "boundary particle ") + std::to_string(i) + " of " + std::to_string(p.size()) +
           " (x = " + show(p.x[i]) + ", m = " + show(p.m[i]) + ", eps = " + show(p.eps[i]) + ")";
}
const std::string set_note = "14 unevenly spaced particles, masses 4:1 across the middle, eps 1 | 4, gamma = 5/3, " + kernel_note;

// The sums at particle i with smoothing length h over every particle within
// 2h, as the lesson writes them, and the forms of the usual slips.
enum class Sum { lesson, own_share, no_self, no_gamma, rho_eps, left_only, right_only };
struct Sums {
    double P = 0.0, dP_dh = 0.0, rho = 0.0;
};
Sums sums_at(const sph::Particles& p, Index i, double h, Sum how = Sum::lesson) {
    Sums s;
    for (Index j = 0; j < p.size(); ++j) {
        if (j == i && how == Sum::no_self) continue;
        if ((how == Sum::left_only && j > i) || (how == Sum::right_only && j < i)) continue;
        const double r = p.x[i] - p.x[j];
        if (!(std::abs(r) < 2.0 * h)) continue;
        const Index k = how == Sum::own_share ? i : j;
        double x_k = (gamma_ - 1.0) * p.m[k] * p.eps[k];
        if (how == Sum::no_gamma) x_k = p.m[k] * p.eps[k];
        if (how == Sum::rho_eps) x_k = (gamma_ - 1.0) * p.rho[k] * p.eps[k];
        const double w = W_test(r, h);
        s.P += x_k * w;
        s.dP_dh += x_k * -(w + r * dW_test(r, h)) / h;
        s.rho += p.m[k] * w;
    }
    return s;
}

// Names the slip in a summed pressure, if it is a usual one.
void name_sum_fault(const sph::Particles& p, Index i, double h, double got, Wrong& w, bool pairs) {
    if (same(got, sums_at(p, i, h, Sum::no_self).P)) {
        w.what = "the particle's own share is missing from its pressure: the sum includes j = i";
        w.hint = "P_i starts at x_i W(0, h_i), x_i = (gamma - 1) m_i eps_i: the particle itself, at distance zero";
    } else if (same(got, sums_at(p, i, h, Sum::own_share).P)) {
        w.what = "P_i adds the particle's own share x_i for each neighbour: it adds the neighbour's, x_j = (gamma - 1) m_j eps_j";
        w.hint = "P_i = sum_j x_j W(x_i - x_j, h_i): each neighbour brings its own share";
    } else if (same(got, sums_at(p, i, h, Sum::no_gamma).P)) {
        w.what = "the pressure's shares leave out gamma - 1: x_j = (gamma - 1) m_j eps_j";
        w.hint = "P = (gamma - 1) rho eps summed: each share is (gamma - 1) m_j eps_j";
    } else if (same(got, sums_at(p, i, h, Sum::rho_eps).P)) {
        w.what = "the sum takes (gamma - 1) rho_j eps_j, an interpolated pressure: the shares are x_j = (gamma - 1) m_j eps_j";
        w.hint = "sum_j x_j W_ij with x_j = (gamma - 1) m_j eps_j, as lesson 02 sums m_j W_ij (not rho_j W_ij)";
    } else if (same(got, sums_at(p, i, h, Sum::left_only).P) || same(got, sums_at(p, i, h, Sum::right_only).P)) {
        w.what = pairs ? "each pair adds to one of its particles only: it adds to both" : "the sum takes the neighbours on one side only";
        w.hint = pairs ? "for the pair (i, j): P_i += x_j W(x_ij, h_i) and P_j += x_i W(x_ij, h_j)"
                       : "every particle within 2h of x_i, on both sides (the particles are ordered by x)";
    } else if (!pairs && same(got, sums_at(p, i, p.h[i]).P)) {
        w.what = "pressure_at sums at p.h[i]: it sums at the h it is given (the Newton iteration asks for many)";
        w.hint = "W(x_i - x_j, h) with the argument h";
    } else {
        w.what = pairs ? "P_i is not sum_j x_j W(x_i - x_j, h_i) over the particles within reach, itself included"
                       : "the summed P at one particle is not sum_j x_j W(x_i - x_j, h) over the particles within 2h, itself included";
        w.hint = "x_j = (gamma - 1) m_j eps_j; every particle within 2h, boundary particles included as neighbours";
    }
}

// ---- One pair ----

// Two particles, i on the left, every quantity of one unlike the other's
// (P the summed pressures, not (gamma - 1) rho eps); a and deps from other
// pairs already there.
struct PePair {
    sph::Particles p = sph::judge::blank(2, 0, 2);
    double v_ij = 0.5, dW_i = 37.0, dW_j = 23.0, Pi = 0.4;
    PePair() {
        p.x << 0.0, 0.01;
        p.m << 0.002, 0.003;
        p.rho << 1.0, 0.8;
        p.eps << 2.0, 3.5;
        p.P << 0.9, 0.6;
        p.Omega << 1.1, 0.95;
        p.a << 0.1, -0.2;
        p.deps << 0.05, 0.07;
    }
    std::string inputs(const std::string& energy) const {
        return "a pair i, j (i on the left) with m = 0.002, 0.003, eps = 2, 3.5, summed P = 0.9, 0.6, rho = 1, 0.8, Omega = 1.1, "
               "0.95, gamma = 5/3, v_ij = 0.5, dW_i = 37, dW_j = 23, Pi_ij = 0.4, energy " + energy +
               ", and a = 0.1, -0.2, deps = 0.05, 0.07 from other pairs";
    }
    double q_i() const { return (gamma_ - 1.0) * 2.0; }
    double q_j() const { return (gamma_ - 1.0) * 3.5; }
    double G_i() const { return q_i() * q_j() * dW_i / (1.1 * 0.9); }    // q_i q_j dW_i / (Omega_i P_i)
    double G_j() const { return q_i() * q_j() * dW_j / (0.95 * 0.6); }
    double G_Pi() const { return Pi * 0.5 * (dW_i + dW_j); }
    double F() const { return G_i() + G_j() + G_Pi(); }
};
const double m_i = 0.002, m_j = 0.003;   // the pair's, as PePair sets them

struct Added {
    double a_i, a_j, e_i, e_j;
};
Added added(const sph::Particles& after) {
    const PePair before;   // as it was before the pair added its terms
    return {after.a[0] - before.p.a[0], after.a[1] - before.p.a[1], after.deps[0] - before.p.deps[0],
            after.deps[1] - before.p.deps[1]};
}
const char* energy_name(sph::EnergyEquation e) { return e == sph::EnergyEquation::pdv ? "pdv" : "symmetric"; }

// ---- The levelling conduction ----

// Two particles, i on the left or on the right, with deps from other pairs;
// P_i against P_j and eps_i against eps_j as the case asks. dW_ij has the
// sign a kernel's gradient has, opposite to x_ij's.
struct LevelPair {
    sph::Particles p = sph::judge::blank(2, 0, 2);
    bool i_left;
    double x_ij, dW_ij, alpha_u = 0.7;
    LevelPair(double P_i, double P_j, double eps_i, double eps_j, bool i_on_left = true)
        : i_left(i_on_left), x_ij(i_on_left ? -0.01 : 0.01), dW_ij(i_on_left ? 30.0 : -30.0) {
        p.x << (i_left ? 0.0 : 0.01), (i_left ? 0.01 : 0.0);
        p.m << 0.002, 0.003;
        p.rho << 1.0, 0.8;
        p.P << P_i, P_j;
        p.eps << eps_i, eps_j;
        p.deps << 0.05, 0.07;
    }
    // v_ij for a pair that approaches (+1), is at rest (0) or recedes (-1).
    double v(int approach) const { return approach == 0 ? 0.0 : approach * (x_ij < 0.0 ? 0.3 : -0.3); }
    std::string inputs(double v_ij) const {
        return std::string("a pair i, j (i on the ") + (i_left ? "left" : "right") + ", x_ij = " + show(x_ij) +
               ") with m = 0.002, 0.003, rho = 1, 0.8, P = " + show(p.P[0]) + ", " + show(p.P[1]) + ", eps = " + show(p.eps[0]) +
               ", " + show(p.eps[1]) + ", gamma = 5/3, v_ij = " + show(v_ij) + ", dW_ij = " + show(dW_ij) +
               ", alpha_u = 0.7, and deps = 0.05, 0.07 from other pairs";
    }
    // The lesson's C_ij, with Price's eps term where `price` says (1: where
    // it has the sign of P_i - P_j, the lesson's; 2: always; 0: never).
    double C(int price) const {
        const double rho_ij = 0.9, dP = p.P[0] - p.P[1], v_sig = std::sqrt(std::abs(dP) / rho_ij);
        const double du_P = dP / ((gamma_ - 1.0) * rho_ij), du_eps = p.eps[0] - p.eps[1];
        const bool add = price == 2 || (price == 1 && du_eps * du_P > 0.0);
        return alpha_u * v_sig * (du_P + (add ? du_eps : 0.0)) / rho_ij * (x_ij < 0.0 ? -dW_ij : dW_ij);
    }
};

// The lesson's run and the solver's: the same model, particles and times.
struct Runs {
    sph::Run solver, yours;
};
Runs both_runs(const sph::Model& model, const sph::Particles& start, const std::vector<double>& times) {
    Runs r;
    r.solver = sph::run_leapfrog(start, model, times, {}, {}, sph::fast_steps());
    if (r.solver.stopped) throw std::runtime_error("the solver's own run stopped: " + *r.solver.stopped);
    sph::Model capped = model;
    capped.max_steps = 10 * r.solver.steps + 10;   // a run whose step has collapsed stops
    r.yours = sph::run_leapfrog(start, capped, times, {}, {}, sph::plain_steps());
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<Check> checks = {
        {"pressure_at: the summed P and rho at one particle, itself and every particle within 2h", [] {
             // Sums of up to 14 positive terms: 1e-13 of the sum.
             const sph::Particles p = particles();
             struct Case { Index i; double h; };
             // From the particle alone (h below half a spacing) to every one;
             // the first and last particles have neighbours on one side only.
             for (const Case c : {Case{6, 0.0331}, Case{6, 0.137}, Case{3, 0.211}, Case{9, 0.173}, Case{0, 0.157}, Case{13, 0.19},
                                  Case{7, 0.71}}) {
                 const Sums want = sums_at(p, c.i, c.h);
                 const sph::plain::PressureAt got = sph::plain::pressure_at(p, c.i, c.h, gamma_, W_test, dW_test);
                 const std::string inputs = who(p, c.i) + ", h = " + show(c.h) + " (p.h[i] = " + show(p.h[c.i]) + "); " + set_note;
                 if (!(std::abs(got.P - want.P) <= 1e-13 * want.P)) {
                     Wrong w{"", inputs, "", "", ""};
                     name_sum_fault(p, c.i, c.h, got.P, w, false);
                     expect("P", got.P, want.P, 1e-13 * want.P, w, "sum_j (gamma - 1) m_j eps_j W(x_i - x_j, h)");
                 }
                 sph::judge::margin(std::abs(got.P - want.P) / (1e-13 * want.P));
                 Wrong w{"the density summed beside the pressure is not sum_j m_j W(x_i - x_j, h)", inputs, "", "",
                         "rho = sum_j m_j W(x_i - x_j, h) over the same particles, itself included (lesson 02's sum at this h)"};
                 if (same(got.rho, sums_at(p, c.i, c.h, Sum::own_share).rho))
                     w.what = "the density adds the particle's own mass for each neighbour: it adds the neighbour's, m_j";
                 expect("rho", got.rho, want.rho, 1e-13 * want.rho, w, "sum_j m_j W(x_i - x_j, h)");
             }
         }},
        {"pressure_at: dP/dh against a centred difference of its own P in h", [] {
             // (P(h + d) - P(h - d)) / 2d at d = 1e-6 h is off by d^2 P'''/6
             // ~ 1e-12 P/h and by round-off ~1e-16 P / d = 1e-10 P/h: 1e-8
             // P/h covers both (no neighbour lies within 1e-4 h of the reach
             // 2h at these h, where W's second derivative jumps); leaving out
             // the r dW/dr of dW/dh moves dP/dh by a good part of P/h.
             const sph::Particles p = particles();
             struct Case { Index i; double h; };
             for (const Case c : {Case{6, 0.137}, Case{3, 0.211}, Case{9, 0.173}, Case{0, 0.157}, Case{12, 0.31}}) {
                 const double d = 1e-6 * c.h;
                 const auto at = [&](double h) { return sph::plain::pressure_at(p, c.i, h, gamma_, W_test, dW_test); };
                 const double P = at(c.h).P, got = at(c.h).dP_dh;
                 const double fd = (at(c.h + d).P - at(c.h - d).P) / (2.0 * d);
                 const std::string inputs = who(p, c.i) + ", h = " + show(c.h) + "; " + set_note;
                 Wrong w{"dP/dh is not the derivative of the summed P with respect to h", inputs, "", "",
                         "dW/dh = -(W + r dW/dr) / h in one dimension, summed with the same shares x_j"};
                 double no_r = 0.0, plus = 0.0, minus_r = 0.0;
                 for (Index j = 0; j < p.size(); ++j) {
                     const double r = p.x[c.i] - p.x[j];
                     if (!(std::abs(r) < 2.0 * c.h)) continue;
                     const double x_j = (gamma_ - 1.0) * p.m[j] * p.eps[j], W = W_test(r, c.h), rdW = r * dW_test(r, c.h);
                     no_r += x_j * -W / c.h;
                     plus += x_j * (W + rdW) / c.h;
                     minus_r += x_j * -(W - rdW) / c.h;
                 }
                 if (same(got, no_r)) {
                     w.what = "dP/dh leaves out the r dW/dr term: dW/dh = -(W + r dW/dr) / h";
                     w.hint = "W(r, h) = f(|r|/h) / h, so dW/dh = -f/h^2 - f' |r|/h^3 = -(W + r dW/dr) / h";
                 } else if (same(got, plus)) {
                     w.what = "dP/dh has the wrong sign: dW/dh = -(W + r dW/dr) / h";
                     w.hint = "a wider kernel is lower at its centre: near r = 0, dW/dh < 0";
                 } else if (same(got, minus_r)) {
                     w.what = "dP/dh takes -(W - r dW/dr) / h: the term is + r dW/dr (r dW/dr <= 0 for a kernel that falls)";
                     w.hint = "dW/dh = -(W + r dW/dr) / h, r = x_i - x_j and dW/dr at that r";
                 }
                 expect("dP/dh", got, fd, 1e-8 * P / c.h, w, "(P(h + d) - P(h - d)) / 2d, d = 1e-6 h");
             }
         }},
        {"summation_pressure: P_i at each real particle's own h, over the pairs, itself included; made twice, the same", [] {
             // Sums of up to 14 positive terms: 1e-13 of the sum.
             for (const bool twice : {false, true}) {
                 sph::Particles p = particles();
                 std::vector<sph::Pair> pairs;
                 sph::list_pairs(sph::find_pairs(p.x, p.h), p.x, p.h, pairs);
                 sph::plain::summation_pressure(p, pairs, gamma_, W_test);
                 if (twice) sph::plain::summation_pressure(p, pairs, gamma_, W_test);
                 const sph::Particles fresh = particles();
                 for (Index i = p.first; i < p.last; ++i) {
                     const double want = sums_at(fresh, i, fresh.h[i]).P, got = p.P[i];
                     sph::judge::margin(std::abs(got - want) / (1e-13 * want));
                     if (std::abs(got - want) <= 1e-13 * want) continue;
                     Wrong w{"", who(fresh, i) + ", h_i = " + show(fresh.h[i]) + (twice ? ", the sum made twice" : "") + "; " + set_note,
                             "", "", ""};
                     double own_h_j = 0.0;   // the neighbours' h in place of the particle's
                     for (Index j = 0; j < fresh.size(); ++j)
                         own_h_j += (gamma_ - 1.0) * fresh.m[j] * fresh.eps[j] * W_test(fresh.x[i] - fresh.x[j], fresh.h[j]);
                     if (twice && (same(got, 2.0 * want) || same(got, 2.0 * want + 3.0) || same(got, want + 3.0))) {
                         w.what = "summation_pressure adds to the pressure the particle had: each sum starts afresh";
                         w.hint = "set P_i to its own share x_i W(0, h_i) first, then add the neighbours'";
                     } else if (!twice && same(got, want + 3.0)) {
                         w.what = "summation_pressure adds to the pressure the particle had: each sum starts afresh";
                         w.hint = "set P_i to its own share x_i W(0, h_i) first, then add the neighbours'";
                     } else if (same(got, own_h_j)) {
                         w.what = "P_i takes W(x_i - x_j, h_j): each particle's sum uses its own h, h_i";
                         w.hint = "for the pair (i, j): P_i += x_j W(x_ij, h_i) and P_j += x_i W(x_ij, h_j)";
                     } else {
                         name_sum_fault(fresh, i, fresh.h[i], got, w, true);
                     }
                     expect("P_i", got, want, 1e-13 * want, w, "sum_j (gamma - 1) m_j eps_j W(x_i - x_j, h_i)");
                 }
             }
         }},
        {"solve_pressure_smoothing_lengths: h P = eta x at each real particle, with P, rho and Omega at that h", [] {
             // The solve stops when |eta x / h - P| < pressure_h_tolerance
             // eta x / h (sph/smoothing_length.hpp); the check's own sum at
             // that h differs by round-off only: twice the tolerance. P, rho
             // and Omega from the sums at the h found: 1e-12 (sums of a few
             // terms and one ratio).
             const double eta = 1.2;
             sph::Particles p = particles();
             const sph::Particles start = p;
             sph::plain::solve_pressure_smoothing_lengths(p, eta, gamma_, W_test, dW_test);
             for (Index i = 0; i < p.size(); ++i) {
                 if (p.is_real(i)) continue;
                 if (p.h[i] != start.h[i])
                     fail({"the solve changes a boundary particle's h: they keep theirs", who(p, i), "h = " + show(start.h[i]),
                           "h = " + show(p.h[i]), "solve for the real particles only, p.first <= i < p.last"});
             }
             for (Index i = p.first; i < p.last; ++i) {
                 const double h = p.h[i], x_i = (gamma_ - 1.0) * p.m[i] * p.eps[i];
                 const Sums s = sums_at(p, i, h);
                 const std::string inputs = who(p, i) + " starting at h = " + show(start.h[i]) + ", eta = 1.2; " + set_note;
                 const double f = eta * x_i / h - s.P, tol = 2.0 * sph::pressure_h_tolerance * eta * x_i / h;
                 sph::judge::margin(std::abs(f) / tol);
                 if (!(std::abs(f) <= tol)) {
                     Wrong w{"the h found is not the pressure's: h P = eta x, P summed at that h", inputs,
                             "eta x / h - P(h) = 0 to pressure_h_tolerance eta x / h = " + figures(tol / 2.0, 3),
                             "eta x / h - P(h) = " + figures(f, 6) + " at h = " + figures(h, 17),
                             "Newton on f(h) = eta x_i / h - P(h), f'(h) = -eta x_i / h^2 - dP/dh, from the particle's h, until |f| < "
                             "pressure_h_tolerance eta x_i / h"};
                     if (std::abs(eta * p.m[i] / h - s.rho) <= 1e-6 * s.rho)
                         w.what = "h follows the density, lesson 06's h = eta m / rho: here h P = eta x, x = (gamma - 1) m eps";
                     else if (std::abs(h - start.h[i]) == 0.0)
                         w.what = "the solve leaves h where it was: h P = eta x does not hold there";
                     else if (std::abs(f) <= 1e-5 * eta * x_i / h)
                         w.what = "h P = eta x holds only roughly: the solve stops at |f| < pressure_h_tolerance eta x / h";
                     fail(w);
                 }
                 const auto show_at = [&](const std::string& what, const std::string& hint) {
                     return Wrong{what, inputs + ", h found = " + figures(h, 17), "", "", hint};
                 };
                 if (!same(p.P[i], s.P) && same(p.P[i], start.P[i]))
                     fail(show_at("the solve does not set P_i: it leaves the pressure summed at the h it found in p.P",
                                  "p.P[i] = the summed P at the final h"));
                 expect("P_i", p.P[i], s.P, 1e-12 * s.P,
                        show_at("P_i is not the summed pressure at the h found", "p.P[i] = sum_j x_j W(x_i - x_j, h_i) at the final h"),
                        "sum_j x_j W(x_i - x_j, h)");
                 expect("rho_i", p.rho[i], s.rho, 1e-12 * s.rho,
                        show_at("rho_i is not the density summed at the h found", "p.rho[i] = sum_j m_j W(x_i - x_j, h_i) at the final h"),
                        "sum_j m_j W(x_i - x_j, h)");
                 const double Omega = 1.0 + h / s.P * s.dP_dh;
                 Wrong w = show_at("Omega_i is not the pressure's grad-h factor, 1 + (h_i / P_i) dP_i/dh_i",
                                   "Omega_i = 1 + h / P * dP/dh, from the same sums as the final h (Hopkins's f_ij = 1 / Omega_i)");
                 double drho_dh = 0.0;
                 for (Index j = 0; j < p.size(); ++j) {
                     const double r = p.x[i] - p.x[j];
                     if (std::abs(r) < 2.0 * h) drho_dh += p.m[j] * -(W_test(r, h) + r * dW_test(r, h)) / h;
                 }
                 if (same(p.Omega[i], 1.0 + h / s.rho * drho_dh))
                     w.what = "Omega_i is the density's, 1 + (h/rho) drho/dh: here h follows P, and Omega is the pressure's, 1 + (h/P) dP/dh";
                 else if (same(p.Omega[i], 1.0 - h / s.P * s.dP_dh))
                     w.what = "Omega_i has the wrong sign of its term: Omega_i = 1 + (h_i / P_i) dP_i/dh_i";
                 expect("Omega_i", p.Omega[i], Omega, 1e-12 * std::max(1.0, std::abs(Omega)), w, "1 + (h/P) dP/dh");
             }
         }},
        {"the pair force: one pair's accelerations, q_i q_j (dW_i/(Omega_i P_i) + dW_j/(Omega_j P_j)) + Pi_ij dW_ij", [] {
             for (const auto energy : {sph::EnergyEquation::pdv, sph::EnergyEquation::symmetric}) {
                 PePair t;
                 sph::plain::add_pressure_energy_pair_forces(t.p, 0, 1, t.v_ij, t.dW_i, t.dW_j, t.Pi, gamma_, energy);
                 const double F = t.F(), want_i = 0.1 - m_j * F, want_j = -0.2 + m_i * F;
                 const double tol_i = 1e-13 * std::abs(m_j * F), tol_j = 1e-13 * std::abs(m_i * F);   // a few roundings
                 sph::judge::margin(std::max(std::abs(t.p.a[0] - want_i) / tol_i, std::abs(t.p.a[1] - want_j) / tol_j));
                 if (std::abs(t.p.a[0] - want_i) <= tol_i && std::abs(t.p.a[1] - want_j) <= tol_j) continue;
                 const Added d = added(t.p);
                 const double F_i = -d.a_i / m_j, q_i = t.q_i(), q_j = t.q_j();
                 Wrong w{"", t.inputs(energy_name(energy)),
                         two("a_i", want_i, t.p.a[0], "a_j", want_j, t.p.a[1], true) +
                             "  (a_i -= m_j F_ij, a_j += m_i F_ij, F_ij = q_i q_j (dW_i/(Omega_i P_i) + dW_j/(Omega_j P_j)) + Pi_ij dW_ij)",
                         two("a_i", want_i, t.p.a[0], "a_j", want_j, t.p.a[1], false), ""};
                 const double de_form = 0.9 / (1.1 * 1.0) * t.dW_i + 0.6 / (0.95 * 0.64) * t.dW_j + t.G_Pi();
                 if (same(F_i, de_form)) {
                     w.what = "the pair force is lesson 06's, P_i/(Omega_i rho_i^2) dW_i + ...: pressure-energy's is q_i q_j dW_i/(Omega_i P_i) + ...";
                     w.hint = "the particle's volume is x_i / P_i here, not m_i / rho_i: F_ij = q_i q_j (dW_i/(Omega_i P_i) + dW_j/(Omega_j P_j)) + Pi_ij dW_ij";
                 } else if (same(F_i, q_i * q_i * t.dW_i / (1.1 * 0.9) + q_j * q_j * t.dW_j / (0.95 * 0.6) + t.G_Pi())) {
                     w.what = "each side's term takes its own q twice: both take q_i q_j, q = (gamma - 1) eps";
                     w.hint = "F_ij = q_i q_j [dW_i/(Omega_i P_i) + dW_j/(Omega_j P_j)] + Pi_ij dW_ij";
                 } else if (same(F_i, q_i * q_j * (t.dW_i / 0.9 + t.dW_j / 0.6) + t.G_Pi())) {
                     w.what = "the pair force leaves out Omega: each side's term is divided by Omega P";
                     w.hint = "F_ij = q_i q_j [dW_i/(Omega_i P_i) + dW_j/(Omega_j P_j)] + Pi_ij dW_ij";
                 } else if (same(F_i, t.G_i() + t.G_j())) {
                     w.what = "Pi_ij is missing from the pair force: F_ij ends in + Pi_ij dW_ij";
                     w.hint = "lesson 04's viscosity with the mean gradient dW_ij = (dW_i + dW_j)/2";
                 } else if (same(F_i, t.G_i() + t.G_j() + t.Pi * t.dW_i) || same(F_i, t.G_i() + t.G_j() + t.Pi * t.dW_j)) {
                     w.what = "Pi_ij takes one side's kernel gradient: it takes the mean, dW_ij = (dW_i + dW_j)/2";
                     w.hint = "F_ij = ... + Pi_ij (dW_i + dW_j) / 2";
                 } else if (same(d.a_i, m_j * F) && same(d.a_j, -m_i * F)) {
                     w.what = "the pair's accelerations have the wrong sign: a_i -= m_j F_ij, a_j += m_i F_ij";
                     w.hint = "the pressure pushes i (on the left) away from j: dW > 0 here, so a_i falls";
                 } else if (same(t.p.a[0], -m_j * F) || same(t.p.a[1], m_i * F)) {
                     w.what = "the pair sets a_i and a_j: it adds to them, the other pairs add theirs";
                     w.hint = "a_i -= ..., a_j += ...";
                 } else if (same(d.a_i, -m_i * F) || same(d.a_j, m_j * F)) {
                     w.what = "each particle is pushed with its own mass: a_i -= m_j F_ij, a_j += m_i F_ij";
                     w.hint = "the sum over neighbours j takes their masses m_j";
                 } else {
                     w.what = "the pair's accelerations do not follow pressure-energy SPH's force";
                     w.hint = "q = (gamma - 1) eps; F_ij = q_i q_j (dW_i/(Omega_i P_i) + dW_j/(Omega_j P_j)) + Pi_ij (dW_i + dW_j)/2";
                 }
                 fail(w);
             }
         }},
        {"the pair's heat: with pdv each its own P dV work and half the viscous heat; with symmetric half of F_ij v_ij each", [] {
             for (const auto energy : {sph::EnergyEquation::pdv, sph::EnergyEquation::symmetric}) {
                 PePair t;
                 sph::plain::add_pressure_energy_pair_forces(t.p, 0, 1, t.v_ij, t.dW_i, t.dW_j, t.Pi, gamma_, energy);
                 const bool pdv = energy == sph::EnergyEquation::pdv;
                 const double v = t.v_ij, F = t.F();
                 const double e_i = pdv ? m_j * (t.G_i() + 0.5 * t.G_Pi()) * v : 0.5 * m_j * F * v;
                 const double e_j = pdv ? m_i * (t.G_j() + 0.5 * t.G_Pi()) * v : 0.5 * m_i * F * v;
                 const double want_i = 0.05 + e_i, want_j = 0.07 + e_j;
                 // A few roundings of the pair's term: 1e-13 of it.
                 const double tol_i = 1e-13 * std::abs(e_i), tol_j = 1e-13 * std::abs(e_j);
                 sph::judge::margin(std::max(std::abs(t.p.deps[0] - want_i) / tol_i, std::abs(t.p.deps[1] - want_j) / tol_j));
                 if (std::abs(t.p.deps[0] - want_i) <= tol_i && std::abs(t.p.deps[1] - want_j) <= tol_j) continue;
                 const Added d = added(t.p);
                 Wrong w{"", t.inputs(energy_name(energy)),
                         two("deps_i", want_i, t.p.deps[0], "deps_j", want_j, t.p.deps[1], true) +
                             (pdv ? "  (deps_i += m_j (q_i q_j dW_i/(Omega_i P_i) + Pi_ij dW_ij / 2) v_ij, and j's mirror)"
                                  : "  (deps_i += m_j F_ij v_ij / 2, deps_j += m_i F_ij v_ij / 2)"),
                         two("deps_i", want_i, t.p.deps[0], "deps_j", want_j, t.p.deps[1], false), ""};
                 if (pdv && same(d.e_i, 0.5 * m_j * F * v) && same(d.e_j, 0.5 * m_i * F * v)) {
                     w.what = "with energy = pdv the heat is half the pair's work each: pdv gives each particle its own P dV work";
                     w.hint = "pdv: deps_i += m_j (q_i q_j dW_i/(Omega_i P_i) + Pi_ij dW_ij / 2) v_ij; symmetric: m_j F_ij v_ij / 2";
                 } else if (!pdv && same(d.e_i, m_j * (t.G_i() + 0.5 * t.G_Pi()) * v)) {
                     w.what = "with energy = symmetric the heat is each particle's own P dV work: symmetric gives half of F_ij v_ij each";
                     w.hint = "symmetric: deps_i += m_j F_ij v_ij / 2, deps_j += m_i F_ij v_ij / 2, as eq. (12)";
                 } else if (pdv && same(d.e_i, m_j * (t.G_j() + 0.5 * t.G_Pi()) * v)) {
                     w.what = "deps_i takes j's P dV term: each particle's own work has its own gradient, q_i q_j dW_i/(Omega_i P_i) for i";
                     w.hint = "deps_i += m_j (G_i + Pi_ij dW_ij / 2) v_ij, deps_j += m_i (G_j + Pi_ij dW_ij / 2) v_ij";
                 } else if (pdv && same(d.e_i, m_j * (t.G_i() + t.G_Pi()) * v)) {
                     w.what = "each particle takes all of the viscous heat: each takes half, Pi_ij dW_ij / 2";
                     w.hint = "the viscosity's work is shared: half to each particle";
                 } else if (same(d.e_i, -e_i) && same(d.e_j, -e_j)) {
                     w.what = "the pair's heat has the wrong sign: compression (v_ij dW > 0 here) heats";
                     w.hint = "deps += ... v_ij, with v_ij = v_i - v_j as given";
                 } else if (same(t.p.deps[0], e_i) || same(t.p.deps[1], e_j)) {
                     w.what = "the pair sets deps_i and deps_j: it adds to them, the other pairs add theirs";
                     w.hint = "deps_i += ..., deps_j += ...";
                 } else {
                     w.what = std::string("the pair's heat does not follow pressure-energy SPH's with energy = ") + energy_name(energy);
                     w.hint = "pdv: deps_i += m_j (q_i q_j dW_i/(Omega_i P_i) + Pi_ij dW_ij / 2) v_ij; symmetric: m_j F_ij v_ij / 2";
                 }
                 fail(w);
             }
         }},
        {"the pair force and heat are antisymmetric: momentum and energy are conserved, with both energy equations", [] {
             // What the pair adds: m_i da_i + m_j da_j = 0, and with v_i - v_j =
             // v_ij, sum m (v da + deps) = 0; sums of terms of the pair's size,
             // 1e-13 of their magnitudes.
             for (const auto energy : {sph::EnergyEquation::pdv, sph::EnergyEquation::symmetric}) {
                 PePair t;
                 sph::plain::add_pressure_energy_pair_forces(t.p, 0, 1, t.v_ij, t.dW_i, t.dW_j, t.Pi, gamma_, energy);
                 const Added d = added(t.p);
                 const double v_i = 0.2, v_j = v_i - t.v_ij;   // any pair of velocities with v_i - v_j = v_ij
                 const double momentum = m_i * d.a_i + m_j * d.a_j, ms = std::abs(m_i * d.a_i) + std::abs(m_j * d.a_j);
                 const double energy_sum = m_i * (v_i * d.a_i + d.e_i) + m_j * (v_j * d.a_j + d.e_j);
                 const double es = std::abs(m_i * v_i * d.a_i) + std::abs(m_i * d.e_i) + std::abs(m_j * v_j * d.a_j) + std::abs(m_j * d.e_j);
                 expect("m_i da_i + m_j da_j", momentum, 0.0, 1e-13 * ms,
                        {"the pair changes the total momentum: what j does to i, i does back to j", t.inputs(energy_name(energy)), "", "",
                         "a_i -= m_j F_ij and a_j += m_i F_ij, with one F_ij for both"});
                 expect("sum m (v da + deps)", energy_sum, 0.0, 1e-13 * es,
                        {"the pair changes the total energy: the work of its force must reappear as heat", t.inputs(energy_name(energy)),
                         "", "", "the two particles' heat adds up to m_i m_j F_ij v_ij, with either energy equation"});
             }
         }},
        {"levelling conduction: none between approaching particles, some between particles at rest or receding", [] {
             // No tolerance: an approaching pair adds nothing (deps exactly as
             // it was), and a pair at rest or receding with P_i != P_j adds
             // something (deps not as it was).
             for (const bool i_left : {true, false})
                 for (const int approach : {1, 0, -1}) {
                     LevelPair t(0.9, 0.6, 2.0, 3.5, i_left);
                     const double v_ij = t.v(approach);
                     sph::plain::add_pair_levelling_conduction(t.p, 0, 1, v_ij, t.dW_ij, t.alpha_u, gamma_);
                     const bool moved = t.p.deps[0] != 0.05 || t.p.deps[1] != 0.07;
                     if (approach > 0 && moved)
                         fail({"the levelling conduction acts between approaching particles (v_ij x_ij < 0): it leaves them to the viscosity",
                               t.inputs(v_ij), "deps = 0.05, 0.07 (unchanged)",
                               two("deps_i", 0.05, t.p.deps[0], "deps_j", 0.07, t.p.deps[1], false),
                               "if v_ij x_ij < 0 (approaching), return: a shock is the viscosity's"});
                     if (approach <= 0 && !moved)
                         fail({approach == 0 ? "no heat flows between particles at rest relative to each other: only approaching ones (v_ij x_ij < 0) are left out"
                                             : "no heat flows between receding particles: only approaching ones (v_ij x_ij < 0) are left out",
                               t.inputs(v_ij), "deps changed by the pair's conduction", "deps = 0.05, 0.07 (unchanged)",
                               "a contact at rest is where the levelling matters: return only if v_ij x_ij < 0, strictly"});
                 }
         }},
        {"levelling conduction: the heat flows from the higher pressure to the lower, and conserves energy", [] {
             // m_i deps_i + m_j deps_j: two terms of the pair's size, 1e-13 of
             // them. (eps_i - eps_j with the sign of P_i - P_j: both of du_ij's
             // terms then say which way the heat goes.)
             for (const bool i_left : {true, false})
                 for (const auto& [P_i, P_j] : {std::pair{0.9, 0.6}, std::pair{0.6, 0.9}})
                     for (const int approach : {0, -1}) {
                         LevelPair t(P_i, P_j, P_i > P_j ? 3.5 : 2.0, P_i > P_j ? 2.0 : 3.5, i_left);
                         const double v_ij = t.v(approach);
                         sph::plain::add_pair_levelling_conduction(t.p, 0, 1, v_ij, t.dW_ij, t.alpha_u, gamma_);
                         const double de_i = t.p.deps[0] - 0.05, de_j = t.p.deps[1] - 0.07;
                         const bool i_higher = P_i > P_j;
                         if ((i_higher && !(de_i < 0.0 && de_j > 0.0)) || (!i_higher && !(de_i > 0.0 && de_j < 0.0)))
                             fail({"the levelling heat does not flow from the higher pressure to the lower: it must lower the higher P",
                                   t.inputs(v_ij),
                                   std::string(i_higher ? "deps_i falls, deps_j rises" : "deps_i rises, deps_j falls") + " (P_" +
                                       (i_higher ? "i" : "j") + " is the higher)",
                                   "deps_i changes by " + figures(de_i, 6) + ", deps_j by " + figures(de_j, 6),
                                   "C_ij = alpha_u v_sig du_ij / rho_ij (x_ij/|x_ij|) dW_ij, and (x_ij/|x_ij|) dW_ij <= 0: deps_i += m_j C_ij, "
                                   "deps_j -= m_i C_ij"});
                         expect("m_i deps_i + m_j deps_j", m_i * de_i + m_j * de_j, 0.0,
                                1e-13 * (std::abs(m_i * de_i) + std::abs(m_j * de_j)),
                                {"the levelling conduction changes the total energy: what one particle loses the other gains", t.inputs(v_ij),
                                 "", "", "deps_i += m_j C_ij and deps_j -= m_i C_ij, with one C_ij"});
                     }
         }},
        {"levelling conduction: the pressure difference as an energy, and Price's eps term only where it levels P too", [] {
             // A few roundings of the formula: 1e-13 of the term.
             struct Case { double P_i, P_j, eps_i, eps_j; const char* about; };
             for (const bool i_left : {true, false})
                 for (const Case c : {Case{0.9, 0.6, 2.0, 3.5, "eps_i - eps_j against P_i - P_j: no eps term"},
                                      Case{0.9, 0.6, 3.5, 2.0, "eps_i - eps_j with P_i - P_j: the eps term added"},
                                      Case{0.6, 0.9, 2.0, 3.5, "eps_i - eps_j with P_i - P_j: the eps term added"}}) {
                     LevelPair t(c.P_i, c.P_j, c.eps_i, c.eps_j, i_left);
                     const double v_ij = t.v(-1);
                     sph::plain::add_pair_levelling_conduction(t.p, 0, 1, v_ij, t.dW_ij, t.alpha_u, gamma_);
                     const double C = t.C(1), want_i = 0.05 + m_j * C, want_j = 0.07 - m_i * C;
                     const double tol_i = 1e-13 * std::abs(m_j * C), tol_j = 1e-13 * std::abs(m_i * C);
                     sph::judge::margin(std::max(std::abs(t.p.deps[0] - want_i) / tol_i, std::abs(t.p.deps[1] - want_j) / tol_j));
                     if (std::abs(t.p.deps[0] - want_i) <= tol_i && std::abs(t.p.deps[1] - want_j) <= tol_j) continue;
                     const double got_C = (t.p.deps[0] - 0.05) / m_j;
                     Wrong w{"", t.inputs(v_ij) + " (" + c.about + ")",
                             two("deps_i", want_i, t.p.deps[0], "deps_j", want_j, t.p.deps[1], true) +
                                 "  (deps_i += m_j C_ij, deps_j -= m_i C_ij, C_ij = alpha_u v_sig du_ij / rho_ij (x_ij/|x_ij|) dW_ij)",
                             two("deps_i", want_i, t.p.deps[0], "deps_j", want_j, t.p.deps[1], false), ""};
                     const double rho_ij = 0.9, dP = c.P_i - c.P_j, v_sig = std::sqrt(std::abs(dP) / rho_ij);
                     if (same(got_C, t.C(2)) && t.C(2) != C) {
                         w.what = "Price's eps term is added where eps_i - eps_j has the other sign from P_i - P_j: there it would unlevel P";
                         w.hint = "du_ij = (P_i - P_j)/((gamma - 1) rho_ij) + (eps_i - eps_j if (eps_i - eps_j)(P_i - P_j) > 0, else 0)";
                     } else if (same(got_C, t.C(0)) && t.C(0) != C) {
                         w.what = "Price's eps term is missing where eps_i - eps_j has the sign of P_i - P_j: there it levels P too, and is added";
                         w.hint = "du_ij = (P_i - P_j)/((gamma - 1) rho_ij) + (eps_i - eps_j if (eps_i - eps_j)(P_i - P_j) > 0, else 0)";
                     } else if (same(got_C, t.alpha_u * v_sig * (c.eps_i - c.eps_j) / rho_ij * (t.x_ij < 0.0 ? -t.dW_ij : t.dW_ij))) {
                         w.what = "the conduction acts on eps_i - eps_j alone, lesson 07's: this one acts on the pressure difference as an energy";
                         w.hint = "du_ij = (P_i - P_j)/((gamma - 1) rho_ij), plus eps_i - eps_j where it levels P too";
                     } else if (same(got_C, -C)) {
                         w.what = std::string("the levelling heat has the wrong sign") +
                                  (i_left ? "" : " when i is on the right: (x_ij/|x_ij|) dW_ij is <= 0 whichever side i is on");
                         w.hint = "(x_ij/|x_ij|) dW_ij <= 0, so C_ij < 0 where du_ij > 0: i loses heat";
                     } else if (same(got_C, C * rho_ij)) {
                         w.what = "C_ij leaves out its / rho_ij: C_ij = alpha_u v_sig du_ij / rho_ij (x_ij/|x_ij|) dW_ij";
                         w.hint = "du_ij has its own rho_ij inside, (P_i - P_j)/((gamma - 1) rho_ij), and C_ij divides by rho_ij again";
                     } else if (same(got_C, C / rho_ij)) {
                         w.what = "C_ij divides by rho_ij once too often: C_ij = alpha_u v_sig du_ij / rho_ij (x_ij/|x_ij|) dW_ij";
                         w.hint = "rho_ij = (rho_i + rho_j)/2 appears in v_sig, in du_ij and once in C_ij";
                     } else {
                         w.what = "the levelling conduction does not follow the lesson's C_ij";
                         w.hint = "v_sig = sqrt(|P_i - P_j| / rho_ij); C_ij = alpha_u v_sig du_ij / rho_ij (x_ij/|x_ij|) dW_ij";
                     }
                     fail(w);
                 }
         }},
        {"a contact in pressure balance on the 4:1 lattice stays level with the summed pressure", [] {
             // P = 1 on both sides, rho 1 | 0.25 at one spacing, at rest
             // (N = 400, to t = 0.05; pressure_energy_model() without its
             // conductivity). On the lattice the shares x_j per length are
             // the same on both sides, so the sum is level by construction
             // and nothing moves: P stays 1 to round-off of a few terms over
             // the run's steps; 1e-11 is far above that, and any physical
             // blip (a density-energy P = (gamma - 1) rho eps jumps by tens
             // of per cent there) far above it.
             sph::Model model = sph::pressure_energy_model();
             model.conductivity.alpha_u = 0.0;
             constexpr sph::ShockTube balanced{-0.5, 0.5, 0.0, {1.0, 0.0, 1.0 / 0.4}, {0.25, 0.0, 4.0 / 0.4}};
             const sph::Particles start = sph::make_particles(balanced, 400, model);
             const Runs r = both_runs(model, start, {0.05});
             const std::string what = "a contact at rest, P = 1 on both sides, rho 1 | 0.25 (masses 4:1), N = 400, to t = 0.05, "
                                      "pressure_energy_model() without conduction";
             if (r.yours.stopped)
                 fail({"the contact in pressure balance breaks down", what, "t = 0.05", *r.yours.stopped,
                       "a level pressure pushes nothing: look at the force's two sides"});
             Index worst = r.yours.p.first;
             for (Index i = r.yours.p.first; i < r.yours.p.last; ++i)
                 if (std::abs(r.yours.p.P[i] - 1.0) > std::abs(r.yours.p.P[worst] - 1.0)) worst = i;
             expect("P", r.yours.p.P[worst], 1.0, 1e-11,
                    {"a contact in pressure balance does not stay level with your summed pressure",
                     what + "; the particle " + std::to_string(worst - r.yours.p.first) + " of 400 at x = " + show(r.yours.p.x[worst]),
                     "", "", "on the lattice h P = eta x gives h = dx and P = x / dx on both sides: check the h solve and P's shares"},
                    "level, as the pressure at the start");
         }},
        {"lesson 11's run on the worksheet's 4:1 lattice against the exact solution, as the solver's", [] {
             // The lesson's run (pressure_energy_model(): h from the summed
             // pressure, the levelling conduction at 0.2; N = 1000 on the
             // worksheet's equal spacing to t = 0.2) with every lesson's
             // functions as they are linked, and the same run with the
             // solver's own loops (sph::fast_steps()), which the lesson's
             // tests hold equal to the lesson's functions. Correct functions
             // change the run by round-off, and the solve for h by where
             // within its tolerance it stops; 1e-3 of the solver's L1 and of
             // its blip is far above that and below what a wrong term does.
             const sph::Model model = sph::pressure_energy_model();
             const sph::Particles start =
                 sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 1000, sph::Layout::equal_spacing), model);
             const auto exact = sph::exact_solution(sph::worksheet_tube, model.gamma);
             const Runs r = both_runs(model, start, sph::worksheet_times);
             const std::string what = "pressure_energy_model(), the worksheet's lattice (masses 4:1), N = 1000, to t = 0.2";
             if (r.yours.stopped)
                 fail({"lesson 11's run breaks down", what, "t = 0.2 in " + std::to_string(r.solver.steps) + " steps", *r.yours.stopped,
                       "the one-step checks above passed: look at how the h solve starts from the particles' h"});
             const double want = sph::l1_density_error(r.solver.p, exact, r.solver.t, -0.4, 0.4);
             const double got = sph::l1_density_error(r.yours.p, exact, r.yours.t, -0.4, 0.4);
             expect("L1(rho) on [-0.4, 0.4]", got, want, 1e-3 * want,
                    {"lesson 11's run is not as close to the exact solution as the solver's", what, "", "",
                     "the one-step checks above passed: look at what the run adds, the boundary particles and the tube's ends"},
                    "the solver's own loops");
             const double blip_want = sph::contact_pressure_blip(r.solver.p, exact, r.solver.t);
             const double blip_got = sph::contact_pressure_blip(r.yours.p, exact, r.yours.t);
             expect("max |P/p* - 1| within 0.03 of the contact", blip_got, blip_want, 1e-3 * blip_want,
                    {"lesson 11's run leaves another pressure blip at the contact than the solver's", what, "", "",
                     "the summed pressure and the levelling conduction are what keep it small"},
                    "the solver's own loops");
         }},
    };
    return sph::judge::run("11", checks, argc, argv);
}
