// Lesson 03, the learner's checks: pressure, sound_speed, add_pair_forces
// and symplectic_euler (lessons/03_pressure/pressure.cpp), by what every
// correct version satisfies: eqs. (6) and (5) on known states; one pair's
// terms of (8) and (12) on a hand-built pair, against the equations and
// against what they conserve (momentum, energy); one step of the
// integrator on hand-built particles, with a stand-in for the sums; and the
// lesson's run, which must break down as lesson 03's does. (The project's
// own checks are tests/test_03_pressure.cpp.)
#include <cmath>
#include <limits>
#include <string>

#include "common.hpp"
#include "course/plain_steps.hpp"
#include "lessons/03_pressure/pressure.hpp"
#include "sph/shock_tube.hpp"

using sph::judge::Check;
using sph::judge::expect_near;
using sph::judge::fail;
using sph::judge::show;

namespace {

// A kernel derivative of the checks' own (odd, as dW is), so that these
// checks test the pair's terms and not lesson 01's kernel: -r / h^3.
double dW_test(double r, double h) { return -r / (h * h * h); }

// Two particles, i on the left; sums of other pairs already in a and deps
// (the pair adds to them); p.v unlike v_n (the velocity the force takes).
struct Pair {
    sph::Particles p = sph::judge::blank(2, 0, 2);
    sph::Array v_n = sph::Array(2);
    double Pi = 0.3;
    Pair() {
        p.x << 0.0, 0.01;
        p.h << 0.005, 0.007;
        p.m << 0.002, 0.003;
        p.rho << 1.0, 0.8;
        p.P << 1.0, 0.5;
        p.v << 0.9, -0.4;
        p.a << 0.1, -0.2;
        p.deps << 0.05, 0.07;
        v_n << 0.3, -0.2;
    }
    std::string inputs() const {
        return "two particles at x = 0 and 0.01, h = 0.005 and 0.007, m = 0.002 and 0.003, rho = 1 and 0.8, P = 1 and 0.5, "
               "v_n = 0.3 and -0.2, Pi_ij = 0.3, dW(r, h) = -r/h^3 for this check, and a = 0.1, -0.2 and deps = 0.05, 0.07 "
               "from other pairs";
    }
};

bool near(double a, double b) { return std::abs(a - b) <= 1e-12 * std::abs(b); }

}  // namespace

int main(int argc, char** argv) {
    const std::vector<Check> checks = {
        {"(6) pressure of known states", [] {
             // Two roundings: 1e-15 of the value.
             struct Case { double gamma, rho, eps, P; };
             for (const Case c : {Case{1.4, 1.0, 2.5, 1.0}, Case{1.4, 0.25, 1.795, 0.1795}, Case{5.0 / 3.0, 2.0, 3.0, 4.0}}) {
                 const double got = sph::plain::pressure(c.gamma, c.rho, c.eps);
                 expect_near("P", got, c.P, 1e-15 * c.P,
                             {near(got, c.gamma * c.rho * c.eps) ? "pressure uses gamma where eq. (6) has gamma - 1"
                                                                 : "pressure(gamma, rho, eps) does not follow eq. (6)",
                              "gamma = " + show(c.gamma) + ", rho = " + show(c.rho) + ", eps = " + show(c.eps),
                              "P = " + show(c.P) + "  ((gamma - 1) rho eps)", "", "eq. (6): P = (gamma - 1) rho eps"});
             }
         }},
        {"(5) sound speed of known states", [] {
             struct Case { double gamma, rho, P, c; };
             for (const Case c : {Case{1.4, 1.0, 1.0, std::sqrt(1.4)}, Case{5.0 / 3.0, 2.0, 4.0, std::sqrt(10.0 / 3.0)}}) {
                 const double got = sph::plain::sound_speed(c.gamma, c.rho, c.P);
                 // The source prints eq. (5)'s first term as (gamma - 1) rho eps, which is P.
                 const bool misprint = near(got, std::sqrt(c.P + (c.gamma - 1.0) * c.P / c.rho));
                 expect_near("c_s", got, c.c, 1e-15 * c.c,
                             {misprint ? "sound_speed follows eq. (5) as printed: its first term, (gamma - 1) rho eps, is a misprint"
                              : near(got, std::sqrt(c.P / c.rho)) ? "sound_speed leaves gamma out: c_s^2 = gamma P / rho"
                                                                  : "sound_speed(gamma, rho, P) does not follow eq. (5)",
                              "gamma = " + show(c.gamma) + ", rho = " + show(c.rho) + ", P = " + show(c.P),
                              "c_s = " + show(c.c) + "  (sqrt(gamma P / rho))", "",
                              misprint ? "dP/drho at constant eps is (gamma - 1) eps, not (gamma - 1) rho eps (a pressure): then c_s^2 = gamma P / rho (lesson 03's text)"
                                       : "eq. (5) simplifies: (gamma - 1) eps + (P/rho^2)(gamma - 1) rho = gamma P / rho"});
             }
         }},
        {"(8) one pair's accelerations", [] {
             Pair t;
             sph::plain::add_pair_forces(t.p, t.v_n, 0, 1, t.Pi, dW_test);
             const auto& p = t.p;
             const double dW = dW_test(0.0 - 0.01, 0.006);   // h_ij = (h_i + h_j) / 2
             const double bracket = 1.0 / (1.0 * 1.0) + 0.5 / (0.8 * 0.8);
             const double F = (bracket + t.Pi) * dW;
             const double want_i = 0.1 - 0.003 * F, want_j = -0.2 + 0.002 * F;
             const int digits = std::max(sph::judge::digits_to_tell(p.a[0], want_i), sph::judge::digits_to_tell(p.a[1], want_j));
             sph::judge::Wrong w{"", t.inputs(), "a_i = " + show(want_i, digits) + ", a_j = " + show(want_j, digits) +
                                                     "  (a_i -= m_j F_ij, a_j += m_i F_ij, F_ij = (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) dW_ij)",
                                 "a_i = " + show(p.a[0], digits) + ", a_j = " + show(p.a[1], digits), ""};
             // The bracket of eq. (8) as the usual slips write it.
             const auto with_bracket = [&](double b) { return near(p.a[0], 0.1 - 0.003 * (b + t.Pi) * dW); };
             sph::judge::margin(std::max(std::abs(p.a[0] - want_i) / (1e-13 * std::abs(want_i)),
                                         std::abs(p.a[1] - want_j) / (1e-13 * std::abs(want_j))));
             if (near(p.a[0], want_i) && near(p.a[1], want_j)) return;
             if (near(p.a[0], 0.1 + 0.003 * F) && near(p.a[1], -0.2 - 0.002 * F)) {
                 w.what = "the pair's accelerations have the wrong sign: eq. (8) has a minus, a_i = -sum_j m_j (...) dW_ij";
                 w.hint = "the pressure pushes i away from j: a_i -= m_j F_ij and a_j += m_i F_ij, with dW_ij = dW(x_i - x_j, h_ij)";
             } else if (near(p.a[0], 0.1 + 0.003 * F) || near(p.a[1], -0.2 - 0.002 * F)) {
                 w.what = std::string(near(p.a[0], 0.1 + 0.003 * F) ? "a_i" : "a_j") +
                          " has the wrong sign: eq. (8) pushes the two apart, equal and opposite";
                 w.hint = "a_i -= m_j F_ij and a_j += m_i F_ij: dW_ji = -dW_ij, so j gets the opposite sign (and momentum is kept)";
             } else if (near(p.a[0], -0.003 * F) || near(p.a[1], 0.002 * F)) {
                 w.what = "add_pair_forces sets a_i and a_j: it adds to them, the other pairs add theirs";
                 w.hint = "the sum over all pairs is made pair by pair: each pair adds its share to what is there";
             } else if (near(p.a[0], 0.1 - 0.002 * F) || near(p.a[1], -0.2 + 0.003 * F)) {
                 w.what = "a_i takes its own mass: eq. (8) sums the neighbour's, a_i -= m_j F_ij and a_j += m_i F_ij";
                 w.hint = "each particle is pushed by the other's mass";
             } else if (with_bracket(2.0 * 1.0 / (1.0 * 1.0)) || with_bracket(2.0 * 0.5 / (0.8 * 0.8))) {
                 w.what = std::string("the bracket of eq. (8) takes ") + (with_bracket(2.0) ? "P_i/rho_i^2" : "P_j/rho_j^2") +
                          " twice: it has one term of each particle, P_i/rho_i^2 + P_j/rho_j^2";
                 w.hint = "each particle's pressure over its own density squared: p.P[i] / (p.rho[i] * p.rho[i]) + p.P[j] / (p.rho[j] * p.rho[j])";
             } else if (with_bracket(1.0 / 1.0 + 0.5 / 0.8)) {
                 w.what = "the bracket of eq. (8) takes P/rho: each term is P over rho squared, P_i/rho_i^2 + P_j/rho_j^2";
                 w.hint = "P_i / (rho_i * rho_i): the symmetric form of the pressure gradient divides by rho twice";
             } else if (near(p.a[0], 0.1 - 0.003 * bracket * dW)) {
                 w.what = "Pi_ij is missing from the bracket of eq. (8)";
                 w.hint = "F_ij = (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) dW_ij: lesson 04's viscosity comes in as Pi_ij";
             } else if (near(p.a[0], 0.1 - 0.003 * (bracket + t.Pi) * dW_test(-0.01, 0.005)) ||
                        near(p.a[0], 0.1 - 0.003 * (bracket + t.Pi) * dW_test(-0.01, 0.007))) {
                 w.what = "dW_ij takes one particle's h: eq. (8) takes the pair's, h_ij = (h_i + h_j) / 2";
                 w.hint = "the pair's gradient is taken at the mean of the two smoothing lengths, (h_i + h_j) / 2";
             } else {
                 w.what = "the pair's accelerations do not follow eq. (8)";
                 w.hint = "F_ij = (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) dW(x_i - x_j, h_ij); a_i -= m_j F_ij; a_j += m_i F_ij";
             }
             fail(w);
         }},
        {"(12) one pair's heating", [] {
             Pair t;
             sph::plain::add_pair_forces(t.p, t.v_n, 0, 1, t.Pi, dW_test);
             const auto& p = t.p;
             const double F = (1.0 + 0.5 / 0.64 + t.Pi) * dW_test(-0.01, 0.006);
             const double v_ij = 0.3 - (-0.2);
             const double want_i = 0.05 + 0.003 * 0.5 * F * v_ij, want_j = 0.07 + 0.002 * 0.5 * F * v_ij;
             sph::judge::Wrong w{"", t.inputs(), "deps_i = " + show(want_i) + ", deps_j = " + show(want_j) +
                                                     "  (deps_i += m_j F_ij v_ij / 2, deps_j += m_i F_ij v_ij / 2)",
                                 "deps_i = " + show(p.deps[0]) + ", deps_j = " + show(p.deps[1]), ""};
             sph::judge::margin(std::max(std::abs(p.deps[0] - want_i) / (1e-13 * std::abs(want_i)),
                                         std::abs(p.deps[1] - want_j) / (1e-13 * std::abs(want_j))));
             if (near(p.deps[0], want_i) && near(p.deps[1], want_j)) return;
             if (near(p.deps[0] - 0.05, 2.0 * (want_i - 0.05))) {
                 w.what = "the pair's heating is twice eq. (12)'s: the 1/2 in front of its sum is missing";
                 w.hint = "each of the two particles gets half the pair's work: deps_i += m_j F_ij v_ij / 2";
             } else if (near(p.deps[0] - 0.05, (want_i - 0.05) * (0.9 + 0.4) / v_ij)) {
                 w.what = "the heating takes p.v: eq. (12) takes the velocities of the force's time, v_n";
                 w.hint = "v_ij = v_n[i] - v_n[j] (the leap-frog passes its v^n estimate, eq. (9), as v_n)";
             } else if (near(p.deps[0] - 0.05, -(want_i - 0.05))) {
                 w.what = "the pair's heating has the wrong sign: compression (v_ij dW_ij > 0 here) heats";
                 w.hint = "deps_i += m_j F_ij v_ij / 2 and deps_j += m_i F_ij v_ij / 2: the same sign for both";
             } else if (near(p.deps[0], 0.003 * 0.5 * F * v_ij)) {
                 w.what = "add_pair_forces sets deps_i and deps_j: it adds to them, the other pairs add theirs";
                 w.hint = "each pair adds its heating to what the other pairs gave";
             } else {
                 w.what = "the pair's heating does not follow eq. (12)";
                 w.hint = "deps_i += m_j F_ij v_ij / 2 and deps_j += m_i F_ij v_ij / 2, v_ij = v_n[i] - v_n[j]";
             }
             fail(w);
         }},
        {"(8), (12) one pair conserves momentum and energy", [] {
             // What the pair adds: m_i da_i + m_j da_j = 0 and
             // m_i (v_i da_i + deps_i) + m_j (...) = 0, to round-off of terms
             // ~1e-1: 1e-13 of the largest.
             Pair t;
             const sph::Particles before = t.p;
             sph::plain::add_pair_forces(t.p, t.v_n, 0, 1, t.Pi, dW_test);
             const sph::Array da = t.p.a - before.a, de = t.p.deps - before.deps;
             const double momentum = (t.p.m * da).sum(), scale = (t.p.m * da.abs()).sum();
             const double energy = (t.p.m * (t.v_n * da + de)).sum(), e_scale = (t.p.m * ((t.v_n * da).abs() + de.abs())).sum();
             expect_near("m_i da_i + m_j da_j", momentum, 0.0, 1e-13 * scale,
                         {"the pair changes the total momentum: what j does to i, i does back to j", t.inputs(), "", "",
                          "a_i -= m_j F_ij and a_j += m_i F_ij, with one F_ij for both"});
             expect_near("sum m (v_n da + deps)", energy, 0.0, 1e-13 * e_scale,
                         {"the pair changes the total energy: the work of its forces must reappear as heat", t.inputs(), "", "",
                          "deps_i += m_j F_ij v_ij / 2 and deps_j += m_i F_ij v_ij / 2"});
         }},
        {"symplectic Euler: one step", [] {
             // Four real particles between two boundary particles, and a
             // stand-in for the sums; dt = 0.01. Exact arithmetic on small
             // numbers: 1e-14 of each.
             // (The boundary particles have a velocity of their own, so that
             // an update that moves them shows.)
             sph::Particles p = sph::judge::blank(6, 1, 5);
             p.x << -0.1, 0.0, 0.1, 0.2, 0.3, 0.4;
             p.v << 0.25, 0.5, -0.3, 0.2, 0.1, -0.15;
             p.eps << 1.0, 2.0, 2.5, 1.5, 1.8, 1.0;
             p.h.setConstant(0.1);
             const sph::Particles start = p;
             const double dt = 0.01;
             sph::judge::StandIn stand_in;
             sph::plain::symplectic_euler(p, dt, stand_in.sums());
             const std::string inputs = "four particles at x = 0, 0.1, 0.2, 0.3 with v = 0.5, -0.3, 0.2, 0.1 between two boundary "
                                        "particles with v = 0.25 and -0.15, dt = 0.01, and sums that give a = 2 + sin(5x), deps = 1 + 3x^2";
             if (stand_in.forces_calls.size() != 1 || stand_in.density_x.size() != 1)
                 fail({"symplectic_euler calls sums.forces " + std::to_string(stand_in.forces_calls.size()) + " and sums.density " +
                           std::to_string(stand_in.density_x.size()) + " times: once each, forces first",
                       inputs, "", "", "sums.forces(p, p.v) for a^n and deps^n; then the update; then sums.density(p) at x^{n+1}"});
             if (stand_in.forces_calls[0].density_calls_before != 0)
                 fail({"symplectic_euler calls sums.density before sums.forces: the forces come first, at x^n", inputs, "", "",
                       "forces, update, density"});
             for (sph::Index i = 0; i < 6; ++i) {
                 const double A = sph::judge::StandIn::A(start.x[i]), D = sph::judge::StandIn::D(start.x[i]);
                 const bool real = p.is_real(i);
                 const double v = real ? start.v[i] + dt * A : start.v[i], x = real ? start.x[i] + dt * v : start.x[i];
                 const double eps = real ? start.eps[i] + dt * D : start.eps[i];
                 const std::string who = (real ? "particle " : "boundary particle ") + std::to_string(i) + " (x = " + show(start.x[i]) + ")";
                 if (!real && (p.x[i] != start.x[i] || p.v[i] != start.v[i] || p.eps[i] != start.eps[i]))
                     fail({"symplectic_euler moves a boundary particle: they keep their state", who, "", "",
                           "update the real particles only, p.first <= i < p.last"});
                 if (std::abs(stand_in.forces_calls[0].v_n[i] - start.v[i]) > 1e-14)
                     fail({"symplectic_euler gives the forces velocities other than v^n", who, "v = " + show(start.v[i]),
                           "v = " + show(stand_in.forces_calls[0].v_n[i]), "sums.forces(p, p.v): symplectic Euler takes the forces at v^n"});
                 expect_near("v^{n+1}", p.v[i], v, 1e-14,
                             {"v^{n+1} is not v^n + dt a^n", who + ", " + inputs, "", "", "v += dt a, with the a the forces just gave"});
                 if (std::abs(p.x[i] - (start.x[i] + dt * start.v[i])) < 1e-14 && real)
                     fail({"x moves with the old velocity: symplectic Euler moves it with the one just kicked, x^{n+1} = x^n + dt v^{n+1}",
                           who + ", " + inputs, "x = " + show(x), "x = " + show(p.x[i]), "update v first, then x with the new v"});
                 expect_near("x^{n+1}", p.x[i], x, 1e-14,
                             {"x^{n+1} is not x^n + dt v^{n+1}", who + ", " + inputs, "", "", "x += dt v, after v += dt a"});
                 if (real && std::abs(p.eps[i] - (start.eps[i] + dt * sph::judge::StandIn::D(p.x[i]))) < 1e-14)
                     fail({"eps is advanced with the rate at the new positions: eq. (11) takes deps^n, from the forces at the step's start",
                           who + ", " + inputs, "eps = " + show(eps), "eps = " + show(p.eps[i]), "eps += dt deps, with the deps the forces gave"});
                 expect_near("eps^{n+1}", p.eps[i], eps, 1e-14,
                             {"eps^{n+1} is not eps^n + dt deps^n, eq. (11)", who + ", " + inputs, "", "", "eps += dt deps"});
                 expect_near("x when the density was made", stand_in.density_x[0][i], x, 1e-14,
                             {"sums.density is called before the particles have moved: it gives the density at x^{n+1}", who, "", "",
                              "call sums.density(p) last"});
             }
         }},
        {"lesson 03's run without viscosity breaks down, as the lesson's does", [] {
             // The lesson's model and particles, with every lesson's
             // functions as they are linked (yours from the lesson you
             // started at). Any correct version streams particles through
             // each other near the membrane within the first ten steps.
             const sph::Model model{.h_over_dx = 2.0, .boundary = sph::Boundary::fixed, .gamma = 1.4, .cfl = 0.25};
             sph::Particles start = sph::make_particles(sph::worksheet_tube, 1000, model);
             sph::update_density(start, model, sph::plain_steps());
             const sph::Run run = sph::run_symplectic_euler(start, model, sph::cfl_time_step(start, model.cfl), 0.2, sph::plain_steps());
             if (!run.stopped || run.stopped->find("crossed") == std::string::npos || run.t > 0.01)
                 fail({"lesson 03's run does not break down as it should: two particles cross near the membrane before t = 0.01",
                       "N = 1000, h = 2 dx, CFL 0.25, no viscosity, to t = 0.2",
                       "a breakdown, particles crossing, before t = 0.01",
                       run.stopped ? *run.stopped : "the run reached t = " + show(run.t),
                       "without viscosity nothing turns the collision into heat (lesson 03's text); check the sign of (8)"});
         },
         "the run calls your functions thousands of times: one that never returns for some particles, or is very slow?"},
    };
    return sph::judge::run("03", checks, argc, argv);
}
