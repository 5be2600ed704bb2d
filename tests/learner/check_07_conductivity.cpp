// Lesson 07, the learner's checks: add_pair_conduction
// (lessons/07_conductivity/conductivity.cpp), by what every correct version
// of Price's conductivity satisfies: one pair's heat flow against the
// formula, with the usual slips named; heat from hot to cold whichever side
// of the pair each particle is; none where the pressure is level, however
// eps jumps; a flow that grows as the square root of the pressure jump and
// in proportion to alpha_u; the same pair seen from either end; the energy
// kept on random pairs; and the lesson's run, whose pressure blip at the
// contact it removes. (The project's own checks, which also pin this
// implementation's numbers, are tests/test_07_conductivity.cpp.)
//
// The random pairs are drawn afresh each run: their messages print the
// seed, and SPH_JUDGE_SEED=N repeats a run.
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
#include "lessons/07_conductivity/conductivity.hpp"
#include "sph/conductivity.hpp"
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

// ---- One pair.

// Two particles and what other pairs already gave them (deps); the kernel
// gradient as the pair loop passes it, dW_ij = dW(x_i - x_j, h_ij): positive
// when i is left of j, negative when right (odd in x_ij).
struct ConductionPair {
    Particles p = sph::judge::blank(2, 0, 2);
    double dW_ij = 40.0, alpha_u = 0.7;
    ConductionPair() {
        p.x << 0.0, 0.01;
        p.m << 0.002, 0.003;
        p.rho << 1.0, 0.5;
        p.P << 0.6, 1.0;
        p.eps << 2.5, 3.0;
        p.c_s << 1.3, 1.2;
        p.deps << 0.05, 0.07;
    }
    double rho_ij() const { return 0.5 * (p.rho[0] + p.rho[1]); }
    double v_sig() const { return std::sqrt(std::abs(p.P[0] - p.P[1]) / rho_ij()); }
    // C_ij = alpha_u v_sig (eps_i - eps_j) / rho_ij (x_ij/|x_ij|) dW_ij, with
    // the signal speed and the density given (to tell a slip by its numbers).
    double C(double v_sig, double rho) const {
        return alpha_u * v_sig * (p.eps[0] - p.eps[1]) / rho * std::copysign(1.0, p.x[0] - p.x[1]) * dW_ij;
    }
    double C() const { return C(v_sig(), rho_ij()); }
    std::string inputs() const {
        return "two particles at x = " + show(p.x[0]) + " and " + show(p.x[1]) + " with m = " + show(p.m[0]) + " and " +
               show(p.m[1]) + ", rho = " + show(p.rho[0]) + " and " + show(p.rho[1]) + ", P = " + show(p.P[0]) + " and " +
               show(p.P[1]) + ", eps = " + show(p.eps[0]) + " and " + show(p.eps[1]) + ", c_s = " + show(p.c_s[0]) + " and " +
               show(p.c_s[1]) + ", dW_ij = " + show(dW_ij) + ", alpha_u = " + show(alpha_u) + ", and deps = " + show(p.deps[0]) +
               ", " + show(p.deps[1]) + " from other pairs";
    }
    // The learner's pair, (i, j) = (0, 1), or seen from j, (1, 0) with
    // dW_ji = -dW_ij: the changes of deps_0 and deps_1.
    std::pair<double, double> run(bool from_j = false) const {
        Particles q = p;
        if (from_j) sph::plain::add_pair_conduction(q, 1, 0, -dW_ij, alpha_u);
        else sph::plain::add_pair_conduction(q, 0, 1, dW_ij, alpha_u);
        return {q.deps[0] - p.deps[0], q.deps[1] - p.deps[1]};
    }
    // The round-off of a change read as after - before.
    double tolerance(int k) const { return 1e-13 * (p.m[1 - k] * std::abs(C()) + std::abs(p.deps[k])); }
};

// Fails, naming the slip where it can, unless the pair's changes are
// m_j C_ij for i and -m_i C_ij for j.
void check_pair(const ConductionPair& t, const std::string& inputs, bool from_j = false) {
    const auto [d_i, d_j] = t.run(from_j);
    const double m_i = t.p.m[0], m_j = t.p.m[1], C = t.C();
    const double tol_i = t.tolerance(0), tol_j = t.tolerance(1);
    sph::judge::margin(std::max(std::abs(d_i - m_j * C) / tol_i, std::abs(d_j + m_i * C) / tol_j));
    if (std::abs(d_i - m_j * C) <= tol_i && std::abs(d_j + m_i * C) <= tol_j) return;
    const auto [a, b] = told_apart(m_j * C, d_i, tol_i);
    const auto [c, e] = told_apart(-m_i * C, d_j, tol_j);
    Wrong w{"", inputs,
            "deps_i changes by " + a + ", deps_j by " + c +
                "  (deps_i += m_j C_ij, deps_j -= m_i C_ij, C_ij = alpha_u v_sig (eps_i - eps_j) / rho_ij (x_ij/|x_ij|) dW_ij, "
                "v_sig = sqrt(|P_i - P_j| / rho_ij), rho_ij = (rho_i + rho_j)/2)",
            "deps_i changes by " + b + ", deps_j by " + e, ""};
    const auto is = [&](double C_slip) { return near(d_i, m_j * C_slip, m_j * std::abs(C)) && near(d_j, -m_i * C_slip, m_i * std::abs(C)); };
    const double rho_ij = t.rho_ij(), dP = std::abs(t.p.P[0] - t.p.P[1]);
    const bool left = t.p.x[0] < t.p.x[1];
    if (!std::isfinite(d_i) || !std::isfinite(d_j)) {
        w.what = "the heat flow is not a number: v_sig takes the square root of P_i - P_j, negative here, without its absolute value";
        w.hint = "v_sig = sqrt(|P_i - P_j| / rho_ij): the jump's size, whichever side is higher";
    } else if (is(-C)) {
        w.what = left ? "heat flows from the colder particle to the hotter: (x_ij/|x_ij|) dW_ij is never positive"
                      : "the heat flows the wrong way when i is right of j: (x_ij/|x_ij|) dW_ij is -|dW_ij| whichever side i is on";
        w.hint = left ? "with x_ij = x_i - x_j < 0 here (i left of j) and dW_ij > 0, x_ij/|x_ij| dW_ij = -dW_ij: then the hotter one loses"
                      : "the pair loop gives i < j, i on the left, but the formula has x_ij/|x_ij|: take std::copysign(1.0, x_i - x_j) * dW_ij";
    } else if (near(d_i, m_j * C, m_j * std::abs(C)) && near(d_j, m_i * C, m_i * std::abs(C))) {
        w.what = "what i gains, j does not lose: the heat flows between the two, deps_j -= m_i C_ij";
        w.hint = "deps_i += m_j C_ij and deps_j -= m_i C_ij: then m_i deps_i + m_j deps_j does not change, energy is kept";
    } else if (near(d_i, m_i * C, m_j * std::abs(C)) || near(d_j, -m_j * C, m_i * std::abs(C))) {
        w.what = "deps_i takes its own mass: deps_i += m_j C_ij, deps_j -= m_i C_ij";
        w.hint = "each particle's share comes with the other's mass, as in the pair force";
    } else if (near(d_i, m_j * C - t.p.deps[0], m_j * std::abs(C)) && near(d_j, -m_i * C - t.p.deps[1], m_i * std::abs(C))) {
        w.what = "add_pair_conduction sets deps_i and deps_j: it adds to them, the pair's force and the other pairs add theirs";
        w.hint = "deps_i += m_j C_ij; deps_j -= m_i C_ij";
    } else if (is(t.C(0.5 * (t.p.c_s[0] + t.p.c_s[1]), rho_ij)) || is(t.C(std::max(t.p.c_s[0], t.p.c_s[1]), rho_ij)) ||
               is(t.C(t.p.c_s[0], rho_ij))) {
        w.what = "v_sig is the sound speed: Price's signal speed here is sqrt(|P_i - P_j| / rho_ij), zero where the pressure is level";
        w.hint = "with the sound speed heat would flow across every contact for ever, and on the plateaus wherever eps is noisy";
    } else if (is(t.C(dP / rho_ij, rho_ij))) {
        w.what = "v_sig is |P_i - P_j| / rho_ij: a speed is its square root, sqrt(|P_i - P_j| / rho_ij)";
        w.hint = "P / rho has the units of a speed squared";
    } else if (is(t.C(t.v_sig(), t.p.rho[0])) || is(t.C(t.v_sig(), t.p.rho[1])) ||
               is(t.C(std::sqrt(dP / t.p.rho[0]), t.p.rho[0])) || is(t.C(std::sqrt(dP / t.p.rho[1]), t.p.rho[1])) ||
               is(t.C(t.v_sig(), std::sqrt(t.p.rho[0] * t.p.rho[1]))) || is(t.C(t.v_sig(), 1.0))) {
        w.what = "C_ij's density is not the pair's mean: rho_ij = (rho_i + rho_j)/2, in v_sig and under (eps_i - eps_j)";
        w.hint = "rho_ij = 0.5 (rho_i + rho_j), the same in both places";
    } else if (is(t.C() / t.alpha_u)) {
        w.what = "alpha_u is missing: C_ij = alpha_u v_sig (eps_i - eps_j) / rho_ij (x_ij/|x_ij|) dW_ij";
        w.hint = "alpha_u sets the conduction's strength (the lesson runs Price's 1; this check " + show(t.alpha_u) + ")";
    } else {
        w.what = "the pair's heat flow does not follow Price's conductivity";
        w.hint = "C_ij = alpha_u v_sig (eps_i - eps_j) / rho_ij (x_ij/|x_ij|) dW_ij; deps_i += m_j C_ij; deps_j -= m_i C_ij";
    }
    fail(w);
}

// A pair drawn from rng: any order, any jump.
ConductionPair random_pair(std::mt19937& rng) {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    ConductionPair t;
    const bool i_left = U(rng) < 0.5;
    t.p.x << (i_left ? 0.0 : 0.01), (i_left ? 0.01 : 0.0);
    t.p.m << 0.001 + 0.01 * U(rng), 0.001 + 0.01 * U(rng);
    t.p.rho << 0.1 + U(rng), 0.1 + U(rng);
    t.p.P << 0.1 + U(rng), 0.1 + U(rng);
    t.p.eps << 0.5 + 3.0 * U(rng), 0.5 + 3.0 * U(rng);
    t.p.c_s << 0.5 + U(rng), 0.5 + U(rng);
    t.p.deps << U(rng) - 0.5, U(rng) - 0.5;
    t.dW_ij = (i_left ? 1.0 : -1.0) * 100.0 * U(rng);
    t.alpha_u = 0.1 + 2.0 * U(rng);
    return t;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<Check> checks = {
        {"one pair's heat flow: Price's term, each side with the other's mass", [] {
             // A few operations on numbers of order one: 1e-13 of each term
             // (and of the deps from other pairs, the change being read as
             // after - before).
             const ConductionPair t;
             check_pair(t, t.inputs());
         }},
        {"heat flows from hot to cold whichever side of the pair i is on", [] {
             for (const bool i_hotter : {false, true}) {
                 ConductionPair t;
                 t.p.x << 0.01, 0.0;   // i right of j: x_ij > 0, dW_ij < 0
                 t.dW_ij = -40.0;
                 if (i_hotter) t.p.eps << 3.0, 2.5;
                 const auto [d_i, d_j] = t.run();
                 const bool right_way = i_hotter ? (d_i < 0.0 && d_j > 0.0) : (d_i > 0.0 && d_j < 0.0);
                 if (!right_way && std::isfinite(d_i) && std::isfinite(d_j) && (d_i != 0.0 || d_j != 0.0)) {
                     sph::judge::margin(std::numeric_limits<double>::infinity());
                     fail({"the heat flows the wrong way when i is right of j: (x_ij/|x_ij|) dW_ij is -|dW_ij| whichever side i is on",
                           t.inputs() + " (i right of j, " + (i_hotter ? "i hotter" : "j hotter") + ")",
                           std::string(i_hotter ? "deps_i falls, deps_j rises" : "deps_i rises, deps_j falls") + " (heat from hot to cold)",
                           "deps_i changes by " + show(d_i) + ", deps_j by " + show(d_j),
                           "the pair loop gives i < j, i on the left, but the formula has x_ij/|x_ij|: take std::copysign(1.0, x_i - x_j) * dW_ij"});
                 }
                 check_pair(t, t.inputs() + " (i right of j)");
             }
         }},
        {"no heat flows where the pressure is level, however eps jumps", [] {
             // A settled contact: P level, rho and eps jumping. v_sig = 0, so
             // the flow is exactly zero.
             ConductionPair t;
             t.p.P << 0.8, 0.8;
             t.p.eps << 2.0, 4.0;
             t.p.rho << 1.0, 0.5;
             const auto [d_i, d_j] = t.run();
             sph::judge::margin(d_i == 0.0 && d_j == 0.0 ? 0.0 : std::numeric_limits<double>::infinity());
             if (d_i != 0.0 || d_j != 0.0)
                 fail({"heat flows where the pressure is level: Price's signal speed, sqrt(|P_i - P_j| / rho_ij), is zero there",
                       t.inputs() + " (a settled contact: P level, eps jumping)", "deps_i and deps_j unchanged",
                       "deps_i changes by " + show(d_i) + ", deps_j by " + show(d_j),
                       "v_sig = sqrt(|P_i - P_j| / rho_ij), not the sound speed: the conductivity acts only while a blip lasts"});
         }},
        {"the flow grows as the square root of the pressure jump, and in proportion to alpha_u", [] {
             // Ratios of two flows, each good to round-off: 1e-12.
             ConductionPair base;
             const double flow = base.run().first;
             ConductionPair jump = base;   // the jump P_j - P_i four times as large
             jump.p.P[1] = jump.p.P[0] + 4.0 * (base.p.P[1] - base.p.P[0]);
             const double ratio = jump.run().first / flow;
             Wrong w{"", base.inputs() + ", then P_j - P_i four times as large", "", "", ""};
             if (near(ratio, 4.0, 1.0)) {
                 w.what = "the flow grows in proportion to the pressure jump: v_sig = sqrt(|P_i - P_j| / rho_ij), its square root";
                 w.hint = "P / rho has the units of a speed squared";
             } else if (near(ratio, 1.0, 1.0)) {
                 w.what = "the flow does not depend on the pressure jump: v_sig = sqrt(|P_i - P_j| / rho_ij)";
                 w.hint = "Price's signal speed comes from the jump, not from the sound speed";
             } else {
                 w.what = "the flow does not grow as the square root of the pressure jump, v_sig = sqrt(|P_i - P_j| / rho_ij)";
                 w.hint = "four times the jump, twice the flow";
             }
             expect("the flow's ratio", ratio, 2.0, 1e-12, w, "sqrt(4)");
             ConductionPair stronger = base;
             stronger.alpha_u = 3.0 * base.alpha_u;
             expect("the flow's ratio", stronger.run().first / flow, 3.0, 1e-12,
                    {"the flow is not in proportion to alpha_u", base.inputs() + ", then alpha_u three times as large", "", "",
                     "C_ij = alpha_u v_sig (eps_i - eps_j) / rho_ij (x_ij/|x_ij|) dW_ij"});
         }},
        {"the pair seen from j gives the same, and the energy is kept, on random pairs", [] {
             // m_i deps_i + m_j deps_j unchanged, to round-off of its terms:
             // 1e-13 of their sizes (and of the deps from other pairs).
             std::mt19937 rng(seed());
             for (int k = 0; k < 200; ++k) {
                 const ConductionPair t = random_pair(rng);
                 const std::string inputs = "pair " + std::to_string(k) + " of 200 drawn at random: " + t.inputs() + "; " + seed_note();
                 const auto [d_i, d_j] = t.run();
                 const double m_i = t.p.m[0], m_j = t.p.m[1];
                 const double scale = m_i * (std::abs(d_i) + std::abs(t.p.deps[0])) + m_j * (std::abs(d_j) + std::abs(t.p.deps[1]));
                 expect("m_i deps_i + m_j deps_j's change", m_i * d_i + m_j * d_j, 0.0, 1e-13 * scale,
                        {"the pair's heat flow changes the total energy: what i gains, j loses", inputs, "", "",
                         "deps_i += m_j C_ij and deps_j -= m_i C_ij"});
                 check_pair(t, inputs);
                 const auto [e_i, e_j] = t.run(true);
                 expect("deps_i's change seen from j", e_i, d_i, t.tolerance(0) + 1e-13 * std::abs(d_i),
                        {"the pair's heat flow changes when i and j swap: the same pair must give the same flow", inputs +
                             "; called as (j, i) with dW_ji = -dW_ij", "", "",
                         "C_ij changes sign with i and j (eps_i - eps_j does, x_ij/|x_ij| dW_ij does not)"});
                 expect("deps_j's change seen from j", e_j, d_j, t.tolerance(1) + 1e-13 * std::abs(d_j),
                        {"the pair's heat flow changes when i and j swap: the same pair must give the same flow", inputs +
                             "; called as (j, i) with dW_ji = -dW_ij", "", "",
                         "C_ij changes sign with i and j (eps_i - eps_j does, x_ij/|x_ij| dW_ij does not)"});
             }
         }},
        {"lesson 07's run: the contact's pressure blip removed, the L1 as the book's", [] {
             // The lesson's run (lesson 06's model with alpha_u = 1, equal
             // masses, N = 1000, stopping at the worksheet's figure times),
             // with every lesson's functions as they are linked.
             sph::Model model = sph::grad_h_model();
             model.conductivity = sph::price_conductivity;
             const sph::Particles start =
                 sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 1000, sph::Layout::equal_mass), model);
             const sph::Run run = sph::run_leapfrog(start, model, sph::worksheet_times, {}, {}, sph::plain_steps());
             const std::string what = "lesson 06's run (N = 1000 of equal mass, h = 1 x m/rho, grad-h) with alpha_u = 1, to t = 0.2";
             if (run.stopped)
                 fail({"lesson 07's run breaks down", what, "t = 0.2", *run.stopped,
                       "the one-step checks above passed: look at how the pair loop calls yours (src/course/plain_steps.cpp)"});
             const auto exact = sph::exact_solution(sph::worksheet_tube, 1.4);
             // The blip is the largest |P_i / p* - 1| near the contact, one
             // particle's: round-off and the solve's tolerance move it far
             // less than 10 % of the book's value, while a conduction at 0.3 or
             // 3 times Price's strength moves it by a third or more (the
             // book's "Try this").
             const double blip = sph::contact_pressure_blip(run.p, exact, run.t);
             expect("the blip, max |P / p* - 1| within 0.03 of the contact", blip, 0.0050, 0.1 * 0.0050,
                    {blip > 0.0050 ? "lesson 07's run leaves more of the contact's pressure blip than Price's conductivity does"
                                   : "lesson 07's run levels the contact's pressure more than Price's conductivity does",
                     what, "", "", "the checks above passed, so look at how strong the flow is: alpha_u, v_sig and rho_ij as the lesson has them"});
             // Any correct version gives the book's L1 but for round-off and
             // the solve's tolerance: 1 % allows for that many times over.
             expect("L1(rho) on [-0.4, 0.4] at t = 0.2", sph::l1_density_error(run.p, exact, run.t, -0.4, 0.4), 1.421e-3, 0.01 * 1.421e-3,
                    {"lesson 07's run is not as close to the exact solution as the lesson's", what, "", "",
                     "the checks above passed: the conduction moves heat only, so look at the strength of the flow"});
         }},
    };
    return sph::judge::run("07", checks, argc, argv);
}
