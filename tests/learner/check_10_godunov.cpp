// Lesson 10, the learner's checks: limited_slopes, add_godunov_pair_forces
// and add_godunov_pair_forces_sph_in_rarefactions
// (lessons/10_godunov/godunov.cpp), by what every correct version satisfies:
// the slopes exact on linear data, zero at an extremum and next to a jump,
// and van Leer's limiter of each side's estimate with the weights the lesson
// gives; one pair's Godunov force and heat on a hand-built pair whose every
// term differs (masses, densities, Omega, the two sides' dW, v_n against
// p.v, P* against P_i and P_j), what it conserves, and where lesson 06's pair
// takes over; and the lesson's run against the exact solution. These are
// checks of a learner's code; the project's own are tests/test_10_godunov.cpp.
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
#include "lessons/10_godunov/godunov.hpp"
#include "sph/errors.hpp"
#include "sph/godunov.hpp"
#include "sph/leapfrog.hpp"
#include "sph/neighbours.hpp"
#include "sph/riemann.hpp"
#include "sph/shock_tube.hpp"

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
    return 6;   // the same to the last figure
}
std::string two(const std::string& name_a, double want_a, double got_a, const std::string& name_b, double want_b,
                 double got_b, bool want) {
    const int na = figures_to_tell(want_a, got_a), nb = figures_to_tell(want_b, got_b);
    return name_a + " = " + figures(want ? want_a : got_a, na) + ", " + name_b + " = " + figures(want ? want_b : got_b, nb);
}
// a and b equal to round-off (1e-11: far above it, far below any slip's
// size): how the checks recognise the form of a usual mistake.
bool same(double a, double b) { return std::abs(a - b) <= 1e-11 * std::max(std::abs(a), std::abs(b)); }

// A kernel derivative of the checks' own, odd and reaching 2h, so that these
// checks test the slopes and not lesson 01's or 09's kernel:
// d/dr of 15/(32h) (1 - q^2/4)^2.
double dW_test(double r, double h) {
    const double q = std::abs(r) / h;
    return q < 2.0 ? -15.0 * r * (1.0 - 0.25 * q * q) / (32.0 * h * h * h) : 0.0;
}
const std::string dW_note = "dW(r, h) = -15 r (1 - q^2/4) / (32 h^3) of the checks' own";

// ---- The slopes ----

// Twelve particles, unevenly spaced, with masses, densities and h unlike
// each other's (so that each weight m_j/rho_j dW_ij and each choice of h
// shows), and q of each quantity set by the check; the two at each end are
// boundary particles, which have slopes too (the pairs they are in take them).
sph::Particles slope_particles() {
    const Index n = 12;
    sph::Particles p = sph::judge::blank(n, 2, n - 2);
    for (Index k = 0; k < n; ++k) {
        p.x[k] = 0.1 * double(k) + 0.03 * std::sin(7.1 * double(k));
        p.h[k] = 0.13 + 0.05 * (0.5 + 0.5 * std::sin(3.3 * double(k)));
        p.m[k] = 0.1 * (1.0 + 0.6 * std::cos(2.3 * double(k)));
        p.rho[k] = 1.0 + 0.5 * std::sin(1.7 * double(k));
    }
    return p;
}
std::vector<sph::Pair> pairs_of(const sph::Particles& p) {
    std::vector<sph::Pair> list;
    sph::list_pairs(sph::find_pairs(p.x, p.h), p.x, p.h, list);
    return list;
}

// How a slope is made: the lesson's way, and the usual slips.
enum class Weights { lesson, other_h, own_mass, left_h, right_h, left_flipped, right_flipped };
enum class Limiter { mc, minmod, mean, minmod_of_doubles, one_sum };
struct Sides {
    Array left, right;        // g of each side (0 with no neighbour there)
    Array left_w, right_w;    // the sums of weights times (x_j - x_i), > 0 where a side has a neighbour
    Array all;                // both sides in one sum
};
Sides one_sided(const sph::Particles& p, const std::vector<sph::Pair>& pairs, const Array& q, bool own_h, Weights how) {
    const Index n = p.size();
    Array nl = Array::Zero(n), nr = Array::Zero(n), dl = Array::Zero(n), dr = Array::Zero(n);
    for (const auto [i, j] : pairs) {
        const double x_ij = p.x[i] - p.x[j], h_ij = 0.5 * (p.h[i] + p.h[j]);
        bool mine = own_h;
        if (how == Weights::other_h) mine = !own_h;
        double h_for_i = mine ? p.h[i] : h_ij, h_for_j = mine ? p.h[j] : h_ij;
        if (how == Weights::left_h) h_for_i = h_for_j = p.h[i];
        if (how == Weights::right_h) h_for_i = h_for_j = p.h[j];
        const double vol_i = how == Weights::own_mass ? p.m[i] / p.rho[i] : p.m[j] / p.rho[j];
        const double vol_j = how == Weights::own_mass ? p.m[j] / p.rho[j] : p.m[i] / p.rho[i];
        const double w_i = vol_i * dW_test(x_ij, h_for_i), w_j = vol_j * dW_test(x_ij, h_for_j);
        nr[i] += (how == Weights::right_flipped ? -w_i : w_i) * (q[j] - q[i]);
        dr[i] += w_i * (p.x[j] - p.x[i]);
        nl[j] += (how == Weights::left_flipped ? -w_j : w_j) * (q[j] - q[i]);
        dl[j] += w_j * (p.x[j] - p.x[i]);
    }
    Sides s{Array::Zero(n), Array::Zero(n), dl, dr, Array::Zero(n)};
    for (Index i = 0; i < n; ++i) {
        if (dl[i] > 0.0) s.left[i] = nl[i] / dl[i];
        if (dr[i] > 0.0) s.right[i] = nr[i] / dr[i];
        if (dl[i] + dr[i] > 0.0) s.all[i] = (nl[i] + nr[i]) / (dl[i] + dr[i]);
    }
    return s;
}
Array limited(const Sides& s, Limiter how) {
    Array out(s.left.size());
    for (Index i = 0; i < out.size(); ++i) {
        const double l = s.left[i], r = s.right[i];
        switch (how) {
            case Limiter::mc: out[i] = sph::minmod(sph::minmod(2.0 * l, 2.0 * r), 0.5 * (l + r)); break;
            case Limiter::minmod: out[i] = sph::minmod(l, r); break;
            case Limiter::mean: out[i] = 0.5 * (l + r); break;
            case Limiter::minmod_of_doubles: out[i] = sph::minmod(2.0 * l, 2.0 * r); break;
            case Limiter::one_sum: out[i] = s.all[i]; break;
        }
    }
    return out;
}
Array expected_slopes(const sph::Particles& p, const std::vector<sph::Pair>& pairs, const Array& q, bool own_h,
                      Weights w = Weights::lesson, Limiter l = Limiter::mc) {
    return limited(one_sided(p, pairs, q, own_h, w), l);
}
bool all_same(const Array& a, const Array& b, double tol) { return ((a - b).abs() <= tol).all(); }

struct Quantities {
    Array rho, v_n, P, v;   // v: p.v, unlike v_n
};
std::string particle(const sph::Particles& p, Index i) {
    return std::string(p.is_real(i) ? "particle " : "boundary particle ") + std::to_string(i) + " of " + std::to_string(p.size()) + " (x = " + show(p.x[i]) + ", h = " + show(p.h[i]) +
           ", m = " + show(p.m[i]) + ", rho = " + show(p.rho[i]) + ")";
}

// Runs the learner's slopes on the particles with the quantities given (rho
// in the weights is p.rho: the quantity rho is set there too) and compares
// them with the lesson's, naming the slip when one of the usual ones fits.
// `about`: what the data is, for the message.
void check_slopes(sph::Particles p, const Quantities& q, const std::string& about) {
    p.rho = q.rho;
    p.P = q.P;
    p.v = q.v;
    const auto pairs = pairs_of(p);
    for (const bool own_h : {true, false}) {
        sph::plain::Slopes s;
        sph::plain::limited_slopes(p, pairs, q.v_n, dW_test, own_h, s);
        const struct { const char* name; const Array* got; const Array* values; } each[3] = {
            {"rho", &s.rho, &q.rho}, {"v", &s.v, &q.v_n}, {"P", &s.P, &q.P}};
        for (const auto& e : each) {
            if (e.got->size() != p.size())
                fail({"limited_slopes gives " + std::to_string(e.got->size()) + " slopes of " + e.name + " for " +
                          std::to_string(p.size()) + " particles: one each",
                      about, "", "", "resize each of slopes.rho, slopes.v, slopes.P to p.size() and fill every one"});
            const Array want = expected_slopes(p, pairs, *e.values, own_h);
            const Sides sides = one_sided(p, pairs, *e.values, own_h, Weights::lesson);
            // A ratio of sums of a few terms each, and the limiter's choice:
            // 1e-12 of the data's largest slope (each side's g, and the range
            // of the values over the closest spacing, so that where every
            // slope is 0 a sum rounded another way still passes).
            const double spacing = (p.x.tail(p.size() - 1) - p.x.head(p.size() - 1)).minCoeff();
            const double scale = std::max({want.abs().maxCoeff(), sides.left.abs().maxCoeff(), sides.right.abs().maxCoeff(),
                                           (e.values->maxCoeff() - e.values->minCoeff()) / spacing});
            const double tol = 1e-12 * scale;
            for (Index i = 0; i < p.size(); ++i) {
                const double got = (*e.got)[i], w = want[i];
                sph::judge::margin(std::abs(got - w) / tol);
                if (std::abs(got - w) <= tol) continue;
                const int n = figures_to_tell(w, got);
                Wrong wr{"", particle(p, i) + "; " + about + "; own_h = " + (own_h ? "true" : "false") + ", " + dW_note,
                         std::string("slope of ") + e.name + " = " + figures(w, n) + "  (one side's g = " + figures(sides.left[i], 6) +
                             ", the other's " + figures(sides.right[i], 6) + ", limited)",
                         std::string("slope of ") + e.name + " = " + figures(got, n), ""};
                const bool one_side_only = sides.left_w[i] <= 0.0 || sides.right_w[i] <= 0.0;
                const Array* got_all = e.got;
                if (!p.is_real(i) && got == 0.0 && w != 0.0) {
                    wr.what = "a boundary particle has no slope: every particle has one, boundary particles and ghosts too";
                    wr.hint = "fill the slopes of every particle, 0 <= i < p.size(): the pairs of real particles with them take them";
                } else if (std::isnan(got) && one_side_only) {
                    wr.what = "a particle with no neighbour on one side gets NaN: that side's g is 0/0, and must be 0";
                    wr.hint = "g = 0 for a side whose denominator sum_j m_j/rho_j (x_j - x_i) dW_ij is 0";
                } else if (e.values == &q.v_n && all_same(*got_all, expected_slopes(p, pairs, q.v, own_h), tol)) {
                    wr.what = "the slopes of v take p.v: the velocity of the forces' time is v_n";
                    wr.hint = "limited_slopes(p, pairs, v_n, ...): take v_n[j] - v_n[i], as the pair's Riemann problem does";
                } else if (all_same(*got_all, -want, tol)) {
                    wr.what = std::string("the slopes of ") + e.name + " have the wrong sign";
                    wr.hint = "g_i = sum_j m_j/rho_j (q_j - q_i) dW_ij / sum_j m_j/rho_j (x_j - x_i) dW_ij: both sums with the same sign";
                } else if (all_same(*got_all, expected_slopes(p, pairs, *e.values, own_h, Weights::left_flipped), tol) ||
                           all_same(*got_all, expected_slopes(p, pairs, *e.values, own_h, Weights::right_flipped), tol)) {
                    wr.what = "one side's g has the wrong sign: for the pair (i, j) both of j's sums change sign, dW_ji = -dW_ij and q_i - q_j";
                    wr.hint = "j's left side adds w_j (q_j - q_i) and w_j (x_j - x_i), w_j = m_i/rho_i dW(x_i - x_j, h_j): the same signs as i's";
                } else if (all_same(*got_all, expected_slopes(p, pairs, *e.values, own_h, Weights::other_h), tol)) {
                    wr.what = own_h ? "with own_h the slopes take dW at h_ij: each particle's sums take its own h, dW(x_ij, h_i)"
                                    : "without own_h the slopes take dW at each particle's own h: then both take h_ij = (h_i + h_j)/2";
                    wr.hint = "dW_ij is dW(x_i - x_j, h_i) with own_h (lesson 06's grad-h form), else dW(x_i - x_j, h_ij)";
                } else if (all_same(*got_all, expected_slopes(p, pairs, *e.values, own_h, Weights::left_h), tol) ||
                           all_same(*got_all, expected_slopes(p, pairs, *e.values, own_h, Weights::right_h), tol)) {
                    wr.what = "both particles of a pair take one particle's h: i's sums take dW(x_ij, h_i), j's dW(x_ij, h_j)";
                    wr.hint = "for the pair (i, j): i weighs j with dW(x_ij, h_i), j weighs i with dW(x_ij, h_j)";
                } else if (all_same(*got_all, expected_slopes(p, pairs, *e.values, own_h, Weights::own_mass), tol)) {
                    wr.what = "the slopes weigh each neighbour with the particle's own m_i/rho_i: the weight is the neighbour's, m_j/rho_j";
                    wr.hint = "g_i = sum_j m_j/rho_j (q_j - q_i) dW_ij / sum_j m_j/rho_j (x_j - x_i) dW_ij";
                } else if (all_same(*got_all, expected_slopes(p, pairs, *e.values, own_h, Weights::lesson, Limiter::mean), tol) ||
                           all_same(*got_all, expected_slopes(p, pairs, *e.values, own_h, Weights::lesson, Limiter::one_sum), tol)) {
                    wr.what = "the slopes are not limited: the mean of the two sides (or one sum over both) makes new extrema at a jump";
                    wr.hint = "van Leer's monotonised central limiter: minmod(minmod(2 g_left, 2 g_right), (g_left + g_right)/2)";
                } else if (all_same(*got_all, expected_slopes(p, pairs, *e.values, own_h, Weights::lesson, Limiter::minmod), tol)) {
                    wr.what = "the slopes are limited by minmod(g_left, g_right): the lesson's limiter is van Leer's monotonised central";
                    wr.hint = "minmod(minmod(2 g_left, 2 g_right), (g_left + g_right)/2): steeper than minmod in smooth flow";
                } else if (all_same(*got_all, expected_slopes(p, pairs, *e.values, own_h, Weights::lesson, Limiter::minmod_of_doubles),
                                    tol)) {
                    wr.what = "the limiter leaves out the central slope (g_left + g_right)/2: it is minmod(minmod(2 g_left, 2 g_right), (g_left + g_right)/2)";
                    wr.hint = "the central slope is what smooth flow takes; twice each side only bounds it";
                } else if (one_side_only && w == 0.0) {
                    wr.what = "a particle with neighbours on one side only has a slope: with no neighbour on one side that side's g is 0, so the limited slope is 0";
                    wr.hint = "g = 0 for a side with no neighbour; minmod of anything with 0 is 0";
                } else {
                    wr.what = std::string("the limited slope of ") + e.name + " is not the lesson's";
                    wr.hint = "each side's g_i = sum_j m_j/rho_j (q_j - q_i) dW_ij / sum_j m_j/rho_j (x_j - x_i) dW_ij over that side's "
                              "neighbours; then minmod(minmod(2 g_left, 2 g_right), (g_left + g_right)/2)";
                }
                fail(wr);
            }
        }
    }
}

// ---- One pair ----

// Two particles, i on the left, every quantity of one unlike the other's;
// a and deps from other pairs already there (the pair adds to them); p.v
// unlike v_n (the velocity the force takes).
struct GodunovPair {
    sph::Particles p = sph::judge::blank(2, 0, 2);
    Array v_n = Array(2);
    double dW_i = 37.0, dW_j = 23.0;   // dW(x_i - x_j, h) > 0 for i on the left: two h, two values
    GodunovPair() {
        p.x << 0.0, 0.01;
        p.h << 0.008, 0.011;
        p.m << 0.002, 0.003;
        p.rho << 1.0, 0.8;
        p.P << 1.0, 0.5;
        p.Omega << 1.1, 0.9;
        p.v << 0.9, -0.4;
        p.a << 0.1, -0.2;
        p.deps << 0.05, 0.07;
        v_n << 0.3, -0.2;
    }
    std::string inputs(const sph::Star& star) const {
        return "a pair i, j (i on the left) with m = 0.002, 0.003, rho = 1, 0.8, P = 1, 0.5, Omega = 1.1, 0.9, v_n = 0.3, -0.2 "
               "(p.v = 0.9, -0.4), dW_i = 37, dW_j = 23, P* = " + show(star.p) + ", v* = " + show(star.u) +
               ", and a = 0.1, -0.2, deps = 0.05, 0.07 from other pairs";
    }
    // Godunov form: G_ij = dW_i/(Omega_i rho_i^2) + dW_j/(Omega_j rho_j^2).
    double G() const { return dW_i / (1.1 * 1.0 * 1.0) + dW_j / (0.9 * 0.8 * 0.8); }
    // Lesson 06's pair with each side's own P.
    double A_i() const { return 1.0 * dW_i / (1.1 * 1.0 * 1.0); }
    double A_j() const { return 0.5 * dW_j / (0.9 * 0.8 * 0.8); }
};

const double m_i = 0.002, m_j = 0.003, v_i = 0.3, v_j = -0.2;   // the pair's, as GodunovPair sets them

// What the pair added: da_i, da_j, de_i, de_j.
struct Added {
    double a_i, a_j, e_i, e_j;
};
Added added(const GodunovPair&, const sph::Particles& after) {
    const GodunovPair before;   // as it was before the pair added its terms
    return {after.a[0] - before.p.a[0], after.a[1] - before.p.a[1], after.deps[0] - before.p.deps[0],
            after.deps[1] - before.p.deps[1]};
}

// The pair's accelerations against a_i = -m_j F, a_j = +m_i F (added), naming the slip.
void check_accelerations(const GodunovPair& t, const sph::Particles& p, const sph::Star& star, double F, const std::string& form,
                         bool godunov) {
    const double want_i = 0.1 - m_j * F, want_j = -0.2 + m_i * F;
    const double tol_i = 1e-13 * std::abs(m_j * F), tol_j = 1e-13 * std::abs(m_i * F);   // a few roundings of the pair's term
    sph::judge::margin(std::max(std::abs(p.a[0] - want_i) / tol_i, std::abs(p.a[1] - want_j) / tol_j));
    if (std::abs(p.a[0] - want_i) <= tol_i && std::abs(p.a[1] - want_j) <= tol_j) return;
    const Added d = added(t, p);
    Wrong w{"", t.inputs(star), two("a_i", want_i, p.a[0], "a_j", want_j, p.a[1], true) + "  (" + form + ")",
            two("a_i", want_i, p.a[0], "a_j", want_j, p.a[1], false), ""};
    const double F_i = -d.a_i / m_j;   // the F_ij yours gave i
    const double G = t.G(), own = t.A_i() + t.A_j();
    if (godunov && (same(F_i, own) || same(F_i, 0.5 * (1.0 + 0.5) * G) || same(F_i, 1.0 * G) || same(F_i, 0.5 * G))) {
        w.what = "the pair force takes the particles' own pressures: Godunov form takes the pair's P* for both, F_ij = P* G_ij";
        w.hint = "P*_ij (star.p) replaces P_i, P_j and the viscosity: a_i -= m_j P* G_ij, a_j += m_i P* G_ij";
    } else if (!godunov && same(F_i, star.p * G)) {
        w.what = "P* is below both P_i and P_j, and the pair still takes P*: there lesson 06's pair takes over, each side its own P";
        w.hint = "if star.p < min(P_i, P_j): lesson 06's add_grad_h_pair_forces with Pi_ij = 0 and the P dV energy; else the Godunov pair";
    } else if (same(d.a_i, m_j * F) && same(d.a_j, -m_i * F)) {
        w.what = "the pair's accelerations have the wrong sign: a_i -= m_j F_ij, a_j += m_i F_ij (eq. (8)'s minus)";
        w.hint = "the pressure pushes i (on the left) away from j: dW_ij > 0 here, so a_i falls";
    } else if (same(p.a[0], -m_j * F) || same(p.a[1], m_i * F)) {
        w.what = "the pair sets a_i and a_j: it adds to them, the other pairs add theirs";
        w.hint = "a_i -= ..., a_j += ...: the sum over all pairs is made pair by pair";
    } else if (same(d.a_i, -m_j * F) != same(d.a_j, m_i * F)) {
        w.what = std::string(same(d.a_i, -m_j * F) ? "a_j" : "a_i") + " is not the opposite of the other's push: the pair's forces are equal and opposite";
        w.hint = "a_i -= m_j F_ij and a_j += m_i F_ij, with one F_ij for both (G_ji = -G_ij)";
    } else if (same(d.a_i, -m_i * F) || same(d.a_j, m_j * F)) {
        w.what = "each particle is pushed with its own mass: a_i -= m_j F_ij, a_j += m_i F_ij";
        w.hint = "eq. (8) sums over the neighbours j with their masses m_j";
    } else if (godunov && (same(F_i, star.p * (t.dW_i / 1.0 + t.dW_j / 0.64)))) {
        w.what = "G_ij leaves out Omega: G_ij = dW_i/(Omega_i rho_i^2) + dW_j/(Omega_j rho_j^2)";
        w.hint = "p.Omega is 1 unless h is solved with its grad-h terms (lesson 06); divide by it anyway";
    } else if (godunov && (same(F_i, star.p * (t.dW_i / 1.1 + t.dW_j / (0.9 * 0.8))))) {
        w.what = "G_ij divides by rho, not rho^2: G_ij = dW_i/(Omega_i rho_i^2) + dW_j/(Omega_j rho_j^2)";
        w.hint = "each side's term is lesson 03's P/rho^2 with P* for P";
    } else if (godunov && (same(F_i, star.p * (t.dW_i / 1.1 + t.dW_i / (0.9 * 0.64))) ||
                           same(F_i, star.p * (t.dW_j / 1.1 + t.dW_j / (0.9 * 0.64))) ||
                           same(F_i, star.p * 0.5 * (t.dW_i + t.dW_j) * (1.0 / 1.1 + 1.0 / (0.9 * 0.64))))) {
        w.what = "G_ij takes one kernel gradient for both sides: i's term has dW_i = dW(x_ij, h_i), j's has dW_j";
        w.hint = "G_ij = dW_i/(Omega_i rho_i^2) + dW_j/(Omega_j rho_j^2)";
    } else {
        w.what = "the pair's accelerations do not follow " + form;
        w.hint = godunov ? "F_ij = P* G_ij, G_ij = dW_i/(Omega_i rho_i^2) + dW_j/(Omega_j rho_j^2); a_i -= m_j F_ij; a_j += m_i F_ij"
                         : "lesson 06's pair: F_ij = P_i dW_i/(Omega_i rho_i^2) + P_j dW_j/(Omega_j rho_j^2); a_i -= m_j F_ij; a_j += m_i F_ij";
    }
    fail(w);
}

// Conservation of what the pair added: sum m da = 0 and sum m (v_n da + de) = 0.
void check_conserved(const GodunovPair& t, const sph::Particles& p, const sph::Star& star, const std::string& hint) {
    // Sums of two and four terms of the pair's size: 1e-13 of their magnitudes.
    const Added d = added(t, p);
    const double momentum = m_i * d.a_i + m_j * d.a_j, momentum_scale = std::abs(m_i * d.a_i) + std::abs(m_j * d.a_j);
    const double energy = m_i * (v_i * d.a_i + d.e_i) + m_j * (v_j * d.a_j + d.e_j);
    const double energy_scale = std::abs(m_i * v_i * d.a_i) + std::abs(m_i * d.e_i) + std::abs(m_j * v_j * d.a_j) + std::abs(m_j * d.e_j);
    const auto tell = [](double v) { return figures(v, 6); };
    sph::judge::margin(std::abs(momentum) / (1e-13 * momentum_scale));
    if (!(std::abs(momentum) <= 1e-13 * momentum_scale))
        fail({"the pair is not antisymmetric, it changes the total momentum: m_i da_i = -m_j da_j", t.inputs(star),
              "m_i da_i + m_j da_j = 0", "m_i da_i + m_j da_j = " + tell(momentum) + "  (of terms " + tell(momentum_scale) + ")",
              "a_i -= m_j F_ij and a_j += m_i F_ij, with one F_ij for both"});
    sph::judge::margin(std::abs(energy) / (1e-13 * energy_scale));
    if (!(std::abs(energy) <= 1e-13 * energy_scale))
        fail({"the pair changes the total energy: the work of its forces must reappear as heat", t.inputs(star),
              "sum m (v_n da + deps) = 0", "sum m (v_n da + deps) = " + tell(energy) + "  (of terms " + tell(energy_scale) + ")", hint});
}

const std::string godunov_form = "F_ij = P* G_ij, G_ij = dW_i/(Omega_i rho_i^2) + dW_j/(Omega_j rho_j^2)";
const std::string sph_form = "lesson 06's F_ij = P_i dW_i/(Omega_i rho_i^2) + P_j dW_j/(Omega_j rho_j^2)";

// The Godunov pair's heat, naming the slip.
void check_heat(const GodunovPair& t, const sph::Particles& p, const sph::Star& star) {
    const double F = star.p * t.G();
    const double want_i = 0.05 + m_j * F * (v_i - star.u), want_j = 0.07 + m_i * F * (star.u - v_j);
    // A few roundings of the pair's term: 1e-13 of it.
    const double tol_i = 1e-13 * std::abs(m_j * F * (v_i - star.u)), tol_j = 1e-13 * std::abs(m_i * F * (star.u - v_j));
    sph::judge::margin(std::max(std::abs(p.deps[0] - want_i) / tol_i, std::abs(p.deps[1] - want_j) / tol_j));
    if (std::abs(p.deps[0] - want_i) <= tol_i && std::abs(p.deps[1] - want_j) <= tol_j) return;
    const Added d = added(t, p);
    Wrong w{"", t.inputs(star),
            two("deps_i", want_i, p.deps[0], "deps_j", want_j, p.deps[1], true) + "  (deps_i += m_j F_ij (v_i - v*), deps_j += m_i F_ij (v* - v_j))",
            two("deps_i", want_i, p.deps[0], "deps_j", want_j, p.deps[1], false), ""};
    const double pv_i = 0.9, pv_j = -0.4;
    if (same(d.e_i, m_j * F * 0.5 * (v_i - v_j)) && same(d.e_j, m_i * F * 0.5 * (v_i - v_j))) {
        w.what = "the heat takes v_ij / 2, eq. (12) as lesson 03 writes it: Godunov form takes v_i - v*, the work of P* on gas moving at v*";
        w.hint = "deps_i += m_j F_ij (v_i - v*), deps_j += m_i F_ij (v* - v_j), with v* = star.u";
    } else if (same(d.e_i, m_j * F * (v_i - star.u)) && same(d.e_j, m_i * F * (v_j - star.u))) {
        w.what = "deps_j has the wrong sign: from j's side the heat is m_i F_ij (v* - v_j)";
        w.hint = "G_ji = -G_ij: j's heat m_i P* G_ji (v_j - v*) = m_i F_ij (v* - v_j)";
    } else if (same(d.e_i, -m_j * F * (v_i - star.u)) && same(d.e_j, -m_i * F * (star.u - v_j))) {
        w.what = "the pair's heat has the wrong sign: deps_i += m_j F_ij (v_i - v*), deps_j += m_i F_ij (v* - v_j)";
        w.hint = "a compressing pair (v_i > v* > v_j, F_ij > 0) heats both particles";
    } else if (same(d.e_i, m_j * F * (pv_i - star.u)) || same(d.e_j, m_i * F * (star.u - pv_j))) {
        w.what = "the heat takes p.v: the velocities of the force's time are v_n";
        w.hint = "v_n[i] - star.u and star.u - v_n[j]";
    } else if (same(p.deps[0], m_j * F * (v_i - star.u)) || same(p.deps[1], m_i * F * (star.u - v_j))) {
        w.what = "the pair sets deps_i and deps_j: it adds to them, the other pairs add theirs";
        w.hint = "deps_i += ..., deps_j += ...";
    } else if (same(d.e_i, m_j * F * (v_j - star.u)) || same(d.e_j, m_i * F * (star.u - v_i))) {
        w.what = "each particle's heat takes the other's velocity: deps_i has v_i - v*, deps_j has v* - v_j";
        w.hint = "the work of P* on the gas between them, seen from each particle";
    } else {
        w.what = "the pair's heat does not follow eq. (12) in Godunov form";
        w.hint = "deps_i += m_j F_ij (v_i - v*), deps_j += m_i F_ij (v* - v_j), F_ij = P* G_ij";
    }
    fail(w);
}

// Lesson 06's pair (no viscosity, P dV energy), naming the slip.
void check_sph_heat(const GodunovPair& t, const sph::Particles& p, const sph::Star& star) {
    const double v_ij = v_i - v_j, A_i = t.A_i(), A_j = t.A_j();
    const double want_i = 0.05 + m_j * A_i * v_ij, want_j = 0.07 + m_i * A_j * v_ij;
    // A few roundings of the pair's term: 1e-13 of it.
    const double tol_i = 1e-13 * std::abs(m_j * A_i * v_ij), tol_j = 1e-13 * std::abs(m_i * A_j * v_ij);
    sph::judge::margin(std::max(std::abs(p.deps[0] - want_i) / tol_i, std::abs(p.deps[1] - want_j) / tol_j));
    if (std::abs(p.deps[0] - want_i) <= tol_i && std::abs(p.deps[1] - want_j) <= tol_j) return;
    const Added d = added(t, p);
    Wrong w{"", t.inputs(star),
            two("deps_i", want_i, p.deps[0], "deps_j", want_j, p.deps[1], true) +
                "  (each its own P dV work: deps_i += m_j P_i dW_i/(Omega_i rho_i^2) v_ij, deps_j += m_i P_j dW_j/(Omega_j rho_j^2) v_ij)",
            two("deps_i", want_i, p.deps[0], "deps_j", want_j, p.deps[1], false), ""};
    if (same(d.e_i, 0.5 * m_j * (A_i + A_j) * v_ij)) {
        w.what = "the heat is half the pair's work each (the symmetric energy): here each particle does its own P dV work";
        w.hint = "add_grad_h_pair_forces(p, i, j, v_ij, dW_i, dW_j, 0.0, EnergyEquation::pdv)";
    } else {
        w.what = "where P* is below both P, the pair's heat is not lesson 06's P dV work";
        w.hint = "add_grad_h_pair_forces(p, i, j, v_n[i] - v_n[j], dW_i, dW_j, 0.0, EnergyEquation::pdv): no viscosity, its own P each";
    }
    fail(w);
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<Check> checks = {
        {"slopes: exact where rho, v and P are linear in x", [] {
             // For q = a + b x every difference quotient is b, so each side's
             // weighted mean of them is b whatever the weights: the slope is
             // b wherever both sides have a neighbour, 0 at the two ends.
             sph::Particles p = slope_particles();
             const Quantities q{1.0 + 0.5 * p.x, -0.3 + 2.0 * p.x, 0.7 - 0.4 * p.x, 5.0 + 9.0 * p.x};
             check_slopes(p, q, "rho = 1 + 0.5 x, v_n = -0.3 + 2 x (p.v = 5 + 9 x), P = 0.7 - 0.4 x");
         }},
        {"slopes: zero next to a jump, where one side is flat, and at an extremum", [] {
             // Exact zeros: next to a jump one side's differences are all 0;
             // at a peak the two sides' g differ in sign. The check compares
             // with the lesson's slopes, 0 at each such particle, and names
             // an unlimited slope there.
             sph::Particles p = slope_particles();
             const double jump = 0.5 * (p.x[5] + p.x[6]);
             const Array left = (p.x < jump).cast<double>();
             check_slopes(p, {0.25 + 0.75 * left, -0.1 + 0.5 * left, 0.1795 + 0.8205 * left, 0.2 + 0.0 * left},
                          "a jump between particles 5 and 6: rho 1 | 0.25, v_n 0.4 | -0.1, P 1 | 0.1795");
             const Array peak = 1.0 - 2.0 * (p.x - p.x[6]).abs();
             check_slopes(p, {1.0 + 0.5 * peak, -peak, 0.5 + 0.3 * peak, 0.0 * peak},
                          "a peak at particle 6: rho = 1 + 0.5 t, v_n = -t, P = 0.5 + 0.3 t, t = 1 - 2|x - x_6|");
         }},
        {"slopes: van Leer's limiter of each side's weighted estimate, on smooth data of unequal masses", [] {
             // Smooth, nonlinear data: each side's g differs from the other's,
             // so the weights m_j/rho_j dW_ij (and which h they take) show, and
             // the limiter takes each of its three branches somewhere.
             sph::Particles p = slope_particles();
             const Array x = p.x;
             check_slopes(p, {1.0 + 0.3 * (4.0 * x).sin(), 0.5 * (3.0 * x).cos() + x * x, 0.8 + 0.2 * (x * x * x) - 0.1 * (9.0 * x).sin(),
                              (5.0 * x).sin()},
                          "rho = 1 + 0.3 sin 4x, v_n = 0.5 cos 3x + x^2, P = 0.8 + 0.2 x^3 - 0.1 sin 9x");
         }},
        {"(8) Godunov form: one pair's accelerations, with P* in place of P_i and P_j", [] {
             GodunovPair t;
             const sph::Star star{0.73, 0.12};
             sph::plain::add_godunov_pair_forces(t.p, t.v_n, 0, 1, t.dW_i, t.dW_j, star);
             check_accelerations(t, t.p, star, star.p * t.G(), godunov_form, true);
         }},
        {"(12) Godunov form: one pair's heat, from v_i - v* and v* - v_j", [] {
             GodunovPair t;
             const sph::Star star{0.73, 0.12};
             sph::plain::add_godunov_pair_forces(t.p, t.v_n, 0, 1, t.dW_i, t.dW_j, star);
             check_heat(t, t.p, star);
         }},
        {"(8), (12) Godunov form: the pair is antisymmetric and conserves momentum and energy", [] {
             for (const sph::Star star : {sph::Star{0.73, 0.12}, sph::Star{2.1, -0.35}}) {
                 GodunovPair u;
                 sph::plain::add_godunov_pair_forces(u.p, u.v_n, 0, 1, u.dW_i, u.dW_j, star);
                 check_conserved(u, u.p, star, "deps_i += m_j F_ij (v_i - v*), deps_j += m_i F_ij (v* - v_j): the two add up to F_ij v_ij");
             }
         }},
        {"sph_in_rarefactions: where P* is below both P, lesson 06's pair, each its own P and P dV work", [] {
             GodunovPair t;
             const sph::Star star{0.3, 0.05};   // below P_i = 1 and P_j = 0.5
             sph::plain::add_godunov_pair_forces_sph_in_rarefactions(t.p, t.v_n, 0, 1, t.dW_i, t.dW_j, star);
             check_accelerations(t, t.p, star, t.A_i() + t.A_j(), sph_form, false);
             check_sph_heat(t, t.p, star);
             check_conserved(t, t.p, star, "lesson 06's P dV heat: deps_i += m_j P_i dW_i/(Omega_i rho_i^2) v_ij, and j's mirror");
         }},
        {"sph_in_rarefactions: elsewhere the Godunov pair, P* between or above the two P", [] {
             for (const sph::Star star : {sph::Star{0.7, 0.05}, sph::Star{1.3, 0.05}}) {   // between 0.5 and 1, above both
                 GodunovPair t;
                 sph::plain::add_godunov_pair_forces_sph_in_rarefactions(t.p, t.v_n, 0, 1, t.dW_i, t.dW_j, star);
                 const Added d = added(t, t.p);
                 const double own = t.A_i() + t.A_j();
                 if (same(-d.a_i / m_j, own) && same(d.a_j / m_i, own))
                     fail({star.p < 1.0 ? "P* lies between P_j and P_i, and the pair takes lesson 06's: only where P* is below both, P* < min(P_i, P_j), does it take over"
                                        : "P* is above both P, and the pair takes lesson 06's: only where P* is below both, P* < min(P_i, P_j), does it take over",
                           t.inputs(star), "the Godunov pair (P* G_ij)", "lesson 06's pair (each its own P)",
                           "a pair with a shock or a contact between them keeps P*: the test is star.p < std::min(P_i, P_j)"});
                 check_accelerations(t, t.p, star, star.p * t.G(), godunov_form, true);
                 check_heat(t, t.p, star);
             }
         }},
        {"lesson 10's run: Godunov SPH on the worksheet's tube against the exact solution, as the solver's", [] {
             // The lesson's run (godunov_model(): the exact Riemann solver,
             // second order, h = m/rho from the density sum, CFL 0.15; N =
             // 1000 equal masses to t = 0.2) with every lesson's functions as
             // they are linked, and the same run with the solver's own loops
             // (sph::fast_steps(), src/sph/godunov.cpp), which the lesson's
             // tests hold equal to the lesson's functions. Correct functions
             // change the run by round-off only (sums in another order), which
             // the steps carry on; 1e-3 of the solver's L1 and of its blip is
             // far above that and below what a wrong slope or pair does.
             const sph::Model model = sph::godunov_model();
             const sph::Particles start =
                 sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 1000, sph::Layout::equal_mass), model);
             const auto exact = sph::exact_solution(sph::worksheet_tube, model.gamma);
             const sph::Run solver = sph::run_leapfrog(start, model, sph::worksheet_times, {}, {}, sph::fast_steps());
             if (solver.stopped) throw std::runtime_error("the solver's own run stopped: " + *solver.stopped);
             sph::Model capped = model;
             capped.max_steps = 10 * solver.steps;   // a run whose step has collapsed stops
             const sph::Run run = sph::run_leapfrog(start, capped, sph::worksheet_times, {}, {}, sph::plain_steps());
             const std::string what = "godunov_model(): the exact solver, second order, N = 1000 equal masses, CFL 0.15, to t = 0.2";
             if (run.stopped)
                 fail({"lesson 10's run breaks down", what, "t = 0.2 in " + std::to_string(solver.steps) + " steps", *run.stopped,
                       "the one-step checks above passed: look at what the run adds, the pairs at the tube's ends and their slopes"});
             const double want = sph::l1_density_error(solver.p, exact, solver.t, -0.4, 0.4);
             const double got = sph::l1_density_error(run.p, exact, run.t, -0.4, 0.4);
             const int n = figures_to_tell(want, got);
             sph::judge::margin(std::abs(got - want) / (1e-3 * want));
             if (!(std::abs(got - want) <= 1e-3 * want))
                 fail({"lesson 10's run is not as close to the exact solution as the solver's", what,
                       "L1(rho) on [-0.4, 0.4] = " + figures(want, n) + "  (the solver's own loops)",
                       "L1(rho) on [-0.4, 0.4] = " + figures(got, n), "the one-step checks above passed: look at the slopes' ends"});
             const double blip_want = sph::contact_pressure_blip(solver.p, exact, solver.t);
             const double blip_got = sph::contact_pressure_blip(run.p, exact, run.t);
             const int nb = figures_to_tell(blip_want, blip_got);
             sph::judge::margin(std::abs(blip_got - blip_want) / (1e-3 * blip_want));
             if (!(std::abs(blip_got - blip_want) <= 1e-3 * blip_want))
                 fail({"lesson 10's run leaves another pressure blip at the contact than the solver's", what,
                       "max |P/p* - 1| within 0.03 of the contact = " + figures(blip_want, nb) + "  (the solver's own loops)",
                       "max |P/p* - 1| within 0.03 of the contact = " + figures(blip_got, nb),
                       "at the contact P and v are level: there the pair's P* is P, and the limiter keeps the density's jump"});
         }},
    };
    return sph::judge::run("10", checks, argc, argv);
}
