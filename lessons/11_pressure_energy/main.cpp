// Lesson 11: pressure-energy SPH (lessons/11_pressure_energy/pressure_energy.hpp).
// On the worksheet's own lattice (equal spacing, so the masses jump 4:1 at
// the contact) the default physics of the scenes, lesson 06's h with Price's
// conductivity at 0.3, leaves a pressure blip at the contact: the first
// light particle's density sum takes in a heavy neighbour. Summing the
// pressure instead, with h from it and a conductivity that levels the
// pressure, takes most of it out (the lesson prints both blips, and its book
// page, worksheet/11_pressure_energy.md, quotes them).
//
//   build/bin/lesson11_pressure_energy [FIGURES_DIR]
//
// Figure: lesson11_pressure_energy.png: pressure and eps near the contact at
// t = 0.2, N = 1000, the default physics against pressure-energy SPH.
#include <cstdio>

#include "course/figures.hpp"
#include "course/lesson_main.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "plot/figure.hpp"
#include "sph/errors.hpp"
#include "sph/model.hpp"
#include "sph/riemann.hpp"

constexpr int N = 1000;
constexpr double x_lo = 0.09, x_hi = 0.18;   // around the contact, at x = 0.135 by t = 0.2

int main(int argc, char** argv) {
    return sph::run_lesson(argc, argv, [](const std::filesystem::path& figures) {
        // The scenes' default physics, and lesson 11's (src/sph/models.hpp).
        const sph::Model before_model = sph::scene_default_model();
        const sph::Model after_model = sph::pressure_energy_model();
        const auto exact = sph::exact_solution(sph::worksheet_tube, before_model.gamma);
        const sph::Run before = sph::run_worksheet_tube(before_model, N, sph::Layout::equal_spacing);
        const sph::Run after = sph::run_worksheet_tube(after_model, N, sph::Layout::equal_spacing);

        plot::Figure fig(1400, 640, 2);
        fig.metadata = {{"Lesson", "11"},
                        {"Parameters", "worksheet lattice (4:1 masses), N=1000, t=0.2; pressure-energy, alpha_u=0.2"}};
        const sph::Quantity qs[] = {sph::Quantity::P, sph::Quantity::eps};
        const char* titles[] = {"Pressure near the contact", "Specific internal energy near the contact"};
        for (int k = 0; k < 2; ++k) {
            auto& panel = sph::add_solution_panel(fig, titles[k], qs[k], before.p, before.v, exact, before.t, x_lo, x_hi,
                                                  "default physics", plot::vermilion);
            panel.series[1].size = 10.0f;   // under the blue markers, a ring around them
            sph::add_particles(panel, qs[k], after.p, after.v, "pressure-energy", plot::blue, 7.0f);
            panel.x.min = x_lo;
            panel.x.max = x_hi;
            panel.legend = k == 0 ? plot::Corner::bottom_right : plot::Corner::top_left;
        }
        fig.panels[0].y.min = 0.30;   // below the default physics' blip (the lesson prints it); p* is 0.43
        fig.panels[0].y.max = 0.50;
        plot::save_png(fig, figures / "lesson11_pressure_energy.png");
        std::printf("lesson11: worksheet lattice, N = %d, t = 0.2: pressure blip at the contact %.2f %% with the default "
                    "physics, %.2f %% pressure-energy; L1(rho) %.3e and %.3e\n",
                    N, 100 * sph::contact_pressure_blip(before.p, exact, before.t),
                    100 * sph::contact_pressure_blip(after.p, exact, after.t),
                    sph::l1_density_error(before.p, exact, before.t, -0.4, 0.4),
                    sph::l1_density_error(after.p, exact, after.t, -0.4, 0.4));
    });
}
