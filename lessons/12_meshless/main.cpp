// Lesson 12: meshless finite mass (src/sph/meshless.hpp). Each particle is a
// cell of fixed mass, its faces move with the Riemann problems across them,
// and only momentum and energy cross a face: a particle method that
// converges like a grid code. First with each cell's faces halfway to its
// two neighbours (nearest faces), then with a face between every pair that
// the kernel joins (kernel faces, Hopkins 2015).
//
//   build/bin/lesson12_meshless [FIGURES_DIR]
//
// Figure: lesson12_meshless.png. Top: the worksheet's tube at t = 0.2 with
// N = 1000 equal-mass particles, density, the two forms against lesson 10's
// Godunov SPH, and around the contact (x = 0.135) and the shock (0.297).
// Bottom: L1(rho) on
// [-0.4, 0.4] against N, and against the Riemann problems solved in the run
// (what each form costs), N = 250 ... 4000.
#include <cmath>
#include <cstdio>
#include <vector>

#include "course/figures.hpp"
#include "course/lesson_main.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "plot/figure.hpp"
#include "sph/conserved.hpp"
#include "sph/errors.hpp"
#include "sph/finite_volume.hpp"
#include "sph/meshless.hpp"
#include "sph/model.hpp"
#include "sph/riemann.hpp"

constexpr int N = 1000;
const std::vector<int> Ns = {250, 500, 1000, 2000, 4000};

// A run of the worksheet's tube to t = 0.2 by the lesson's functions, and
// how many Riemann problems it solved: a face's each step (nearest), or a
// pair's (kernel: the pairs within reach, counted after each step).
struct Measured {
    sph::Run run;
    double riemann = 0;
};
Measured run_tube(const sph::Model& model, int n) {
    const sph::Particles start = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), n,
                                                                  sph::Layout::equal_mass), model);
    Measured m;
    sph::Pairs pairs;
    std::vector<sph::Pair> list;
    double faces = double(start.size() - 1);   // before the first step
    const auto count = [&](const sph::Particles& p, double) {
        m.riemann += faces;
        if (model.kernel_faces()) {
            sph::find_pairs(p.x, p.h, pairs);
            sph::list_pairs(pairs, p.x, p.h, list);
            faces = double(list.size());
        }
    };
    if (model.kernel_faces()) {
        sph::Particles p = start;
        sph::MeshlessWork w;
        sph::refresh_meshless(p, model, w, sph::plain_meshless_steps(), 0.0, true);
        faces = double(sph::pair_list(w.pairs, p.x, p.h).size());
    }
    m.run = sph::run_meshless(start, model, sph::worksheet_times, {}, count, sph::plain_meshless_steps());
    if (m.run.stopped) throw std::runtime_error(*m.run.stopped);
    return m;
}

// How many particles the contact spreads over: those within 0.03 of it whose
// density lies between its two sides' (10 % to 90 % of the jump).
int contact_width(const sph::Particles& p, const sph::ExactRiemann& exact, double t) {
    const double x_c = exact.x0() + exact.waves().contact * t, lo = exact.rho_star_right(), hi = exact.rho_star_left();
    int n = 0;
    for (sph::Index i = p.first; i < p.last; ++i)
        if (std::abs(p.x[i] - x_c) < 0.03 && p.rho[i] > lo + 0.1 * (hi - lo) && p.rho[i] < hi - 0.1 * (hi - lo)) ++n;
    return n;
}

int main(int argc, char** argv) {
    return sph::run_lesson(argc, argv, [](const std::filesystem::path& figures) {
        const sph::Model nearest = sph::meshless_model();   // HLLC, second order, CFL 0.8 (src/sph/models.hpp)
        sph::Model kernel = nearest;
        kernel.meshless.faces = sph::Faces::kernel;
        kernel.cfl = sph::kernel_faces_cfl;
        const auto exact = sph::exact_solution(sph::worksheet_tube, nearest.gamma);

        std::printf("lesson12: worksheet, equal-mass particles, t = 0.2: L1(rho) on [-0.4, 0.4], steps, Riemann "
                    "problems per particle and step\n");
        struct Curve { const char* name; const sph::Model* model; int N_max; std::vector<Measured> runs; };
        Curve curves[] = {{"nearest faces", &nearest, 4000, {}}, {"kernel faces", &kernel, 2000, {}}};
        for (auto& c : curves)
            for (const int n : Ns) {
                if (n > c.N_max) continue;
                c.runs.push_back(run_tube(*c.model, n));
                const sph::Run& r = c.runs.back().run;
                std::printf("lesson12:   %-14s N = %4d: L1 %.3e, %5ld steps, %.2f Riemann problems per particle-step\n",
                            c.name, n, sph::l1_density_error(r.p, exact, r.t, -0.4, 0.4), r.steps,
                            c.runs.back().riemann / (double(r.steps) * n));
            }
        // The reference: N equal cells, fixed in space, the same tube and measure.
        std::vector<Measured> grid;
        for (const int n : Ns) {
            Measured m;
            m.run = sph::run_finite_volume(sph::regions(sph::worksheet_tube), n, nearest.gamma, nearest.cfl,
                                           sph::worksheet_times);
            if (m.run.stopped) throw std::runtime_error(*m.run.stopped);
            m.riemann = double(m.run.steps) * (n + 3);   // its faces, the ends' included
            grid.push_back(m);
            std::printf("lesson12:   %-14s N = %4d: L1 %.3e, %5ld steps (the reference: %d cells of a fixed grid)\n",
                        "Eulerian grid", n, sph::l1_density_error(m.run.p, exact, m.run.t, -0.4, 0.4), m.run.steps, n);
        }
        const auto at_N = [&](const Curve& c) -> const sph::Run& {
            for (std::size_t k = 0; k < Ns.size(); ++k)
                if (Ns[k] == N) return c.runs[k].run;
            throw std::logic_error("no run at N");
        };
        const sph::Run &a = at_N(curves[0]), &b = at_N(curves[1]);
        const sph::Run g = sph::run_worksheet_tube(sph::godunov_model(), N, sph::Layout::equal_mass);   // lesson 10
        std::printf("lesson12: N = %d: contact blip |P/p* - 1| and the contact's width (particles between 10 %% and "
                    "90 %% of its jump)\n", N);
        for (const auto& [name, r] : {std::pair{"nearest faces", &a}, {"kernel faces", &b}, {"Godunov SPH", &g}})
            std::printf("lesson12:   %-14s blip %.2f %%, contact %d particles, L1 %.3e\n", name,
                        100 * sph::contact_pressure_blip(r->p, exact, r->t), contact_width(r->p, exact, r->t),
                        sph::l1_density_error(r->p, exact, r->t, -0.4, 0.4));
        // The ends are at rest: no work is done on the tube, and the total
        // energy is the fluxes' to round-off.
        const sph::Particles start = sph::make_particles(sph::lattice(sph::regions(sph::worksheet_tube), N,
                                                                      sph::Layout::equal_mass), nearest);
        const double E0 = sph::total_energy(start, start.v);
        std::printf("lesson12: total energy at t = 0.2 against t = 0: %+.1e (nearest faces), %+.1e (kernel faces)\n",
                    sph::total_energy(a.p, a.v) / E0 - 1.0, sph::total_energy(b.p, b.v) / E0 - 1.0);

        plot::Figure fig(1400, 1160, 2);
        fig.metadata = {{"Lesson", "12"},
                        {"Parameters", "meshless finite mass, HLLC, 2nd order; nearest CFL 0.8, kernel CFL 0.4, h=m/rho"}};
        using sph::Quantity;
        for (const auto& [title, lo, hi] : {std::tuple{"Worksheet, t = 0.2, N = 1000: density", -0.5, 0.5},
                                            {"Around the contact and the shock", 0.11, 0.32}}) {
            auto& panel = sph::add_solution_panel(fig, title, Quantity::rho, g.p, g.v, exact, g.t, lo, hi,
                                                  "Godunov SPH (lesson 10)", plot::vermilion);
            panel.series[1].size = 9.0f;
            sph::add_particles(panel, Quantity::rho, b.p, b.v, "kernel faces", plot::orange, 6.5f);
            sph::add_particles(panel, Quantity::rho, a.p, a.v, "nearest faces", plot::blue, 4.0f);
            panel.x.min = lo;
            panel.x.max = hi;
            panel.y.min = lo < 0 ? 0.0 : 0.2;
            panel.y.max = lo < 0 ? 1.15 : 0.6;
            panel.legend = plot::Corner::bottom_left;
        }
        auto& by_N = fig.add_panel("L1(ρ) on [−0.4, 0.4] against N", "N", "L1(ρ)");
        auto& by_cost = fig.add_panel("L1(ρ) against the Riemann problems solved", "Riemann problems in the run",
                                      "L1(ρ)");
        const plot::Rgb colours[] = {plot::blue, plot::orange, plot::grey};
        const plot::Series::Shape shapes[] = {plot::Series::Shape::disc, plot::Series::Shape::square,
                                              plot::Series::Shape::diamond};
        const char* names[] = {curves[0].name, curves[1].name, "Eulerian grid (reference)"};
        for (int k = 0; k < 3; ++k) {
            const std::vector<Measured>& runs = k < 2 ? curves[k].runs : grid;
            std::vector<double> n, cost, L1;
            std::vector<std::string> labels;
            for (std::size_t j = 0; j < runs.size(); ++j) {
                const sph::Run& r = runs[j].run;
                n.push_back(Ns[j]);
                cost.push_back(runs[j].riemann);
                L1.push_back(sph::l1_density_error(r.p, exact, r.t, -0.4, 0.4));
                labels.push_back(k == 2 ? "" : "N=" + std::to_string(Ns[j]));   // the grid's N as the particles'
            }
            for (auto* panel : {&by_N, &by_cost}) {
                const auto& x = panel == &by_N ? n : cost;
                panel->add(plot::line("", x, L1, colours[k], 2.0f));
                panel->add(plot::markers(names[k], x, L1, colours[k], 10.0f));
                panel->series.back().shape = shapes[k];
                if (panel == &by_cost) panel->series.back().point_labels = labels;
            }
        }
        for (auto* panel : {&by_N, &by_cost}) {
            panel->x.log = panel->y.log = true;
            panel->legend = plot::Corner::top_right;
        }
        by_cost.x.max = 1e8;   // room for the last point's label
        plot::save_png(fig, figures / "lesson12_meshless.png");
    });
}
