// Lesson 07: artificial conductivity (src/sph/conductivity.hpp). Lesson 06's
// run has a pressure "blip" at the contact: the density there is smoothed
// over 2h by the summation, eps is not, so P = (gamma - 1) rho eps is off.
// Price's conductivity smooths eps over the same 2h and the blip goes.
//
//   build/bin/lesson07_conductivity [FIGURES_DIR]
//
// Figure: lesson07_conductivity.png: pressure and eps near the contact at
// t = 0.2, N = 1000, without and with conductivity.
#include <cstdio>
#include <string>
#include <vector>

#include "course/figures.hpp"
#include "course/lesson_main.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "plot/figure.hpp"
#include "sph/errors.hpp"
#include "sph/model.hpp"
#include "sph/riemann.hpp"

int main(int argc, char** argv) {
    return sph::run_lesson(argc, argv, [](const std::filesystem::path& figures) {
        // Lesson 06's model (src/course/worksheet_runs.hpp), and the same with
        // Price's conductivity.
        const sph::Model without = sph::grad_h_model();
        sph::Model conducting = without;
        conducting.conductivity.alpha_u = 1.0;   // Price's value
        const auto exact = sph::exact_solution(sph::worksheet_tube, without.gamma);
        const sph::Run before = sph::run_worksheet_tube(without, 1000, sph::Layout::equal_mass);
        const sph::Run after = sph::run_worksheet_tube(conducting, 1000, sph::Layout::equal_mass);

        plot::Figure fig(1400, 640, 2);
        fig.metadata = {{"Lesson", "07"}, {"Parameters", "lesson 06's run, N=1000, t=0.2; conductivity alpha_u=1"}};
        const sph::Quantity qs[] = {sph::Quantity::P, sph::Quantity::eps};
        const char* names[] = {"Pressure near the contact", "Specific internal energy near the contact"};
        for (int k = 0; k < 2; ++k) {
            auto& panel = sph::add_solution_panel(fig, names[k], qs[k], before.p, before.v, exact, before.t, 0.09, 0.18,
                                                  "no conductivity", plot::vermilion);
            panel.series[1].size = 10.0f;   // under the blue markers, a ring around them
            const auto& p = after.p;
            const auto& q = k == 0 ? p.P : p.eps;
            panel.add(plot::markers("α_u = 1", std::vector<double>(p.x.data() + p.first, p.x.data() + p.last),
                                    std::vector<double>(q.data() + p.first, q.data() + p.last), plot::blue, 7.0f));
            panel.x.min = 0.09;
            panel.x.max = 0.18;
            panel.legend = k == 0 ? plot::Corner::bottom_right : plot::Corner::top_left;
        }
        fig.panels[0].y.min = 0.40;
        fig.panels[0].y.max = 0.46;
        plot::save_png(fig, figures / "lesson07_conductivity.png");
        std::printf("lesson07: N = 1000, t = 0.2: pressure blip at the contact %.2f %% without conductivity, %.2f %% with; "
                    "L1(rho) %.3e and %.3e\n",
                    100 * sph::contact_pressure_blip(before.p, exact, before.t),
                    100 * sph::contact_pressure_blip(after.p, exact, after.t),
                    sph::l1_density_error(before.p, exact, before.t, -0.4, 0.4),
                    sph::l1_density_error(after.p, exact, after.t, -0.4, 0.4));
    });
}
