// `sph bench [--quick]`: the worksheet problem to t = 0.2 at N = 125 ... 64000
// (doubling; --quick stops at 4000) for each solver variant, each timing
// repeated for a stable median; the L1 density error over [-0.4, 0.4] and
// over the whole tube, and the order of convergence between rows; in its
// summary, the quickest run to three errors, also between the doublings.
// Writes speed_vs_error.png (L1 against wall time, log-log), .csv and .md.
#include "bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "plot/figure.hpp"
#include "io/input_file.hpp"
#include "io/atomic_file.hpp"
#include "io/text.hpp"
#include "scene/limits.hpp"
#include "scene/scene.hpp"
#include "sph/models.hpp"
#include "scene/scene_run.hpp"
#include "sph/errors.hpp"
#include "sph/finite_volume.hpp"

namespace sph_cli {
namespace {

struct Variant {
    std::string name;
    std::function<void(sph::Scene&)> change;   // what it changes in the preset's scene
    plot::Rgb colour;
    std::string preset = "worksheet";
    int N_max = 64000;                         // the full run's largest N (the slow variants stop earlier)
    plot::Series::Shape shape = plot::Series::Shape::disc;   // with the colour, what tells the curves apart
    // The reference line: not a scheme of the course but what a user would
    // pick instead, run by its own code (not the scene's) on the preset's
    // tube, and said apart in the summary.
    std::function<sph::Run(const sph::Scene&)> reference = {};
};

// Lesson 12's meshless finite mass with its defaults (physics = {scheme =
// "mfm"}) on lesson 06's equal-mass particles, and the faces given.
void meshless_setting(sph::Scene& sc, sph::Faces faces) {
    sc.layout = sph::Layout::equal_mass;
    const sph::Model preset = sc.model;   // its gas, ends and guard
    sc.model = sph::meshless_default_model(sph::scene_default_model());
    sc.model.gamma = preset.gamma;
    sc.model.boundary = preset.boundary;
    sc.model.dt_min = preset.dt_min;
    sc.model.meshless.faces = faces;
    if (faces == sph::Faces::kernel) sc.model.cfl = sph::kernel_faces_cfl;
}

// The reference: an Eulerian MUSCL-Hancock finite-volume run on N equal
// cells of the preset's tube (sph/finite_volume.hpp), HLLC's fluxes, CFL 0.8.
sph::Run grid_run(const sph::Scene& sc) {
    return sph::run_finite_volume(sph::regions(sc), sc.n, sc.model.gamma, 0.8, sc.outputs, sph::RiemannSolver::hllc);
}

// What lessons 06-09's variants share, on top of the worksheet scene:
// lesson 06's model (equal-mass particles and h = 1 x m/rho, lesson 06 says
// why, with the signal-speed step and the P dV energy); then the smoothing
// of each. And eps advanced by the mean of the step's two rates: with
// eq. (11) as printed (the lessons' own runs) every one of these stops
// converging at some N and then gets worse (worksheet/10_godunov.md
// measures where, and why).
void lesson06_setting(sph::Scene& sc, sph::Smoothing smoothing) {
    sc.layout = sph::Layout::equal_mass;
    const double dt_min = sc.model.dt_min;   // the scene's guard
    sc.model = sph::grad_h_model();          // sph/models.hpp, on the worksheet preset's gas and ends
    sc.model.dt_min = dt_min;
    sc.model.energy_update = sph::EnergyUpdate::trapezoid;
    sc.model.smoothing = smoothing;
}

using Shape = plot::Series::Shape;
const std::vector<Variant> variants = {
    {"fixed h = 2 dx (the worksheet's)", [](sph::Scene&) {}, plot::vermilion, "worksheet", 64000, Shape::square},
    {"adaptive h = 2 m/ρ (no grad-h terms)", [](sph::Scene& sc) { sc.model.smoothing = sph::Smoothing::adaptive; },
     plot::blue, "worksheet", 64000, Shape::disc},
    {"adaptive h, lagged (one sum a step)", [](sph::Scene& sc) { sc.model.smoothing = sph::Smoothing::lagged; },
     plot::green, "worksheet", 64000, Shape::triangle_up},
    {"grad-h, Newton-Raphson, h = m/ρ, equal mass",
     [](sph::Scene& sc) { lesson06_setting(sc, sph::Smoothing::grad_h); }, plot::orange, "worksheet", 16000, Shape::diamond},
    {"adaptive h = m/ρ + conductivity",
     [](sph::Scene& sc) {
         lesson06_setting(sc, sph::Smoothing::adaptive);
         sc.model.conductivity.alpha_u = 1.0;
     },
     plot::sky, "worksheet", 16000, Shape::triangle_down},
    {"adaptive h = m/ρ + viscosity switch",
     [](sph::Scene& sc) {
         lesson06_setting(sc, sph::Smoothing::adaptive);
         sc.model.viscosity_switch.on = true;
     },
     plot::purple, "worksheet", 16000, Shape::square},
    {"Wendland C2, h = 3 m/ρ",
     [](sph::Scene& sc) {
         lesson06_setting(sc, sph::Smoothing::adaptive);
         sc.model.kernel = sph::Kernel::wendland_c2;
         sc.model.h_over_dx = 3.0;
     },
     plot::Rgb{140, 86, 75}, "worksheet", 16000, Shape::triangle_up},
    // Lesson 10: each pair's Riemann problem in place of the viscosity, the
    // exact solver and HLLC. The exact solver costs many times a step of SPH
    // (figures/speed_vs_error.md gives the cost per particle-step), so it
    // stops at 8000.
    {"Godunov SPH, exact solver (worksheet_godunov)", [](sph::Scene&) {}, plot::Rgb{0, 0, 140}, "worksheet_godunov", 8000,
     Shape::diamond},
    {"Godunov SPH, HLLC solver",
     [](sph::Scene& sc) { sc.model.godunov.solver = sph::RiemannSolver::hllc; }, plot::grey,
     "worksheet_godunov", 16000, Shape::triangle_down},
    // Lesson 11: the scenes' default physics with the summed pressure and
    // the pressure-levelling conductivity, on the worksheet's lattice (4:1
    // masses), as the lesson runs it.
    {"pressure-energy SPH (lesson 11)",
     [](sph::Scene& sc) {
         const double dt_min = sc.model.dt_min;
         sc.model = sph::pressure_energy_model();
         sc.model.dt_min = dt_min;
     },
     plot::Rgb{0, 90, 70}, "worksheet", 16000, Shape::diamond},
    // Lesson 12: particles as cells of fixed mass, the Riemann fluxes through
    // their faces: nearest faces (a Lagrangian finite-volume scheme) to N =
    // 32000, well past L1 <= 3e-5; kernel faces, ten times dearer a step, to 16000.
    {"meshless finite mass, nearest faces (lesson 12)", [](sph::Scene& sc) { meshless_setting(sc, sph::Faces::nearest); },
     plot::Rgb{200, 30, 30}, "worksheet", 32000, Shape::triangle_up},
    {"meshless finite mass, kernel faces (lesson 12)", [](sph::Scene& sc) { meshless_setting(sc, sph::Faces::kernel); },
     plot::Rgb{240, 130, 170}, "worksheet", 16000, Shape::triangle_down},
    // The reference line: a grid code on the same tube, the same measure.
    {"reference: Eulerian MUSCL-Hancock, uniform grid", [](sph::Scene&) {}, plot::Rgb{90, 0, 130}, "worksheet", 32000,
     Shape::square, grid_run},
    {"worksheet_accurate (preset)", [](sph::Scene&) {}, plot::black, "worksheet_accurate", 64000, Shape::disc},
};

struct Row {
    std::string variant;
    int N = 0;
    long steps = 0;
    double median = 0, fastest = 0, slowest = 0;   // wall seconds of the stepping
    double ns_per_particle_step = 0;
    double L1_window = 0, L1_tube = 0;
    double order = NAN;   // against the previous row of the same variant
};

long peak_rss_kib() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
    return 0;
}

// The cost of a run per particle and step, in nanoseconds.
double ns_per_particle_step(double seconds, long steps, int n) { return 1e9 * seconds / (double(steps) * n); }

// Runs one variant at one N often enough for a stable median: at least three
// times, and until two seconds have been spent (at most fifteen times); a run
// of more than 30 s only once (its spread then reads 0), which bounds the
// full report's time (the README gives it beside the command).
Row measure(const Variant& v, int N) {
    sph::Scene sc = sph::load_scene(v.preset, {.n = N});
    v.change(sc);
    const auto exact = sph::exact_solution(sc);
    std::vector<double> times;
    sph::Run run;
    double total = 0;
    while (times.size() < 3 || (total < 2.0 && times.size() < 15)) {
        run = v.reference ? v.reference(sc) : sph::run_scene(sc);
        if (run.stopped) throw std::runtime_error(v.name + " at N = " + std::to_string(N) + ": " + *run.stopped);
        times.push_back(run.seconds);
        total += run.seconds;
        if (times.size() == 1 && run.seconds > 30.0) break;
    }
    std::sort(times.begin(), times.end());
    Row r;
    r.variant = v.name;
    r.N = N;
    r.steps = run.steps;
    r.median = times[times.size() / 2];
    r.fastest = times.front();
    r.slowest = times.back();
    r.ns_per_particle_step = ns_per_particle_step(r.median, run.steps, N);
    r.L1_window = sph::l1_density_error(run.p, *exact, run.t, -0.4, 0.4);
    r.L1_tube = sph::l1_density_error(run.p, *exact, run.t, -1e300, 1e300);
    return r;
}

// Least-squares slope of log y against log x.
double fitted_exponent(const std::vector<double>& x, const std::vector<double>& y) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = double(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
        const double lx = std::log(x[k]), ly = std::log(y[k]);
        sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

using sph::printf_string;   // the numbers of the summary and the tables

// n rounded up to two significant digits (8047 -> 8100, 391 -> 400).
int two_digits_up(double n) {
    const double unit = std::pow(10.0, std::floor(std::log10(n)) - 1.0);
    return int(std::ceil(n / unit - 1e-9) * unit);
}

// The quickest run to L1 <= target between the doublings. Where two rows of
// a variant bracket the target, its error falls between them as a power of
// N, which puts the crossing at N* (rounded up to two digits); the run there
// takes about the lower row's time times (N*/N)^2. The candidates are run in
// the order of that estimate, each while its estimate beats the quickest run
// so far (`best`, the doublings' own to begin with) and is at most 20 s; a
// run whose error is still above the target is made again with 3 % more
// particles, up to four times, and never at the upper row's N.
// (reference: among the reference line's rows, else among the course's.)
const Variant* variant_named(const std::string& name) {
    for (const auto& v : variants)
        if (v.name == name) return &v;
    return nullptr;
}
bool is_reference(const Row& r) {
    const Variant* v = variant_named(r.variant);
    return v && v->reference;
}

std::optional<Row> quickest_between(const std::vector<Row>& rows, double target, double best, bool reference = false) {
    struct Candidate { const Variant* v; int N, N_upper; double estimate; };
    std::vector<Candidate> candidates;
    for (std::size_t k = 1; k < rows.size(); ++k) {
        const Row &a = rows[k - 1], &b = rows[k];
        if (a.variant != b.variant || !(a.L1_window > target && b.L1_window <= target)) continue;
        if (is_reference(a) != reference) continue;
        const int N = two_digits_up(a.N * std::pow(a.L1_window / target, 1.0 / b.order));   // (b.order: from a to b)
        const double estimate = a.median * std::pow(double(N) / a.N, 2.0);
        for (const auto& v : variants)
            if (v.name == a.variant && N < b.N && estimate <= 20.0) candidates.push_back({&v, N, b.N, estimate});
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) { return x.estimate < y.estimate; });
    std::optional<Row> quickest;
    for (const auto& c : candidates) {
        if (c.estimate >= best) break;
        for (int N = c.N, tries = 0; N < c.N_upper && tries < 4; N = std::max(N + 1, two_digits_up(1.03 * N)), ++tries) {
            const Row r = measure(*c.v, N);
            if (r.L1_window > target) continue;
            if (r.median < best) {
                best = r.median;
                quickest = r;
            }
            break;
        }
    }
    return quickest;
}

// The figure: L1 against wall time, one curve per variant, N at the points.
void plot_report(const std::vector<Row>& rows, const std::filesystem::path& out_dir) {
    plot::Figure fig(1200, 820);
    fig.metadata = {{"Report", "sph bench"}, {"Problem", "worksheet, t = 0.2"}};
    auto& p = fig.add_panel("Speed against error, the worksheet problem at t = 0.2 (points: N doubling from 125)",
                            "wall time of the run [s]",
                            "L1 density error on [−0.4, 0.4]");
    p.x.log = p.y.log = true;
    for (const auto& v : variants) {
        std::vector<double> t, e;
        std::vector<std::string> labels;
        for (const auto& r : rows)
            if (r.variant == v.name) {
                t.push_back(r.median);
                e.push_back(r.L1_window);
                // The adaptive curves run close together: N is written at
                // the first variant's points, and at the last's where it
                // leaves the bundle (the points of all are in the same N
                // order). An empty label is none.
                const bool labelled = &v == &variants.front() || (&v == &variants.back() && r.N >= 2000);
                labels.push_back(labelled ? "N=" + std::to_string(r.N) : "");
            }
        if (t.empty()) continue;   // a CSV from before the variant existed (--replot)
        p.add(plot::line("", t, e, v.colour, 2.5f));
        p.add(plot::markers(v.name, t, e, v.colour, 10.0f));   // the legend shows each curve's marker
        p.series.back().shape = v.shape;
        p.series.back().point_labels = labels;
    }
    // The curves fall from top left to bottom right, and lesson 12's and the
    // reference's run below the rest, into the bottom left: the legend goes
    // where it hides the fewest points, with a band of its own if need be.
    p.legend = plot::Corner::best;
    p.legend_room = true;
    plot::save_png(fig, out_dir / "speed_vs_error.png");
}

}  // namespace

int bench(bool quick, const std::filesystem::path& out_dir) {
    const int N_max = quick ? 4000 : 64000;
    std::vector<Row> rows;
    const long rss_before = peak_rss_kib();
    std::printf("%-38s %6s %6s %10s %10s %8s %10s %10s %6s\n", "variant", "N", "steps", "median s", "spread s",
                "ns/p-s", "L1 window", "L1 tube", "order");
    for (const auto& v : variants) {
        for (int N = 125; N <= std::min(N_max, v.N_max); N *= 2) {
            Row r = measure(v, N);
            if (!rows.empty() && rows.back().variant == r.variant)
                r.order = std::log(rows.back().L1_window / r.L1_window) / std::log(double(r.N) / rows.back().N);
            std::printf("%-38s %6d %6ld %10.4f %10.4f %8.1f %10.3e %10.3e %6.2f\n", r.variant.c_str(), r.N, r.steps,
                        r.median, r.slowest - r.fastest, r.ns_per_particle_step, r.L1_window, r.L1_tube, r.order);
            std::fflush(stdout);
            rows.push_back(r);
        }
    }
    const long rss_after = peak_rss_kib();

    // Throughput where the target is set: N = 1e5, h = 2 dx, to t = 0.002.
    sph::Scene big = sph::load_scene("worksheet", {.n = 100000, .t_end = 0.002});
    std::ostringstream summary;
    for (int threads : {1, 2}) {
        big.model.threads = threads;
        std::vector<double> per_step;
        for (int k = 0; k < 3; ++k) {
            const auto run = sph::run_scene(big);
            per_step.push_back(ns_per_particle_step(run.seconds, run.steps, big.n));
        }
        std::sort(per_step.begin(), per_step.end());
        summary << "N = 1e5, fixed h = 2 dx, " << threads << (threads == 1 ? " thread: " : " threads (OpenMP): ")
                << printf_string("%.1f", per_step[1]) << " ns per particle-step (median of 3, " << printf_string("%.1f", per_step[0])
                << " to " << printf_string("%.1f", per_step[2]) << ").\n";
    }
    // Another model on the same tube and N against the worksheet's scheme,
    // per particle-step: three runs of each, alternated, and the medians
    // of the other's time and of the ratio, in the summary's words.
    const auto against_fixed = [&](const sph::Scene& fixed, const sph::Scene& other, const std::string& what) {
        std::vector<double> ratio, per_step;
        for (int k = 0; k < 3; ++k) {
            const auto a = sph::run_scene(fixed), b = sph::run_scene(other);
            const double ns_a = ns_per_particle_step(a.seconds, a.steps, fixed.n);
            const double ns_b = ns_per_particle_step(b.seconds, b.steps, other.n);
            per_step.push_back(ns_b);
            ratio.push_back(ns_b / ns_a);
        }
        std::sort(per_step.begin(), per_step.end());
        std::sort(ratio.begin(), ratio.end());
        summary << "N = 1e5, " << what << ": " << printf_string("%.1f", per_step[1]) << " ns per particle-step, "
                << printf_string("%.2f", ratio[1]) << " times the worksheet scheme's (medians of 3, alternated).\n";
    };
    // The default physics of a scene (grad-h h = m/rho, conductivity: what the
    // hard cases run with), to the same end time (issue 28's target: at most
    // 1.5 times); Godunov SPH with HLLC (lesson 10), to t = 0.0005 (at most 3).
    big.model.threads = 1;
    against_fixed(big, sph::load_scene("worksheet", {.n = 100000, .t_end = 0.002, .set = {"physics={}"}}),
                  "the default physics of a scene (grad-h, h = m/ρ, conductivity 0.3), 1 thread");
    against_fixed(sph::load_scene("worksheet", {.n = 100000, .t_end = 0.0005}),
                  sph::load_scene("worksheet", {.n = 100000, .t_end = 0.0005,
                                                .set = {"physics={scheme=\"gsph\", riemann=\"hllc\"}"}}),
                  "Godunov SPH with HLLC (physics = {scheme = \"gsph\", riemann = \"hllc\"}), 1 thread, to t = 0.0005");
    // The worksheet at N = 1000; the quickest run of any variant to L1 <=
    // 2e-3, 1e-4 and 3e-5 on the doublings, and between them where a
    // variant's crossing there is quicker (quickest_between).
    for (const auto& r : rows)
        if (r.variant == variants.front().name && r.N == 1000)
            summary << "The worksheet (fixed h) at N = 1000: " << printf_string("%.4f", r.median) << " s, L1 "
                    << printf_string("%.3e", r.L1_window) << ".\n";
    // The course's schemes first, then the reference line by itself (a
    // grid's cells against particles: worksheet/speed.md says how the two
    // L1 differ).
    for (const bool reference : {false, true})
        for (const auto& [target, written] : {std::pair{2e-3, "2e-3"}, {1e-4, "1e-4"}, {3e-5, "3e-5"}}) {
            const Row* quickest = nullptr;
            for (const auto& r : rows)
                if (is_reference(r) == reference && r.L1_window <= target && (!quickest || r.median < quickest->median))
                    quickest = &r;
            const auto said = [](const Row& r) {
                return r.variant + " at N = " + std::to_string(r.N) + ", L1 " + printf_string("%.3e", r.L1_window) + " in " +
                       printf_string("%.4f", r.median) + " s";
            };
            const char* what = reference ? "The reference line: quickest to L1 <= " : "Quickest to L1 <= ";
            const auto between = quickest ? quickest_between(rows, target, quickest->median, reference) : std::nullopt;
            if (between)
                summary << what << written << ": " << said(*between) << " (between the doublings; on them: "
                        << said(*quickest) << ").\n";
            else if (quickest)
                summary << what << written << ": " << said(*quickest) << ".\n";
            else if (!reference)
                summary << "No variant reaches L1 <= " << written << " at the N run (up to " << N_max << ").\n";
            else
                summary << "The reference line does not reach L1 <= " << written << " at the N run.\n";
        }
    // What each variant costs per particle-step against the worksheet's
    // fixed h, both measured in this run at one N that every variant runs:
    // a ratio, which holds from machine to machine where a time does not.
    {
        constexpr int N_cost = 4000;
        const Row* fixed = nullptr;
        for (const auto& r : rows)
            if (r.variant == variants.front().name && r.N == N_cost) fixed = &r;
        if (fixed) {
            summary << "Cost per particle-step at N = " << N_cost << ", relative to fixed h = 2 dx in this run ("
                    << printf_string("%.1f", fixed->ns_per_particle_step) << " ns):";
            const char* separator = " ";
            for (const auto& r : rows)
                if (r.N == N_cost && &r != fixed) {
                    summary << separator << r.variant << " " << printf_string("%.2f", r.ns_per_particle_step / fixed->ns_per_particle_step);
                    separator = "; ";
                }
            summary << ".\n";
        }
    }
    // Where any variant's error grows with N (a negative order).
    std::string rising;
    for (const auto& r : rows)
        if (std::isfinite(r.order) && r.order < 0)
            rising += (rising.empty() ? "" : "; ") + r.variant + " at N = " + std::to_string(r.N) + " (order " +
                      printf_string("%.2f", r.order) + ")";
    summary << (rising.empty() ? "No variant's error grows with N." : "Error grows with N: " + rising + ".") << "\n";
    for (const auto& v : variants) {
        std::vector<double> n, t;
        for (const auto& r : rows)
            if (r.variant == v.name && r.N >= 1000) { n.push_back(r.N); t.push_back(r.median); }
        if (n.size() >= 2)
            summary << v.name << ": wall time grows as N^" << printf_string("%.2f", fitted_exponent(n, t))
                    << " (fitted over N >= 1000).\n";
    }
    // The accurate preset's targets (issue 13): L1 at N = 1000 and 4000, and
    // the order from N = 1000 to the largest N run (end to end).
    auto L1_of = [&](const std::string& name, int N) {
        for (const auto& r : rows)
            if (r.variant == name && r.N == N) return r.L1_window;
        return double(NAN);
    };
    const std::string best = variants.back().name;
    const int N_last = std::min(N_max, variants.back().N_max);
    const double e1000 = L1_of(best, 1000), e4000 = L1_of(best, 4000), e_last = L1_of(best, N_last);
    summary << best << ": L1 " << printf_string("%.3e", e1000) << " at N = 1000, " << printf_string("%.3e", e4000) << " at N = 4000, ";
    if (N_last != 4000) summary << printf_string("%.3e", e_last) << " at N = " << N_last << ", ";
    summary << "order "
            << printf_string("%.2f", std::log(e1000 / e_last) / std::log(N_last / 1000.0)) << " from N = 1000 to " << N_last
            << ".\n";
    summary << "Peak memory: " << printf_string("%.0f", 1024.0 * (rss_after - rss_before) / N_max)
            << " bytes per particle above the start-up footprint (at N = " << N_max << ").\n";
    std::printf("\n%s", summary.str().c_str());

    // The data, the table and the figure.
    sph::write_file_atomically(out_dir / "speed_vs_error.csv", [&](std::ostream& out) {
        out << "variant,N,steps,wall_median_s,wall_min_s,wall_max_s,ns_per_particle_step,L1_window,L1_tube,order\n";
        for (const auto& r : rows)
            out << '"' << r.variant << "\"," << r.N << ',' << r.steps << ',' << r.median << ',' << r.fastest << ','
                << r.slowest << ',' << r.ns_per_particle_step << ',' << r.L1_window << ',' << r.L1_tube << ','
                << (std::isfinite(r.order) ? printf_string("%.3f", r.order) : "") << '\n';
    });
    sph::write_file_atomically(out_dir / "speed_vs_error.md", [&](std::ostream& out) {
        out << "| variant | N | steps | wall (median) | spread | ns / particle-step | L1 on [-0.4, 0.4] | L1 over the tube | order |\n"
            << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
        for (const auto& r : rows)
            out << "| " << r.variant << " | " << r.N << " | " << r.steps << " | " << printf_string("%.4f s", r.median) << " | "
                << printf_string("%.4f s", r.slowest - r.fastest) << " | " << printf_string("%.1f", r.ns_per_particle_step) << " | "
                << printf_string("%.3e", r.L1_window) << " | " << printf_string("%.3e", r.L1_tube) << " | "
                << (std::isfinite(r.order) ? printf_string("%.2f", r.order) : "") << " |\n";
        out << "\n" << summary.str();
    });
    plot_report(rows, out_dir);
    std::printf("wrote %s/speed_vs_error.{png,csv,md}\n", out_dir.c_str());
    return 0;
}

int replot(const std::filesystem::path& out_dir) {
    // The rows back from the CSV that a run wrote: "variant",N,steps,median,
    // fastest,slowest,ns,L1 window,L1 tube,order (the variant may hold commas).
    const auto csv = out_dir / "speed_vs_error.csv";
    std::vector<Row> rows;
    const auto parse = [&](std::string_view text, std::size_t number) {
        if (number == 1) return;   // the header
        const std::string line(text);
        const auto bad = [&] { return std::runtime_error(csv.string() + ":" + std::to_string(number) + ": not a row of sph bench"); };
        const auto close = line.find('"', 1);
        if (line.empty() || line[0] != '"' || close == std::string::npos || close + 1 >= line.size()) throw bad();
        Row r;
        r.variant = line.substr(1, close - 1);
        std::istringstream fields(line.substr(close + 2));
        std::string f[9];
        for (auto& field : f) std::getline(fields, field, ',');
        try {
            r.N = std::stoi(f[0]);
            r.steps = std::stol(f[1]);
            r.median = std::stod(f[2]);
            r.fastest = std::stod(f[3]);
            r.slowest = std::stod(f[4]);
            r.ns_per_particle_step = std::stod(f[5]);
            r.L1_window = std::stod(f[6]);
            r.L1_tube = std::stod(f[7]);
            r.order = f[8].empty() ? NAN : std::stod(f[8]);
        } catch (const std::exception&) {
            throw bad();
        }
        if (!(r.median > 0.0 && std::isfinite(r.median)) || !(r.L1_window > 0.0 && std::isfinite(r.L1_window))) throw bad();
        rows.push_back(r);
    };
    if (!std::filesystem::exists(csv)) throw std::runtime_error(csv.string() + ": cannot be read (run sph bench first)");
    sph::read_lines(csv, csv.string(), {"CSV file"}, sph::bench_csv_limits, parse);
    if (rows.empty()) throw std::runtime_error(csv.string() + ": no rows");
    plot_report(rows, out_dir);
    std::printf("wrote %s/speed_vs_error.png from its CSV\n", out_dir.c_str());
    return 0;
}

}  // namespace sph_cli
