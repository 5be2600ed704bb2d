// `sph run` (run.hpp).
#include "run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <utility>
#include <vector>

#include "bad_input.hpp"
#include "course/figures.hpp"
#include "io/atomic_file.hpp"
#include "io/text.hpp"
#include "panels.hpp"
#include "paths.hpp"
#include "plot/figure.hpp"
#include "progress.hpp"
#include "reference.hpp"
#include "scene/limits.hpp"
#include "scene/scene_run.hpp"
#include "spacetime.hpp"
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
// the presets' rows are shorter), a figure or the space-time image as 1 MiB
// and the animation as 4 MiB (each above the largest the course commits, in
// figures/).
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

// What --out will not write because --t-end ends the run before them:
// "; --t-end 0.05 ends the run before the scene's output times 0.1 and
// 0.2, which are not written" (said with --out only: without it the
// output times write nothing).
std::string cut_outputs_text(const sph::Scene& sc, bool out) {
    const std::vector<double>& cut = sc.outputs_cut;
    if (!out || cut.empty()) return "";
    const std::string times = cut.size() == 1   ? sph::printf_string("time %g", cut[0])
                              : cut.size() == 2 ? sph::printf_string("times %g and %g", cut[0], cut[1])
                                                : sph::printf_string("%zu output times from %g to %g", cut.size(), cut.front(), cut.back());
    return sph::printf_string("; --t-end %g ends the run before the scene's %s%s, which %s not written", sc.t_end,
                              cut.size() > 2 ? "" : "output ", times.c_str(), cut.size() == 1 ? "is" : "are");
}

}  // namespace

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
    // (scene/limits.hpp; scenes/README.md gives them): its files and bytes
    // now, its time once its first steps are timed (sph::RunTimer). Until
    // then nothing is written or created, so that a run refused for its
    // time leaves nothing behind either.
    const OutputPlan plan = plan_outputs(sc, !out_dir.empty(), !csv.empty(), !png.empty());
    const std::string unless = " without --yes (scenes/README.md, Limits)";
    if (!flags.yes) {
        if (plan.files > sph::max_files_without_yes)
            throw BadInput("the run would write " + std::to_string(plan.files) + " files, more than the " +
                           std::to_string(sph::max_files_without_yes) + unless);
        if (plan.bytes > sph::max_bytes_without_yes)
            throw BadInput("the run would write about " + bytes_text(plan.bytes) + ", more than the " +
                           bytes_text(sph::max_bytes_without_yes) + unless);
    }

    const auto exact = sph::exact_solution(sc);
    const sph::ExactRiemann* ex = exact ? &*exact : nullptr;
    Progress progress(sc.t_end, !flags.quiet);
    SpaceTime spacetime(sc);
    sph::DensityFilm film(sc.name, sc.t_end, animation_frames, ex);
    const bool recording = !out_dir.empty();
    const sph::Particles start = sph::make_particles(sc);
    if (recording) {
        spacetime.record(start, 0.0);
        film.record(start, 0.0);
    }
    sph::RunTimer timer(sc, !(flags.yes && flags.quiet));   // (--yes --quiet: nothing to estimate)
    bool decided = false;
    // The time, once known: refused past the limit without --yes, else
    // printed (unless --quiet), and the folder made.
    const auto decide = [&](bool run_over) {
        decided = true;
        const sph::RunEstimate estimate = timer.estimate(run_over);
        const std::string threads = sc.model.threads == 1 ? "one thread" : std::to_string(sc.model.threads) + " threads";
        const std::string how =
            estimate.run_over ? sph::printf_string("timed: the whole run, %ld step%s", estimate.timed_steps,
                                                   estimate.timed_steps == 1 ? "" : "s")
                              : sph::printf_string("timed on its first %ld step%s%s", estimate.timed_steps,
                                                   estimate.timed_steps == 1 ? "" : "s",
                                                   estimate.pilot_n ? sph::printf_string(" and a pilot of %d particles",
                                                                                         estimate.pilot_n).c_str()
                                                                    : "");
        const std::string size = sph::printf_string(
            "about %.3g steps of %d particles (%.3g particle-steps), about %s at %.3g ns a particle-step on %s (%s)",
            estimate.steps, sc.n, estimate.particle_steps, duration_text(estimate.seconds).c_str(),
            estimate.ns_per_particle_step, threads.c_str(), how.c_str());
        if (!flags.yes && estimate.seconds > sph::max_seconds_without_yes)
            throw BadInput("the run would take " + size + ", more than the " +
                           duration_text(sph::max_seconds_without_yes) + unless +
                           (estimate.reaches_step_limit ? ", and it would stop at its step limit, physics.max_steps" : ""));
        if (!flags.quiet)
            std::fprintf(stderr, "sph: %s: %s%s; %zu file%s to write, about %s%s\n", sc.name.c_str(), size.c_str(),
                         estimate.reaches_step_limit ? " (it reaches the step limit first)" : "", plan.files,
                         plan.files == 1 ? "" : "s", bytes_text(plan.bytes).c_str(),
                         cut_outputs_text(sc, !out_dir.empty()).c_str());
        if (!out_dir.empty()) fs::create_directories(out_dir);
    };
    std::size_t output = 0;
    auto at_output = [&](const sph::Run& r) {
        if (!decided) decide(r.t >= sc.t_end);   // an output time before the time is known: decided on fewer steps
        const std::string tag = tags.at(output++);
        if (out_dir.empty()) return;
        check_finite(r, ex);
        sph::write_snapshot_csv(stem + "_" + tag + ".csv", r.p, r.v, ex, r.t);
        four_panels(sc, r, ex, stem + "_" + tag + ".png", "");
    };
    auto after_step = [&](const sph::Particles& p, double t) {
        if (!decided && timer.step_done()) decide(false);
        if (decided) progress.update(t);
        if (recording) spacetime.record(p, t), film.record(p, t);
    };
    sph::Run run;
    try {
        timer.start();
        run = sph::run_scene(sc, start, at_output, after_step);
        if (!decided) decide(true);   // a run shorter than its timing, or one that broke down first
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

}  // namespace sph_cli
