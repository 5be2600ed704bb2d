// Lesson 03: pressure. The equation of state (6), the sound speed (5), the
// pressure force (8) and the energy equation (12), without viscosity, moved by
// the simplest integrator (symplectic Euler, one fixed step): the lesson's
// own functions (pressure.cpp beside this file), with lesson 01's kernel and
// lesson 02's density, put together by src/course/plain_steps.hpp.
//
//   build/bin/lesson03_pressure [FIGURES_DIR]
//
// Figure: lesson03_no_viscosity.png, density and velocity against the exact
// solution at t = 0.2, or at the last good state if the run breaks down.
#include <cstdio>

#include "course/figures.hpp"
#include "course/lesson_main.hpp"
#include "course/plain_steps.hpp"
#include "plot/figure.hpp"
#include "sph/errors.hpp"
#include "sph/integrate.hpp"
#include "sph/model.hpp"
#include "sph/particles.hpp"
#include "sph/riemann.hpp"

constexpr int N = 1000;
constexpr double t_end = 0.2;
// The model: Model's defaults, which are lesson 03's (sph/model.hpp): h = 2 dx,
// fixed boundary particles, the ideal gas with gamma = 1.4, no viscosity yet
// (lesson 04), and dt = CFL h / max c_s with CFL 0.25 at t = 0, then fixed.
constexpr sph::Model model{};

int main(int argc, char** argv) {
    return sph::run_lesson(argc, argv, [](const std::filesystem::path& figures) {
        const auto& tube = sph::worksheet_tube;
        sph::Particles start = sph::make_particles(tube, N, model);
        const sph::Steps& steps = sph::plain_steps();   // the lessons' functions
        sph::update_density(start, model, steps);        // rho, (6), (5)
        const sph::Run run = sph::run_symplectic_euler(start, model, sph::cfl_time_step(start, model.cfl), t_end, steps);
        const sph::Particles& p = run.p;

        // If it stopped early, look closely at the interface, where it failed.
        const bool whole = !run.stopped;
        const double x_lo = whole ? -0.5 : -0.03, x_hi = whole ? 0.5 : 0.03;
        const auto exact = sph::exact_solution(tube, model.gamma);
        char title[96];
        std::snprintf(title, sizeof title, "No viscosity: density at t = %.4f%s", run.t, whole ? "" : " (last good)");
        plot::Figure fig(1400, 620, 2);
        fig.metadata = {{"Lesson", "03"},
                        {"Parameters", "N=1000 h/dx=2 CFL=0.25 symplectic Euler, no viscosity, fixed boundary"}};
        auto& rho = sph::add_solution_panel(fig, title, sph::Quantity::rho, p, p.v, exact, run.t, x_lo, x_hi);
        rho.y.min = 0.0;
        rho.y.max = 1.15;
        auto& v = sph::add_solution_panel(fig, "Velocity", sph::Quantity::v, p, p.v, exact, run.t, x_lo, x_hi);
        v.legend = plot::Corner::top_left;
        if (!whole) rho.series.back().size = v.series.back().size = 7.0f;   // few particles in view: larger markers
        plot::save_png(fig, figures / "lesson03_no_viscosity.png");
        std::printf("lesson03: N = %d, %ld steps, t = %.4f, L1(rho) on [-0.4, 0.4] = %.4g%s%s\n", N, run.steps, run.t,
                    sph::l1_density_error(p, exact, run.t, -0.4, 0.4), whole ? "" : "; ", run.stopped.value_or("").c_str());
    });
}
