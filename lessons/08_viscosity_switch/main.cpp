// Lesson 08: a viscosity switch (src/sph/viscosity_switch.hpp). Lesson 04's
// alpha = 1 acts wherever two particles approach, also in the noise behind
// the shock and at the contact. With the switch each particle's alpha_i
// rises where the gas is compressed and decays to alpha_min = 0.1 elsewhere.
//
//   build/bin/lesson08_viscosity_switch [FIGURES_DIR]
//
// Figure: lesson08_viscosity_switch.png. Top: alpha_i along the tube at
// t = 0.063 and t = 0.2. Bottom: density between the contact and the shock,
// without and with the switch (N = 1000).
#include <cstdio>
#include <string>
#include <vector>

#include "course/figures.hpp"
#include "course/lesson_main.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "io/text.hpp"
#include "plot/figure.hpp"
#include "sph/errors.hpp"
#include "sph/model.hpp"
#include "sph/riemann.hpp"

// The switch: alpha_i between alpha_min and 1, decaying at the rate
// sigma c_s / h (the book's exercise changes sigma).
constexpr sph::ViscositySwitch viscosity_switch{.on = true, .alpha_min = 0.1, .sigma = 0.1};

std::vector<double> real(const sph::Particles& p, const sph::Array& a) {
    return {a.data() + p.first, a.data() + p.last};
}

int main(int argc, char** argv) {
    return sph::run_lesson(argc, argv, [](const std::filesystem::path& figures) {
        // Lesson 06's model (src/course/worksheet_runs.hpp), and the same
        // with the switch: each particle's alpha_i between alpha_min and the
        // viscosity's alpha = 1, decaying over h / (sigma c_s).
        const sph::Model plain_model = sph::grad_h_model();
        sph::Model switched = plain_model;
        switched.viscosity_switch = viscosity_switch;
        const auto exact = sph::exact_solution(sph::worksheet_tube, plain_model.gamma);
        const sph::Run plain = sph::run_worksheet_tube(plain_model, 1000, sph::Layout::equal_mass);
        std::vector<sph::Run> snapshots;   // at each output time
        const sph::Run with = sph::run_worksheet_tube(switched, 1000, sph::Layout::equal_mass,
                                                      [&](const sph::Run& r) { snapshots.push_back(r); });

        plot::Figure fig(1400, 1160, 1);
        fig.metadata = {{"Lesson", "08"}, {"Parameters", sph::printf_string("lesson 06's run, N=1000; switch alpha in [%g, 1], sigma=%g",
                                                             viscosity_switch.alpha_min, viscosity_switch.sigma)}};
        auto& a = fig.add_panel("Each particle's α_i (the shock runs right, the rarefaction left)", "x", "α_i");
        // t = 0.2 first and larger, so that where both sit at alpha_min the
        // earlier time's markers show inside the later's.
        a.add(plot::markers("t = 0.2", real(with.p, with.p.x), real(with.p, with.p.alpha), plot::blue, 7.0f));
        a.add(plot::markers("t = 0.063", real(snapshots[1].p, snapshots[1].p.x), real(snapshots[1].p, snapshots[1].p.alpha),
                            plot::orange, 3.5f));
        a.x.min = -0.5;
        a.x.max = 0.5;
        a.y.min = 0.0;
        a.y.max = 1.1;
        a.legend = plot::Corner::top_left;
        auto& rho = sph::add_solution_panel(fig, "Density at t = 0.2 between the rarefaction and the shock", sph::Quantity::rho,
                                            plain.p, plain.v, exact, plain.t, -0.12, 0.34, "α = 1 everywhere",
                                            plot::vermilion);
        rho.series[1].size = 10.0f;
        rho.add(plot::markers("with the switch", real(with.p, with.p.x), real(with.p, with.p.rho), plot::blue, 6.0f));
        rho.x.min = -0.12;
        rho.x.max = 0.34;
        rho.y.min = 0.2;
        rho.y.max = 0.6;
        rho.legend = plot::Corner::bottom_left;
        plot::save_png(fig, figures / "lesson08_viscosity_switch.png");
        std::printf("lesson08: N = 1000, t = 0.2: L1(rho) %.3e with alpha = 1, %.3e with the switch; alpha_i from %.3f to %.3f\n",
                    sph::l1_density_error(plain.p, exact, plain.t, -0.4, 0.4),
                    sph::l1_density_error(with.p, exact, with.t, -0.4, 0.4),
                    with.p.alpha.segment(with.p.first, with.p.real_count()).minCoeff(),
                    with.p.alpha.segment(with.p.first, with.p.real_count()).maxCoeff());
    });
}
