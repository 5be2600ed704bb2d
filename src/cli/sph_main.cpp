// The `sph` command: any shock tube from a scene file, with the lessons' solver.
//
//   sph run [SCENE] [--n N] [--t-end T] [--out DIR] [--csv FILE] [--png FILE]
//           [--reference FILE] [--set KEY=VALUE]... [--quiet] [--yes]
//   sph list
//   sph compare A.csv B.csv
//
// Exit status: 0 done; 2 bad input (nothing written); 3 the flow broke down
// (the last good state written where outputs were asked for); 1 anything
// else, a failed write to standard output among them.
#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bad_input.hpp"
#include "bench.hpp"
#include "compare.hpp"
#include "panels.hpp"
#include "paths.hpp"
#include "progress.hpp"
#include "reference.hpp"
#include "report.hpp"
#include "spacetime.hpp"
#include "sph_main.hpp"
#include "plot/figure.hpp"
#include "course/figures.hpp"
#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "io/text.hpp"
#include "scene/scene.hpp"
#include "scene/scene_run.hpp"
#include "sph/errors.hpp"

namespace fs = std::filesystem;

namespace sph_cli {
namespace {

// Each time as it goes into file names, t0.025, with as many significant
// figures as it takes (6 at least) for no two times to share a name.
std::vector<std::string> time_tags(const std::vector<double>& times) {
    for (int figures = 6;; ++figures) {
        std::vector<std::string> tags;
        for (double t : times) tags.push_back(sph::printf_string("t%.*g", figures, t));
        std::vector<std::string> sorted = tags;
        std::sort(sorted.begin(), sorted.end());
        if (std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end() || figures == 17) return tags;
    }
}

// Runs a command; an error becomes one line on stderr and its exit status:
// 2 for bad input, 1 for anything else.
template <class Command>
int exit_status_of(Command command) {
    try {
        return command();
    } catch (const sph::SceneError& e) {
        std::fprintf(stderr, "sph: error: %s\n", sph::printable(e.what()).c_str());
        return 2;
    } catch (const BadInput& e) {
        std::fprintf(stderr, "sph: error: %s\n", sph::printable(e.what()).c_str());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "sph: error: %s\n", sph::printable(e.what()).c_str());
        return 1;
    }
}

// The animation of an --out run: 60 frames after t = 0 (a frame every 1/60
// of the run; 80 ms each, so about five seconds).
constexpr int animation_frames = 60;

// A run's state with a number in it that is not one: never written, and
// never a run that ends with status 0. (The loader refuses the states whose
// exact solution would give one, and the solver stops at a particle that
// gets one; this is the last guard, at each output.)
struct NotFinite : std::runtime_error {
    using std::runtime_error::runtime_error;
};

void check_finite(const sph::Run& r, const sph::ExactRiemann* exact) {
    const sph::Particles& p = r.p;
    for (sph::Index i = p.first; i < p.last; ++i) {
        const std::pair<const char*, double> values[] = {{"x", p.x[i]}, {"rho", p.rho[i]}, {"v", r.v[i]}, {"eps", p.eps[i]},
                                                         {"P", p.P[i]}, {"h", p.h[i]},     {"m", p.m[i]}};
        for (const auto& [name, v] : values)
            if (!std::isfinite(v))
                throw NotFinite(sph::printf_string("at t = %.6g particle %ld has %s = %g", r.t, long(i - p.first), name, v));
        if (exact) {
            const sph::ExactSample e = exact->sample(p.x[i], r.t);
            if (!(std::isfinite(e.rho) && std::isfinite(e.u) && std::isfinite(e.p) && std::isfinite(e.eps)))
                throw NotFinite(sph::printf_string("at t = %.6g the exact solution is not finite at x = %.6g", r.t, p.x[i]));
        }
    }
}

// What a run will write, known before it starts: its files and an
// estimate of their bytes, on the high side: a CSV row as 11 values of 16
// bytes (%.9g and its comma: 9 digits, a sign, a point and an exponent;
// the presets' rows are 76 to 127 bytes), a figure or the space-time image
// as 1 MiB and the animation as 4 MiB (the course's largest: 0.3 MB and
// 1.0 MB).
struct OutputPlan {
    std::size_t files = 0;
    double bytes = 0;
};

OutputPlan plan_outputs(const sph::Scene& sc, bool out, bool csv, bool png) {
    constexpr double csv_row = 11 * 16, figure = 1 << 20, animation = 4 << 20;
    const double csv_file = double(sc.n + 1) * csv_row;
    OutputPlan plan;
    const auto add = [&](std::size_t files, double bytes) { plan.files += files; plan.bytes += bytes; };
    if (csv) add(1, csv_file);
    if (png) add(1, figure);
    if (out) {
        add(sc.outputs.size(), double(sc.outputs.size()) * csv_file);
        add(sc.outputs.size(), double(sc.outputs.size()) * figure);
        add(2, figure + animation);
    }
    return plan;
}

// "0.05 s", "12 minutes", "6.6 days": a time for a person to read.
std::string duration_text(double seconds) {
    if (seconds < 120) return sph::printf_string("%.2g s", seconds);
    if (seconds < 2 * 3600) return sph::printf_string("%.0f minutes", seconds / 60);
    if (seconds < 2 * 86400) return sph::printf_string("%.1f hours", seconds / 3600);
    return sph::printf_string("%.1f days", seconds / 86400);
}

// "11 KiB", "176 MiB", "2.5 GiB": in the binary units of the limits.
std::string bytes_text(double bytes) {
    if (bytes < double(1 << 20)) return sph::printf_string("%.0f KiB", bytes / (1 << 10));
    if (bytes < double(1 << 30)) return sph::printf_string("%.0f MiB", bytes / (1 << 20));
    return sph::printf_string("%.3g GiB", bytes / (1 << 30));
}

// The flags of a run, as given (an option not given is nullopt; one given
// as "" is bad input, not the same as leaving it out).
struct RunFlags {
    std::optional<std::string> out_dir, csv, png, reference;
    bool quiet = false, yes = false;
    int threads = 1;
};

int run_command(const std::string& scene_name, const sph::SceneOverrides& overrides, const RunFlags& flags) {
    for (const auto& [flag, value] : {std::pair<const char*, const std::optional<std::string>*>{"--out", &flags.out_dir},
                                      {"--csv", &flags.csv}, {"--png", &flags.png}, {"--reference", &flags.reference}})
        if (*value && (*value)->empty()) throw BadInput(std::string(flag) + ": expected a path, got an empty one");
    const std::string out_dir = flags.out_dir.value_or(""), csv = flags.csv.value_or(""), png = flags.png.value_or(""),
                      reference = flags.reference.value_or("");
    sph::Scene sc = sph::load_scene(scene_name, overrides);
    sc.model.threads = flags.threads;
    // Every output its own file: --csv and --png apart, and neither one of
    // the folder's; none of them an input; then each writable, by a name
    // whose temporary the file system takes.
    const std::vector<std::string> tags = time_tags(sc.outputs);
    const std::string stem = (fs::path(out_dir) / sc.name).string();
    std::vector<fs::path> planned;
    if (!out_dir.empty()) {
        for (const auto& tag : tags) {
            planned.push_back(stem + "_" + tag + ".csv");
            planned.push_back(stem + "_" + tag + ".png");
        }
        planned.push_back(stem + "_spacetime.png");
        planned.push_back(stem + "_animation.png");
        for (const auto& p : planned)
            if (const auto why = sph::not_replaceable(p))
                throw BadInput("--out " + sph::printable(out_dir) + ": " + sph::printable(p.string()) + " " + *why);
        // The longest name a breakdown's last good state can get (t%.9g).
        std::vector<fs::path> named = planned;
        named.push_back(stem + "_t-1.23456789e-100_last_good.csv");
        for (const auto& p : named)
            if (const auto why = sph::name_too_long(p))
                throw BadInput("--out " + sph::printable(out_dir) + ": " + sph::printable(p.filename().string()) + ": " + *why);
    }
    if (!csv.empty() && !png.empty() && same_file(csv, png))
        throw BadInput("--csv " + sph::printable(csv) + " and --png " + sph::printable(png) + ": the same file");
    for (const auto& [flag, file] : {std::pair<std::string, std::string>{"--csv", csv}, {"--png", png}})
        for (const auto& p : planned)
            if (!file.empty() && same_file(file, p))
                throw BadInput(flag + " " + sph::printable(file) + ": the same file as one of --out's");
    // No output may replace what the run reads: the scene (a preset's too)
    // and the reference, by any path or hard link to them.
    std::vector<std::pair<std::string, fs::path>> inputs = {{"the scene file " + sph::printable(sc.source), sc.file}};
    if (!reference.empty()) inputs.push_back({"--reference " + sph::printable(reference), reference});
    for (const auto& [what, input] : inputs) {
        for (const auto& [flag, file] : {std::pair<std::string, std::string>{"--csv", csv}, {"--png", png}})
            if (!file.empty() && same_file(file, input))
                throw BadInput(flag + " " + sph::printable(file) + ": is " + what + ", which the run reads; it is not replaced");
        for (const auto& p : planned)
            if (same_file(p, input))
                throw BadInput("--out " + sph::printable(out_dir) + ": " + sph::printable(p.filename().string()) + " is " +
                               what + ", which the run reads; it is not replaced");
        // A breakdown's last good state: NAME_t..._last_good.csv or .png in the folder.
        const std::string name = input.filename().string(), prefix = sc.name + "_t";
        if (!out_dir.empty() && same_file(input.parent_path().empty() ? "." : input.parent_path(), out_dir) &&
            name.rfind(prefix, 0) == 0 &&
            (name.size() > 14 && (name.compare(name.size() - 14, 14, "_last_good.csv") == 0 ||
                                  name.compare(name.size() - 14, 14, "_last_good.png") == 0)))
            throw BadInput("--out " + sph::printable(out_dir) + ": " + what +
                           " has the name a breakdown's last good state would get there; it is not replaced");
    }
    if (!csv.empty()) check_writable_file("--csv", csv);
    if (!png.empty()) check_writable_file("--png", png);
    if (!reference.empty() && png.empty()) throw BadInput("--reference " + sph::printable(reference) + ": needs --png (it is drawn there)");
    const std::optional<Reference> ref = reference.empty() ? std::nullopt : std::optional(load_reference(reference));
    if (!out_dir.empty()) check_writable_dir("--out", out_dir);

    // The run's size, against the limits a run needs --yes to pass
    // (scene/limits.hpp; scenes/README.md gives them).
    const OutputPlan plan = plan_outputs(sc, !out_dir.empty(), !csv.empty(), !png.empty());
    const sph::RunEstimate estimate = sph::estimate_run(sc);
    const std::string size = sph::printf_string(
        "about %.3g steps of %d particles (%.3g particle-steps), about %s at %.0f ns a particle-step on one thread",
        estimate.steps, sc.n, estimate.particle_steps, duration_text(estimate.seconds).c_str(),
        estimate.ns_per_particle_step);
    if (!flags.yes) {
        const std::string unless = " without --yes (scenes/README.md, Limits)";
        if (plan.files > sph::max_files_without_yes)
            throw BadInput("the run would write " + std::to_string(plan.files) + " files, more than the " +
                           std::to_string(sph::max_files_without_yes) + unless);
        if (plan.bytes > sph::max_bytes_without_yes)
            throw BadInput("the run would write about " + bytes_text(plan.bytes) + ", more than the " +
                           bytes_text(sph::max_bytes_without_yes) + unless);
        if (estimate.seconds > sph::max_seconds_without_yes)
            throw BadInput("the run would take " + size + ", more than the " +
                           duration_text(sph::max_seconds_without_yes) + unless +
                           (estimate.reaches_step_limit ? ", and it would stop at its step limit, physics.max_steps" : ""));
    }
    if (!flags.quiet)
        std::fprintf(stderr, "sph: %s: %s%s; %zu file%s to write, about %s\n", sc.name.c_str(), size.c_str(),
                     estimate.reaches_step_limit ? " (it reaches the step limit first)" : "", plan.files,
                     plan.files == 1 ? "" : "s", bytes_text(plan.bytes).c_str());
    if (!out_dir.empty()) fs::create_directories(out_dir);

    const auto exact = sph::exact_solution(sc);
    const sph::ExactRiemann* ex = exact ? &*exact : nullptr;
    Progress progress(sc.t_end, !flags.quiet);
    SpaceTime spacetime(sc);
    sph::DensityFilm film(sc.name, sc.t_end, animation_frames, ex);
    const bool recording = !out_dir.empty();
    std::size_t output = 0;
    auto at_output = [&](const sph::Run& r) {
        const std::string tag = tags.at(output++);
        if (out_dir.empty()) return;
        check_finite(r, ex);
        sph::write_snapshot_csv(stem + "_" + tag + ".csv", r.p, r.v, ex, r.t);
        four_panels(sc, r, ex, stem + "_" + tag + ".png", "");
    };
    auto after_step = [&](const sph::Particles& p, double t) {
        progress.update(t);
        if (recording) spacetime.record(p, t), film.record(p, t);
    };
    if (recording) {
        const sph::Particles start = sph::make_particles(sc);
        spacetime.record(start, 0.0);
        film.record(start, 0.0);
    }
    sph::Run run;
    try {
        run = sph::run_scene(sc, at_output, after_step);
        check_finite(run, ex);
    } catch (const NotFinite& e) {
        progress.finish();
        std::fprintf(stderr, "sph: %s: %s: nothing more written (report it: the scene's checks should have refused this)\n",
                     sc.name.c_str(), e.what());
        return 3;
    }
    progress.finish();

    const std::string note = run.stopped ? " (last good state)" : "";
    if (run.stopped && !out_dir.empty()) {
        const std::string tag = sph::printf_string("t%.9g", run.t);
        sph::write_snapshot_csv(stem + "_" + tag + "_last_good.csv", run.p, run.v, ex, run.t);
        four_panels(sc, run, ex, stem + "_" + tag + "_last_good.png", note);
    }
    if (!csv.empty()) sph::write_snapshot_csv(csv, run.p, run.v, ex, run.t);
    if (!png.empty()) {
        const std::optional<Reference> thin = ref ? std::optional(drawn(*ref)) : std::nullopt;
        four_panels(sc, run, ex, png, note, thin ? &*thin : nullptr);
    }
    if (recording) {
        plot::Figure fig(1200, 820);
        fig.metadata = {{"Scene", sc.name}, {"Source", sc.source}};
        auto& panel = fig.add_panel(sc.name + ": density in space and time", "x", "t");
        panel.heatmap = spacetime.finish();
        plot::save_png(fig, stem + "_spacetime.png");
        film.save(stem + "_animation.png", {{"Scene", sc.name}, {"Source", sc.source}});
    }

    const long boundary = long(run.p.size() - run.p.real_count());
    std::string line = sph::printf_string(
        "sph: %s: %ld particles modelled (%ld real + %ld %s), %ld steps, %.3f s", sc.name.c_str(), long(run.p.size()),
        long(run.p.real_count()), boundary, sc.model.boundary == sph::Boundary::fixed ? "boundary" : "ghost", run.steps,
        run.seconds);
    if (ex) {
        const auto [lo, hi] = sph::error_window(sc, run.t);
        const double window = sph::l1_density_error(run.p, *ex, run.t, lo, hi),
                     tube = sph::l1_density_error(run.p, *ex, run.t, -1e300, 1e300);
        if (!(std::isfinite(window) && std::isfinite(tube))) {
            std::fprintf(stderr, "sph: %s: the L1 error is not finite (%g, %g)\n", sc.name.c_str(), window, tube);
            return 3;
        }
        line += sph::printf_string(", L1(rho) = %.4g on [%.4g, %.4g], %.4g over the tube", window, lo, hi, tube);
    } else {
        line += ", no exact solution";
    }
    std::printf("%s\n", line.c_str());
    if (run.stopped) {
        std::fprintf(stderr, "sph: %s: %s\n", sc.name.c_str(), run.stopped->c_str());
        return 3;
    }
    return 0;
}

int dispatch(int argc, char** argv) {
    CLI::App app{"sph: a shock tube of your choice, solved with smoothed particle hydrodynamics.\n"
                 "A scene is a preset name (see `sph list`) or a TOML file; scenes/README.md documents its keys.\n"
                 "Examples:\n"
                 "  sph run                           the worksheet's tube, summary only\n"
                 "  sph run sod --png sod.png         Sod's tube, final state as a figure\n"
                 "  sph run blast_waves --out runs/   every output time, a space-time image and an animation\n"
                 "  sph run my.toml --set physics.alpha=0.5 --n 400",
                 "sph"};
    app.require_subcommand(1);
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return std::string("sph: error: ") + e.what() + " (see sph --help)\n";
    });

    auto* run = app.add_subcommand("run", "run a scene to its end time and print a one-line summary");
    std::string scene = "worksheet", out_dir, csv, png, reference;
    int n = 0;
    double t_end = 0.0;
    std::vector<std::string> sets;
    bool quiet = false, yes = false;
    run->add_option("SCENE", scene, "a preset name or the path of a .toml scene file (default: worksheet)");
    auto* n_opt = run->add_option("--n", n, "particles over the domain (overrides the scene's n)");
    auto* t_opt = run->add_option("--t-end", t_end, "end time (overrides t_end; later outputs are dropped)");
    auto* out_opt = run->add_option("--out", out_dir, "folder for every output time's CSV and PNG, the space-time image and the animation (NAME_animation.png)");
    auto* csv_opt = run->add_option("--csv", csv, "the final snapshot as CSV (x, rho, v, eps, P, h, m, exact values)");
    auto* png_opt = run->add_option("--png", png, "the final state as a four-panel figure (rho, v, P, eps)");
    auto* reference_opt = run->add_option("--reference", reference,
                    "a CSV of another run (sph run --csv: x, rho, v, P, eps) drawn on --png's figure as a line, e.g. a converged high-N run");
    run->add_option("--set", sets, "override a scene key, e.g. --set physics.alpha=0.5 (repeatable)");
    run->add_flag("--quiet", quiet, "no progress bar, no estimate of the run's length");
    run->add_flag("--yes", yes,
                  "run even past the limits on a run's files, bytes and estimated time (scenes/README.md, Limits)");
    int threads = 1;
    run->add_option("--threads", threads, "OpenMP threads for the step (default 1; same results for any number)")
        ->check(CLI::Range(1, 256));

    auto* list = app.add_subcommand("list", "list the preset scenes");

    auto* compare = app.add_subcommand("compare", "the L1 distance of two runs' densities (CSVs of sph run --csv), over the x both cover");
    std::string compare_a, compare_b;
    compare->add_option("A", compare_a, "a CSV of sph run --csv")->required();
    compare->add_option("B", compare_b, "another")->required();

    auto* bench = app.add_subcommand("bench", "speed against error on the worksheet problem (writes speed_vs_error.*)");
    bool quick = false;
    std::string bench_out = SPH_BENCH_DIR;
    bench->add_flag("--quick", quick, "N up to 4000 instead of 64000 (under a minute instead of about 25)");
    bench->add_option("--out", bench_out,
                      "folder for speed_vs_error.{png,csv,md} (default: build/bench; the committed report: --out figures)");
    bool replot = false;
    bench->add_flag("--replot", replot, "only redraw speed_vs_error.png from the CSV in --out (no measuring)");

    auto* hard = app.add_subcommand("report", "the hard cases: every preset with the default physics, the worksheet's scheme and Godunov SPH (writes hard_cases.*)");
    std::string report_out = SPH_BENCH_DIR;
    hard->add_option("--out", report_out,
                     "folder for hard_cases.{md,csv,png} (default: build/bench; the committed report: --out figures)");
    std::vector<std::string> report_sets;
    hard->add_option("--set", report_sets,
                     "change the default physics' column, e.g. --set physics.conductivity=0 (repeatable)");
    int report_n = 0;
    auto* report_n_opt = hard->add_option("--n", report_n, "particles for every preset instead of its own N (a quick look)");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int status = app.exit(e);
        return status == 0 ? 0 : 2;
    }

    if (bench->parsed())
        return exit_status_of([&] {
            check_writable_dir("--out", bench_out);
            if (replot) {
                try {
                    return sph_cli::replot(bench_out);
                } catch (const std::runtime_error& e) {   // a missing or broken CSV: bad input
                    throw BadInput(e.what());
                }
            }
            fs::create_directories(bench_out);
            return sph_cli::bench(quick, bench_out);
        });
    if (hard->parsed())
        return exit_status_of([&] {
            check_writable_dir("--out", report_out);
            return sph_cli::report(report_out, report_sets,   // creates the folder once the scenes load
                                   *report_n_opt ? std::optional<int>(report_n) : std::nullopt);
        });
    if (compare->parsed()) return exit_status_of([&] { return compare_command(compare_a, compare_b); });
    if (list->parsed()) {
        for (const auto& [name, description] : sph::list_presets())
            std::printf("%-22s %s\n", sph::printable(name).c_str(), sph::printable(description).c_str());
        return 0;
    }
    return exit_status_of([&] {
        sph::SceneOverrides overrides;
        if (*n_opt) overrides.n = n;
        if (*t_opt) overrides.t_end = t_end;
        overrides.set = sets;
        RunFlags flags;
        const auto given = [](CLI::Option* o, const std::string& v) { return *o ? std::optional(v) : std::nullopt; };
        flags.out_dir = given(out_opt, out_dir);
        flags.csv = given(csv_opt, csv);
        flags.png = given(png_opt, png);
        flags.reference = given(reference_opt, reference);
        flags.quiet = quiet;
        flags.yes = yes;
        flags.threads = threads;
        return run_command(scene, overrides, flags);
    });
}

}  // namespace

int sph_main(int argc, char** argv) {
    sph::remove_temporaries_on_signals();
    // A reader that has gone (sph list | head -0) is a failed write like any
    // other, said below with exit status 1, not a death by SIGPIPE.
    ::signal(SIGPIPE, SIG_IGN);
    int status = dispatch(argc, argv);
    // What was printed must have reached standard output: a full disk or a
    // closed pipe behind it is an error, not a silent success.
    errno = 0;
    std::cout.flush();   // (synchronised with stdio: this flushes stdout too)
    const bool flushed = std::fflush(stdout) == 0;
    const int e = errno;
    if (!flushed || std::ferror(stdout) || !std::cout) {
        std::fprintf(stderr, "sph: error: cannot write to standard output%s%s\n", e ? ": " : "", e ? std::strerror(e) : "");
        std::clearerr(stdout);
        if (status == 0) status = 1;
    }
    return status;
}

}  // namespace sph_cli
