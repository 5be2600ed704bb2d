// Lesson 04: artificial viscosity. Lesson 03's run again, with Monaghan's
// Pi_ij (alpha = 1, beta = 2, eta^2 = 0.01 h^2) in eqs. (8) and (12): the
// lesson's own function (viscosity.cpp beside this file) with those of
// lessons 01-03.
//
//   build/bin/lesson04_viscosity [FIGURES_DIR]
//
// Figure: lesson04_viscosity.png. Top: both runs just before the unviscous
// one breaks down, close to the interface. Bottom: the viscous run at t = 0.2.
#include <cstdio>

#include "course/figures.hpp"
#include "course/lesson_main.hpp"
#include "course/plain_steps.hpp"
#include "plot/figure.hpp"
#include "sph/conserved.hpp"
#include "sph/errors.hpp"
#include "sph/integrate.hpp"
#include "sph/model.hpp"
#include "sph/models.hpp"
#include "sph/particles.hpp"
#include "sph/riemann.hpp"

constexpr int N = 1000;
constexpr double t_end = 0.2;
// Lesson 03's model, and the worksheet's scheme: the same with this lesson's
// viscosity, Monaghan's with alpha = 1, beta = 2, eta^2 = 0.01 h^2
// (sph/models.hpp).
constexpr sph::Model unviscous{};
constexpr sph::Model viscous = sph::worksheet_model();

int main(int argc, char** argv) {
    return sph::run_lesson(argc, argv, [](const std::filesystem::path& figures) {
        const auto& tube = sph::worksheet_tube;
        const auto exact = sph::exact_solution(tube, viscous.gamma);
        sph::Particles start = sph::make_particles(tube, N, viscous);
        const sph::Steps& steps = sph::plain_steps();   // the lessons' functions
        sph::update_density(start, viscous, steps);
        const double dt = sph::cfl_time_step(start, viscous.cfl);
        const double E0 = sph::total_energy(start, start.v);

        // Without viscosity: as far as it gets.
        const sph::Run broke = sph::run_symplectic_euler(start, unviscous, dt, t_end, steps);
        const sph::Particles& bare = broke.p;
        // With viscosity, to the same moment, then to the end.
        const sph::Particles early = sph::run_symplectic_euler(start, viscous, dt, broke.t, steps).p;
        const sph::Run run = sph::run_symplectic_euler(start, viscous, dt, t_end, steps);
        const sph::Particles& p = run.p;

        plot::Figure fig(1400, 1680, 2);
        fig.metadata = {{"Lesson", "04"},
                        {"Parameters", "N=1000 h/dx=2 CFL=0.25 symplectic Euler, alpha=1 beta=2 eta2=0.01h2"}};
        char when[64];
        std::snprintf(when, sizeof when, "t = %.4f", broke.t);
        const sph::Quantity top[] = {sph::Quantity::rho, sph::Quantity::v};
        const char* names[] = {"Density", "Velocity"};
        for (int k = 0; k < 2; ++k) {
            auto& panel = sph::add_solution_panel(fig, std::string(names[k]) + " at " + when, top[k], bare, bare.v,
                                                  exact, broke.t, -0.03, 0.03, "no viscosity", plot::vermilion);
            const auto& q = k == 0 ? early.rho : early.v;
            panel.add(plot::markers("with Π_ij", std::vector<double>(early.x.data() + early.first, early.x.data() + early.last),
                                    std::vector<double>(q.data() + early.first, q.data() + early.last), plot::blue, 7.0f));
            panel.series[1].size = 7.0f;
            panel.legend = k == 0 ? plot::Corner::top_right : plot::Corner::top_left;
        }
        // The viscous run to t = 0.2; if it too breaks down (try beta = 0),
        // its last good state, close to the interface where it failed, as
        // lesson 03 draws its own.
        const bool whole = !run.stopped;
        const double x_lo = whole ? -0.5 : -0.03, x_hi = whole ? 0.5 : 0.03;
        std::snprintf(when, sizeof when, whole ? "t = %.3f" : "t = %.4f (last good)", run.t);
        auto& rho = sph::add_solution_panel(fig, std::string("With Π_ij: density at ") + when, sph::Quantity::rho, p,
                                            p.v, exact, run.t, x_lo, x_hi);
        rho.y.min = 0.0;
        rho.y.max = 1.15;
        auto& v = sph::add_solution_panel(fig, std::string("With Π_ij: velocity at ") + when, sph::Quantity::v, p, p.v,
                                          exact, run.t, x_lo, x_hi);
        v.legend = plot::Corner::top_left;
        // The pressure: level across the contact in the exact solution, with
        // a blip there in SPH's (the density is smoothed, the energy not).
        auto& P = sph::add_solution_panel(fig, std::string("With Π_ij: pressure at ") + when, sph::Quantity::P, p, p.v,
                                          exact, run.t, x_lo, x_hi);
        P.legend = plot::Corner::bottom_left;
        if (whole) {
            auto& blip = sph::add_solution_panel(fig, "… and around the contact (x ≈ 0.135)", sph::Quantity::P, p, p.v,
                                                 exact, run.t, 0.05, 0.25);
            blip.series[1].size = 7.0f;
            blip.y.min = 0.35;
            blip.y.max = 0.48;
            blip.legend = plot::Corner::bottom_left;
        } else {   // what broke, in words, and the energy there
            char title[128];
            std::snprintf(title, sizeof title, "With this Π_ij the run broke down too, after t = %.4f (the lesson prints why)",
                          run.t);
            fig.title = title;
            auto& why = sph::add_solution_panel(fig, std::string("With Π_ij: ε at ") + when, sph::Quantity::eps, p, p.v,
                                                exact, run.t, x_lo, x_hi);
            why.legend = plot::Corner::bottom_left;
            for (auto* panel : {&rho, &v, &P, &why}) panel->series.back().size = 7.0f;   // few particles in view
        }
        plot::save_png(fig, figures / "lesson04_viscosity.png");

        std::printf("lesson04: N = %d, %ld steps to t = %.4f with viscosity%s%s; L1(rho) on [-0.4, 0.4] = %.4g; "
                    "energy drift %.2e of E0\n",
                    N, run.steps, run.t, run.stopped ? ", " : "", run.stopped.value_or("").c_str(),
                    sph::l1_density_error(p, exact, run.t, -0.4, 0.4), (sph::total_energy(p, p.v) - E0) / E0);
    });
}
