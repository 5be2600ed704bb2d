// Lesson 10: Godunov SPH (src/sph/godunov.hpp). Each pair of particles
// solves its own Riemann problem (src/sph/riemann_solvers.hpp: lesson 03's
// exact solver, or an approximate one), and its star pressure P* and
// velocity v* take the place of P_i, P_j and the artificial viscosity: no
// alpha, no beta, no switch.
//
//   build/bin/lesson10_godunov [FIGURES_DIR]
//
// Figure: lesson10_godunov.png. Top: the worksheet's tube at t = 0.2 with
// N = 1000: density, and pressure around the contact, for Godunov SPH, lesson
// 05's scheme and worksheet_accurate (the best SPH of lessons 06-09). Bottom:
// the strong shock (Toro's test 3, pressure ratio 1e5) at t = 0.012 with
// N = 500, density and pressure, Godunov SPH against lesson 06's SPH
// (viscosity alone).
#include <cstdio>
#include <stdexcept>

#include "course/figures.hpp"
#include "course/lesson_main.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "plot/figure.hpp"
#include "sph/errors.hpp"
#include "sph/leapfrog.hpp"
#include "sph/model.hpp"
#include "sph/riemann.hpp"
#include "sph/riemann_solvers.hpp"

constexpr int N = 1000;
// The strong shock's run: its shocked gas is a thin shell (0.23 < x < 0.28),
// and its sound speed, 37, makes its steps short: 500 particles put 25 in
// the shell, in many steps (the lesson prints how many, and its book page
// quotes them).
constexpr int N_strong = 500;

// Toro's test 3: P = 1000 against 0.01 at one density (so equal spacing is
// equal mass), gamma 1.4, to t = 0.012; eps = P / ((gamma - 1) rho).
constexpr double t_strong = 0.012;
constexpr sph::ShockTube strong_tube{-0.5, 0.5, 0.0, {1.0, 0.0, 1000.0 / 0.4}, {1.0, 0.0, 0.01 / 0.4}};

sph::Run run_strong(const sph::Model& model) {
    const sph::Run run = sph::run_leapfrog(sph::make_particles(strong_tube, N_strong, model), model, {t_strong}, {}, {},
                                           sph::plain_steps());
    if (run.stopped) throw std::runtime_error(*run.stopped);
    return run;
}

// The three solvers' p* on Toro's tests 1-5 (his Table 4.1, gamma 1.4).
void print_toro_tests() {
    const sph::Primitive tests[5][2] = {{{1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}},
                                        {{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}},
                                        {{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}},
                                        {{1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}},
                                        {{5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}}};
    std::printf("lesson10: p* on Toro's tests 1-5: exact, HLLC, two-rarefaction (and their error)\n");
    for (int k = 0; k < 5; ++k) {
        const auto& [L, R] = tests[k];
        const double exact = sph::exact_star(1.4, L, R).p, hllc = sph::hllc_star(1.4, L, R).p;
        const double trrs = sph::two_rarefaction_star(1.4, L, R).p;
        std::printf("lesson10:   test %d: %-10.6g %-10.6g (%+5.1f %%)  %-10.6g (%+5.1f %%)\n", k + 1, exact, hllc,
                    100 * (hllc / exact - 1), trrs, 100 * (trrs / exact - 1));
    }
}

int main(int argc, char** argv) {
    return sph::run_lesson(argc, argv, [](const std::filesystem::path& figures) {
        print_toro_tests();
        const sph::Model godunov = sph::godunov_model();   // the exact solver, second order
        const sph::Run g = sph::run_worksheet_tube(godunov, N, sph::Layout::equal_mass);
        const sph::Run w = sph::run_worksheet_tube(sph::worksheet_model(), N, sph::Layout::equal_spacing);   // lesson 05
        const sph::Run a = sph::run_worksheet_tube(sph::accurate_model(), N, sph::Layout::equal_mass);
        const auto exact = sph::exact_solution(sph::worksheet_tube, godunov.gamma);
        const sph::Run gs = run_strong(godunov), ss = run_strong(sph::grad_h_model());
        const auto exact_strong = sph::exact_solution(strong_tube, godunov.gamma);

        plot::Figure fig(1400, 1160, 2);
        fig.metadata = {{"Lesson", "10"}, {"Parameters", "Godunov SPH: exact solver, 2nd order, h = m/rho; N=1000, 500"}};
        using sph::Quantity;
        auto& rho = sph::add_solution_panel(fig, "Worksheet, t = 0.2: density", Quantity::rho, w.p, w.v, exact, w.t, -0.5,
                                            0.5, "lesson 05", plot::vermilion);
        sph::add_particles(rho, Quantity::rho, g.p, g.v, "Godunov SPH", plot::blue, 4.0f);
        rho.y.min = 0.0;
        rho.y.max = 1.15;
        auto& P = sph::add_solution_panel(fig, "Worksheet: pressure around the contact", Quantity::P, w.p, w.v, exact, w.t,
                                          0.08, 0.2, "lesson 05", plot::vermilion);
        sph::add_particles(P, Quantity::P, a.p, a.v, "worksheet_accurate", plot::orange, 8.0f);
        sph::add_particles(P, Quantity::P, g.p, g.v, "Godunov SPH", plot::blue, 4.0f);
        P.y.min = 0.35;
        P.y.max = 0.48;
        P.legend = plot::Corner::bottom_left;
        // The strong shock's shocked gas is a thin shell, 0.23 < x < 0.28: the panels show it.
        auto& rs = sph::add_solution_panel(fig, "Strong shock, t = 0.012: density of the shell", Quantity::rho, ss.p, ss.v,
                                           exact_strong, ss.t, 0.2, 0.3, "lesson 06 (viscosity)", plot::vermilion);
        sph::add_particles(rs, Quantity::rho, gs.p, gs.v, "Godunov SPH", plot::blue, 4.0f);
        rs.y.min = 0.0;
        rs.y.max = 8.5;
        rs.legend = plot::Corner::top_right;
        auto& ps = sph::add_solution_panel(fig, "Strong shock: pressure of the shell", Quantity::P, ss.p, ss.v, exact_strong,
                                           ss.t, 0.2, 0.3, "lesson 06 (viscosity)", plot::vermilion);
        sph::add_particles(ps, Quantity::P, gs.p, gs.v, "Godunov SPH", plot::blue, 4.0f);
        ps.y.min = 0.0;
        ps.y.max = 900.0;
        ps.legend = plot::Corner::top_right;
        plot::save_png(fig, figures / "lesson10_godunov.png");

        std::printf("lesson10: worksheet, N = %d, t = 0.2: L1(rho) on [-0.4, 0.4] and contact blip |P/p* - 1|\n", N);
        for (const auto& [name, r] : {std::pair{"lesson 05", &w}, {"worksheet_accurate", &a}, {"Godunov SPH", &g}})
            std::printf("lesson10:   %-20s L1 %.3e, blip %.2f %%, %ld steps\n", name,
                        sph::l1_density_error(r->p, exact, r->t, -0.4, 0.4),
                        100 * sph::contact_pressure_blip(r->p, exact, r->t), r->steps);
        std::printf("lesson10: strong shock, N = %d, t = 0.012: L1(rho) on [-0.4, 0.4] and contact blip\n", N_strong);
        for (const auto& [name, r] : {std::pair{"lesson 06", &ss}, {"Godunov SPH", &gs}})
            std::printf("lesson10:   %-20s L1 %.3e, blip %.1f %%, %ld steps\n", name,
                        sph::l1_density_error(r->p, exact_strong, r->t, -0.4, 0.4),
                        100 * sph::contact_pressure_blip(r->p, exact_strong, r->t, 0.01), r->steps);
    });
}
