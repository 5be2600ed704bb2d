// Lesson 08, the learner's checks: add_pair_divergence, finish_divergence and
// update_viscosity_switch (lessons/08_viscosity_switch/viscosity_switch.cpp),
// by what every correct version satisfies: one pair's share of div v and
// the divergence made of it, with the usual slips named; div v of a linear
// velocity field, which the grad-h estimate gives exactly on any particles,
// whatever their masses and h; alpha_i's decay at rest with its time scale
// h / (sigma c), its rise under compression (and none under expansion),
// within [alpha_min, alpha_max] for any dt; the implicit step on random
// states; and the lesson's run. (The project's own checks, which also pin
// this implementation's numbers, are tests/test_08_viscosity_switch.cpp.)
//
// The random particles and states are drawn afresh each run: their messages
// print the seed, and SPH_JUDGE_SEED=N repeats a run.
#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "common.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "lessons/01_kernel/kernel.hpp"
#include "lessons/08_viscosity_switch/viscosity_switch.hpp"
#include "sph/errors.hpp"
#include "sph/leapfrog.hpp"
#include "sph/riemann.hpp"
#include "sph/shock_tube.hpp"

using sph::Index;
using sph::Particles;
using sph::judge::Check;
using sph::judge::fail;
using sph::judge::show;
using sph::judge::Wrong;

namespace {

// ---- What these checks share (kept here: tests/learner/common.hpp is not
// this lesson's to change).

// This run's seed: a new one each run, or SPH_JUDGE_SEED's.
unsigned seed() {
    static const unsigned s = [] {
        const char* given = std::getenv("SPH_JUDGE_SEED");
        return given && *given ? unsigned(std::strtoul(given, nullptr, 10)) : unsigned(std::random_device{}());
    }();
    return s;
}
std::string seed_note() { return "seed " + std::to_string(seed()) + " (SPH_JUDGE_SEED=" + std::to_string(seed()) + " repeats it)"; }

// show() gives 6 figures, which can hide the difference between what was
// expected and what came: these give as many as tell the two apart.
std::string figures(double v, int n) {
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", n, v);
    return text;
}
std::pair<std::string, std::string> told_apart(double want, double got, double tolerance = 0.0) {
    if (std::abs(got - want) <= tolerance) return {figures(want, 6), figures(got, 6)};   // (they agree)
    for (int n = 6; n < 17; ++n)
        if (figures(want, n) != figures(got, n)) return {figures(want, n), figures(got, n)};
    return {figures(want, 17), figures(got, 17)};
}

// |got - want| <= tolerance, else fail(w), with expected and got (if not
// given) shown to the figures that tell them apart.
void expect(const std::string& name, double got, double want, double tolerance, Wrong w, const std::string& formula = "") {
    const double error = std::abs(got - want);
    sph::judge::margin(error / tolerance);
    if (error <= tolerance) return;
    const auto [a, b] = told_apart(want, got);
    if (w.expected.empty()) w.expected = name + " = " + a + (formula.empty() ? "" : "  (" + formula + ")");
    if (w.got.empty()) w.got = name + " = " + b;
    fail(std::move(w));
}

bool near(double a, double b, double scale) { return std::abs(a - b) <= 1e-9 * scale; }

// ---- The divergence.

// Three particles, 0 < 1 < 2 in x, and their three pairs, (0, 2) and (1, 2)
// first (the other pairs), then (0, 1), each with the kernel gradients of
// its two sides (positive: i is left of j). What the sums hold between the
// pairs and finish_divergence is the functions' own affair (a pair of them
// that keeps -sum and divides by +Omega rho is right too): div v is checked.
struct ThreePairs {
    Particles p = sph::judge::blank(3, 0, 3);
    struct Pair {
        Index i, j;
        double dW_i, dW_j;
    };
    std::vector<Pair> pairs = {{0, 2, 12.0, 9.0}, {1, 2, 25.0, 20.0}, {0, 1, 30.0, 18.0}};
    ThreePairs() {
        p.m << 0.002, 0.003, 0.0025;
        p.rho << 1.0, 0.8, 0.6;
        p.Omega << 0.9, 1.25, 1.1;
        p.v << 0.4, -0.1, 0.05;
        p.div_v << 0.3, -0.7, 0.2;   // what the pair loop zeroes first
    }
    std::string inputs() const {
        return "three particles with m = 0.002, 0.003, 0.0025, rho = 1, 0.8, 0.6, Omega = 0.9, 1.25, 1.1, v = 0.4, -0.1, 0.05; "
               "p.div_v zeroed, then the pairs (0, 2) with dW_i = 12, dW_j = 9, (1, 2) with 25, 20, and (0, 1) with 30, 18; "
               "then finish_divergence";
    }
};
// The sums after the three pairs, as the header has them (each particle's
// sum_j m_j v_ij dW_ij(h_i)), or with one of the usual slips.
enum class PairSlip { none, j_takes_dW_i, swapped, own_mass, j_sign, sets };
std::array<double, 3> sums_of(const ThreePairs& t, PairSlip slip) {
    std::array<double, 3> S{0.0, 0.0, 0.0};
    for (const auto& q : t.pairs) {
        const double v_ij = t.p.v[q.i] - t.p.v[q.j];
        const double m_i = slip == PairSlip::own_mass ? t.p.m[q.j] : t.p.m[q.i], m_j = slip == PairSlip::own_mass ? t.p.m[q.i] : t.p.m[q.j];
        const double dW_i = slip == PairSlip::swapped ? q.dW_j : q.dW_i;
        const double dW_j = slip == PairSlip::swapped ? q.dW_i : slip == PairSlip::j_takes_dW_i ? q.dW_i : q.dW_j;
        const double add_i = m_j * v_ij * dW_i, add_j = (slip == PairSlip::j_sign ? -1.0 : 1.0) * m_i * v_ij * dW_j;
        if (slip == PairSlip::sets) {
            S[std::size_t(q.i)] = add_i;
            S[std::size_t(q.j)] = add_j;
        } else {
            S[std::size_t(q.i)] += add_i;
            S[std::size_t(q.j)] += add_j;
        }
    }
    return S;
}

// Real particles [5, 35) between five boundary particles a side, drawn from
// rng: spacings 0.01 then 0.02, each within 25 %, masses within 40 % of the
// gas's, and each particle's own h, 1 to 2 of its spacings (the real
// particles' not eta m / rho: these checks hold for any h). rho and Omega
// are the checks' own sums with lesson 01's M4 at each particle's h.
Particles tube(std::mt19937& rng) {
    std::uniform_real_distribution<double> jitter(0.75, 1.25), mass(0.6, 1.4), spacings(1.0, 2.0);
    const Index n = 40;
    Particles p = sph::judge::blank(n, 5, 35);
    double x = 0.0;
    for (Index k = 0; k < n; ++k) {
        const bool left = k < n / 2;
        const double s = (left ? 0.01 : 0.02) * jitter(rng);
        x += s;
        p.x[k] = x;
        p.m[k] = (left ? 0.01 : 0.005) * mass(rng);
        p.h[k] = spacings(rng) * s;
    }
    for (Index i = 0; i < n; ++i) {
        double rho = 0.0, drho_dh = 0.0;
        for (Index j = 0; j < n; ++j) {
            const double r = p.x[i] - p.x[j], w = sph::plain::W(r, p.h[i]);
            rho += p.m[j] * w;
            drho_dh += p.m[j] * -(w + r * sph::plain::dW(r, p.h[i])) / p.h[i];
        }
        p.rho[i] = rho;
        p.Omega[i] = 1.0 + p.h[i] / rho * drho_dh;
    }
    return p;
}
const std::string tube_words =
    "30 particles between five boundary particles a side, spacing 0.01 then 0.02 (each within 25 %), masses 0.01 then 0.005 "
    "(each within 40 %), each its own h (1 to 2 spacings), rho and Omega their M4 sums at that h";

// The learner's divergence of the velocities v over every pair within
// reach, as the pair loop makes it (x_ij = x_i - x_j, i < j, dW_i with h_i,
// dW_j with h_j); returns div v.
sph::Array divergence(Particles p, const sph::Array& v) {
    p.div_v.setZero();
    for (Index i = 0; i < p.size(); ++i)
        for (Index j = i + 1; j < p.size(); ++j) {
            const double x_ij = p.x[i] - p.x[j];
            if (std::abs(x_ij) >= 2.0 * std::max(p.h[i], p.h[j])) continue;
            sph::plain::add_pair_divergence(p, i, j, v[i] - v[j], sph::plain::dW(x_ij, p.h[i]), sph::plain::dW(x_ij, p.h[j]));
        }
    sph::plain::finish_divergence(p);
    return p.div_v;
}

// ---- The switch.

// The lesson's model with its switch, at values unlike the lesson's own (so
// that one taken from elsewhere shows): alpha_max = 0.8, alpha_min = 0.05,
// sigma = 0.2.
sph::Model switch_model() {
    sph::Model m = sph::grad_h_model();
    m.viscosity.alpha = 0.8;
    m.viscosity_switch = {.on = true, .alpha_min = 0.05, .sigma = 0.2};
    return m;
}
const std::string model_words = "alpha_max = model.viscosity.alpha = 0.8, alpha_min = 0.05, sigma = 0.2";

// The implicit step of the header, and the usual slips.
enum class Slip { none, explicit_euler, abs_div, no_max, no_sigma, inverted_tau, alpha_max_one, alpha_min_lesson, sigma_lesson };
double stepped(double alpha, double div_v, double c, double h, double dt, Slip s = Slip::none) {
    const double alpha_max = s == Slip::alpha_max_one ? 1.0 : 0.8;
    const double alpha_min = s == Slip::alpha_min_lesson ? 0.1 : 0.05;
    const double sigma = s == Slip::sigma_lesson ? 0.1 : 0.2;
    const double inv_tau = s == Slip::no_sigma ? c / h : s == Slip::inverted_tau ? h / (sigma * c) : sigma * c / h;
    const double S = s == Slip::abs_div ? std::abs(div_v) : s == Slip::no_max ? -div_v : std::max(0.0, -div_v);
    if (s == Slip::explicit_euler) return alpha + dt * (-(alpha - alpha_min) * inv_tau + S * (alpha_max - alpha));
    return (alpha + dt * (alpha_min * inv_tau + S * alpha_max)) / (1.0 + dt * inv_tau + dt * S);
}

// Four real particles between two boundary particles, with the states
// given; the learner's step; alpha after it.
struct SwitchState {
    double alpha, div_v, c, h;
};
Particles switch_particles(const std::vector<SwitchState>& states) {
    const Index n = Index(states.size()) + 2;
    Particles p = sph::judge::blank(n, 1, n - 1);
    p.alpha.setConstant(0.5);
    p.div_v.setConstant(-30.0);   // the boundary particles: compressed, c and h their own, so that a step of theirs shows
    p.c_s.setConstant(2.0);
    p.h.setConstant(0.01);
    for (Index k = 0; k < Index(states.size()); ++k) {
        p.alpha[k + 1] = states[std::size_t(k)].alpha;
        p.div_v[k + 1] = states[std::size_t(k)].div_v;
        p.c_s[k + 1] = states[std::size_t(k)].c;
        p.h[k + 1] = states[std::size_t(k)].h;
    }
    return p;
}
std::string state_words(const SwitchState& s, double dt) {
    return "alpha = " + show(s.alpha) + ", div v = " + show(s.div_v) + ", c_s = " + show(s.c) + ", h = " + show(s.h) + ", dt = " + show(dt) +
           " (tau = h / (sigma c_s) = " + show(s.h / (0.2 * s.c)) + "), " + model_words;
}

// Fails, naming the slip where it can, unless each real particle's alpha
// after one step is the implicit step's; and if a boundary particle's moved.
void check_step(const std::vector<SwitchState>& states, double dt, const std::string& context) {
    Particles p = switch_particles(states);
    const Particles before = p;
    sph::plain::update_viscosity_switch(p, switch_model(), dt);
    for (Index i = 0; i < p.size(); ++i)
        if (!p.is_real(i) && p.alpha[i] != before.alpha[i])
            fail({"update_viscosity_switch changes a boundary particle's alpha: only the real ones' are stepped",
                  "boundary particle " + std::to_string(i) + " with alpha = 0.5, div v = -30; " + context, "alpha = 0.5",
                  "alpha = " + show(p.alpha[i]), "loop over p.first <= i < p.last"});
    for (Index k = 0; k < Index(states.size()); ++k) {
        const SwitchState& s = states[std::size_t(k)];
        const double got = p.alpha[k + 1], want = stepped(s.alpha, s.div_v, s.c, s.h, dt);
        // One division and a few operations on numbers of order one: 1e-14.
        const double tol = 1e-14;
        sph::judge::margin(std::abs(got - want) / tol);
        if (std::abs(got - want) <= tol) continue;
        const auto is = [&](Slip slip) { return near(got, stepped(s.alpha, s.div_v, s.c, s.h, dt, slip), 1.0); };
        Wrong w{"", "particle " + std::to_string(k) + ": " + state_words(s, dt) + "; " + context, "", "", ""};
        if (!std::isfinite(got)) {
            w.what = "alpha_i is not a number after the step";
            w.hint = "alpha^{n+1} = (alpha^n + dt (alpha_min / tau + max(0, -div v) alpha_max)) / (1 + dt / tau + dt max(0, -div v))";
        } else if (is(Slip::explicit_euler)) {
            w.what = "alpha_i is stepped explicitly: the lesson takes the step implicitly, which keeps alpha_i in [alpha_min, alpha_max] for any dt";
            w.hint = "alpha^{n+1} = (alpha^n + dt (alpha_min / tau + S alpha_max)) / (1 + dt / tau + dt S), S = max(0, -div v)";
        } else if (is(Slip::no_sigma)) {
            w.what = "the decay's time scale leaves out sigma: tau_i = h_i / (sigma c_i)";
            w.hint = "1 / tau = sigma c_s / h, sigma from model.viscosity_switch";
        } else if (is(Slip::inverted_tau)) {
            w.what = "the decay's rate is h / (sigma c): it is its inverse, 1 / tau = sigma c_s / h";
            w.hint = "alpha decays over the time sound takes to cross h, a few times over: tau = h / (sigma c_s)";
        } else if (is(Slip::abs_div)) {
            w.what = "alpha_i grows where the gas expands: the source is max(0, -div v), compression only";
            w.hint = "S = std::max(0.0, -div_v): zero where div v > 0";
        } else if (is(Slip::no_max)) {
            w.what = "alpha_i's source is -div v, negative where the gas expands: it is max(0, -div v)";
            w.hint = "S = std::max(0.0, -div_v)";
        } else if (is(Slip::alpha_max_one)) {
            w.what = "alpha_max is taken as 1: it is the model's viscosity alpha, model.viscosity.alpha";
            w.hint = "alpha_max = model.viscosity.alpha (the lesson's is 1; this check's " + show(0.8) + ")";
        } else if (is(Slip::alpha_min_lesson) || is(Slip::sigma_lesson)) {
            w.what = "alpha_min or sigma is the lesson's number: they are the model's, model.viscosity_switch";
            w.hint = "alpha_min = model.viscosity_switch.alpha_min, sigma = model.viscosity_switch.sigma";
        } else {
            w.what = "alpha_i after one step is not the implicit step of the switch's equation";
            w.hint = "alpha^{n+1} = (alpha^n + dt (alpha_min / tau + S alpha_max)) / (1 + dt / tau + dt S), 1/tau = sigma c_s / h, S = max(0, -div v)";
        }
        expect("alpha", got, want, tol, w, "(alpha + dt (alpha_min / tau + S alpha_max)) / (1 + dt / tau + dt S)");
    }
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<Check> checks = {
        {"each pair's share of div v, then div v_i = -sum_i / (Omega_i rho_i)", [] {
             const ThreePairs t;
             Particles p = t.p;
             p.div_v.setZero();
             for (const auto& q : t.pairs) sph::plain::add_pair_divergence(p, q.i, q.j, p.v[q.i] - p.v[q.j], q.dW_i, q.dW_j);
             const sph::Array sums = p.div_v;
             sph::plain::finish_divergence(p);
             const auto S = sums_of(t, PairSlip::none);
             // Three terms each, a few operations on numbers of order one:
             // 1e-13 of the sum of their sizes, over Omega rho.
             bool right = true;
             std::string expected, yours;
             for (Index k = 0; k < 3; ++k) {
                 double size = 0.0;
                 for (const auto& q : t.pairs)
                     if (q.i == k || q.j == k) size += std::abs(t.p.m[q.i == k ? q.j : q.i] * (t.p.v[q.i] - t.p.v[q.j]) * (q.i == k ? q.dW_i : q.dW_j));
                 const double want = -S[std::size_t(k)] / (t.p.Omega[k] * t.p.rho[k]), tol = 1e-13 * size / (t.p.Omega[k] * t.p.rho[k]);
                 sph::judge::margin(std::abs(p.div_v[k] - want) / tol);
                 right = right && std::abs(p.div_v[k] - want) <= tol;
                 const auto [a, b] = told_apart(want, p.div_v[k], tol);
                 expected += (k ? ", " : "div v = ") + a;
                 yours += (k ? ", " : "div v = ") + b;
             }
             if (right) return;
             Wrong w{"", t.inputs(), expected + "  (sum_i = sum_j m_j v_ij dW_ij(h_i), each pair adding m_j v_ij dW_i to i and m_i v_ij dW_j to j; div v_i = -sum_i / (Omega_i rho_i))",
                     yours, ""};
             // Which sums the pairs left: the header's (or their negatives,
             // then finish_divergence is at fault), or a slip's.
             const auto matches = [&](const std::array<double, 3>& e, double sign) {
                 for (Index k = 0; k < 3; ++k)
                     if (!near(sums[k], sign * e[std::size_t(k)], std::abs(S[0]) + std::abs(S[1]) + std::abs(S[2]))) return false;
                 return true;
             };
             const double sign = matches(S, 1.0) ? 1.0 : matches(S, -1.0) ? -1.0 : 0.0;
             const auto slip = [&](PairSlip s) { return matches(sums_of(t, s), 1.0) || matches(sums_of(t, s), -1.0); };
             if (sign != 0.0) {   // the pairs' sums are right: finish_divergence is not
                 const auto finished_as = [&](const std::function<double(Index)>& k) {
                     for (Index i = 0; i < 3; ++i)
                         if (!near(p.div_v[i], -sign * sums[i] * k(i), std::abs(sums[i] / (t.p.Omega[i] * t.p.rho[i])))) return false;
                     return true;
                 };
                 if (finished_as([&](Index i) { return -1.0 / (t.p.Omega[i] * t.p.rho[i]); })) {
                     w.what = "div v has the wrong sign: div v_i = -1/(Omega_i rho_i) sum_j m_j v_ij dW_ij(h_i)";
                     w.hint = "particles approaching (v_ij dW_ij > 0: the left one faster) is compression, div v < 0";
                 } else if (finished_as([&](Index i) { return 1.0 / t.p.rho[i]; })) {
                     w.what = "div v leaves out Omega_i: div v_i = -sum_i / (Omega_i rho_i)";
                     w.hint = "with h following the density the estimate divides by Omega_i rho_i (Omega is 1 where h is fixed)";
                 } else if (finished_as([&](Index i) { return t.p.Omega[i] / t.p.rho[i]; })) {
                     w.what = "div v multiplies by Omega_i: div v_i = -sum_i / (Omega_i rho_i)";
                     w.hint = "divide by both Omega_i and rho_i";
                 } else if (finished_as([&](Index i) { return 1.0 / t.p.Omega[i]; }) || finished_as([](Index) { return 1.0; })) {
                     w.what = "div v leaves out rho_i: div v_i = -sum_i / (Omega_i rho_i)";
                     w.hint = "the sum of m_j (...) is a density times a velocity gradient: divide by Omega_i rho_i";
                 } else {
                     w.what = "finish_divergence does not make div v_i = -sum_i / (Omega_i rho_i) of the sums";
                     w.hint = "p.div_v = -p.div_v / (p.Omega * p.rho), for every particle";
                 }
             } else if (slip(PairSlip::j_takes_dW_i)) {
                 w.what = "j's sum takes i's kernel gradient: each particle's sum has its own h, m_i v_ij dW_j for j";
                 w.hint = "div v_j's sum adds m_i v_ji dW_ji(h_j) = m_i v_ij dW_j (both factors change sign)";
             } else if (slip(PairSlip::swapped)) {
                 w.what = "each particle's sum takes the other's kernel gradient: i's has dW_i = dW(x_ij, h_i)";
                 w.hint = "div v_i adds m_j v_ij dW_i, div v_j adds m_i v_ij dW_j";
             } else if (slip(PairSlip::own_mass)) {
                 w.what = "each particle's sum takes its own mass: div v_i sums m_j v_ij dW_ij";
                 w.hint = "div v_i adds m_j v_ij dW_i, div v_j adds m_i v_ij dW_j";
             } else if (slip(PairSlip::j_sign)) {
                 w.what = "j's share has the wrong sign: v_ji dW_ji = v_ij dW_ij, both factors change sign";
                 w.hint = "div v_j adds m_i v_ij dW_j, with the same sign as i's share";
             } else if (slip(PairSlip::sets)) {
                 w.what = "add_pair_divergence sets the sums: it adds to them, each pair its share";
                 w.hint = "p.div_v[i] += m_j v_ij dW_i; p.div_v[j] += m_i v_ij dW_j";
             } else {
                 w.what = "the pairs' shares of div v do not follow div v_i = -1/(Omega_i rho_i) sum_j m_j v_ij dW_ij(h_i)";
                 w.hint = "p.div_v[i] += m_j v_ij dW_i; p.div_v[j] += m_i v_ij dW_j; then finish_divergence divides by -Omega rho";
             }
             fail(w);
         }},
        {"div v of a linear velocity field is its gradient, on particles with unequal masses and h", [] {
             // With rho_i and Omega_i the sums at h_i,
             //   sum_j m_j x_ij dW(x_ij, h_i) = -h_i drho/dh - rho_i = -Omega_i rho_i,
             // so for v = v_0 + g x the estimate gives g exactly, on any
             // particles. Round-off: 1e-12 of the sum of its terms' sizes,
             // each with the size of v_i and v_j as well as of v_ij (whose
             // subtraction loses the figures v_0 takes).
             std::mt19937 rng(seed());
             std::uniform_real_distribution<double> U(-1.0, 1.0);
             for (int k = 0; k < 20; ++k) {
                 const Particles p = tube(rng);
                 const double g = 10.0 * U(rng), v_0 = U(rng);
                 const sph::Array v = v_0 + g * p.x;
                 const sph::Array div = divergence(p, v);
                 for (Index i = p.first; i < p.last; ++i) {
                     double scale = 0.0;
                     for (Index j = 0; j < p.size(); ++j)
                         scale += p.m[j] * (std::abs(v[i] - v[j]) + std::abs(v[i]) + std::abs(v[j])) * std::abs(sph::plain::dW(p.x[i] - p.x[j], p.h[i]));
                     const double tol = 1e-12 * scale / (std::abs(p.Omega[i]) * p.rho[i]);
                     Wrong w{"", "particle " + std::to_string(i - p.first) + " of 30 (x = " + show(p.x[i]) + ", h = " + show(p.h[i]) +
                                     ", Omega = " + show(p.Omega[i]) + ") of " + tube_words + ", with v = " + show(v_0) + " + " + show(g) +
                                     " x; " + seed_note(),
                             "", "", ""};
                     if (near(div[i], g * p.Omega[i], std::abs(g))) {
                         w.what = "div v of a linear field is g Omega_i, not g: div v_i leaves out Omega_i";
                         w.hint = "sum_j m_j x_ij dW_ij(h_i) = -Omega_i rho_i exactly: dividing by Omega_i rho_i gives g";
                     } else if (near(div[i], -g, std::abs(g))) {
                         w.what = "div v of a linear field is -g: div v_i = -1/(Omega_i rho_i) sum_j m_j v_ij dW_ij(h_i)";
                         w.hint = "a velocity rising with x spreads the gas: div v > 0";
                     } else {
                         w.what = "div v of a linear velocity field v = v_0 + g x is not g";
                         w.hint = "div v_i = -1/(Omega_i rho_i) sum_j m_j v_ij dW_ij(h_i), with each particle's own h (dW_i for i, dW_j for j)";
                     }
                     expect("div v", div[i], g, tol, w, "g, exactly, for any particles");
                 }
             }
         }},
        {"alpha decays at rest towards alpha_min with the time scale h / (sigma c_s)", [] {
             // At div v = 0 the implicit step leaves (alpha - alpha_min) / (1 +
             // dt / tau): at dt = tau, half. Particles of several h and c_s.
             std::vector<SwitchState> states = {{0.8, 0.0, 1.0, 0.01}, {0.5, 0.0, 2.0, 0.01}, {0.3, 0.0, 1.0, 0.03}, {0.6, 0.0, 0.5, 0.002}};
             Particles p = switch_particles(states);
             for (Index k = 0; k < 4; ++k) {
                 Particles q = p;
                 const SwitchState& s = states[std::size_t(k)];
                 const double tau = s.h / (0.2 * s.c);
                 sph::plain::update_viscosity_switch(q, switch_model(), tau);
                 const double want = 0.05 + 0.5 * (s.alpha - 0.05), got = q.alpha[k + 1];
                 const double f = (got - 0.05) / (s.alpha - 0.05);
                 Wrong w{"", "particle " + std::to_string(k) + ": " + state_words(s, tau) + " (dt = tau)", "", "", ""};
                 if (near(f, 0.0, 1.0)) {
                     w.what = "alpha_i is stepped explicitly: at dt = tau it falls all the way to alpha_min, where the lesson's implicit step halves the excess";
                     w.hint = "alpha^{n+1} = (alpha^n + dt alpha_min / tau) / (1 + dt / tau) at rest";
                 } else if (near(f, 1.0 / (1.0 + 1.0 / 0.2), 1.0)) {
                     w.what = "the decay's time scale leaves out sigma: tau_i = h_i / (sigma c_i)";
                     w.hint = "1 / tau = sigma c_s / h, sigma from model.viscosity_switch";
                 } else if (near(f, 1.0 / (1.0 + tau * tau), 1.0)) {
                     w.what = "the decay's rate is h / (sigma c): it is its inverse, 1 / tau = sigma c_s / h";
                     w.hint = "alpha decays over the time sound takes to cross h, a few times over: tau = h / (sigma c_s)";
                 } else if (near(got, stepped(s.alpha, 0.0, s.c, s.h, tau, Slip::alpha_min_lesson), 1.0) ||
                            near(got, stepped(s.alpha, 0.0, s.c, s.h, tau, Slip::sigma_lesson), 1.0)) {
                     w.what = "alpha_min or sigma is the lesson's number: they are the model's, model.viscosity_switch";
                     w.hint = "alpha_min = model.viscosity_switch.alpha_min, sigma = model.viscosity_switch.sigma";
                 } else if (near(f, 1.0, 1.0)) {
                     w.what = "alpha does not decay at rest: it relaxes to alpha_min over tau = h / (sigma c_s)";
                     w.hint = "the decay term -(alpha - alpha_min) / tau, taken implicitly";
                 } else {
                     w.what = "alpha does not decay at rest with the time scale tau = h / (sigma c_s) and the implicit step";
                     w.hint = "at div v = 0: alpha^{n+1} = (alpha^n + dt alpha_min / tau) / (1 + dt / tau)";
                 }
                 // One division and a few operations: 1e-14.
                 expect("alpha", got, want, 1e-14, w, "alpha_min + (alpha - alpha_min) / 2");
             }
         }},
        {"alpha rises under compression towards alpha_max, not under expansion, and stays in [alpha_min, alpha_max] for any dt", [] {
             // From alpha_min, compressed hard for a step long against tau:
             // alpha close to alpha_max, never above. Expanding: as at rest.
             for (const double dt : {1e-6, 1e-3, 1.0, 1e6}) {
                 const std::vector<SwitchState> states = {{0.05, -1e4, 1.0, 0.01}, {0.05, 1e4, 1.0, 0.01}, {0.8, 50.0, 1.0, 0.01}, {0.4, -30.0, 2.0, 0.005}};
                 Particles p = switch_particles(states);
                 sph::plain::update_viscosity_switch(p, switch_model(), dt);
                 for (Index k = 0; k < 4; ++k) {
                     const double got = p.alpha[k + 1];
                     const SwitchState& s = states[std::size_t(k)];
                     const std::string at = "particle " + std::to_string(k) + ": " + state_words(s, dt);
                     // The step's values are weighted means of alpha, alpha_min
                     // and alpha_max: within the range to round-off, 1e-15.
                     if (!(got >= 0.05 - 1e-15 && got <= 0.8 + 1e-15))
                         fail({"alpha_i leaves [alpha_min, alpha_max] in one step: the implicit step keeps it inside for any dt", at,
                               "0.05 <= alpha <= 0.8", "alpha = " + show(got),
                               "alpha^{n+1} = (alpha^n + dt (alpha_min / tau + S alpha_max)) / (1 + dt / tau + dt S): a mean with positive weights"});
                     if (s.div_v > 0.0 && got > s.alpha + 1e-15)
                         fail({"alpha_i grows where the gas expands: the source is max(0, -div v), compression only", at,
                               "alpha = " + show(stepped(s.alpha, s.div_v, s.c, s.h, dt)) + "  (as at rest)", "alpha = " + show(got),
                               "S = std::max(0.0, -div_v): zero where div v > 0"});
                 }
                 // At div v = -1e4 with dt = 1e-3 the source's dt S is 10, ten
                 // times the decay's dt / tau: alpha goes most of the way up.
                 if (dt == 1e-3) {
                     const double want = stepped(0.05, -1e4, 1.0, 0.01, dt), got = p.alpha[1];
                     if (!(got > 0.05 + 0.5 * (want - 0.05)))
                         fail({"alpha_i does not rise under compression: its source is max(0, -div v) (alpha_max - alpha)",
                               "particle 0: " + state_words(states[0], dt), "alpha = " + show(want), "alpha = " + show(got),
                               "S = max(0, -div v) is large where the gas is compressed: it pulls alpha up to alpha_max"});
                 }
             }
             for (const double dt : {1e-6, 1e-3, 1.0, 1e6}) {
                 const std::vector<SwitchState> states = {{0.05, -1e4, 1.0, 0.01}, {0.05, 1e4, 1.0, 0.01}, {0.8, 50.0, 1.0, 0.01}, {0.4, -30.0, 2.0, 0.005}};
                 check_step(states, dt, "dt = " + show(dt));
             }
         }},
        {"the implicit step on random states, and the boundary particles left alone", [] {
             std::mt19937 rng(seed() + 1);
             std::uniform_real_distribution<double> U(0.0, 1.0);
             for (int k = 0; k < 100; ++k) {
                 std::vector<SwitchState> states(6);
                 for (auto& s : states) s = {0.05 + 0.75 * U(rng), 200.0 * (U(rng) - 0.5), 0.2 + 2.0 * U(rng), 0.001 + 0.02 * U(rng)};
                 const double dt = std::pow(10.0, -6.0 + 5.0 * U(rng));
                 check_step(states, dt, "states drawn at random, " + seed_note());
             }
         }},
        {"lesson 08's run: alpha_i high at the shock, alpha_min on the plateau, and the book's L1", [] {
             // The lesson's run (lesson 06's model with the switch, alpha in
             // [0.1, 1], sigma = 0.1, N = 1000, stopping at the worksheet's
             // figure times), with every lesson's functions as they are linked.
             sph::Model model = sph::grad_h_model();
             model.viscosity_switch = {.on = true, .alpha_min = 0.1, .sigma = 0.1};
             const sph::Particles start =
                 sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 1000, sph::Layout::equal_mass), model);
             const sph::Run run = sph::run_leapfrog(start, model, sph::worksheet_times, {}, {}, sph::plain_steps());
             const std::string what = "lesson 06's run (N = 1000 of equal mass, h = 1 x m/rho, grad-h) with the switch, alpha in [0.1, 1], "
                                      "sigma = 0.1, to t = 0.2";
             if (run.stopped)
                 fail({"lesson 08's run breaks down", what, "t = 0.2", *run.stopped,
                       "the one-step checks above passed: look at how the pair loop calls yours (src/course/plain_steps.cpp)"});
             const auto exact = sph::exact_solution(sph::worksheet_tube, 1.4);
             const double shock = exact.x0() + exact.waves().right_head * run.t;
             double at_shock = 0.0, plateau = 0.0;
             for (Index i = run.p.first; i < run.p.last; ++i) {
                 if (std::abs(run.p.x[i] - shock) < 0.01) at_shock = std::max(at_shock, run.p.alpha[i]);
                 if (run.p.x[i] > -0.05 && run.p.x[i] < 0.1) plateau = std::max(plateau, run.p.alpha[i]);
             }
             // Both are the largest alpha_i of a few particles: round-off and
             // the solve's tolerance move them by far less than the bounds,
             // 0.01 at the shock (the book quotes 0.417; a decay five times as
             // fast, its "Try this", gives 0.317) and 0.005 on the plateau (the
             // book's 0.102, where a switch that does not decay stays near 1).
             expect("the largest alpha_i within 0.01 of the shock", at_shock, 0.417, 0.01,
                    {"lesson 08's run does not raise alpha_i at the shock as the switch does", what, "", "",
                     "the checks above passed, so look at how the run calls yours: div v from the forces, then the step"});
             expect("the largest alpha_i on the plateau, -0.05 < x < 0.1", plateau, 0.102, 0.005,
                    {"lesson 08's run does not let alpha_i decay to alpha_min on the plateau", what, "", "",
                     "alpha relaxes over tau = h / (sigma c_s) where nothing is compressed"});
             // Any correct version gives the book's L1 but for round-off and
             // the solve's tolerance: 1 % allows for that many times over.
             expect("L1(rho) on [-0.4, 0.4] at t = 0.2", sph::l1_density_error(run.p, exact, run.t, -0.4, 0.4), 1.262e-3, 0.01 * 1.262e-3,
                    {"lesson 08's run is not as close to the exact solution as the lesson's", what, "", "",
                     "the checks above passed, so look at how the run calls yours: div v from the forces, then the step"});
         }},
    };
    return sph::judge::run("08", checks, argc, argv);
}
