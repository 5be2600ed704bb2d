// Lesson 05: the worksheet's leap-frog, eqs. (4), (7), (9), (11), (13), with
// the viscosity of lesson 04: the whole solver, made of the lessons' own
// functions (this lesson's in leapfrog.cpp beside this file). It regenerates
// the worksheet's Figures 2-5 (density at four times) and Figure 6 (the
// solution at t = 0.2).
//
//   build/bin/lesson05_leapfrog [FIGURES_DIR]
//
// Figures: figure2_density.png ... figure5_density.png, figure6_solution.png,
// each with its data as .csv; lesson05_energy.png (the total energy against
// time, leap-frog and lesson 04's symplectic Euler); lesson05_animation.png
// (the density and the exact solution every 0.004, an animated PNG).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "course/figures.hpp"
#include "course/lesson_main.hpp"
#include "course/plain_steps.hpp"
#include "plot/figure.hpp"
#include "sph/conserved.hpp"
#include "sph/errors.hpp"
#include "sph/integrate.hpp"
#include "sph/leapfrog.hpp"
#include "sph/model.hpp"
#include "sph/models.hpp"
#include "sph/particles.hpp"
#include "sph/riemann.hpp"

constexpr int N = 1000;
constexpr double figure_times[] = {0.025, 0.063, 0.127, 0.2};   // Figures 2, 3, 4, 5
// Lesson 04's model, the worksheet's scheme (sph/models.hpp), now stepped by
// eq. (4) with CFL 0.25.
constexpr sph::Model model = sph::worksheet_model();

int main(int argc, char** argv) {
    return sph::run_lesson(argc, argv, [](const std::filesystem::path& figures) {
        const auto& tube = sph::worksheet_tube;
        const auto exact = sph::exact_solution(tube, model.gamma);
        sph::Particles p = sph::make_particles(tube, N, model);
        const sph::Steps& steps = sph::plain_steps();   // the lessons' functions
        sph::Pairs pairs = sph::update_density(p, model, steps);
        sph::LeapFrog clock;
        const double E0 = sph::total_energy(p, p.v);
        const std::string params = "N=1000 h/dx=2 CFL=0.25 leap-frog, alpha=1 beta=2 eta2=0.01h2, fixed boundary";
        double seconds = 0.0;
        // The tube in motion: a frame every 0.004 (50 after t = 0).
        sph::DensityFilm film("worksheet", 0.2, 50, &exact);
        film.record(p, 0.0);
        const auto record = [&](const sph::Particles& q, const sph::LeapFrog& c) { film.record(q, c.t); };

        for (int k = 0; k < 4; ++k) {
            const double t_out = figure_times[k];
            const auto started = std::chrono::steady_clock::now();
            const auto stopped = sph::advance_to(p, model, pairs, clock, t_out, record, steps);
            seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            if (stopped) throw std::runtime_error(stopped->message());
            const sph::Array v = sph::velocity_at_time(p, clock);

            const std::string name = "figure" + std::to_string(k + 2);
            char title[80];
            std::snprintf(title, sizeof title, "Figure %d: density at t = %g", k + 2, t_out);
            plot::Figure fig(1200, 760);
            fig.metadata = {{"Figure", "worksheet Figure " + std::to_string(k + 2)}, {"Parameters", params}};
            auto& panel = sph::add_solution_panel(fig, title, sph::Quantity::rho, p, v, exact, clock.t, -0.5, 0.5);
            panel.y.min = 0.0;
            panel.y.max = 1.15;
            plot::save_png(fig, figures / (name + "_density.png"));
            sph::write_snapshot_csv(figures / (name + "_density.csv"), p, v, exact, clock.t);
            std::printf("lesson05: t = %-5g  steps %4ld  L1(rho) on [-0.4, 0.4] = %.4g\n", clock.t, clock.steps,
                        sph::l1_density_error(p, exact, clock.t, -0.4, 0.4));
        }

        // Figure 6: all four quantities at t = 0.2, the exact solution from our
        // own Riemann solver, with the particles over it.
        const sph::Array v = sph::velocity_at_time(p, clock);
        plot::Figure fig6(1400, 1100, 2);
        fig6.title = "Figure 6: the solution at t = 0.2";
        fig6.metadata = {{"Figure", "worksheet Figure 6"}, {"Parameters", params}};
        const sph::Quantity qs[] = {sph::Quantity::rho, sph::Quantity::v, sph::Quantity::P, sph::Quantity::eps};
        const char* titles[] = {"Density", "Velocity", "Pressure", "Specific internal energy"};
        const plot::Corner corners[] = {plot::Corner::top_right, plot::Corner::top_left, plot::Corner::top_right,
                                        plot::Corner::bottom_left};   // where each panel has no data
        for (int k = 0; k < 4; ++k)
            sph::add_solution_panel(fig6, titles[k], qs[k], p, v, exact, clock.t, -0.5, 0.5).legend = corners[k];
        plot::save_png(fig6, figures / "figure6_solution.png");
        sph::write_snapshot_csv(figures / "figure6_solution.csv", p, v, exact, clock.t);

        // The animation, drawn now that the run is over.
        const auto drawing = std::chrono::steady_clock::now();
        const auto animation = figures / "lesson05_animation.png";
        film.save(animation, {{"Lesson", "05"}, {"Parameters", params}});
        std::printf("lesson05: %s, %d frames, %.2f MB, drawn and written in %.2f s\n",
                    animation.filename().c_str(), film.frames(), double(std::filesystem::file_size(animation)) / 1e6,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - drawing).count());

        // The gas beyond the ends pushes with P_L on the left and P_R on the
        // right, so the tube's momentum grows as (P_L - P_R) t; the stored
        // velocities v^{n+1/2} add up to exactly that (with v^{-1/2} = v^0
        // they sum the impulses dt a^k up to the present time).
        const double P_L = (model.gamma - 1) * tube.left.rho * tube.left.eps;
        const double P_R = (model.gamma - 1) * tube.right.rho * tube.right.eps;
        std::printf("lesson05: N = %d, %ld steps to t = %g in %.3f s; momentum - (P_L - P_R) t = %.1e, "
                    "energy drift %.2e of E0\n", N, clock.steps, clock.t, seconds,
                    sph::total_momentum(p, p.v) - (P_L - P_R) * clock.t, (sph::total_energy(p, v) - E0) / E0);

        // Why the leap-frog: the total energy against time for the same model
        // stepped by lesson 04's symplectic Euler (its fixed step: eq. (4) at
        // t = 0, shortened to land on t = 0.2) and by the leap-frog, seen at
        // 80 times (so it lands on those instead of the figures' four).
        const sph::Particles start = sph::make_particles(tube, N, model);
        std::vector<double> t_euler{0.0}, drift_euler{0.0}, t_leap{0.0}, drift_leap{0.0};
        long leap_steps = 0;
        {
            sph::Particles q = start;
            sph::Pairs q_pairs = sph::update_density(q, model, steps);
            const long n_steps = long(std::ceil(0.2 / sph::cfl_time_step(q, model.cfl) - 1e-9));
            for (long n = 1; n <= n_steps; ++n) {
                if (const auto why = sph::symplectic_euler_step(q, model, q_pairs, 0.2 / n_steps, steps))
                    throw std::runtime_error(why->message());
                t_euler.push_back(0.2 * n / n_steps);
                drift_euler.push_back((sph::total_energy(q, q.v) - E0) / E0);
            }
        }
        {
            sph::Particles q = start;
            sph::Pairs q_pairs = sph::update_density(q, model, steps);
            sph::LeapFrog c;
            for (int k = 1; k <= 80; ++k) {
                if (const auto why = sph::advance_to(q, model, q_pairs, c, 0.2 * k / 80, {}, steps))
                    throw std::runtime_error(why->message());
                t_leap.push_back(c.t);
                drift_leap.push_back((sph::total_energy(q, sph::velocity_at_time(q, c)) - E0) / E0);
            }
            leap_steps = c.steps;
        }
        plot::Figure energy(1200, 700);
        energy.metadata = {{"Lesson", "05"}, {"Parameters", "N=1000 h/dx=2, lesson 04's model: symplectic Euler and leap-frog"}};
        auto& e = energy.add_panel("Why the leap-frog: the total energy E against time (N = 1000)", "t",
                                   "(E − E0) / E0");
        e.add(plot::line("symplectic Euler (lesson 04), first order", t_euler, drift_euler, plot::vermilion, 2.5f));
        e.add(plot::line("leap-frog (this lesson), second order", t_leap, drift_leap, plot::blue, 2.5f));
        e.add(plot::markers("", t_leap, drift_leap, plot::blue, 6.0f));
        e.x.min = 0.0;
        e.x.max = 0.2;
        e.legend = plot::Corner::top_left;
        plot::save_png(energy, figures / "lesson05_energy.png");
        std::printf("lesson05: energy drift at t = 0.2: %.2e with symplectic Euler (%zu steps), %.2e with the "
                    "leap-frog seen at 80 times (%ld steps)\n",
                    drift_euler.back(), drift_euler.size() - 1, drift_leap.back(), leap_steps);
    });
}
