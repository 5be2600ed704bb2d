// Lesson 05, the learner's checks: time_step and leapfrog
// (lessons/05_leapfrog/leapfrog.cpp), by what every correct version of
// eqs. (4), (9), (7), (11) and (13) does in one step on hand-built
// particles, with a stand-in for the sums that records how it is called (a
// whole run cannot tell a step from the largest bound, or eps advanced with
// the rate after the step, from the worksheet's: both run stably); and the
// lesson's run against the exact solution, with what it conserves. (The
// project's own checks are tests/test_05_leapfrog.cpp.)
#include <cmath>
#include <limits>
#include <string>

#include "common.hpp"
#include "course/plain_steps.hpp"
#include "lessons/05_leapfrog/leapfrog.hpp"
#include "sph/conserved.hpp"
#include "sph/errors.hpp"
#include "sph/leapfrog.hpp"
#include "sph/riemann.hpp"
#include "sph/shock_tube.hpp"

using sph::judge::Check;
using sph::judge::expect_near;
using sph::judge::fail;
using sph::judge::show;
using sph::judge::StandIn;

namespace {

// Four real particles between two boundary particles whose h / c_s is far
// smaller than any real one's (the boundary's bound must not count).
sph::Particles for_time_step() {
    sph::Particles p = sph::judge::blank(6, 1, 5);
    p.h << 1e-4, 0.02, 0.03, 0.01, 0.02, 1e-4;
    p.c_s << 10.0, 1.0, 2.0, 0.5, 1.5, 10.0;
    return p;
}
const std::string time_step_inputs =
    "four real particles with h = 0.02, 0.03, 0.01, 0.02 and c_s = 1, 2, 0.5, 1.5, CFL 0.25, between two boundary particles "
    "with h = 1e-4, c_s = 10";

// Four real particles between two boundary particles, at v^{n-1/2} with the
// step before's a^{n-1}.
sph::Particles for_step() {
    sph::Particles p = sph::judge::blank(6, 1, 5);
    p.x << -0.1, 0.0, 0.1, 0.2, 0.3, 0.4;
    p.v << 0.25, 0.5, -0.3, 0.2, 0.1, -0.15;   // (the boundary particles' own, so that moving them shows)
    p.a << 0.3, 0.4, -0.2, 0.1, 0.3, -0.1;
    p.eps << 1.0, 2.0, 2.5, 1.5, 1.8, 1.0;
    p.h.setConstant(0.1);
    return p;
}
const std::string step_inputs =
    "four particles at x = 0, 0.1, 0.2, 0.3 with v^{n-1/2} = 0.5, -0.3, 0.2, 0.1 and a^{n-1} = 0.4, -0.2, 0.1, 0.3, between two "
    "boundary particles with v = 0.25 and -0.15, dt = 0.01, and sums that give a = 2 + sin(5x), deps = 1 + 3x^2 at the positions they are called at";

bool near(double a, double b) { return std::abs(a - b) <= 1e-12 * std::abs(b); }

}  // namespace

int main(int argc, char** argv) {
    const std::vector<Check> checks = {
        {"(4) the step: the smallest CFL h / c_s over the real particles", [] {
             const sph::Particles p = for_time_step();
             const double inf = std::numeric_limits<double>::infinity();
             const double got = sph::plain::time_step(p, 0.25, inf), want = 0.25 * 0.02 / 1.5;
             sph::judge::Wrong w{"", time_step_inputs + ", dt_old = infinity", "dt = " + show(want) + "  (CFL h_i / c_s,i, the smallest)",
                                 "dt = " + show(got), ""};
             sph::judge::margin(std::abs(got - want) / (1e-15 * want));
             if (near(got, want)) return;
             if (near(got, 0.25 * 0.03 / 2.0) || near(got, 0.25 * 0.02 / 1.0)) {
                 w.what = "the time step is the largest of the particles' bounds: eq. (4) takes the smallest, CFL h / max c_s";
                 w.hint = "the step must be short enough for every particle: dt = min over i of CFL h_i / c_s,i";
             } else if (near(got, 0.02 / 1.5)) {
                 w.what = "the time step leaves out the CFL factor: eq. (4) is CFL h / c_s, the smallest over the particles";
                 w.hint = "multiply each bound h_i / c_s,i by cfl (0.25 here): the step must be a fraction of the sound crossing time";
             } else if (near(got, 0.25 * 0.01 / 2.0)) {
                 w.what = "the time step takes the smallest h over the largest c_s, CFL h_min / c_max: eq. (4) takes each particle's own "
                          "h_i / c_s,i, and the smallest of those";
                 w.hint = "with one h the two agree; here h differs, and h_min / c_max is shorter than any particle needs: "
                          "dt = min over i of CFL h_i / c_s,i";
             } else if (near(got, 0.25 * 1e-4 / 10.0)) {
                 w.what = "the time step counts the boundary particles: eq. (4) takes the real ones";
                 w.hint = "loop over p.first <= i < p.last: the boundary particles do not move";
             } else {
                 w.what = "the time step does not follow eq. (4), dt = min(dt_old, CFL h / max c_s)";
                 w.hint = "with each particle's own h: the smallest CFL h_i / c_s,i over the real particles";
             }
             fail(w);
         }},
        {"(4) the step never grows: min(dt_old, ...)", [] {
             const sph::Particles p = for_time_step();
             const double got = sph::plain::time_step(p, 0.25, 0.001);
             expect_near("dt", got, 0.001, 1e-18,
                         {"the time step is longer than the step before: eq. (4) is min(dt_old, CFL h / max c_s)",
                          time_step_inputs + ", dt_old = 0.001", "dt = 0.001  (dt_old, shorter than every bound)", "",
                          "start from dt_old, and take the smaller of it and each bound"});
         }},
        {"(9) the forces take v^n = v^{n-1/2} + dt/2 a^{n-1}", [] {
             sph::Particles p = for_step();
             const sph::Particles start = p;
             StandIn stand_in;
             sph::plain::leapfrog(p, 0.01, stand_in.sums());
             if (stand_in.forces_calls.empty())
                 fail({"leapfrog does not call sums.forces: the step needs a^n and deps^n", step_inputs, "", "",
                       "sums.forces(p, v_n) with v_n from eq. (9), before the kick"});
             const auto& call = stand_in.forces_calls.front();
             for (sph::Index i = 0; i < p.size(); ++i) {
                 const double want = start.v[i] + 0.5 * 0.01 * start.a[i];
                 const std::string who = "particle " + std::to_string(i) + " (x = " + show(start.x[i]) + ")";
                 if (std::abs(call.v_n[i] - start.v[i]) < 1e-15 && start.a[i] != 0.0)
                     fail({"the forces get v^{n-1/2}, the velocity half a step back: eq. (9) estimates v^n for the viscosity",
                           who + ": " + step_inputs, "v_n = " + show(want) + "  (v^{n-1/2} + dt/2 a^{n-1})", "v_n = " + show(call.v_n[i]),
                           "before the forces, carry p.v half a step on with the acceleration it holds, the step before's"});
                 expect_near("v_n", call.v_n[i], want, 1e-15,
                             {"the velocity the forces take is not eq. (9)'s v^n = v^{n-1/2} + dt/2 a^{n-1}", who + ": " + step_inputs,
                              "", "", "p.a holds a^{n-1} until the forces are made again"});
                 expect_near("x when the forces were made", call.x[i], start.x[i], 1e-15,
                             {"the forces are made after the particles have moved: they take x^n", who, "", "",
                              "sums.forces first, then the kick and the drift"});
             }
         }},
        {"(7), (13) the kick with a^n, then the drift with v^{n+1/2}", [] {
             sph::Particles p = for_step();
             const sph::Particles start = p;
             StandIn stand_in;
             const double dt = 0.01;
             sph::plain::leapfrog(p, dt, stand_in.sums());
             for (sph::Index i = 0; i < p.size(); ++i) {
                 const std::string who = (p.is_real(i) ? "particle " : "boundary particle ") + std::to_string(i) + " (x = " + show(start.x[i]) + ")";
                 if (!p.is_real(i)) {
                     if (p.x[i] != start.x[i] || p.v[i] != start.v[i] || p.eps[i] != start.eps[i])
                         fail({"leapfrog moves a boundary particle: they keep their state", who, "", "",
                               "update the real particles only, p.first <= i < p.last"});
                     continue;
                 }
                 const double v = start.v[i] + dt * StandIn::A(start.x[i]), x = start.x[i] + dt * v;
                 if (near(p.v[i], start.v[i] + dt * start.a[i]))
                     fail({"the kick uses the step before's acceleration: eq. (7) takes a^n, the one the forces just gave",
                           who + ": " + step_inputs, "v = " + show(v), "v = " + show(p.v[i]), "v^{n+1/2} = v^{n-1/2} + dt a^n, after sums.forces"});
                 expect_near("v^{n+1/2}", p.v[i], v, 1e-14,
                             {"v^{n+1/2} is not v^{n-1/2} + dt a^n, eq. (7)", who + ": " + step_inputs, "", "",
                              "the kick starts from p.v (v^{n-1/2}), not from v_n"});
                 if (near(p.x[i], start.x[i] + dt * (start.v[i] + 0.5 * dt * start.a[i])) || near(p.x[i], start.x[i] + dt * start.v[i]))
                     fail({"the drift does not use v^{n+1/2}: eq. (13) moves x with the velocity just kicked", who + ": " + step_inputs,
                           "x = " + show(x), "x = " + show(p.x[i]), "x^{n+1} = x^n + dt v^{n+1/2}: kick first, then drift"});
                 expect_near("x^{n+1}", p.x[i], x, 1e-14,
                             {"x^{n+1} is not x^n + dt v^{n+1/2}, eq. (13)", who + ": " + step_inputs, "", "", "x += dt v, after v += dt a"});
             }
         }},
        {"(11) eps^{n+1} = eps^n + dt deps^n, as printed", [] {
             sph::Particles p = for_step();
             const sph::Particles start = p;
             StandIn stand_in;
             const double dt = 0.01;
             sph::plain::leapfrog(p, dt, stand_in.sums());
             for (sph::Index i = p.first; i < p.last; ++i) {
                 const double x_new = start.x[i] + dt * (start.v[i] + dt * StandIn::A(start.x[i]));
                 const double D_n = StandIn::D(start.x[i]), D_new = StandIn::D(x_new), want = start.eps[i] + dt * D_n;
                 const std::string who = "particle " + std::to_string(i) + " (x = " + show(start.x[i]) + ")";
                 if (near(p.eps[i], start.eps[i] + 0.5 * dt * (D_n + D_new)))
                     fail({"eps is advanced by the mean of the step's two rates, the trapezoid of lesson 10: this lesson writes eq. (11) as printed",
                           who + ": " + step_inputs, "eps = " + show(want) + "  (eps^n + dt deps^n)", "eps = " + show(p.eps[i]),
                           "the trapezoid is second order and lesson 10 shows why it pays; eq. (11) is first order, and is what Figures 2-6 show"});
                 if (near(p.eps[i], start.eps[i] + dt * D_new))
                     fail({"eps is advanced with the rate after the step: eq. (11) takes deps^n, from the forces at x^n",
                           who + ": " + step_inputs, "eps = " + show(want) + "  (eps^n + dt deps^n)", "eps = " + show(p.eps[i]),
                           "eps += dt deps in the same loop as the kick, with the deps sums.forces gave at the step's start"});
                 expect_near("eps^{n+1}", p.eps[i], want, 1e-14,
                             {"eps^{n+1} is not eps^n + dt deps^n, eq. (11)", who + ": " + step_inputs, "", "", "eps += dt deps"});
             }
         }},
        {"one step calls the forces once, then the density at x^{n+1}", [] {
             sph::Particles p = for_step();
             const sph::Particles start = p;
             StandIn stand_in;
             const double dt = 0.01;
             sph::plain::leapfrog(p, dt, stand_in.sums());
             if (stand_in.forces_calls.size() != 1 || stand_in.density_x.size() != 1)
                 fail({"leapfrog calls sums.forces " + std::to_string(stand_in.forces_calls.size()) + " and sums.density " +
                           std::to_string(stand_in.density_x.size()) + " times: once each, forces first",
                       step_inputs, "", "", "sums.forces(p, v_n); the kick and drift; sums.density(p)"});
             for (sph::Index i = p.first; i < p.last; ++i)
                 expect_near("x when the density was made", stand_in.density_x[0][i], p.x[i], 1e-15,
                             {"sums.density is called before the particles have moved: it gives the density at x^{n+1}",
                              "particle " + std::to_string(i), "", "", "call sums.density(p) last"});
         }},
        {"lesson 05's run: the worksheet's Figure 5, its error, momentum and energy", [] {
             // The lesson's model and particles, with every lesson's
             // functions as they are linked. Any correct version gives the
             // lesson's L1 = 6.768e-3 at t = 0.2 to round-off; 1 % allows for
             // that many times over. The lesson's run takes 475 steps; a
             // cap of ten times that stops a run whose step has collapsed.
             sph::Model model{.h_over_dx = 2.0, .boundary = sph::Boundary::fixed, .gamma = 1.4,
                              .viscosity = {.alpha = 1.0, .beta = 2.0, .eta2_over_h2 = 0.01},
                              .time_step = sph::TimeStep::sound, .cfl = 0.25};
             model.max_steps = 4750;
             const sph::Particles start = sph::make_particles(sph::worksheet_tube, 1000, model);
             const sph::Run run = sph::run_leapfrog(start, model, {0.2}, {}, {}, sph::plain_steps());
             const std::string what = "N = 1000, h = 2 dx, CFL 0.25, alpha = 1, beta = 2, the leap-frog, to t = 0.2";
             if (run.stopped && run.stopped->find("step limit") != std::string::npos)
                 fail({"lesson 05's run takes more than 4750 steps (the lesson's takes 475): the time step of eq. (4) is far too short",
                       what, "475 steps", *run.stopped, "time_step returns the smallest CFL h_i / c_s,i, 0.25 x 0.002 / 1.18 = 4.2e-4 at the start"});
             if (run.stopped)
                 fail({"lesson 05's run breaks down", what, "t = 0.2", *run.stopped, "the one-step checks above passed: look at how the step is taken in time"});
             const double L1 = sph::l1_density_error(run.p, sph::exact_solution(sph::worksheet_tube, 1.4), run.t, -0.4, 0.4);
             expect_near("L1(rho) on [-0.4, 0.4] at t = 0.2", L1, 6.768e-3, 0.01 * 6.768e-3,
                         {"lesson 05's run is not as close to the exact solution as the lesson's", what, "", "", "the worksheet's Figure 5"});
             // The gas beyond the ends pushes with P_L = 1 and P_R = 0.1795: the
             // stored v^{n+1/2} add up to (P_L - P_R) t, to round-off of 1000
             // terms of 1e-3: 1e-13.
             // A run that starts with half a kick, v^{-1/2} = v^0 + dt/2 a^0,
             // holds (P_L - P_R) dt_0 / 2 more: the worksheet starts at v^0.
             {
                 sph::Particles first = start;
                 sph::update_density(first, model, sph::plain_steps());
                 const double dt_0 = 0.25 * (first.h.segment(first.first, first.last - first.first) /
                                             first.c_s.segment(first.first, first.last - first.first)).minCoeff();
                 const double extra = sph::total_momentum(run.p, run.p.v) - (1.0 - 0.1795) * 0.2;
                 if (std::abs(extra - (1.0 - 0.1795) * 0.5 * dt_0) < 0.01 * (1.0 - 0.1795) * 0.5 * dt_0)
                     fail({"the run starts with half a kick, v^{-1/2} = v^0 + dt/2 a^0: the worksheet starts the leap-frog at v^{-1/2} = v^0",
                           what, "momentum = " + show((1.0 - 0.1795) * 0.2, 10) + "  ((P_L - P_R) t)",
                           "momentum = " + show(sph::total_momentum(run.p, run.p.v), 10) + ", (P_L - P_R) dt_0 / 2 more",
                           "the first step's eq. (9) gives v^0 from v^{-1/2} = v^0 and a^{-1} = 0: nothing to add before it"});
             }
             expect_near("the momentum", sph::total_momentum(run.p, run.p.v), (1.0 - 0.1795) * 0.2, 1e-13,
                         {"lesson 05's run does not keep its momentum: the boundary's push, (P_L - P_R) t", what, "", "",
                          "the kick adds dt a to every real particle's v, and the pair forces are equal and opposite"});
             // The leap-frog keeps the energy to 6e-5 here (lesson 05); 1e-4.
             const double E0 = sph::total_energy(start, start.v);
             expect_near("the energy drift, (E - E0) / E0", (sph::total_energy(run.p, run.v) - E0) / E0, 0.0, 1e-4,
                         {"lesson 05's run does not keep its energy as the leap-frog does", what, "", "",
                          "the energy drifts when the kick, the drift and eq. (11) are not in step: v_n for the forces, then v, eps, x"});
         },
         "the run calls your functions thousands of times: one that never returns for some particles, or is very slow?"},
    };
    return sph::judge::run("05", checks, argc, argv);
}
