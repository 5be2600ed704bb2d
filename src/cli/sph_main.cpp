// The `sph` command: any shock tube from a scene file, with the lessons' solver.
//
//   sph run [SCENE] [--n N] [--t-end T] [--out DIR] [--csv FILE] [--png FILE]
//           [--reference FILE] [--set KEY=VALUE]... [--quiet] [--yes]
//   sph list
//   sph physics [SCENE] [--set KEY=VALUE]...
//   sph compare A.csv B.csv
//
// Exit status: 0 done; 2 bad input (nothing written); 3 the flow broke down
// (the last good state written where outputs were asked for); 1 anything
// else, a failed write to standard output among them.
//
// This file is the wiring: the command line parsed, each subcommand handed
// to its own file (run.cpp, compare.cpp, bench.cpp, report.cpp), and their
// errors and a failed standard output turned into the exit status.
#include <CLI/CLI.hpp>
#include <signal.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "bad_input.hpp"
#include "bench.hpp"
#include "compare.hpp"
#include "paths.hpp"
#include "report.hpp"
#include "run.hpp"
#include "sph_main.hpp"
#include "io/atomic_file.hpp"
#include "io/text.hpp"
#include "scene/physics_keys.hpp"
#include "scene/scene.hpp"

namespace fs = std::filesystem;

namespace sph_cli {
namespace {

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
    auto* t_opt = run->add_option("--t-end", t_end, "end the run at T, on the scene's own tube (its later output times are cut)");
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

    auto* physics = app.add_subcommand(
        "physics", "print the model a scene runs with: gamma, boundary and every [physics] key, as scene lines");
    std::string physics_scene = "worksheet";
    std::vector<std::string> physics_sets;
    physics->add_option("SCENE", physics_scene, "a preset name or the path of a .toml scene file (default: worksheet)");
    physics->add_option("--set", physics_sets, "override a scene key first, as sph run does (repeatable)");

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

    auto* hard = app.add_subcommand("report", "the hard cases: every preset with the default physics, the worksheet's scheme, Godunov SPH and pressure-energy SPH (writes hard_cases.*)");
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
    if (physics->parsed())
        return exit_status_of([&] {
            // Every key of the model's scheme, defaults and all: what a scene
            // that says little (scheme = "gsph" alone) really runs with.
            const sph::Scene sc = sph::load_scene(physics_scene, {.set = physics_sets});
            std::printf("# %s: the model it runs with (scenes/README.md says what each key does)\n%s",
                        sph::printable(sc.source).c_str(), sph::model_toml(sc.model).c_str());
            return 0;
        });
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
