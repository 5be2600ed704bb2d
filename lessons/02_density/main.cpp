// Lesson 02: summation density, rho_i = sum_j m_j W(x_i - x_j, h), over the
// neighbours within 2h (the lesson's own function, density.cpp beside this
// file), and why the ends of the tube need boundary particles.
//
//   build/bin/lesson02_density [FIGURES_DIR]
//
// Figures: figure1_density.png/.csv (worksheet Figure 1: density at t = 0),
//          lesson02_boundaries.png (the tube's ends without and with boundary particles).
#include <cstdio>
#include <string>
#include <vector>

#include "course/lesson_main.hpp"
#include "io/csv.hpp"
#include "io/text.hpp"
#include "lessons/02_density/density.hpp"
#include "plot/figure.hpp"
#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"

constexpr int N = 1000;              // particles on [-0.5, 0.5]
constexpr double h_over_dx = 2.0;    // h = 2 dx: the M4 lattice sum is exact here (lesson 01)

std::vector<double> values(const sph::Array& a, sph::Index begin, sph::Index end) {
    return std::vector<double>(a.data() + begin, a.data() + end);
}

int main(int argc, char** argv) {
    return sph::run_lesson(argc, argv, [](const std::filesystem::path& figures) {
        const auto& tube = sph::worksheet_tube;
        // The same particles without and with boundary particles at the ends.
        const sph::Model bare_ends{.h_over_dx = h_over_dx, .boundary = sph::Boundary::none};
        const sph::Model held_ends{.h_over_dx = h_over_dx, .boundary = sph::Boundary::fixed};
        sph::Particles bare = sph::make_particles(tube, N, bare_ends);
        sph::Particles held = sph::make_particles(tube, N, held_ends);
        std::vector<sph::Pair> pairs;   // neighbours within 2h, each pair once
        sph::list_pairs(sph::find_pairs(bare.x, bare.h), bare.x, bare.h, pairs);
        sph::plain::summation_density(bare, pairs);
        sph::list_pairs(sph::find_pairs(held.x, held.h), held.x, held.h, pairs);
        sph::plain::summation_density(held, pairs);

        const std::string params = "N=" + std::to_string(N) + sph::printf_string(" h/dx=%g", h_over_dx) + " boundary=fixed t=0";
        const std::vector<double> x = values(held.x, held.first, held.last);
        const std::vector<double> rho = values(held.rho, held.first, held.last);
        std::vector<double> step_x = {tube.x_min, tube.x0, tube.x0, tube.x_max};
        std::vector<double> step_rho = {tube.left.rho, tube.left.rho, tube.right.rho, tube.right.rho};

        // The worksheet's Figure 1, and beside it the jump up close (it is
        // 4h = 8 particles wide, a few pixels of the whole tube).
        plot::Figure fig1(1400, 640, 2);
        fig1.metadata = {{"Figure", "worksheet Figure 1"}, {"Parameters", params}};
        auto& p1 = fig1.add_panel("Figure 1: density at t = 0", "x", "ρ");
        auto& jump = fig1.add_panel("… the jump up close", "x", "ρ");
        for (auto* p : {&p1, &jump}) {
            p->add(plot::line("initial state, eq. (1)", step_x, step_rho, plot::black, 2.0f));
            p->add(plot::markers("SPH, ρ_i = Σ_j m_j W(x_i − x_j, h)", x, rho, plot::blue, p == &jump ? 9.0f : 4.0f));
            p->y.min = 0.0;
            p->y.max = 1.15;
            p->legend = plot::Corner::bottom_left;   // empty in both: the low state is on the right
        }
        jump.x.min = -0.012;
        jump.x.max = 0.012;
        plot::save_png(fig1, figures / "figure1_density.png");
        sph::write_csv(figures / "figure1_density.csv",
                       {{"x", x}, {"rho", rho}, {"v", values(held.v, held.first, held.last)},
                        {"eps", values(held.eps, held.first, held.last)},
                        {"h", values(held.h, held.first, held.last)}, {"m", values(held.m, held.first, held.last)}});

        // The two ends, close up: without boundary particles the end particles
        // lose the half of their neighbours beyond the end.
        plot::Figure ends(1400, 640, 2);
        ends.metadata = {{"Lesson", "02"}, {"Parameters", "N=" + std::to_string(N) + sph::printf_string(" h/dx=%g", h_over_dx) + " t=0"}};
        const double reach = 12.0 / N;
        const double lo[] = {tube.x_min - 0.4 * reach, tube.x_max - reach};
        const double hi[] = {tube.x_min + reach, tube.x_max + 0.4 * reach};
        const char* titles[] = {"Left end of the tube", "Right end of the tube"};
        for (int side = 0; side < 2; ++side) {
            auto& p = ends.add_panel(titles[side], "x", "ρ");
            const double ambient = side == 0 ? tube.left.rho : tube.right.rho;
            const double wall = side == 0 ? tube.x_min : tube.x_max;
            p.add(plot::line("initial state", {lo[side], wall, wall, wall, wall, hi[side]},
                             side == 0 ? std::vector<double>{0, 0, ambient, ambient, ambient, ambient}
                                       : std::vector<double>{ambient, ambient, ambient, ambient, 0, 0},
                             plot::black, 2.0f));
            p.add(plot::markers("no boundary particles", values(bare.x, 0, bare.size()),
                                values(bare.rho, 0, bare.size()), plot::vermilion, 11.0f));
            p.add(plot::markers("real particles, fixed boundary", x, rho, plot::blue, 11.0f));
            p.add(plot::markers("boundary particles (held fixed)", values(held.x, 0, held.first),
                                values(held.rho, 0, held.first), plot::grey, 11.0f));
            p.series.back().x.insert(p.series.back().x.end(), held.x.data() + held.last, held.x.data() + held.size());
            p.series.back().y.insert(p.series.back().y.end(), held.rho.data() + held.last, held.rho.data() + held.size());
            p.x.min = lo[side];
            p.x.max = hi[side];
            p.y.min = 0.0;
            p.y.max = 1.25 * ambient;
            p.legend = side == 0 ? plot::Corner::bottom_right : plot::Corner::bottom_left;
        }
        plot::save_png(ends, figures / "lesson02_boundaries.png");

        std::printf("lesson02: N = %d, h = %g dx, boundary particles: %ld on the left, %ld on the right; end "
                    "densities / ambient: %.4f and %.4f without boundary particles, %.6f and %.6f with them\n",
                    N, h_over_dx, long(held.first), long(held.size() - held.last),
                    bare.rho[0] / tube.left.rho, bare.rho[bare.size() - 1] / tube.right.rho,
                    held.rho[held.first] / tube.left.rho, held.rho[held.last - 1] / tube.right.rho);
    });
}
