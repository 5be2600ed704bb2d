// Lesson 04, the learner's checks: Pi_ij (lessons/04_viscosity/viscosity.cpp),
// by what every correct version satisfies: zero for pairs that recede or
// pass at equal speed, Monaghan's formula for those that approach (for
// several alpha, beta and eta), symmetric in i and j, finite when two
// particles meet; and the lesson's viscous run against the exact solution.
// (The project's own checks are tests/test_04_viscosity.cpp.)
#include <cmath>
#include <string>

#include "common.hpp"
#include "course/plain_steps.hpp"
#include "lessons/04_viscosity/viscosity.hpp"
#include "sph/conserved.hpp"
#include "sph/errors.hpp"
#include "sph/riemann.hpp"
#include "sph/shock_tube.hpp"

using sph::judge::Check;
using sph::judge::expect_near;
using sph::judge::fail;
using sph::judge::show;

namespace {

const sph::Viscosity viscosities[] = {{.alpha = 1.0, .beta = 2.0, .eta2_over_h2 = 0.01},
                                      {.alpha = 0.7, .beta = 1.3, .eta2_over_h2 = 0.02}};

std::string inputs(const sph::Viscosity& v, double x, double u, double h, double c, double rho) {
    return "alpha = " + show(v.alpha) + ", beta = " + show(v.beta) + ", eta^2 = " + show(v.eta2_over_h2) + " h^2, x_ij = " +
           show(x) + ", v_ij = " + show(u) + ", h_ij = " + show(h) + ", c_ij = " + show(c) + ", rho_ij = " + show(rho);
}

// Monaghan's Pi_ij as the lesson writes it, for an approaching pair.
double formula(const sph::Viscosity& v, double x, double u, double h, double c, double rho) {
    const double mu = h * u * x / (x * x + v.eta2_over_h2 * h * h);
    return (-v.alpha * c * mu + v.beta * mu * mu) / rho;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<Check> checks = {
        {"Pi_ij is zero for pairs that recede or pass at equal speed", [] {
             for (const auto& visc : viscosities)
                 for (const auto& [x, u] : {std::pair{0.001, 0.3}, {-0.001, -0.3}, {0.002, 0.0}, {-0.002, 0.0}}) {
                     const double got = sph::plain::Pi_ij(visc, x, u, 0.002, 1.2, 0.8);
                     if (got != 0.0)
                         fail({u != 0.0 ? "Pi_ij acts on a pair that recedes: it acts only when the pair approaches, v_ij x_ij < 0"
                                        : "Pi_ij acts on a pair that neither approaches nor recedes (v_ij = 0)",
                               inputs(visc, x, u, 0.002, 1.2, 0.8), "Pi_ij = 0", "Pi_ij = " + show(got),
                               "if v_ij x_ij >= 0, Pi_ij = 0: viscosity turns a collision into heat, and a receding pair has none"});
                 }
         }},
        {"Pi_ij is Monaghan's formula for pairs that approach", [] {
             // A few roundings: 1e-13 of the value.
             for (const auto& visc : viscosities)
                 for (const auto& [x, u] : {std::pair{0.001, -0.3}, {-0.001, 0.3}, {0.0005, -2.0}, {-0.004, 0.05}})
                     for (const double h : {0.002, 0.01}) {
                         const double want = formula(visc, x, u, h, 1.2, 0.8);
                         const double got = sph::plain::Pi_ij(visc, x, u, h, 1.2, 0.8);
                         // The usual slips in the formula, each recognised by its value.
                         const double mu = h * u * x / (x * x + visc.eta2_over_h2 * h * h), rho = 0.8, c = 1.2;
                         const auto is = [&](double slip) { return std::abs(got - want) > 1e-13 * std::abs(want) &&
                                                                   std::abs(got - slip) <= 1e-13 * std::abs(slip); };
                         const std::string in = inputs(visc, x, u, h, c, rho);
                         const int digits = sph::judge::digits_to_tell(got, want);
                         const std::string expected = "Pi_ij = " + show(want, digits) + "  ((-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij)";
                         if (is((-visc.alpha * c * mu + visc.beta * mu) / rho))
                             fail({"Pi_ij's second term is beta mu_ij: Monaghan's is beta mu_ij^2", in, expected, "Pi_ij = " + show(got, digits),
                                   "the quadratic term, beta mu_ij^2, is the one that stops particles passing through each other in strong shocks"});
                         if (is((visc.alpha * c * mu + visc.beta * mu * mu) / rho))
                             fail({"Pi_ij's alpha term has the wrong sign: for an approaching pair mu_ij < 0, and -alpha c_ij mu_ij > 0",
                                   in, expected, "Pi_ij = " + show(got, digits),
                                   "Pi_ij must be positive for approaching pairs (it pushes them apart): -alpha c_ij mu_ij + beta mu_ij^2"});
                         if (is(-visc.alpha * c * mu + visc.beta * mu * mu))
                             fail({"Pi_ij is not divided by rho_ij: both terms are over the pair's mean density", in, expected,
                                   "Pi_ij = " + show(got, digits), "(-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij"});
                         expect_near("Pi_ij", got, want, 1e-13 * std::abs(want),
                                     {"Pi_ij does not follow Monaghan's formula for an approaching pair",
                                      inputs(visc, x, u, h, 1.2, 0.8),
                                      "Pi_ij = " + show(want) + "  ((-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij, mu_ij = h_ij v_ij x_ij / (x_ij^2 + eta^2))",
                                      "", "eta^2 = visc.eta2_over_h2 h_ij^2; both terms over rho_ij"});
                     }
         }},
        {"Pi_ij is the same seen from i or from j, and finite where two particles meet", [] {
             for (const auto& visc : viscosities) {
                 const double a = sph::plain::Pi_ij(visc, 0.001, -0.3, 0.002, 1.2, 0.8);
                 const double b = sph::plain::Pi_ij(visc, -0.001, 0.3, 0.002, 1.2, 0.8);
                 expect_near("Pi_ji", b, a, 1e-15 * std::abs(a),
                             {"Pi_ij changes when i and j swap (x_ij and v_ij both change sign)", inputs(visc, -0.001, 0.3, 0.002, 1.2, 0.8),
                              "", "", "Pi_ij depends on v_ij x_ij and x_ij^2 only"});
                 const double met = sph::plain::Pi_ij(visc, 1e-300, -0.3, 0.002, 1.2, 0.8);
                 if (!std::isfinite(met))
                     fail({"Pi_ij is not finite when two particles nearly meet: eta^2 keeps mu_ij finite",
                           inputs(visc, 1e-300, -0.3, 0.002, 1.2, 0.8), "a finite Pi_ij", "Pi_ij = " + show(met),
                           "mu_ij = h_ij v_ij x_ij / (x_ij^2 + eta^2), eta^2 = 0.01 h_ij^2"});
             }
         }},
        {"lesson 04's viscous run reaches t = 0.2, as accurate and as conservative as the lesson's", [] {
             // The lesson's model with every lesson's functions as they are
             // linked. Any correct version gives the lesson's L1 = 7.00e-3 to
             // round-off (1e-10 of it); 1 % allows for that many times over,
             // and the energy bound is lesson 04's test's (measured 1.06e-3).
             const sph::Model model{.h_over_dx = 2.0, .boundary = sph::Boundary::fixed, .gamma = 1.4,
                                    .viscosity = {.alpha = 1.0, .beta = 2.0, .eta2_over_h2 = 0.01}, .cfl = 0.25};
             sph::Particles start = sph::make_particles(sph::worksheet_tube, 1000, model);
             sph::update_density(start, model, sph::plain_steps());
             const sph::Run run = sph::run_symplectic_euler(start, model, sph::cfl_time_step(start, model.cfl), 0.2, sph::plain_steps());
             const std::string what = "N = 1000, h = 2 dx, CFL 0.25, alpha = 1, beta = 2, symplectic Euler, to t = 0.2";
             if (run.stopped)
                 fail({"lesson 04's run breaks down: with the viscosity it reaches t = 0.2", what, "t = 0.2", *run.stopped,
                       "check that Pi_ij is positive for approaching pairs (it pushes them apart)"});
             const double L1 = sph::l1_density_error(run.p, sph::exact_solution(sph::worksheet_tube, 1.4), run.t, -0.4, 0.4);
             expect_near("L1(rho) on [-0.4, 0.4]", L1, 7.00e-3, 0.01 * 7.00e-3,
                         {"lesson 04's run is not as close to the exact solution as the lesson's", what, "", "",
                          "the checks above passed, so look at how Pi_ij enters lesson 03's pair force"});
             const double E0 = sph::total_energy(start, start.v), drift = (sph::total_energy(run.p, run.p.v) - E0) / E0;
             expect_near("energy drift, (E - E0) / E0", drift, 0.0, 1.5e-3,
                         {"lesson 04's run does not keep its energy: the heat Pi_ij makes must be what the motion loses", what, "",
                          "", "Pi_ij enters both (8) and (12), in the same bracket"});
         },
         "the run calls your functions thousands of times: one that never returns for some particles, or is very slow?"},
    };
    return sph::judge::run("04", checks, argc, argv);
}
