// `sph report`: each preset run at its own N, once with the physics a scene
// gets when its [physics] table is empty (sph::scene_default_model), once
// with the worksheet's scheme (the worksheet preset's [physics]: fixed
// h = 2 dx, eq. (4)'s step, eq. (12)'s energy, no conductivity) and once with
// lesson 10's Godunov SPH and its defaults (physics = {scheme = "gsph"}), once
// with lesson 11's pressure-energy SPH (sph::pressure_energy_model()), and once
// with lesson 12's meshless finite mass and its defaults (physics = {scheme =
// "mfm"}). Each run's
// measures (scene/measures.hpp) go into a table, with ndspmhd's where we
// measured them, and the final densities into one figure.
#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "course/figures.hpp"
#include "io/atomic_file.hpp"
#include "io/text.hpp"
#include "plot/figure.hpp"
#include "scene/measures.hpp"
#include "scene/physics_keys.hpp"
#include "scene/scene.hpp"
#include "scene/scene_run.hpp"
#include "sph/conserved.hpp"
#include "sph/model_names.hpp"
#include "sph/models.hpp"

namespace sph_cli {
namespace {

// ndspmhd (D. Price's public SPH code), its default input (h = 1.2 m/rho with
// grad-h terms, the viscosity switch from alpha 0.1, the conductivity
// switch), the same particles, domain and end time: the L1 over the middle
// 80 % and the contact blip, as measured for issue 12 with the measures of
// scene/measures.hpp. Not rerun here: ndspmhd is not part of this build.
struct Reference { double L1, blip; const char* note; };
const std::map<std::string, Reference> ndspmhd = {
    {"sod", {2.84e-3, 0.030, ""}},
    {"strong_shock", {4.84e-2, 0.061, ""}},
    {"near_vacuum", {3.71e-3, NAN, "centre eps +8.6 %"}},
    {"colliding_shocks", {9.04e-3, 0.026, ""}},
    {"worksheet", {3.43e-3, 0.195, "its 4:1 lattice"}},
    {"leblanc", {NAN, NAN, "breaks down at its default step"}},
};

struct Row {
    std::string preset, scheme;
    int N = 0;
    long steps = 0;
    double seconds = 0;
    std::optional<std::string> stopped;
    double stopped_at = 0;
    std::optional<sph::Measures> m;   // where there is an exact solution and the run completed
    double energy = NAN, gap = NAN;   // energy: NaN where moving ends do work on the gas
    std::vector<double> x, rho;       // the final (or last good) state, for the figure
};

const char* const default_scheme = "default";
const char* const worksheet_scheme = "worksheet";
const char* const godunov_scheme = "gsph";
const char* const pressure_energy_scheme = "pe";
const char* const meshless_scheme = "mfm";
const std::vector<const char*> schemes = {default_scheme, worksheet_scheme, godunov_scheme, pressure_energy_scheme,
                                          meshless_scheme};

// Lesson 11's physics as --set lines on top of the default: each [physics]
// key whose value in sph::pressure_energy_model() is not the default's.
std::vector<std::string> pressure_energy_sets() {
    const sph::Model base = sph::scene_default_model(), pe = sph::pressure_energy_model();
    std::vector<std::string> sets;
    for (const auto& k : sph::physics_keys())
        if (sph::toml_value(k, pe) != sph::toml_value(k, base)) sets.push_back("physics." + k.key + "=" + sph::toml_value(k, pe));
    return sets;
}

// Whether a --set KEY=VALUE sets one of these [physics] keys.
bool sets_one_of(const std::string& set, const std::vector<std::string>& physics_keys) {
    const std::string key = set.substr(0, set.find('='));
    return std::any_of(physics_keys.begin(), physics_keys.end(), [&](const auto& k) { return key == "physics." + k; });
}

// The default physics' scene: the preset with an empty [physics] table,
// then the sets; or the same with physics.scheme = "gsph" (lesson 10) or
// "mfm" (lesson 12), or with lesson 11's pressure-energy keys (before the
// sets, which may change them). A key that belongs to some schemes only
// (physics.alpha, physics.riemann, ...) goes to their rows; the rest
// (physics.cfl, a state, ...) to every row.
sph::Scene default_scene(const std::string& preset, const std::vector<std::string>& sets, std::optional<int> n,
                         const char* scheme = default_scheme) {
    std::vector<std::string> set = {"physics={}"};
    sph::Scheme s = sph::Scheme::sph;
    if (scheme == godunov_scheme) s = sph::Scheme::gsph;
    if (scheme == meshless_scheme) s = sph::Scheme::mfm;
    if (s != sph::Scheme::sph) set.push_back(std::string("physics.scheme=\"") + sph::name(s) + "\"");
    if (scheme == pressure_energy_scheme)
        for (const auto& p : pressure_energy_sets()) set.push_back(p);
    for (const auto& p : sets)
        if (!sets_one_of(p, sph::physics_key_names_refused_by(s))) set.push_back(p);
    return sph::load_scene(preset, {.n = n, .set = set});
}

Row run_row(const std::string& preset, const char* scheme, const sph::Model& worksheet_model,
            const std::vector<std::string>& sets, std::optional<int> n) {
    sph::Scene sc = default_scene(preset, sets, n, scheme == worksheet_scheme ? default_scheme : scheme);
    if (scheme == worksheet_scheme) {
        sph::Model m = worksheet_model;
        m.gamma = sc.model.gamma;
        m.boundary = sc.model.boundary;
        sc.model = m;
    }
    Row r;
    r.preset = preset;
    r.scheme = scheme;
    r.N = sc.n;
    const sph::Particles start = sph::make_particles(sc);
    const double E0 = sph::total_energy(start, start.v);
    const sph::Run run = sph::run_scene(sc);
    r.steps = run.steps;
    r.seconds = run.seconds;
    r.stopped = run.stopped;
    r.stopped_at = run.t;
    // Fixed ends move with the end states: where one moves, it does work on
    // the gas, and the energy need not stay.
    const bool closed = sc.model.boundary != sph::Boundary::fixed || (sc.left.v == 0.0 && sc.right.v == 0.0);
    if (closed && !run.stopped) r.energy = sph::energy_error(E0, run);
    for (sph::Index i = run.p.first; i < run.p.last; ++i) {
        r.x.push_back(run.p.x[i]);
        r.rho.push_back(run.p.rho[i]);
    }
    if (!run.stopped) r.gap = sph::smallest_gap(run);
    if (!run.stopped)
        if (const auto exact = sph::exact_solution(sc)) r.m = sph::measure(sc, run, *exact);
    return r;
}

std::string num(const char* format, double v) { return std::isfinite(v) ? sph::printf_string(format, v) : ""; }
std::string percent(double v) { return std::isfinite(v) ? sph::printf_string("%+.1f %%", 100 * v) : ""; }

}  // namespace

int report(const std::filesystem::path& out_dir, const std::vector<std::string>& sets, std::optional<int> n) {
    const sph::Model worksheet_model = sph::load_scene("worksheet", {}).model;
    // Every scene loads (a bad --set is refused here) before anything is created.
    for (const auto& [preset, description] : sph::list_presets())
        for (const char* scheme : schemes) default_scene(preset, sets, n, scheme == worksheet_scheme ? default_scheme : scheme);
    std::filesystem::create_directories(out_dir);
    std::vector<Row> rows;
    std::printf("%-20s %-9s %6s %7s %8s %10s %10s %8s %8s %8s %8s %10s %6s  %s\n", "preset", "scheme", "N", "steps",
                "wall s", "L1 window", "L1 tube", "shock", "blip", "eps ctr", "eps post", "energy", "gap", "completed");
    double total = 0;
    for (const auto& [preset, description] : sph::list_presets()) {
        for (const char* scheme : schemes) {
            const Row r = run_row(preset, scheme, worksheet_model, sets, n);
            total += r.seconds;
            const auto& m = r.m;
            std::printf("%-20s %-9s %6d %7ld %8.3f %10s %10s %8s %8s %8s %8s %10s %6s  %s\n", preset.c_str(),
                        scheme, r.N, r.steps, r.seconds, m ? num("%.3e", m->L1_window).c_str() : "",
                        m ? num("%.3e", m->L1_tube).c_str() : "", m ? percent(m->shock_error).c_str() : "",
                        m ? percent(m->blip).c_str() : "", m ? percent(m->eps_overshoot).c_str() : "",
                        m ? percent(m->eps_post_shock).c_str() : "", num("%.2e", r.energy).c_str(), num("%.3f", r.gap).c_str(),
                        r.stopped ? sph::printf_string("no, last good t = %.4g", r.stopped_at).c_str() : "yes");
            std::fflush(stdout);
            rows.push_back(r);
        }
    }
    std::printf("\nwall time of the runs: %.1f s\n", total);

    // The data.
    sph::write_file_atomically(out_dir / "hard_cases.csv", [&](std::ostream& out) {
        out << "preset,scheme,N,steps,wall_s,completed,last_good_t,L1_window,L1_tube,shock_error,blip,eps_overshoot,"
               "eps_post_shock,energy_error,min_gap,ndspmhd_L1,ndspmhd_blip\n";
        for (const auto& r : rows) {
            const auto& m = r.m;
            const auto ref = ndspmhd.find(r.preset);
            const bool with_ref = r.scheme == default_scheme && ref != ndspmhd.end() && !n;   // measured at the presets' own N
            out << r.preset << ',' << r.scheme << ',' << r.N << ',' << r.steps << ',' << num("%.4f", r.seconds) << ','
                << (r.stopped ? "no" : "yes") << ',' << (r.stopped ? num("%.6g", r.stopped_at) : "") << ','
                << (m ? num("%.6e", m->L1_window) : "") << ',' << (m ? num("%.6e", m->L1_tube) : "") << ','
                << (m ? num("%.6e", m->shock_error) : "") << ',' << (m ? num("%.6e", m->blip) : "") << ','
                << (m ? num("%.6e", m->eps_overshoot) : "") << ',' << (m ? num("%.6e", m->eps_post_shock) : "")
                << ',' << num("%.6e", r.energy) << ',' << num("%.6f", r.gap) << ','
                << (with_ref ? num("%.3e", ref->second.L1) : "") << ',' << (with_ref ? num("%.3f", ref->second.blip) : "")
                << '\n';
        }
    });

    // The table.
    sph::write_file_atomically(out_dir / "hard_cases.md", [&](std::ostream& out) {
        out << "| preset | scheme | N | steps | wall | completed | L1, middle 80 % | L1, whole tube | shock position "
               "| contact blip | eps at centre | eps behind shock | energy | smallest gap | ndspmhd L1 / blip |\n"
            << "|---|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
        for (const auto& r : rows) {
            const auto& m = r.m;
            std::string ref_cell;
            if (const auto ref = ndspmhd.find(r.preset); r.scheme == default_scheme && ref != ndspmhd.end() && !n) {
                ref_cell = num("%.2e", ref->second.L1);
                if (std::isfinite(ref->second.blip)) ref_cell += " / " + num("%.1f %%", 100 * ref->second.blip);
                if (*ref->second.note) ref_cell += std::string(ref_cell.empty() ? "" : "; ") + ref->second.note;
            }
            out << "| " << r.preset << " | " << r.scheme << " | " << r.N << " | " << r.steps << " | "
                << num("%.2f s", r.seconds) << " | "
                << (r.stopped ? sph::printf_string("no, last good t = %.4g", r.stopped_at) : std::string("yes")) << " | "
                << (m ? num("%.3e", m->L1_window) : "") << " | " << (m ? num("%.3e", m->L1_tube) : "") << " | "
                << (m ? percent(m->shock_error) : "") << " | " << (m ? (std::isfinite(m->blip) ? sph::printf_string("%.1f %%", 100 * m->blip) : std::string()) : "") << " | "
                << (m ? percent(m->eps_overshoot) : "") << " | " << (m ? percent(m->eps_post_shock) : "") << " | "
                << num("%.1e", r.energy) << " | " << num("%.2f", r.gap) << " | " << ref_cell << " |\n";
        }
        std::string command = "build/bin/sph report";
        for (const auto& set : sets) command += " --set '" + set + "'";
        if (n) command += " --n " + std::to_string(*n);
        if (sets.empty() && !n) command += " --out figures";   // the committed report
        out << "\nMade by `" << command << "` (" << sph::printf_string("%.0f", total)
            << " s of runs on the machine that made it). Each preset at its own N, with the physics of a scene\n"
               "whose [physics] table is empty (`default`), with the worksheet's scheme (`worksheet`: fixed\n"
               "h = 2 dx, eq. (4)'s step, eq. (12)'s energy), with Godunov SPH (`gsph`: physics = {scheme =\n"
               "\"gsph\"}, lesson 10), with pressure-energy SPH (`pe`: lesson 11's, the default with\n"
               "formulation = \"pressure_energy\" and the pressure-levelling conductivity at 0.2) and with\n"
               "meshless finite mass (`mfm`: physics = {scheme = \"mfm\"}, lesson 12).\n"
               "L1: mean |rho - rho_exact| over the mean exact\n"
               "density. Shock position: the worst shock's error as a share of the distance it ran. Blip: the\n"
               "worst |P/p* - 1| within 6 spacings of the contact, where there is one; eps at centre: the\n"
               "particle nearest the contact against the star value, where eps is level across it (near vacuum,\n"
               "colliding flows); eps behind shock: the median error in the middle half of the shocked gas.\n"
               "Energy: (E(t_end) - E(0)) / E(0), where the ends are at rest (moving ends do work on the gas).\n"
               "Smallest gap: between neighbours, over the smaller of their spacings (m/rho).\n"
               "ndspmhd's column was measured once for issue 12 (its default input, the same particles and\n"
               "end time); it is quoted, not rerun.\n";
    });

    // The figure: each preset's final density, the five schemes and the exact
    // solution; a log axis where the density spans more than 100 times.
    const int panel_rows = int(rows.size() / schemes.size() + 1) / 2;
    plot::Figure fig(1800, 100 + 440 * panel_rows, 2);
    fig.title = "The hard cases: final density, default physics, the worksheet's scheme, Godunov SPH, pressure-energy SPH, "
                "meshless finite mass";
    fig.metadata = {{"Report", "sph report"}};
    for (std::size_t k = 0; k + schemes.size() - 1 < rows.size(); k += schemes.size()) {
        const Row& dflt = rows[k];
        const Row& ws = rows[k + 1];
        const Row& gsph = rows[k + 2];
        const Row& pe = rows[k + 3];
        const Row& mfm = rows[k + 4];
        const sph::Scene sc = default_scene(dflt.preset, sets, n);
        // A scheme that broke down is named in the title (the table says when),
        // not drawn: its last good state belongs to another time.
        std::string title = dflt.preset + " at t = " + sph::printf_string("%.4g", sc.t_end);
        const auto name_of = [&](const Row* r) {
            return r == &dflt  ? "default physics"
                   : r == &ws  ? "worksheet's scheme"
                   : r == &gsph ? "Godunov SPH"
                   : r == &pe  ? "pressure-energy SPH"
                               : "meshless finite mass";
        };
        for (const Row* r : {&dflt, &ws, &gsph, &pe, &mfm})
            if (r->stopped) title += std::string(" (") + name_of(r) + " broke down)";
        auto& panel = fig.add_panel(title, "x", "ρ");
        for (const Row* r : {&ws, &dflt, &gsph, &pe, &mfm}) {
            if (r->stopped) continue;
            const plot::Rgb color = r == &dflt ? plot::blue : r == &ws ? plot::vermilion : r == &gsph ? plot::purple
                                    : r == &pe ? plot::green : plot::orange;
            // Where the schemes agree their points fall on one another: each
            // drawn smaller than the one before, so that all show.
            const float size = r == &ws ? 7.0f : r == &dflt ? 5.5f : r == &gsph ? 4.0f : r == &pe ? 2.8f : 1.8f;
            panel.add(plot::markers(name_of(r), r->x, r->rho, color, size));
            panel.series.back().opacity = 0.6f;
        }
        if (const auto exact = sph::exact_solution(sc)) {
            std::vector<double> xe, re;
            const double a = dflt.x.front(), b = dflt.x.back();
            for (int j = 0; j <= 2000; ++j) {
                xe.push_back(a + (b - a) * j / 2000.0);
                re.push_back(exact->sample(xe.back(), sc.t_end).rho);
            }
            panel.add(plot::line("exact", xe, re, plot::black, 1.2f));
        }
        panel.log_y_if_wide();
        panel.legend = plot::Corner::best;
        panel.legend_room = true;
    }
    plot::save_png(fig, out_dir / "hard_cases.png");
    std::printf("wrote %s/hard_cases.{md,csv,png}\n", out_dir.c_str());
    return 0;
}

}  // namespace sph_cli
