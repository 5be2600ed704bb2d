// Lesson 06, the learner's checks: density_at, solve_smoothing_lengths and
// add_grad_h_pair_forces (lessons/06_adaptive_h/smoothing_length.cpp), by
// what every correct version satisfies: the density sum and its derivative
// in h at one particle against the sums written out (a failure shows a
// centred difference of the learner's own sum too); the
// solve's h_i, rho_i and Omega_i meeting both equations to the solve's
// tolerance, from a start near the root and from one far off, and its error
// when there is no root; one pair's grad-h force and heat against the
// equations and against what they conserve; and the lesson's run against
// the exact solution. (The project's own checks, which also pin this
// implementation's numbers, are tests/test_06_adaptive_h.cpp.)
//
// The hand-built particles are drawn afresh each run (irregular spacing,
// masses unlike their neighbours', a 4:1 density jump), so that no fixed set
// of points can be written to: every message that uses them prints the seed,
// and SPH_JUDGE_SEED=N repeats a run.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "common.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "lessons/01_kernel/kernel.hpp"
#include "lessons/01_kernel/not_written.hpp"
#include "lessons/06_adaptive_h/smoothing_length.hpp"
#include "sph/conserved.hpp"
#include "sph/errors.hpp"
#include "sph/leapfrog.hpp"
#include "sph/riemann.hpp"
#include "sph/shock_tube.hpp"

using sph::Array;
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

// The worst margin of the check running now, as this file sees it (a check
// run in a child process sends it back; judge.hpp's own is not readable).
double worst_margin = 0.0;
void margin(double m) {
    if (!(m <= worst_margin)) worst_margin = m;   // NaN counts as the worst
    sph::judge::margin(m);
}

// |got - want| <= tolerance, else fail(w), with expected and got (if not
// given) shown to the figures that tell them apart.
void expect(const std::string& name, double got, double want, double tolerance, Wrong w, const std::string& formula = "") {
    const double error = std::abs(got - want);
    margin(error / tolerance);
    if (error <= tolerance) return;
    const auto [a, b] = told_apart(want, got);
    if (w.expected.empty()) w.expected = name + " = " + a + (formula.empty() ? "" : "  (" + formula + ")");
    if (w.got.empty()) w.got = name + " = " + b;
    fail(std::move(w));
}

bool near(double a, double b, double scale) { return std::abs(a - b) <= 1e-9 * scale; }

// Runs body in a child process, stopped after `seconds`, and brings back what
// it found (a failure, a function not written yet, an error, its margin): a
// solve that never ends must not hang the checks. If it does not end in
// time, fails with `hung`.
void in_child(int seconds, const std::function<void()>& body, Wrong hung) {
    std::fflush(stdout);
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
        close(fds[0]);
        alarm(unsigned(seconds));
        worst_margin = 0.0;
        std::string kind = "ok", a, b, c, d, e;
        try {
            body();
        } catch (const sph::judge::Failed& f) {
            kind = "failed", a = f.wrong.what, b = f.wrong.inputs, c = f.wrong.expected, d = f.wrong.got, e = f.wrong.hint;
        } catch (const sph::plain::NotWritten& x) {
            kind = "not_written", a = x.what();
        } catch (const std::exception& x) {
            kind = "error", a = x.what();
        }
        std::fflush(stdout);   // (what the code checked printed, before _exit drops it)
        std::string out = figures(worst_margin, 17) + '\0' + kind + '\0' + a + '\0' + b + '\0' + c + '\0' + d + '\0' + e;
        for (std::size_t at = 0; at < out.size();) {
            const ssize_t n = write(fds[1], out.data() + at, out.size() - at);
            if (n <= 0) break;
            at += std::size_t(n);
        }
        _exit(0);
    }
    close(fds[1]);
    std::string in;
    char buffer[4096];
    for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) != 0;) {
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) break;
        in.append(buffer, std::size_t(n));
    }
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM) {
        margin(std::numeric_limits<double>::infinity());
        fail(std::move(hung));
    }
    std::vector<std::string> parts;
    std::istringstream fields(in);
    for (std::string part; std::getline(fields, part, '\0');) parts.push_back(part);
    if (!WIFEXITED(status) || parts.size() < 2)
        throw std::runtime_error("the check's child process ended without an answer (a crash in the code it runs?)");
    parts.resize(7);
    margin(std::strtod(parts[0].c_str(), nullptr));
    if (parts[1] == "failed") fail({parts[2], parts[3], parts[4], parts[5], parts[6]});
    if (parts[1] == "not_written") throw sph::plain::NotWritten(parts[2]);
    if (parts[1] == "error") throw std::runtime_error(parts[2]);
}

// ---- The hand-built particles.

// A kernel of the checks' own, (1 - q/2)^3 / h for q = |r|/h < 2 (it reaches
// 2h as M4 does, and integrates to one), so that the checks of the sums test
// the sums and not lesson 01's W; and its derivative in r.
double W_test(double r, double h) {
    const double u = 1.0 - 0.5 * std::abs(r) / h;
    return u > 0.0 ? u * u * u / h : 0.0;
}
double dW_test(double r, double h) {
    const double u = 1.0 - 0.5 * std::abs(r) / h;
    return u > 0.0 ? -1.5 * u * u / (h * h) * (r < 0.0 ? -1.0 : 1.0) : 0.0;
}
using Kernel = double (*)(double, double);

// 30 real particles between five boundary particles a side, drawn from rng:
// spacings 0.01 then 0.02 (the density jumps 4:1 in the middle), each within
// 25 % of that, and masses within 40 % of the gas's; every h 0.05 (not an h
// the checks ask for) and rho 7 (no density the sums give), so that what a
// function should not read or write shows.
constexpr Index boundary_count = 5, real_count = 30;
Particles tube(std::mt19937& rng) {
    std::uniform_real_distribution<double> jitter(0.75, 1.25), mass(0.6, 1.4);
    const Index n = real_count + 2 * boundary_count;
    Particles p = sph::judge::blank(n, boundary_count, boundary_count + real_count);
    double x = 0.0;
    for (Index k = 0; k < n; ++k) {
        const bool left = k < n / 2;
        x += (left ? 0.01 : 0.02) * jitter(rng);
        p.x[k] = x;
        p.m[k] = (left ? 0.01 : 0.005) * mass(rng);
    }
    p.h.setConstant(0.05);
    p.rho.setConstant(7.0);
    return p;
}
const std::string tube_words =
    "30 particles between five boundary particles a side, spacing 0.01 then 0.02 (each within 25 %), masses 0.01 then "
    "0.005 (each within 40 %)";

// The sums written out, over every particle (the kernel is zero beyond 2h):
// rho(h) = sum_j m_j W(x_i - x_j, h), drho/dh = sum_j m_j dW/dh with
// dW/dh = -(W + r dW/dr) / h; and the usual slips, to tell a learner which.
struct Sum {
    bool self = true;          // j = i included
    bool own_mass = false;     // m_i in place of m_j
    int side = 0;              // -1: the neighbours left of i only, +1: right only
    double reach = 2.0;        // in units of h
    bool no_W_term = false;    // dW/dh = -r dW/dr / h
    bool no_over_h = false;    // dW/dh = -(W + r dW/dr)
    bool plain_dW = false;     // dW/dh = dW/dr
    bool abs_r = false;        // dW/dh = -(W + |r| dW/dr) / h
    bool real_only = false;    // the boundary particles left out
};
sph::plain::DensityAt sum_at(const Particles& p, Index i, double h, Kernel W, Kernel dW, const Sum& s = {}) {
    sph::plain::DensityAt d;
    for (Index j = 0; j < p.size(); ++j) {
        const double r = p.x[i] - p.x[j];
        if ((j == i && !s.self) || std::abs(r) >= s.reach * h) continue;
        if ((s.side < 0 && j > i) || (s.side > 0 && j < i) || (s.real_only && !p.is_real(j))) continue;
        const double m = s.own_mass ? p.m[i] : p.m[j], w = W(r, h), dw = dW(r, h);
        d.rho += m * w;
        d.drho_dh += m * (s.plain_dW ? dw : s.no_W_term ? -r * dw / h : s.no_over_h ? -(w + r * dw) : s.abs_r ? -(w + std::abs(r) * dw) / h
                                                                                                           : -(w + r * dw) / h);
    }
    return d;
}
// sum_j m_j |term|, the scale of a sum's round-off.
double scale_of(const Particles& p, Index i, double h, Kernel W, Kernel dW, bool derivative) {
    double s = 0.0;
    for (Index j = 0; j < p.size(); ++j) {
        const double r = p.x[i] - p.x[j];
        s += p.m[j] * (derivative ? (std::abs(W(r, h)) + std::abs(r * dW(r, h))) / h : std::abs(W(r, h)));
    }
    return s;
}

// The root of h rho(h) = eta m_i, which rises with h (each term m_j h W(r, h)
// does, for these kernels): by bisection, to round-off.
double root(const Particles& p, Index i, double eta, Kernel W) {
    const auto g = [&](double h) { return h * sum_at(p, i, h, W, W).rho - eta * p.m[i]; };
    double lo = 1e-9, hi = 10.0;
    for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) (g(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
}

std::string who(const Particles& p, Index i) {
    return "particle " + std::to_string(i - p.first) + " of 30 (x = " + show(p.x[i]) + ", m = " + show(p.m[i]) + ")";
}

// ---- The solve.

struct SolveCase {
    double eta;
    std::function<double(Index, double)> start;   // the start h of particle k (0-based among the real), from its root
    std::string start_words;
};

// Solves the particles of `rng` from the case's start and checks each real
// particle: rho_i the sum at h_i, h_i = eta m_i / rho_i, Omega_i from that
// sum, all to the solve's tolerance; the boundary particles untouched.
void check_solve(std::mt19937& rng, const SolveCase& c, bool far) {
    Particles p = tube(rng);
    std::vector<double> roots(std::size_t(p.size()), 0.0), starts = roots;
    for (Index i = p.first; i < p.last; ++i) {
        roots[std::size_t(i)] = root(p, i, c.eta, W_test);
        starts[std::size_t(i)] = p.h[i] = c.start(i - p.first, roots[std::size_t(i)]);
    }
    const Particles before = p;
    const std::string inputs = tube_words + ", eta = " + show(c.eta) + ", each h starting " + c.start_words +
                               ", with a kernel of the checks' own, W = (1 - q/2)^3 / h; " + seed_note();
    sph::SmoothingStats stats;
    try {
        stats = sph::plain::solve_smoothing_lengths(p, c.eta, W_test, dW_test);
    } catch (const std::runtime_error& e) {
        fail({"solve_smoothing_lengths gives up although every particle has a root: " + std::string(e.what()), inputs,
              "h_i, rho_i, Omega_i", "std::runtime_error: " + std::string(e.what()),
              far ? "from far off a Newton step can leave the interval f's signs have shown to hold the root: then halve that "
                    "interval instead (or double h while no sign change has been seen), as the lesson's text says"
                  : "f(h) = eta m_i / h - rho(h) has exactly one root (h rho(h) rises with h): Newton from the start needs a few steps"});
    }
    for (Index i = p.first; i < p.last; ++i) {
        const double h = p.h[i], rho = p.rho[i], Omega = p.Omega[i], h_root = roots[std::size_t(i)];
        const double eta_m = c.eta * p.m[i];
        const std::string at = who(p, i) + ", starting at h = " + show(starts[std::size_t(i)]) + "; " + inputs;
        if (!(h > 0.0) || !std::isfinite(h))
            fail({"solve_smoothing_lengths leaves h_i not a positive number", at, "h = " + show(h_root) + "  (the root of eta m / h = rho(h))",
                  "h = " + show(h), far ? "a Newton step from far off can land at h <= 0: keep h inside the bracket [lo, hi] that f's signs show"
                                        : "h_i = eta m_i / rho_i, by Newton-Raphson on f(h) = eta m_i / h - rho(h)"});
        if (h == starts[std::size_t(i)])
            fail({"solve_smoothing_lengths leaves h_i where it started", at, "h = " + show(h_root), "h = " + show(h),
                  "store the root it finds in p.h[i], with rho_i and Omega_i"});
        const sph::plain::DensityAt d = sum_at(p, i, h, W_test, dW_test);
        // (b) rho_i is the sum at h_i: the solve may stop within its
        // tolerance, h_tolerance of the density, of the sum's own value.
        if (std::abs(h * rho - p.m[i]) < 1e-3 * p.m[i] && std::abs(h * d.rho - p.m[i]) < 1e-3 * p.m[i])
            fail({"solve_smoothing_lengths solves h_i = m_i / rho_i: eta is missing, h_i = eta m_i / rho_i", at,
                  "h = " + show(h_root) + "  (eta m / h = rho(h))", "h = " + show(h) + " (m / h = " + show(p.m[i] / h) + " = rho)",
                  "the density h stands for is eta m_i / h: eta is the solve's argument (the lesson's model has 1, this check " +
                      show(c.eta) + ")"});
        expect("rho_i", rho, d.rho, sph::h_tolerance * d.rho,
               {"rho_i is not the density sum at the h_i the solve found", at, "", "",
                "store rho_i = sum_j m_j W(x_i - x_j, h_i) made at the h_i you store (density_at's rho)"},
               "the sum at h_i = " + figures(h, 10));
        // (a) h_i = eta m_i / rho_i, as the solve's own test: |f| below
        // h_tolerance of eta m / h, and 1e-12 of it for the round-off of the
        // sum the test took.
        const double f = eta_m / h - rho;
        if (!(std::abs(f) <= (sph::h_tolerance + 1e-12) * eta_m / h)) {
            margin(std::abs(f) / (sph::h_tolerance * eta_m / h));
            const auto [a, b] = told_apart(h_root, h);
            fail({std::abs(h / h_root - 1.0) < 1e-2
                      ? "solve_smoothing_lengths stops before |f| < h_tolerance eta m / h: f(h) = eta m / h - rho(h) is not yet small enough"
                      : "solve_smoothing_lengths does not find h_i = eta m_i / rho_i: f(h) = eta m / h - rho(h) is not zero at the h it stores",
                  at, "h = " + a + "  (|f| / (eta m / h) < h_tolerance = " + show(sph::h_tolerance) + ")",
                  "h = " + b + ", |f| / (eta m / h) = " + show(std::abs(f) / (eta_m / h)),
                  far ? "from far off a Newton step can leave the interval f's signs have shown to hold the root: then halve that "
                        "interval instead (or double h while no sign change has been seen), as the lesson's text says"
                      : "Newton-Raphson: h -= f / f', f'(h) = -eta m / h^2 - drho/dh, until |f| < h_tolerance eta m / h"});
        }
        margin(std::abs(f) / (sph::h_tolerance * eta_m / h));
        if (!far) {
            // (c) Omega_i = 1 + (h_i / rho_i) drho/dh at h_i. Taken at an h
            // within the solve's tolerance of h_i it moves by about that much
            // (d Omega / d ln h is of order one for a kernel that reaches a few
            // neighbours): 1e-5 allows for it ten times over, while the slips
            // below move Omega by its whole departure from one, which the
            // jittered spacing and the jump make far larger than that.
            const double want = 1.0 + h / d.rho * d.drho_dh;
            const double tol = 1e-5;
            if (std::abs(Omega - want) > tol) {
                Wrong w{"", at, "", "", ""};
                if (Omega == 1.0) {
                    w.what = "Omega_i is left at 1: the solve sets Omega_i = 1 + (h_i / rho_i) drho/dh";
                    w.hint = "density_at gives drho/dh with rho at the same h: Omega_i = 1 + h_i / rho_i * drho_dh";
                } else if (near(Omega, 1.0 - h / d.rho * d.drho_dh, 1.0)) {
                    w.what = "Omega_i has its term's sign flipped: Omega_i = 1 + (h_i / rho_i) drho/dh";
                    w.hint = "Omega_i = 1 + (h_i / rho_i) drho/dh: where a wider kernel gives a lower density (drho/dh < 0), Omega is below 1";
                } else if (near(Omega, 1.0 + d.drho_dh / d.rho, 1.0) || near(Omega, 1.0 + h * d.drho_dh, 1.0)) {
                    w.what = "Omega_i's term is not (h_i / rho_i) drho/dh: it misses h_i or 1/rho_i";
                    w.hint = "Omega_i = 1 + (h_i / rho_i) drho/dh: the change of ln rho with ln h";
                } else if (near(Omega, 1.0 / want, 1.0)) {
                    w.what = "Omega_i is the inverse of 1 + (h_i / rho_i) drho/dh";
                    w.hint = "Omega_i = 1 + (h_i / rho_i) drho/dh; the forces divide by it";
                } else {
                    w.what = "Omega_i is not 1 + (h_i / rho_i) drho/dh at the h_i the solve found";
                    w.hint = "take Omega_i from the same density_at as rho_i, at the h_i you store";
                }
                expect("Omega_i", Omega, want, tol, w, "1 + (h / rho) drho/dh at h_i");
            }
            margin(std::abs(Omega - want) / tol);
        }
    }
    for (Index i = 0; i < p.size(); ++i) {
        if (p.is_real(i)) continue;
        if (p.h[i] != before.h[i] || p.rho[i] != before.rho[i] || p.Omega[i] != before.Omega[i])
            fail({"solve_smoothing_lengths changes a boundary particle: they keep their h, rho and Omega",
                  "boundary particle " + std::to_string(i) + " (x = " + show(p.x[i]) + "); " + inputs,
                  "h = " + show(before.h[i]) + ", rho = " + show(before.rho[i]) + ", Omega = " + show(before.Omega[i]),
                  "h = " + show(p.h[i]) + ", rho = " + show(p.rho[i]) + ", Omega = " + show(p.Omega[i]),
                  "solve the real particles only, p.first <= i < p.last; the others are neighbours"});
    }
    if (stats.sums < real_count || stats.most_iterations < 1 || stats.sums > long(stats.most_iterations) * real_count)
        fail({"solve_smoothing_lengths does not count its work: SmoothingStats says how many density sums it made", inputs,
              "sums >= 30 (one a particle at least), 1 <= most_iterations, sums <= 30 x most_iterations",
              "sums = " + std::to_string(stats.sums) + ", most_iterations = " + std::to_string(stats.most_iterations) +
                  ", bisections = " + std::to_string(stats.bisections),
              "++stats.sums for each density_at; most_iterations the most any particle took; ++stats.bisections for each halving"});
}

// ---- One pair of the grad-h force.

struct GradHPair {
    Particles p = sph::judge::blank(2, 0, 2);
    double v_ij = 0.5, dW_i = 30.0, dW_j = 18.0, Pi = 0.3;
    GradHPair() {
        p.m << 0.002, 0.003;
        p.rho << 1.0, 0.8;
        p.P << 1.0, 0.5;
        p.Omega << 0.9, 1.25;
        p.a << 0.1, -0.2;
        p.deps << 0.05, 0.07;
    }
    std::string inputs() const {
        return "two particles with m = 0.002 and 0.003, rho = 1 and 0.8, P = 1 and 0.5, Omega = 0.9 and 1.25, v_ij = 0.5, "
               "dW_i = 30, dW_j = 18, Pi_ij = 0.3, and a = 0.1, -0.2 and deps = 0.05, 0.07 from other pairs";
    }
    // P_k / (Omega_k rho_k^2): mode 0 as the grad-h form has it, 1 without
    // Omega, 2 with Omega multiplying (two slips, named when they show).
    double A(int k, int mode = 0) const {
        const double Omega = mode == 0 ? p.Omega[k] : mode == 1 ? 1.0 : 1.0 / p.Omega[k];
        return p.P[k] / (Omega * p.rho[k] * p.rho[k]);
    }
    double F() const { return A(0) * dW_i + A(1) * dW_j + Pi * 0.5 * (dW_i + dW_j); }
};

// Runs the learner's pair and returns (change of a_i, of a_j, of deps_i, of deps_j).
std::array<double, 4> run_pair(const GradHPair& t, sph::EnergyEquation energy, Particles* after = nullptr) {
    Particles p = t.p;
    sph::plain::add_grad_h_pair_forces(p, 0, 1, t.v_ij, t.dW_i, t.dW_j, t.Pi, energy);
    if (after) *after = p;
    return {p.a[0] - t.p.a[0], p.a[1] - t.p.a[1], p.deps[0] - t.p.deps[0], p.deps[1] - t.p.deps[1]};
}

// The lesson's run (grad_h_model(), equal masses, N = 1000, stopping at the
// worksheet's figure times as the lesson does), with every lesson's functions
// as they are linked; made once for the checks that look at it.
struct LessonRun {
    sph::Particles start;
    sph::Run run;
    std::string what = "N = 1000 of equal mass, h = 1 x m/rho solved with rho, the grad-h forces with the P dV energy, "
                       "the signal step, to t = 0.2";
};
const LessonRun& lesson_run() {
    static const LessonRun r = [] {
        LessonRun r;
        const sph::Model model = sph::grad_h_model();
        r.start = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 1000, sph::Layout::equal_mass), model);
        r.run = sph::run_leapfrog(r.start, model, sph::worksheet_times, {}, {}, sph::plain_steps());
        return r;
    }();
    if (r.run.stopped)
        fail({"lesson 06's run breaks down", r.what, "t = 0.2", *r.run.stopped,
              "the one-step checks above passed: look at how the lessons' pair loop calls yours (src/course/plain_steps.cpp)"});
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<Check> checks = {
        {"density_at: rho and drho/dh at one particle, the sums written out", [] {
             std::mt19937 rng(seed());
             Particles p = tube(rng);
             std::uniform_real_distribution<double> spacings(0.6, 2.5);
             for (Index i = p.first; i < p.last; ++i)
                 for (int k = 0; k < 8; ++k) {
                     const double s = 0.5 * (p.x[i + 1] - p.x[i - 1]), h = spacings(rng) * s;
                     const Particles before = p;
                     const sph::plain::DensityAt got = sph::plain::density_at(p, i, h, W_test, dW_test);
                     for (Index j = 0; j < p.size(); ++j)
                         if (p.h[j] != before.h[j] || p.rho[j] != before.rho[j])
                             fail({"density_at changes the particles: it only sums", who(p, i), "", "",
                                   "return the two sums in a DensityAt; the solve stores them"});
                     const auto want = sum_at(p, i, h, W_test, dW_test);
                     const std::string at = who(p, i) + " with h = " + figures(h, 10) + " (p.h[i] = 0.05), " + tube_words +
                                            ", with a kernel of the checks' own, W = (1 - q/2)^3 / h; " + seed_note();
                     // Sums of twenty terms at most: round-off, 1e-12 of the
                     // sum of the terms' sizes.
                     const double rho_tol = 1e-12 * scale_of(p, i, h, W_test, dW_test, false);
                     if (std::abs(got.rho - want.rho) > rho_tol) {
                         const auto is = [&](const Sum& s) { return near(got.rho, sum_at(p, i, h, W_test, dW_test, s).rho, want.rho); };
                         Wrong w{"", at, "", "", ""};
                         if (is({.self = false})) {
                             w.what = "density_at leaves out the particle's own mass: the sum includes j = i";
                             w.hint = "start from m_i W(0, h), the particle itself at distance zero";
                         } else if (near(got.rho, sum_at(p, i, p.h[i], W_test, dW_test).rho, want.rho)) {
                             w.what = "density_at sums with p.h[i]: it takes the h it is given, which the solve varies";
                             w.hint = "W(x_i - x_j, h) with the argument h, not the particle's stored one";
                         } else if (near(got.rho, sum_at(p, i, h, sph::plain::W, sph::plain::dW).rho, want.rho)) {
                             w.what = "density_at uses lesson 01's W: it takes the kernel it is given, W and dW";
                             w.hint = "call the W and dW passed in (lesson 09 passes another kernel)";
                         } else if (is({.own_mass = true})) {
                             w.what = "density_at adds the particle's own mass for each neighbour: rho = sum_j m_j W(x_i - x_j, h)";
                             w.hint = "each neighbour j adds m_j W(x_i - x_j, h)";
                         } else if (is({.side = -1}) || is({.side = 1})) {
                             w.what = "density_at sums the neighbours on one side of the particle only";
                             w.hint = "walk out from i both ways, j = i - 1, i - 2, ... and j = i + 1, ..., while |x_i - x_j| < 2h";
                         } else if (is({.real_only = true})) {
                             w.what = "density_at leaves out the boundary particles: they are neighbours like any other";
                             w.hint = "walk over every particle of the arrays, 0 <= j < p.size(), not only the real ones";
                         } else if (is({.reach = 1.0})) {
                             w.what = "density_at stops at |x_i - x_j| = h: the kernel reaches 2h";
                             w.hint = "the neighbours within 2h all add (the particles are sorted by x: stop at the first beyond 2h)";
                         } else {
                             w.what = "density_at's rho is not sum_j m_j W(x_i - x_j, h) over the particles within 2h";
                             w.hint = "the particles are sorted by x: from i walk left and right while |x_i - x_j| < 2h, and include j = i";
                         }
                         expect("rho", got.rho, want.rho, rho_tol, w, "sum_j m_j W(x_i - x_j, h)");
                     }
                     margin(std::abs(got.rho - want.rho) / rho_tol);
                     const double d_tol = 1e-12 * scale_of(p, i, h, W_test, dW_test, true);
                     if (std::abs(got.drho_dh - want.drho_dh) > d_tol) {
                         const double scale = scale_of(p, i, h, W_test, dW_test, true);
                         const auto is = [&](const Sum& s) { return near(got.drho_dh, sum_at(p, i, h, W_test, dW_test, s).drho_dh, scale); };
                         Wrong w{"", at, "", "", ""};
                         if (is({.no_W_term = true})) {
                             w.what = "drho/dh leaves out the W term: dW/dh = -(W + r dW/dr) / h";
                             w.hint = "W(r, h) = w(r/h) / h in 1D, so dW/dh = -W/h - (r/h) dW/dr: both terms";
                         } else if (near(got.drho_dh, -want.drho_dh, scale)) {
                             w.what = "drho/dh has the wrong sign: dW/dh = -(W + r dW/dr) / h";
                             w.hint = "a wider kernel is lower at its peak: at r = 0, dW/dh = -W/h < 0";
                         } else if (is({.no_over_h = true})) {
                             w.what = "drho/dh misses the 1/h of dW/dh = -(W + r dW/dr) / h";
                             w.hint = "W(r, h) = w(r/h) / h in 1D, so dW/dh = -W/h - (r/h) dW/dr";
                         } else if (is({.plain_dW = true})) {
                             w.what = "drho/dh sums dW/dr: the derivative in h is dW/dh = -(W + r dW/dr) / h";
                             w.hint = "dW is the gradient in r; the sum's change with h is another derivative";
                         } else if (is({.abs_r = true})) {
                             w.what = "drho/dh takes |r| dW/dr: it is r dW/dr, with r = x_i - x_j and its sign";
                             w.hint = "r dW/dr is the same on both sides (r and dW/dr change sign together)";
                         } else if (is({.self = false})) {
                             w.what = "drho/dh leaves out the particle's own term, m_i dW(0, h)/dh = -m_i W(0, h) / h";
                             w.hint = "the sum of drho/dh runs over the same j as rho's, j = i included";
                         } else if (is({.own_mass = true})) {
                             w.what = "drho/dh adds the particle's own mass for each neighbour: the sum has m_j";
                             w.hint = "each neighbour j adds m_j dW(x_i - x_j, h)/dh";
                         } else {
                             w.what = "density_at's drho/dh is not sum_j m_j dW/dh, dW/dh = -(W + r dW/dr) / h";
                             w.hint = "with r = x_i - x_j, W = W(r, h) and dW/dr = dW(r, h), the functions given";
                         }
                         // What a centred difference of the learner's own rho
                         // says, to tell a slip in drho/dh from one in rho.
                         const double dh = 1e-5 * h;
                         const double fd = (sph::plain::density_at(p, i, h + dh, W_test, dW_test).rho -
                                            sph::plain::density_at(p, i, h - dh, W_test, dW_test).rho) / (2.0 * dh);
                         w.got = "drho/dh = " + told_apart(want.drho_dh, got.drho_dh).second + "; a centred difference of your rho in h gives " +
                                 figures(fd, 6);
                         expect("drho/dh", got.drho_dh, want.drho_dh, d_tol, w, "sum_j m_j (-(W + r dW/dr) / h)");
                     }
                     margin(std::abs(got.drho_dh - want.drho_dh) / d_tol);
                 }
         }},
        {"solve: h_i = eta m_i / rho_i with rho_i the sum at h_i, and Omega_i, from a start near the root", [] {
             in_child(60, [] {
                 std::mt19937 rng(seed() + 2);
                 std::uniform_real_distribution<double> off(0.1, 0.25);
                 std::bernoulli_distribution up(0.5);
                 std::vector<double> factor(real_count);
                 for (auto& f : factor) f = up(rng) ? 1.0 + off(rng) : 1.0 / (1.0 + off(rng));
                 check_solve(rng, {1.2, [factor](Index k, double h) { return h * factor[std::size_t(k)]; },
                                   "within 10-25 % of its root"}, false);
             }, {"solve_smoothing_lengths does not end within 60 s from a start near the root", tube_words + ", eta = 1.2; " + seed_note(),
                 "an answer in a few Newton steps a particle", "still running",
                 "stop each particle's iteration when |f| < h_tolerance eta m / h, and give up (throw) after a hundred steps"});
         }},
        {"solve: from a start 30 times too large or too small, the same root", [] {
             in_child(60, [] {
                 std::mt19937 rng(seed() + 3);
                 check_solve(rng, {1.2, [](Index k, double h) { return k % 2 ? h / 30.0 : h * 30.0; },
                                   "30 times too large (even particles) or too small (odd)"}, true);
             }, {"solve_smoothing_lengths does not end within 60 s from a start 30 times too large or too small", tube_words +
                 ", eta = 1.2; " + seed_note(), "an answer", "still running",
                 "from far off a Newton step can leave the root's interval: halve the interval f's signs have shown "
                 "(or double h until f changes sign), and give up (throw) after a hundred steps"});
         }},
        {"solve: where no h satisfies h = eta m / rho it throws std::runtime_error", [] {
             // With the checks' kernel, rho(h) >= m W(0, h) = m / h: at eta =
             // 0.5, eta m / h is below rho(h) for every h.
             in_child(60, [] {
                 std::mt19937 rng(seed() + 4);
                 Particles p = tube(rng);
                 const std::string inputs = tube_words + ", eta = 0.5, with a kernel of the checks' own, W = (1 - q/2)^3 / h, where "
                                            "rho(h) >= m / h > eta m / h for every h; " + seed_note();
                 try {
                     sph::plain::solve_smoothing_lengths(p, 0.5, W_test, dW_test);
                 } catch (const std::runtime_error&) {
                     margin(0.0);
                     return;
                 }
                 fail({"solve_smoothing_lengths returns where no h satisfies h = eta m / rho: it throws std::runtime_error", inputs,
                       "std::runtime_error naming the particle", "it returned, h_0 = " + show(p.h[p.first]),
                       "after a hundred steps (halving narrows any interval 2^100 times) throw std::runtime_error(\"particle \" ...)"});
             }, {"solve_smoothing_lengths does not end within 60 s where no h satisfies h = eta m / rho", tube_words +
                 ", eta = 0.5, where rho(h) > eta m / h for every h; " + seed_note(), "std::runtime_error naming the particle",
                 "still running", "give up after a hundred steps: throw std::runtime_error naming the particle"});
         }},
        {"grad-h pair: the accelerations, each side with its own dW and Omega", [] {
             const GradHPair t;
             const auto d = run_pair(t, sph::EnergyEquation::pdv);
             const double m_i = t.p.m[0], m_j = t.p.m[1], F = t.F();
             // A few operations on numbers of order one: 1e-13 of each term
             // (and of the a from other pairs, the change being after - before).
             const double tol_i = 1e-13 * (m_j * F + 0.1), tol_j = 1e-13 * (m_i * F + 0.2);
             margin(std::max(std::abs(d[0] + m_j * F) / tol_i, std::abs(d[1] - m_i * F) / tol_j));
             if (std::abs(d[0] + m_j * F) <= tol_i && std::abs(d[1] - m_i * F) <= tol_j) return;
             const auto is = [&](double G) { return near(d[0], -m_j * G, m_j * F) && near(d[1], m_i * G, m_i * F); };
             const auto [a, b] = told_apart(-m_j * F, d[0], tol_i);
             const auto [c, e] = told_apart(m_i * F, d[1], tol_j);
             Wrong w{"", t.inputs(),
                     "a_i changes by " + a + ", a_j by " + c + "  (a_i -= m_j F_ij, a_j += m_i F_ij, F_ij = P_i/(Omega_i rho_i^2) dW_i + "
                     "P_j/(Omega_j rho_j^2) dW_j + Pi_ij (dW_i + dW_j)/2)",
                     "a_i changes by " + b + ", a_j by " + e, ""};
             const double dW_ij = 0.5 * (t.dW_i + t.dW_j), A_i = t.A(0), A_j = t.A(1);
             if (is(-F)) {
                 w.what = "the pair's accelerations have the wrong sign: a_i -= m_j F_ij, a_j += m_i F_ij";
                 w.hint = "the pressure pushes the two apart (dW_i, dW_j > 0 here: i is left of j)";
             } else if (near(d[0], m_j * F, m_j * F) || near(d[1], -m_i * F, m_i * F)) {
                 w.what = std::string(near(d[0], m_j * F, m_j * F) ? "a_i" : "a_j") +
                          " has the wrong sign: the pair pushes its two apart, equal and opposite";
                 w.hint = "a_i -= m_j F_ij and a_j += m_i F_ij, one F_ij for both (then momentum is kept)";
             } else if (near(d[0], -m_i * F, m_j * F) || near(d[1], m_j * F, m_i * F)) {
                 w.what = "a_i takes its own mass: a_i -= m_j F_ij and a_j += m_i F_ij";
                 w.hint = "each particle is pushed by the other's mass";
             } else if (near(d[0], -m_j * F - t.p.a[0], m_j * F) && near(d[1], m_i * F - t.p.a[1], m_i * F)) {
                 w.what = "add_grad_h_pair_forces sets a_i and a_j: it adds to them, the other pairs add theirs";
                 w.hint = "a_i -= m_j F_ij; a_j += m_i F_ij";
             } else if (is(t.A(0, 1) * t.dW_i + t.A(1, 1) * t.dW_j + t.Pi * dW_ij)) {
                 w.what = "the grad-h force leaves out Omega: each side's pressure term is P/(Omega rho^2)";
                 w.hint = "Omega_i says how much of a change of rho_i its h takes back: each side divides by its own";
             } else if (is(t.A(0, 2) * t.dW_i + t.A(1, 2) * t.dW_j + t.Pi * dW_ij)) {
                 w.what = "the grad-h force multiplies by Omega: each side's pressure term is P/(Omega rho^2), divided by it";
                 w.hint = "P_i / (Omega_i rho_i^2) dW_i + P_j / (Omega_j rho_j^2) dW_j";
             } else if (is(A_i * t.dW_j + A_j * t.dW_i + t.Pi * dW_ij)) {
                 w.what = "each side's pressure term takes the other's kernel gradient: P_i/(Omega_i rho_i^2) goes with dW_i = dW(x_ij, h_i)";
                 w.hint = "particle i's term with i's h, j's with j's";
             } else if (is((A_i + A_j) * dW_ij + t.Pi * dW_ij)) {
                 w.what = "the pressure terms take the mean gradient: in the grad-h form each side has its own, dW_i and dW_j";
                 w.hint = "P_i/(Omega_i rho_i^2) dW_i + P_j/(Omega_j rho_j^2) dW_j; only Pi_ij takes the mean (dW_i + dW_j)/2";
             } else if (is(A_i * t.dW_i + A_j * t.dW_j)) {
                 w.what = "Pi_ij is missing from the grad-h force";
                 w.hint = "F_ij = ... + Pi_ij (dW_i + dW_j)/2: lesson 04's viscosity comes in with the mean gradient";
             } else if (is(A_i * t.dW_i + A_j * t.dW_j + t.Pi * t.dW_i) || is(A_i * t.dW_i + A_j * t.dW_j + t.Pi * t.dW_j) ||
                        is(A_i * t.dW_i + A_j * t.dW_j + t.Pi * (t.dW_i + t.dW_j))) {
                 w.what = "Pi_ij takes one side's gradient, or their sum: it takes their mean, (dW_i + dW_j)/2";
                 w.hint = "Pi_ij dW_ij with dW_ij = (dW_i + dW_j)/2";
             } else {
                 w.what = "the pair's accelerations do not follow eq. (8) in the grad-h form";
                 w.hint = "F_ij = P_i/(Omega_i rho_i^2) dW_i + P_j/(Omega_j rho_j^2) dW_j + Pi_ij (dW_i + dW_j)/2; a_i -= m_j F_ij; a_j += m_i F_ij";
             }
             fail(w);
         }},
        {"grad-h pair: the heat, each its own P dV work and half the viscous heat (energy = pdv)", [] {
             const GradHPair t;
             const auto d = run_pair(t, sph::EnergyEquation::pdv);
             const double m_i = t.p.m[0], m_j = t.p.m[1], v = t.v_ij, dW_ij = 0.5 * (t.dW_i + t.dW_j);
             const double G_Pi = t.Pi * dW_ij, want_i = m_j * (t.A(0) * t.dW_i + 0.5 * G_Pi) * v, want_j = m_i * (t.A(1) * t.dW_j + 0.5 * G_Pi) * v;
             const double tol_i = 1e-13 * (std::abs(want_i) + 0.05), tol_j = 1e-13 * (std::abs(want_j) + 0.07);
             margin(std::max(std::abs(d[2] - want_i) / tol_i, std::abs(d[3] - want_j) / tol_j));
             if (std::abs(d[2] - want_i) <= tol_i && std::abs(d[3] - want_j) <= tol_j) return;
             const auto is = [&](double e_i, double e_j) { return near(d[2], e_i, std::abs(want_i)) && near(d[3], e_j, std::abs(want_j)); };
             const auto [a, b] = told_apart(want_i, d[2], tol_i);
             const auto [c, e] = told_apart(want_j, d[3], tol_j);
             Wrong w{"", t.inputs() + ", energy = pdv",
                     "deps_i changes by " + a + ", deps_j by " + c +
                         "  (deps_i += m_j (P_i/(Omega_i rho_i^2) dW_i + Pi_ij dW_ij / 2) v_ij, and j's mirror)",
                     "deps_i changes by " + b + ", deps_j by " + e, ""};
             const double F = t.F();
             if (is(0.5 * m_j * F * v, 0.5 * m_i * F * v)) {
                 w.what = "the heat is eq. (12)'s symmetric share where energy = pdv asks for each particle's own P dV work";
                 w.hint = "if (energy == EnergyEquation::pdv) deps_i += m_j (P_i/(Omega_i rho_i^2) dW_i + Pi_ij dW_ij / 2) v_ij; else eq. (12)";
             } else if (is(m_j * (t.A(1) * t.dW_j + 0.5 * G_Pi) * v, m_i * (t.A(0) * t.dW_i + 0.5 * G_Pi) * v)) {
                 w.what = "each particle gets the other's P dV work: deps_i takes P_i/(Omega_i rho_i^2) dW_i";
                 w.hint = "a particle is heated by its own pressure doing work on its own volume";
             } else if (is(m_j * (t.A(0) * t.dW_i + G_Pi) * v, m_i * (t.A(1) * t.dW_j + G_Pi) * v)) {
                 w.what = "each particle gets the pair's whole viscous heat: each gets half, Pi_ij dW_ij / 2";
                 w.hint = "the work of Pi_ij is shared: half to each";
             } else if (is(m_j * t.A(0) * t.dW_i * v, m_i * t.A(1) * t.dW_j * v)) {
                 w.what = "the viscous heat is missing: each particle gets half of Pi_ij dW_ij v_ij as well";
                 w.hint = "deps_i += m_j (P_i/(Omega_i rho_i^2) dW_i + Pi_ij dW_ij / 2) v_ij";
             } else if (is(m_j * (t.A(0, 1) * t.dW_i + 0.5 * G_Pi) * v, m_i * (t.A(1, 1) * t.dW_j + 0.5 * G_Pi) * v)) {
                 w.what = "the P dV heat leaves out Omega: it is P_i/(Omega_i rho_i^2) dW_i v_ij, as in the force";
                 w.hint = "the heat must be the work of the force: the same term, Omega and all";
             } else if (is(m_i * (t.A(0) * t.dW_i + 0.5 * G_Pi) * v, m_j * (t.A(1) * t.dW_j + 0.5 * G_Pi) * v)) {
                 w.what = "deps_i takes its own mass: deps_i += m_j (...), deps_j += m_i (...)";
                 w.hint = "as in the force, each particle's share comes with the other's mass";
             } else if (is(-want_i, -want_j)) {
                 w.what = "the heat has the wrong sign: compression (v_ij dW > 0 here) heats";
                 w.hint = "deps_i += m_j (P_i/(Omega_i rho_i^2) dW_i + Pi_ij dW_ij / 2) v_ij";
             } else if (is(want_i - t.p.deps[0], want_j - t.p.deps[1])) {
                 w.what = "add_grad_h_pair_forces sets deps_i and deps_j: it adds to them, the other pairs add theirs";
                 w.hint = "deps_i += ...; deps_j += ...";
             } else {
                 w.what = "the pair's heat does not follow the P dV form of eq. (12)";
                 w.hint = "deps_i += m_j (P_i/(Omega_i rho_i^2) dW_i + Pi_ij dW_ij / 2) v_ij; deps_j += m_i (P_j/(Omega_j rho_j^2) dW_j + Pi_ij dW_ij / 2) v_ij";
             }
             fail(w);
         }},
        {"grad-h pair: the heat, half the pair's work each (energy = symmetric, eq. (12))", [] {
             const GradHPair t;
             const auto d = run_pair(t, sph::EnergyEquation::symmetric);
             const double m_i = t.p.m[0], m_j = t.p.m[1], v = t.v_ij, F = t.F();
             const double want_i = 0.5 * m_j * F * v, want_j = 0.5 * m_i * F * v;
             const double tol_i = 1e-13 * (want_i + 0.05), tol_j = 1e-13 * (want_j + 0.07);
             margin(std::max(std::abs(d[2] - want_i) / tol_i, std::abs(d[3] - want_j) / tol_j));
             if (std::abs(d[2] - want_i) <= tol_i && std::abs(d[3] - want_j) <= tol_j) return;
             const auto is = [&](double e_i, double e_j) { return near(d[2], e_i, want_i) && near(d[3], e_j, want_j); };
             const auto [a, b] = told_apart(want_i, d[2], tol_i);
             const auto [c, e] = told_apart(want_j, d[3], tol_j);
             const double G_Pi = t.Pi * 0.5 * (t.dW_i + t.dW_j);
             Wrong w{"", t.inputs() + ", energy = symmetric", "deps_i changes by " + a + ", deps_j by " + c + "  (deps_i += m_j F_ij v_ij / 2, deps_j += m_i F_ij v_ij / 2)",
                     "deps_i changes by " + b + ", deps_j by " + e, ""};
             if (is(m_j * (t.A(0) * t.dW_i + 0.5 * G_Pi) * v, m_i * (t.A(1) * t.dW_j + 0.5 * G_Pi) * v)) {
                 w.what = "the heat is the P dV form where energy = symmetric asks for eq. (12)'s half of the pair's work each";
                 w.hint = "the function's last argument says which: EnergyEquation::symmetric is deps_i += m_j F_ij v_ij / 2";
             } else if (is(2.0 * want_i, 2.0 * want_j)) {
                 w.what = "the heat is twice eq. (12)'s: each particle gets half of the pair's work, F_ij v_ij / 2";
                 w.hint = "deps_i += m_j F_ij v_ij / 2";
             } else {
                 w.what = "the pair's heat does not follow eq. (12) with the grad-h F_ij";
                 w.hint = "deps_i += m_j F_ij v_ij / 2 and deps_j += m_i F_ij v_ij / 2, with the F_ij of the accelerations";
             }
             fail(w);
         }},
        {"grad-h pair: momentum and energy kept, and the equations met, on random pairs", [] {
             // m_i da_i + m_j da_j = 0 and sum m (v da + deps) = 0 (the heat
             // is the work of the force), both forms; a few operations on each
             // term: 1e-13 of the sum of the terms' sizes.
             std::mt19937 rng(seed() + 5);
             std::uniform_real_distribution<double> U(0.0, 1.0);
             for (int k = 0; k < 200; ++k) {
                 GradHPair t;
                 t.p.m << 0.001 + 0.01 * U(rng), 0.001 + 0.01 * U(rng);
                 t.p.rho << 0.1 + U(rng), 0.1 + U(rng);
                 t.p.P << 0.1 + U(rng), 0.1 + U(rng);
                 t.p.Omega << 0.6 + 0.9 * U(rng), 0.6 + 0.9 * U(rng);
                 t.p.a << U(rng) - 0.5, U(rng) - 0.5;
                 t.p.deps << U(rng), U(rng);
                 const double v_i = U(rng) - 0.5, v_j = U(rng) - 0.5;
                 t.v_ij = v_i - v_j;
                 t.dW_i = 100.0 * U(rng);
                 t.dW_j = 100.0 * U(rng);
                 t.Pi = t.v_ij > 0.0 ? U(rng) : 0.0;   // i left of j: approaching when v_ij > 0
                 const std::string inputs = "pair " + std::to_string(k) + " of 200 drawn at random: m = " + show(t.p.m[0]) + ", " +
                                            show(t.p.m[1]) + ", rho = " + show(t.p.rho[0]) + ", " + show(t.p.rho[1]) + ", P = " +
                                            show(t.p.P[0]) + ", " + show(t.p.P[1]) + ", Omega = " + show(t.p.Omega[0]) + ", " +
                                            show(t.p.Omega[1]) + ", v = " + show(v_i) + ", " + show(v_j) + ", dW_i = " + show(t.dW_i) +
                                            ", dW_j = " + show(t.dW_j) + ", Pi_ij = " + show(t.Pi) + "; " + seed_note();
                 for (const auto energy : {sph::EnergyEquation::pdv, sph::EnergyEquation::symmetric}) {
                     const std::string form = energy == sph::EnergyEquation::pdv ? ", energy = pdv" : ", energy = symmetric";
                     const auto d = run_pair(t, energy);
                     const double m_i = t.p.m[0], m_j = t.p.m[1];
                     const double momentum = m_i * d[0] + m_j * d[1], p_scale = m_i * std::abs(d[0]) + m_j * std::abs(d[1]);
                     // (The changes are read as after - before, so their
                     // round-off is that of a and deps themselves.)
                     const double a_round = m_i * std::abs(t.p.a[0]) + m_j * std::abs(t.p.a[1]);
                     const double e_round = m_i * (std::abs(v_i * t.p.a[0]) + t.p.deps[0]) + m_j * (std::abs(v_j * t.p.a[1]) + t.p.deps[1]);
                     expect("m_i da_i + m_j da_j", momentum, 0.0, 1e-13 * (p_scale + a_round),
                            {"the pair changes the total momentum: what j does to i, i does back to j", inputs + form, "", "",
                             "a_i -= m_j F_ij and a_j += m_i F_ij, with one F_ij for both"});
                     const double energy_change = m_i * (v_i * d[0] + d[2]) + m_j * (v_j * d[1] + d[3]);
                     const double e_scale = m_i * (std::abs(v_i * d[0]) + std::abs(d[2])) + m_j * (std::abs(v_j * d[1]) + std::abs(d[3]));
                     expect("sum m (v da + deps)", energy_change, 0.0, 1e-13 * (e_scale + e_round),
                            {"the pair changes the total energy: the work of its force must come back as heat", inputs + form, "", "",
                             "the heat's terms are the force's terms times v_ij, shared so that they add up to m_i m_j F_ij v_ij"});
                     const double F = t.F(), dW_ij = 0.5 * (t.dW_i + t.dW_j);
                     const double want_i = energy == sph::EnergyEquation::pdv ? m_j * (t.A(0) * t.dW_i + 0.5 * t.Pi * dW_ij) * t.v_ij
                                                                              : 0.5 * m_j * F * t.v_ij;
                     expect("a_i's change", d[0], -m_j * F, 1e-13 * (m_j * F + std::abs(t.p.a[0])),
                            {"the pair's acceleration of i does not follow eq. (8) in the grad-h form", inputs + form, "", "",
                             "F_ij = P_i/(Omega_i rho_i^2) dW_i + P_j/(Omega_j rho_j^2) dW_j + Pi_ij (dW_i + dW_j)/2; a_i -= m_j F_ij"});
                     expect("deps_i's change", d[2], want_i, 1e-13 * (m_j * F * std::abs(t.v_ij) + t.p.deps[0]),
                            {"the pair's heat of i does not follow the energy equation asked for", inputs + form, "", "",
                             "pdv: deps_i += m_j (P_i/(Omega_i rho_i^2) dW_i + Pi_ij dW_ij / 2) v_ij; symmetric: deps_i += m_j F_ij v_ij / 2"});
                 }
             }
         }},
        {"lesson 06's run: the book's L1 at N = 1000", [] {
             // Any correct version gives the book's L1 but for round-off and
             // for where its solve stops within h_tolerance, which moves each h
             // by about that fraction and the L1 by far less: 1 % of it allows
             // for that many times over, and is a small part of what the grad-h
             // form gains over lesson 05's fixed h (the book's table).
             const LessonRun& r = lesson_run();
             const double L1 = sph::l1_density_error(r.run.p, sph::exact_solution(sph::worksheet_tube, 1.4), r.run.t, -0.4, 0.4);
             expect("L1(rho) on [-0.4, 0.4] at t = 0.2", L1, 1.413e-3, 0.01 * 1.413e-3,
                    {"lesson 06's run is not as close to the exact solution as the lesson's (the book's table, N = 1000)", r.what, "", "",
                     "the checks above passed, so look where they cannot: how the solve starts (from p.h) and when it stops"});
         }},
        {"lesson 06's run keeps its energy", [] {
             // The pair sums keep the energy exactly, so what is left is the
             // leap-frog's time error, which the book quotes for this run and
             // which stays well below 1e-4 of E0; a force and heat that do not
             // balance add to it at every step.
             const LessonRun& r = lesson_run();
             const double E0 = sph::total_energy(r.start, r.start.v);
             expect("the energy drift, (E - E0) / E0", (sph::total_energy(r.run.p, r.run.v) - E0) / E0, 0.0, 1e-4,
                    {"lesson 06's run does not keep its energy as the grad-h form does", r.what, "", "",
                     "the heat must be the work of the force: the same P/(Omega rho^2) dW terms in both"});
         }},
    };
    return sph::judge::run("06", checks, argc, argv);
}
