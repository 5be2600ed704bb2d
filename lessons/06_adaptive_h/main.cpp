// Lesson 06: a smoothing length that follows the density. Lesson 05 keeps
// h = 2 dx for ever; where the rarefaction thins the gas, each particle then
// has fewer neighbours, and the error stops falling with N (an L1 floor, which
// the lesson's book page, worksheet/06_adaptive_h.md, quotes). Here
// h_i = eta m_i / rho_i, solved together with rho_i by Newton-Raphson, with
// the grad-h terms in the forces (src/sph/smoothing_length.hpp,
// src/sph/forces.hpp), on equal-mass particles with eta = 1.
//
//   build/bin/lesson06_adaptive_h [FIGURES_DIR]
//
// Figure: lesson06_adaptive_h.png. Top: density at t = 0.2, fixed h and
// grad-h, N = 1000. Bottom: the error against N for both, and h_i along the tube.
#include <cstdio>
#include <string>
#include <vector>

#include "course/figures.hpp"
#include "course/lesson_main.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "plot/figure.hpp"
#include "sph/conserved.hpp"
#include "sph/errors.hpp"
#include "sph/model.hpp"
#include "sph/riemann.hpp"

int main(int argc, char** argv) {
    return sph::run_lesson(argc, argv, [](const std::filesystem::path& figures) {
        // Lesson 05's model, and this lesson's (src/course/worksheet_runs.hpp):
        // smoothing = grad_h, h = 1 x m/rho, the P dV energy and the signal
        // step, on equal-mass particles.
        const sph::Model worksheet = sph::worksheet_model(), grad_h = sph::grad_h_model();
        auto run = [&](bool follows_density, int N) {
            return follows_density ? sph::run_worksheet_tube(grad_h, N, sph::Layout::equal_mass)
                                   : sph::run_worksheet_tube(worksheet, N, sph::Layout::equal_spacing);
        };
        const auto exact = sph::exact_solution(sph::worksheet_tube, worksheet.gamma);
        const sph::Run fixed = run(false, 1000), adaptive = run(true, 1000);

        plot::Figure fig(1400, 1160, 2);
        fig.metadata = {{"Lesson", "06"}, {"Parameters", "worksheet tube, t=0.2; grad-h: equal mass, h=m/rho, Newton-Raphson"}};
        auto& a = sph::add_solution_panel(fig, "Fixed h = 2 dx (lesson 05), N = 1000", sph::Quantity::rho, fixed.p, fixed.v,
                                          exact, fixed.t, -0.5, 0.5);
        auto& b = sph::add_solution_panel(fig, "h = m/ρ with grad-h terms, N = 1000", sph::Quantity::rho, adaptive.p,
                                          adaptive.v, exact, adaptive.t, -0.5, 0.5);
        for (auto* panel : {&a, &b}) {
            panel->y.min = 0.0;
            panel->y.max = 1.15;
        }

        // The error against N: the fixed h flattens, h = m/rho keeps falling.
        auto& conv = fig.add_panel("L1 density error on [−0.4, 0.4] at t = 0.2", "N (particles)", "L1 error");
        conv.x.log = conv.y.log = true;
        std::vector<double> Ns, e_fixed, e_adaptive;
        for (int N : {250, 500, 1000, 2000}) {
            const auto f = N == 1000 ? fixed : run(false, N), g = N == 1000 ? adaptive : run(true, N);   // 1000: run above
            Ns.push_back(N);
            e_fixed.push_back(sph::l1_density_error(f.p, exact, f.t, -0.4, 0.4));
            e_adaptive.push_back(sph::l1_density_error(g.p, exact, g.t, -0.4, 0.4));
            std::printf("lesson06: N = %4d  L1 fixed h %.3e  grad-h %.3e\n", N, e_fixed.back(), e_adaptive.back());
        }
        conv.add(plot::line("fixed h = 2 dx", Ns, e_fixed, plot::vermilion, 2.5f));
        conv.add(plot::markers("", Ns, e_fixed, plot::vermilion, 9.0f));
        conv.add(plot::line("h = m/ρ, grad-h", Ns, e_adaptive, plot::blue, 2.5f));
        conv.add(plot::markers("", Ns, e_adaptive, plot::blue, 9.0f));
        for (double N : Ns) conv.series.back().point_labels.push_back("N=" + std::to_string(int(N)));   // 250 has no tick
        // A guide of slope -1 (first order), half the grad-h run's error at
        // N = 500, to read its order against.
        conv.add(plot::line("slope −1 (first order)", {500.0, 2000.0}, {0.5 * e_adaptive[1], 0.125 * e_adaptive[1]},
                            plot::grey, 1.5f));
        conv.x.min = 200.0;   // room for the end markers
        conv.x.max = 2500.0;
        conv.legend = plot::Corner::bottom_left;

        // h follows the density: small where the gas is dense.
        auto& h = fig.add_panel("Smoothing length at t = 0.2 (grad-h run)", "x", "h_i");
        const auto& p = adaptive.p;
        h.add(plot::markers("h_i = m_i / ρ_i", std::vector<double>(p.x.data() + p.first, p.x.data() + p.last),
                            std::vector<double>(p.h.data() + p.first, p.h.data() + p.last), plot::blue, 5.0f));
        h.x.min = -0.5;
        h.x.max = 0.5;
        h.y.min = 0.0;
        h.legend = plot::Corner::top_left;
        plot::save_png(fig, figures / "lesson06_adaptive_h.png");
        std::printf("lesson06: N = 1000: fixed h %ld steps, grad-h %ld steps (%.3f s)\n", fixed.steps, adaptive.steps,
                    adaptive.seconds);
        // The solve's work (Newton from the step before's h) and the energy
        // that the grad-h forces keep: E0 is the start's (no motion yet).
        const auto& work = adaptive.h_work;
        const sph::Particles start = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), 1000,
                                                                      sph::Layout::equal_mass), grad_h);
        const double E0 = sph::total_energy(start, start.v);
        std::printf("lesson06: grad-h, N = 1000: %.3g density sums a particle a step (at most %d, %ld bisection "
                    "steps); energy drift %.2g of E0\n",
                    double(work.sums) / (double(adaptive.p.real_count()) * double(adaptive.steps)),
                    work.most_iterations, work.bisections, (sph::total_energy(adaptive.p, adaptive.v) - E0) / E0);
    });
}
