// Lesson 09: a second kernel, Wendland C2 (src/sph/kernels.hpp), selectable
// per scene with physics.kernel. What a kernel does shows in two numbers: how
// far its density sum on a uniform lattice is from the true density (a bias
// that no N removes), and how wide it must be for that bias to be small.
//
//   build/bin/lesson09_wendland [FIGURES_DIR]
//
// Figure: lesson09_wendland.png. Top left: both kernels. Top right: the
// lattice bias against h/dx. Bottom: density at t = 0.2 with each kernel at
// the h/dx it needs (M4: 1, Wendland C2: 3), N = 1000.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "course/figures.hpp"
#include "course/lesson_main.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "plot/figure.hpp"
#include "sph/errors.hpp"
#include "sph/kernels.hpp"
#include "sph/model.hpp"
#include "sph/riemann.hpp"

// Lesson 06's run (src/course/worksheet_runs.hpp) with the given kernel and
// h / (m/rho).
sph::Run run(sph::Kernel kernel, double h_over_dx, int N) {
    sph::Model model = sph::grad_h_model();
    model.kernel = kernel;
    model.h_over_dx = h_over_dx;   // in place of lesson 06's 1
    return sph::run_worksheet_tube(model, N, sph::Layout::equal_mass);
}

int main(int argc, char** argv) {
    return sph::run_lesson(argc, argv, [](const std::filesystem::path& figures) {
        plot::Figure fig(1400, 1160, 2);
        fig.metadata = {{"Lesson", "09"}, {"Parameters", "M4 (eq. 10) and Wendland C2, support 2h; runs: grad-h, N=1000"}};
        auto& k = fig.add_panel("The kernels, h = 1", "q = |r| / h", "W(q)");
        std::vector<double> q, m4, wc2;
        for (int s = 0; s <= 240; ++s) {
            q.push_back(s / 100.0);
            m4.push_back(sph::M4::W(q.back(), 1.0));
            wc2.push_back(sph::WendlandC2::W(q.back(), 1.0));
        }
        k.add(plot::line("M4, eq. (10)", q, m4, plot::vermilion, 2.5f));
        k.add(plot::line("Wendland C2", q, wc2, plot::blue, 2.5f));
        k.legend = plot::Corner::top_right;

        auto& bias = fig.add_panel("Density sum on a uniform lattice: |ρ_sum/ρ − 1|", "h / dx", "bias");
        bias.y.log = true;
        std::vector<double> hs, b_m4, b_wc2, hs_m4, hs_m4_exact;
        for (int s = 0; s <= 40; ++s) {
            const double h = 1.0 + s * 0.1;
            hs.push_back(h);
            b_wc2.push_back(std::abs(sph::lattice_sum<sph::WendlandC2>(h) - 1.0));
            const double bm = std::abs(sph::lattice_sum<sph::M4>(h) - 1.0);
            if (bm > 1e-9) {
                hs_m4.push_back(h);
                b_m4.push_back(bm);
            } else {   // zero (to round-off) at h/dx = 1, 2, 3 ...: off a log axis, so drawn at a floor
                hs_m4_exact.push_back(h);
            }
        }
        constexpr double floor = 3e-7;
        bias.add(plot::markers("M4", hs_m4, b_m4, plot::vermilion, 8.0f));
        bias.add(plot::markers("M4 at whole h/dx: 0 (drawn at 3·10⁻⁷)", hs_m4_exact,
                               std::vector<double>(hs_m4_exact.size(), floor), plot::Rgb{0, 0, 0}, 8.0f));
        bias.y.min = 0.5 * floor;
        bias.add(plot::line("Wendland C2", hs, b_wc2, plot::blue, 2.5f));
        bias.legend = plot::Corner::top_right;

        const auto exact = sph::exact_solution(sph::worksheet_tube, sph::grad_h_model().gamma);
        const sph::Run a = run(sph::Kernel::m4, 1.0, 1000), b = run(sph::Kernel::wendland_c2, 3.0, 1000);
        auto& pa = sph::add_solution_panel(fig, "M4, h = m/ρ, N = 1000", sph::Quantity::rho, a.p, a.v, exact, a.t, -0.5, 0.5);
        auto& pb = sph::add_solution_panel(fig, "Wendland C2, h = 3 m/ρ, N = 1000", sph::Quantity::rho, b.p, b.v, exact, b.t,
                                           -0.5, 0.5);
        for (auto* p : {&pa, &pb}) {
            p->y.min = 0.0;
            p->y.max = 1.15;
        }
        plot::save_png(fig, figures / "lesson09_wendland.png");
        std::printf("lesson09: lattice bias at h/dx = 2: M4 %.1e, Wendland %.2e; at 3: %.1e, %.2e\n",
                    sph::lattice_sum<sph::M4>(2.0) - 1, sph::lattice_sum<sph::WendlandC2>(2.0) - 1,
                    sph::lattice_sum<sph::M4>(3.0) - 1, sph::lattice_sum<sph::WendlandC2>(3.0) - 1);
        std::printf("lesson09: N = 1000, t = 0.2: L1(rho) M4 h = m/rho %.3e (%ld steps), Wendland h = 3 m/rho %.3e (%ld steps)\n",
                    sph::l1_density_error(a.p, exact, a.t, -0.4, 0.4), a.steps,
                    sph::l1_density_error(b.p, exact, b.t, -0.4, 0.4), b.steps);
    });
}
