// The sph command: runs, outputs, and a clear one-line error with exit status
// 2 for every kind of bad input, with nothing written.
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "checks.hpp"
#include "commands.hpp"
#include "io/atomic_file.hpp"
#include "io/text.hpp"
#include "plot/apng.hpp"
#include "plot/figure.hpp"
#include "plot/png.hpp"
#include "scene/scene.hpp"
#include "scene/scene_run.hpp"

namespace fs = std::filesystem;

namespace {

using namespace sph::test;

// Pixels within 40 levels of a colour, in the rectangle at (x0, y0).
long count_colour(const plot::Image& image, int x0, int y0, int width, int height, plot::Rgb colour) {
    long n = 0;
    for (int y = y0; y < y0 + height; ++y)
        for (int x = x0; x < x0 + width; ++x) {
            const auto* c = image.at(x, y);
            n += std::abs(c[0] - colour.r) <= 40 && std::abs(c[1] - colour.g) <= 40 && std::abs(c[2] - colour.b) <= 40;
        }
    return n;
}


// A bad input: exit 2, one line on stderr containing `expect`, and the
// output file named by --csv neither created nor overwritten.
void check_rejected(const std::string& args, const std::string& expect) {
    const fs::path csv = work_dir() / "out.csv";
    std::ofstream(csv) << "old contents\n";
    const Result r = run_sph(args + " --csv '" + csv.string() + "'");
    INFO("sph " << args << "\nstderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find(expect) != std::string::npos);
    CHECK(slurp(csv) == "old contents\n");
}

}  // namespace

TEST_SUITE("cli") {

TEST_CASE("sph run: the worksheet by default, a one-line summary") {
    const Result r = run_sph("run --quiet");
    CHECK(r.status == 0);
    CHECK(lines(r.out) == 1);
    CHECK(r.out.find("1006 particles modelled") != std::string::npos);
    CHECK(r.out.find("475 steps") != std::string::npos);
    CHECK(r.out.find("L1(rho) = 0.00676") != std::string::npos);
    CHECK(r.err.empty());   // not a terminal: no progress bar
}

TEST_CASE("sph run --csv --png --out: the files, complete and right") {
    const fs::path dir = work_dir() / "runs";
    const Result r = run_sph("run sod --n 100 --quiet --csv sod.csv --png sod.png --out '" + dir.string() + "'");
    REQUIRE(r.status == 0);
    for (const char* f : {"sod_t0.1.csv", "sod_t0.1.png", "sod_t0.2.csv", "sod_t0.2.png", "sod_spacetime.png",
                          "sod_animation.png"})
        CHECK_MESSAGE(fs::exists(dir / f), f);
    for (const auto& e : fs::directory_iterator(work_dir()))
        CHECK_MESSAGE(e.path().filename().string().find(sph::temporary_prefix("")) == std::string::npos, e.path());   // no leftovers

    // The CSV: the header, then the 100 real particles in order, each row
    // eleven finite numbers, the exact columns the exact solution at the
    // particle (%.9g: 1e-8 relative), and the density's mean distance from
    // it the L1 error that the summary line prints (4 figures).
    const auto rows = read_csv(work_dir() / "sod.csv");
    REQUIRE(rows.header == "x,rho,v,eps,P,h,m,rho_exact,v_exact,P_exact,eps_exact");
    REQUIRE(rows.values.size() == 100);
    const sph::Scene sc = sph::load_scene("sod", {.n = 100});
    const auto exact = sph::exact_solution(sc);
    REQUIRE(exact.has_value());
    double sum = 0.0, previous_x = -1e300;
    for (const auto& row : rows.values) {
        REQUIRE(row.size() == 11);
        for (double v : row) REQUIRE(std::isfinite(v));
        CHECK(row[0] > previous_x);
        previous_x = row[0];
        CHECK(row[1] > 0.0);
        const sph::ExactSample e = exact->sample(row[0], 0.2);
        CHECK_RELATIVE(row[7], e.rho, 1e-8);
        CHECK_RELATIVE(row[9], e.p, 1e-8);
        sum += std::abs(row[1] - row[7]);
    }
    const auto over_the_tube = r.out.find("over the tube");
    REQUIRE(over_the_tube != std::string::npos);
    const double printed = std::stod(r.out.substr(r.out.rfind(", ", over_the_tube) + 2));
    CHECK_RELATIVE(sum / 100.0, printed, 5e-4);

    // The figure: four panels of the final state, the scene and its file in
    // the text (no folder of this machine), particles and the exact curve
    // drawn in each panel, and the same picture as the last output time's.
    plot::PngText text;
    const plot::Image png = plot::read_png(work_dir() / "sod.png", &text);
    CHECK(png.width == 1400);
    CHECK(png.height == 1100);
    CHECK(text["Scene"] == "sod");
    CHECK(text["Source"] == "scenes/sod.toml");
    for (int panel = 0; panel < 4; ++panel) {
        const int x0 = (panel % 2) * png.width / 2, y0 = (panel / 2) * png.height / 2;
        CAPTURE(panel);
        CHECK(count_colour(png, x0, y0, png.width / 2, png.height / 2, plot::blue) > 200);    // the particles
        CHECK(count_colour(png, x0, y0, png.width / 2, png.height / 2, plot::black) > 500);   // axes, text, the exact curve
    }
    CHECK(plot::read_png(dir / "sod_t0.2.png").rgb == png.rgb);
    CHECK(plot::read_png(dir / "sod_t0.1.png").rgb != png.rgb);
    // The space-time image: the density's colour map fills its plot.
    const plot::Image spacetime = plot::read_png(dir / "sod_spacetime.png");
    CHECK(spacetime.width == 1200);
    CHECK(spacetime.height == 820);
    CHECK(count_colour(spacetime, 0, 0, spacetime.width, spacetime.height, plot::viridis(0.0)) > 2000);
    CHECK(count_colour(spacetime, 0, 0, spacetime.width, spacetime.height, plot::viridis(1.0)) > 2000);
    // The animation: a frame at t = 0 and then one at each step that
    // reaches the next of 60 frame times (at n = 100 a step is longer than
    // the 0.2 / 60 between frames, so some are passed over), the tube
    // changing from the first to the last, particles and the exact curve in
    // each, the last frame held 1.5 s.
    std::vector<int> delays;
    const auto frames = plot::read_apng(dir / "sod_animation.png", &delays);
    CHECK(frames.size() >= 20);
    CHECK(frames.size() <= 61);
    CHECK(frames.front().rgb != frames.back().rgb);
    for (const auto& f : frames) {
        CHECK(count_colour(f, 0, 0, f.width, f.height, plot::blue) > 100);
        CHECK(count_colour(f, 0, 0, f.width, f.height, plot::black) > 500);
    }
    CHECK(delays.back() == 1500);
    plot::PngText film_text;
    plot::read_png(dir / "sod_animation.png", &film_text);
    CHECK(film_text["Source"] == "scenes/sod.toml");
}

// The number before " steps" in a summary line.
long steps_of(const std::string& summary) {
    const auto at = summary.find(" steps");
    REQUIRE(at != std::string::npos);
    return std::stol(summary.substr(summary.rfind(' ', at - 1) + 1));
}

TEST_CASE("sph run --t-end with an outputs list: the run ends at t_end on the scene's own tube") {
    // A project check (issue 42, item 14). Sod has outputs [0.1, 0.2] and
    // the "auto" domain: --t-end 0.001 once sized the tube for t = 0.001,
    // 200 times smaller, and so ran the whole run again scaled down (the
    // same 2284 steps and L1 on a window of the small tube). Now the tube
    // is the scene's and the run stops early.
    const Result full = run_sph("run sod --n 800 --quiet");
    REQUIRE(full.status == 0);
    const fs::path dir = work_dir() / "cut";
    const Result cut = run_sph("run sod --n 800 --t-end 0.001 --csv sod_cut.csv --out '" + dir.string() + "'");
    REQUIRE(cut.status == 0);
    INFO("full: " << full.out << "cut: " << cut.out << cut.err);
    // 1/200 of the time: about 1/200 of the steps (the first steps, before
    // the shock forms, are longer); a factor 20 leaves room for that and
    // fails the whole run again.
    CHECK(steps_of(cut.out) * 20 < steps_of(full.out));
    // The same tube, at rest at its ends: the same window.
    const auto window = [](const std::string& out) { return out.substr(out.find(" on ["), out.find(']') - out.find(" on [")); };
    CHECK(window(cut.out) == window(full.out));
    // The CSV: particles over the whole tube (sod's auto domain is about
    // [-0.28, 0.39]), and its exact columns the solution at t = 0.001 (at
    // t = 0.2 the gas at x = 0.01 is behind the shock, at 0.001 ahead of it).
    const auto rows = read_csv(work_dir() / "sod_cut.csv");
    REQUIRE(rows.values.size() == 800);
    CHECK(rows.values.front()[0] < -0.2);
    CHECK(rows.values.back()[0] > 0.3);
    const sph::Scene sc = sph::load_scene("sod", {.n = 800, .t_end = 0.001});
    const auto exact = sph::exact_solution(sc);
    REQUIRE(exact.has_value());
    CHECK(exact->sample(0.01, 0.001).rho == doctest::Approx(0.125));
    CHECK(exact->sample(0.01, 0.2).rho > 0.2);
    double sum = 0.0;
    for (const auto& row : rows.values) {
        CHECK_RELATIVE(row[7], exact->sample(row[0], 0.001).rho, 1e-8);
        sum += std::abs(row[1] - row[7]);
    }
    // ... and the L1 the summary prints is that state's against it (4 figures).
    const auto over_the_tube = cut.out.find("over the tube");
    REQUIRE(over_the_tube != std::string::npos);
    CHECK_RELATIVE(sum / 800.0, std::stod(cut.out.substr(cut.out.rfind(", ", over_the_tube) + 2)), 5e-4);
    // --out writes t_end's state only, and says which output times it cuts.
    CHECK(fs::exists(dir / "sod_t0.001.csv"));
    CHECK(fs::exists(dir / "sod_t0.001.png"));
    for (const char* f : {"sod_t0.1.csv", "sod_t0.1.png", "sod_t0.2.csv", "sod_t0.2.png"}) CHECK_MESSAGE(!fs::exists(dir / f), f);
    CHECK(lines(cut.err) == 1);
    CHECK(cut.err.find("; --t-end 0.001 ends the run before the scene's output times 0.1 and 0.2, which are not written\n") !=
          std::string::npos);
    // Every output time after t_end (the worksheet's 0.025 to 0.2): the run
    // still ends at t_end; without --out there is nothing to say.
    const Result before_all = run_sph("run --n 64 --t-end 0.01");
    CHECK(before_all.status == 0);
    CHECK(before_all.err.find("ends the run before") == std::string::npos);
    // --set t_end is another scene: its own tube, its outputs checked against it.
    CHECK(run_sph("run sod --quiet --set t_end=0.05").err.find("outputs: 0.1 is outside (0, t_end = 0.05]") != std::string::npos);
}

TEST_CASE("sph run --reference: another run drawn on the figure, under the particles") {
    // A run at N = 400 as the reference of one at N = 100: its line (orange)
    // in each of the four panels, its file named (without a folder) in the
    // legend's text chunk.
    REQUIRE(run_sph("run sod --n 400 --quiet --csv ref400.csv").status == 0);
    const Result r = run_sph("run sod --n 100 --quiet --png with_ref.png --reference ref400.csv");
    REQUIRE(r.status == 0);
    plot::PngText text;
    const plot::Image png = plot::read_png(work_dir() / "with_ref.png", &text);
    CHECK(text["Reference"] == "reference: ref400.csv");
    for (int panel = 0; panel < 4; ++panel) {
        const int x0 = (panel % 2) * png.width / 2, y0 = (panel / 2) * png.height / 2;
        CAPTURE(panel);
        CHECK(count_colour(png, x0, y0, png.width / 2, png.height / 2, plot::orange) > 200);
    }
    REQUIRE(run_sph("run sod --n 100 --quiet --png without.png").status == 0);
    CHECK(count_colour(plot::read_png(work_dir() / "without.png"), 0, 0, png.width, png.height, plot::orange) == 0);
}

TEST_CASE("sph run --reference of more rows than a figure shows: thinned for drawing, its extremes kept") {
    // 100 000 rows of rho = 1 over Sod's tube, and the same with one row at
    // rho = 2: drawn from a few thousand rows (a million cost the renderer a
    // great deal of memory), the spike must still be there: a column of the
    // density panel with orange in over 50 of its pixels (the peak rises
    // about 150 on its axis of 1 to 2), where the flat line and the legend's
    // sample, 4 pixels wide, give no column more than 20.
    for (const bool spike : {false, true}) {
        std::ofstream out(work_dir() / (spike ? "ref_spike.csv" : "ref_flat.csv"));
        out << "x,rho\n";
        for (int k = 0; k < 100000; ++k) out << -0.5 + (k + 0.5) * 1e-5 << "," << (spike && k == 61234 ? 2 : 1) << "\n";
    }
    int tallest[2];
    for (const bool spike : {false, true}) {
        const std::string name = spike ? "spike" : "flat";
        const Result r = run_sph("run sod --n 100 --quiet --png ref_" + name + ".png --reference ref_" + name + ".csv");
        REQUIRE(r.status == 0);
        const plot::Image png = plot::read_png(work_dir() / ("ref_" + name + ".png"));
        tallest[spike] = 0;
        for (int x = 0; x < png.width / 2; ++x)   // the density panel, column by column
            tallest[spike] = std::max(tallest[spike], int(count_colour(png, x, 0, 1, png.height / 2, plot::orange)));
    }
    MESSAGE("the most orange pixels in a column, flat: " << tallest[0] << ", with the spike: " << tallest[1]);
    CHECK(tallest[0] >= 3);   // the line is drawn
    CHECK(tallest[0] <= 20);
    CHECK(tallest[1] > 50);
}

TEST_CASE("sph compare: the L1 distance of two runs' densities over the x both cover") {
    // rho = x on [0, 1] against rho = 0 on [0, 2]: the mean of x over the
    // common [0, 1], 1/2 (the midpoint rule is exact for a linear function);
    // against itself, 0.
    std::ofstream(work_dir() / "ramp.csv") << "x,rho\n0,0\n0.5,0.5\n1,1\n";
    std::ofstream(work_dir() / "zero.csv") << "x,v,rho\n0,7,0\n2,7,0\n";
    Result r = run_sph("compare ramp.csv zero.csv");
    CHECK(r.status == 0);
    CHECK(r.out == "sph compare: L1(rho) = 0.5 between ramp.csv (3 rows) and zero.csv (2 rows), over [0, 1]\n");
    r = run_sph("compare ramp.csv ramp.csv");
    CHECK(r.out.find("L1(rho) = 0 between") != std::string::npos);
    r = run_sph("compare ramp.csv missing.csv");
    CHECK(r.status == 2);
    CHECK(r.err == "sph: error: compare missing.csv: missing.csv: no such CSV file\n");
}

TEST_CASE("sph run FILE --set: a user's scene, overridden") {
    const std::string file = scene_with("user", "n = 1000", "n = 64");
    const Result r = run_sph("run '" + file + "' --set physics.alpha=0.5 --set physics.cfl=0.2 --t-end 0.05 --quiet --png user.png");
    CHECK(r.status == 0);
    CHECK(r.out.find("64 real") != std::string::npos);
    // The figure names the scene file, without its folder (here an absolute path).
    plot::PngText text;
    plot::read_png(work_dir() / "user.png", &text);
    CHECK(text["Source"] == "user.toml");
}

TEST_CASE("sph list and sph --help") {
    const Result l = run_sph("list");
    CHECK(l.status == 0);
    CHECK(lines(l.out) == 11);
    for (const char* name : {"worksheet", "sod", "strong_shock", "near_vacuum", "colliding_shocks", "colliding_flows",
                             "blast_waves", "leblanc", "stationary_contact", "worksheet_accurate", "worksheet_godunov"})
        CHECK_MESSAGE(l.out.find(name) != std::string::npos, name);
    const Result h = run_sph("--help");
    CHECK(h.status == 0);
    CHECK(h.out.find("run") != std::string::npos);
    CHECK(h.out.find("Examples") != std::string::npos);
}

TEST_CASE("sph physics: the whole model a scene runs with, as the keys that give it") {
    // Guards the project: what the user is told is what runs. Godunov SPH
    // alone keeps the scenes' h and step (not worksheet_godunov's), and no
    // key of the other scheme is printed.
    const Result g = run_sph("physics sod --set 'physics={scheme=\"gsph\"}'");
    CHECK(g.status == 0);
    for (const char* line : {"scheme = \"gsph\"\n", "riemann = \"exact\"\n", "order = 2\n", "sph_in_rarefactions = false\n",
                             "smoothing = \"grad_h\"\n", "cfl = 0.25\n", "boundary = \"fixed\"\n"})
        CHECK_MESSAGE(g.out.find(line) != std::string::npos, line);
    CHECK(g.out.find("alpha") == std::string::npos);
    const Result w = run_sph("physics worksheet_godunov");
    CHECK(w.status == 0);
    CHECK(w.out.find("smoothing = \"adaptive\"\n") != std::string::npos);
    CHECK(w.out.find("cfl = 0.15\n") != std::string::npos);
    const Result d = run_sph("physics");   // the worksheet: its own scheme, every SPH key
    CHECK(d.out.find("alpha = 1.0\nbeta = 2.0\n") != std::string::npos);
    CHECK(d.out.find("riemann") == std::string::npos);
    const Result bad = run_sph("physics sod --set physics.alhpa=1");
    CHECK(bad.status == 2);
    CHECK(bad.out.empty());
    CHECK(bad.err.find("did you mean 'physics.alpha'") != std::string::npos);
}

TEST_CASE("a run that breaks down: exit 3, a diagnosis, the last good state written") {
    // Lesson 03's failure: the worksheet without viscosity.
    const Result r = run_sph("run --set physics.alpha=0 --set physics.beta=0 --quiet --csv last.csv");
    CHECK(r.status == 3);
    CHECK(r.err.find("broke down") != std::string::npos);
    CHECK(r.err.find("crossed") != std::string::npos);
    CHECK(r.err.find("try") != std::string::npos);   // a remedy
    CHECK(lines(slurp(work_dir() / "last.csv")) == 1001);
}

TEST_CASE("a run never hangs: the step limit stops it") {
    const Result r = run_sph("run --set physics.max_steps=50 --quiet");
    CHECK(r.status == 3);
    CHECK(r.err.find("step limit") != std::string::npos);
}

TEST_CASE("bad input: one line, exit 2, nothing written") {
    check_rejected("run '" + scene_with("malformed", "gamma = 1.4", "gamma = = 1.4") + "'", "malformed.toml:4: malformed TOML");
    check_rejected("run '" + scene_with("unknown", "gamma = 1.4", "gamma = 1.4\ngamm = 1.4") + "'", "did you mean 'gamma'");
    check_rejected("run '" + scene_with("unknown2", "cfl = 0.25", "cfll = 0.25") + "'", "did you mean 'physics.cfl'");
    check_rejected("run '" + scene_with("missing", "gamma = 1.4", "") + "'", "gamma: missing");
    check_rejected("run '" + scene_with("type", "gamma = 1.4", "gamma = \"air\"") + "'", "gamma: expected a number, got string");
    check_rejected("run '" + scene_with("rho", "rho = 0.25", "rho = -0.25") + "'", "right.rho: must be in [1e-12, 1e+12], got -0.25");
    check_rejected("run '" + scene_with("eps", "eps = 2.5", "eps = -2.5") + "'", "left.eps: must be in [1e-12, 1e+12], got -2.5");
    check_rejected("run '" + scene_with("P", "eps = 2.5", "P = -1") + "'", "left.P: must be in [1e-12, 1e+12], got -1");
    check_rejected("run '" + scene_with("both", "eps = 2.5", "eps = 2.5, P = 1") + "'", "give P or eps, not both");
    check_rejected("run '" + scene_with("gamma", "gamma = 1.4", "gamma = 1.0") + "'", "gamma: must be in [1.01, 10], got 1");
    check_rejected("run '" + scene_with("small", "n = 1000", "n = 15") + "'", "n: must be in [16, 1000000]");
    check_rejected("run '" + scene_with("large", "n = 1000", "n = 1000001") + "'", "n: must be in [16, 1000000]");
    check_rejected("run '" + scene_with("tend", "t_end = 0.2", "t_end = 0") + "'", "t_end: must be a finite number in (0, 1e+06], got 0");
    check_rejected("run '" + scene_with("output", "0.127, 0.2]", "0.127, 0.3]") + "'", "outputs: 0.3 is outside (0, t_end = 0.2]");
    check_rejected("run '" + scene_with("output0", "[0.025,", "[0.0,") + "'", "outputs: 0 is outside");
    check_rejected("run '" + scene_with("cfl", "cfl = 0.25", "cfl = 1.5") + "'", "physics.cfl: must be in (0, 1]");
    check_rejected("run '" + scene_with("cfl0", "cfl = 0.25", "cfl = 0") + "'", "physics.cfl: must be in (0, 1]");
    check_rejected("run '" + scene_with("domain", "[-0.5, 0.5]", "[0.5, -0.5]") + "'", "domain: x_min must be < x_max");
    check_rejected("run '" + scene_with("x0", "x0 = 0.0", "x0 = 0.7") + "'", "x0: must lie inside the domain");
    check_rejected("run '" + scene_with("nan", "gamma = 1.4", "gamma = nan") + "'", "gamma: expected a finite number");
    check_rejected("run '" + scene_with("inf", "rho = 1.0", "rho = inf") + "'", "left.rho: expected a finite number");
    check_rejected("run '" + scene_with("layout", "\"equal_spacing\"", "\"equal\"") + "'", "layout: \"equal\" is not one of");
    check_rejected("run woksheet", "unknown preset 'woksheet' (did you mean 'worksheet'?)");
    check_rejected("run no/such/file.toml", "no/such/file.toml: no such scene file");
    check_rejected("run --set physics.alpha", "--set physics.alpha: expected KEY=VALUE");
    check_rejected("run --set physics.alhpa=1", "did you mean 'physics.alpha'");
    check_rejected("run --set physics.cfl=2", "--set physics.cfl=2: physics.cfl: must be in (0, 1]");
    check_rejected("run --n 8", "--n: must be in [16, 1000000]");
    check_rejected("run --t-end -1", "--t-end: must be a finite number in (0, 1e+06], got -1");
    check_rejected("run --png /no/such/dir/x.png", "--png /no/such/dir/x.png: no such directory");
    check_rejected("run --bogus", "sph: error: The following argument was not expected: --bogus");
}

TEST_CASE("bad input: an unwritable output folder") {
    // /proc takes no new files, even from root.
    check_rejected("run --png /proc/sph_figure.png", "--png /proc/sph_figure.png: cannot write in /proc");
    check_rejected("run --out /proc/sph_runs", "--out /proc/sph_runs: cannot write in /proc");
    // A --csv that names a folder is refused whoever runs it.
    const Result r = run_sph("run --csv '" + work_dir().string() + "'");
    CHECK(r.status == 2);
    CHECK(r.err.find("is a directory") != std::string::npos);
}

TEST_CASE("sph bench --replot: the figure from the CSV, and a broken CSV is bad input") {
    const fs::path dir = work_dir() / "bench";
    fs::create_directories(dir);
    const fs::path csv = dir / "speed_vs_error.csv", png = dir / "speed_vs_error.png";
    const std::string header =
        "variant,N,steps,wall_median_s,wall_min_s,wall_max_s,ns_per_particle_step,L1_window,L1_tube,order\n";
    std::ofstream(csv) << header << "\"fixed h = 2 dx (the worksheet's)\",125,61,0.0001,0.0001,0.0002,11.0,0.0149,0.0119,\n"
                       << "\"fixed h = 2 dx (the worksheet's)\",250,120,0.0004,0.0003,0.0005,10.1,0.0099,0.0079,0.59\n";
    const Result good = run_sph("bench --replot --out '" + dir.string() + "'");
    CHECK(good.status == 0);
    // The figure: its size, and the variant's line and markers in its colour.
    const plot::Image figure = plot::read_png(png);
    CHECK(figure.width == 1200);
    CHECK(figure.height == 820);
    CHECK(count_colour(figure, 0, 0, figure.width, figure.height, plot::vermilion) > 100);
    // One row cut short: exit 2, the file and line named, the figure untouched.
    std::ofstream(csv) << header << "\"fixed h = 2 dx (the worksheet's)\",125,61\n";
    const auto before = fs::last_write_time(png);
    const Result bad = run_sph("bench --replot --out '" + dir.string() + "'");
    INFO("stderr: " << bad.err);
    CHECK(bad.status == 2);
    CHECK(lines(bad.err) == 1);
    CHECK(bad.err.find("speed_vs_error.csv:2") != std::string::npos);
    CHECK(fs::last_write_time(png) == before);
}

TEST_CASE("the committed figures name no folder of the machine that made them") {
    // Their text chunks go into the repository: a path of this machine would
    // make every regenerated figure differ on another checkout.
    int figures = 0;
    for (const auto& e : fs::directory_iterator(SPH_FIGURES_DIR)) {
        if (e.path().extension() != ".png") continue;
        ++figures;
        plot::PngText text;
        plot::read_png(e.path(), &text);
        for (const auto& [key, value] : text) {
            CAPTURE(e.path().filename().string());
            CAPTURE(key);
            CHECK(value.find(SPH_SOURCE_DIR) == std::string::npos);
            CHECK((value.empty() || value[0] != '/'));
        }
    }
    CHECK(figures > 30);
}

TEST_CASE("sph bench writes into the build tree unless told to write figures/") {
    // The committed report is a full run; a quick one must not replace it.
    const fs::path committed = fs::path(SPH_FIGURES_DIR) / "speed_vs_error.png";
    const auto before = fs::last_write_time(committed);
    const Result r = run_sph("bench --replot");   // the quickest bench command: no measuring
    CHECK(fs::last_write_time(committed) == before);
    if (r.status == 0) CHECK(fs::exists(fs::path(SPH_BENCH_DIR) / "speed_vs_error.png"));
    else CHECK(r.err.find(std::string(SPH_BENCH_DIR) + "/speed_vs_error.csv") != std::string::npos);   // nothing measured there yet
}

TEST_CASE("the estimate of a run's steps, made at load, is within a factor of 2 of the steps it takes, for every preset") {
    // A project check. At N = 200 (the message prints each preset's ratio of
    // real steps to the estimate; steps and estimate change alike with N, so
    // the presets' own N give much the same ratios). The time estimate falls
    // back on this count where its pilot did not get so far (scenes/README.md,
    // Limits); a factor of 2 is enough to tell minutes from hours.
    int presets = 0;
    for (const auto& [name, description] : sph::list_presets()) {
        CAPTURE(name);
        const sph::Scene sc = sph::load_scene(name, {.n = 200});
        const sph::RunEstimate estimate = sph::estimate_run(sc);
        const sph::Run run = sph::run_scene(sc);
        REQUIRE_FALSE(run.stopped);
        const double ratio = double(run.steps) / estimate.steps;
        MESSAGE(name << ": " << run.steps << " steps, estimated " << estimate.steps << " (" << ratio << ")");
        CHECK(ratio >= 0.5);
        CHECK(ratio <= 2.0);
        CHECK_FALSE(estimate.reaches_step_limit);
        ++presets;
    }
    CHECK(presets == 11);
}

// What `sph run ARGS --yes` printed of its time: the estimate ("about X s
// at", on stderr), whether it was made before the end ("timed on its
// first K steps", not "timed: the whole run"), and the run's own time and
// steps (the summary's "S steps, T s").
struct TimedRun {
    double estimate = 0, actual = 0;
    long steps = 0;
    bool before_the_end = false;
};

TimedRun timed_run(const std::string& args) {
    const Result r = run_sph("run " + args + " --yes");
    INFO("sph run " << args << "\nstdout: " << r.out << "stderr: " << r.err);
    REQUIRE(r.status == 0);
    TimedRun t;
    const auto about = r.err.find("particle-steps), about ");
    REQUIRE(about != std::string::npos);
    std::istringstream estimate(r.err.substr(about + 23));
    std::string unit;
    estimate >> t.estimate >> unit;
    REQUIRE(unit == "s");   // (runs of seconds here: duration_text prints minutes from 120 s)
    t.before_the_end = r.err.find("(timed on its first ") != std::string::npos;
    t.steps = steps_of(r.out);
    const auto at = r.out.find(" steps, ");
    t.actual = std::stod(r.out.substr(at + 8));
    return t;
}

TEST_CASE("the estimate of a run's time is within a factor of 2 of the run, for every preset at its own N and at N = 1e5") {
    // A project check (issue 42, item 14), on the machine that runs it: the
    // estimate sph run prints against the time the run then reports. A run
    // is given an end time for about 0.4 s: long enough that the clock's
    // resolution and the scheduler's slices (milliseconds) are small
    // parts of it, short enough for 22 of them; a run under 0.25 s is made
    // up to 9 times and its middle ratio taken (one delayed by another
    // program cannot move it). A case is tried up to 3 times: another
    // program that starts or stops during a run changes its time in a way
    // no estimate made before can know, but an estimate that is wrong is
    // wrong on every try. The factor of 2 is the estimate's promise
    // (scenes/README.md, Limits).
#if defined(__SANITIZE_ADDRESS__)
    // The sanitizer build times 5 to 10 times slower code, whose pilot runs
    // out of its CPU budget sooner; the same code runs there in every other
    // sph run, and its memory is what that build checks.
    MESSAGE("skipped in the sanitizer build: a check of time, not of memory");
    return;
#endif
    constexpr double target = 0.4;
    const auto time_text = [](double t) { return sph::printf_string("%.6g", t); };
    // The case: `name` at n particles to t_end (made longer until it has 12
    // steps at least, so that its first steps are timed before its end).
    const auto check_case = [&](const std::string& name, int n, double t_end) {
        CAPTURE(name);
        CAPTURE(n);
        TimedRun last;
        for (int attempt = 0; attempt < 3;) {
            const std::string args = name + " --n " + std::to_string(n) + " --t-end " + time_text(t_end);
            CAPTURE(t_end);
            last = timed_run(args);
            if (last.steps < 12) {
                t_end *= 1.5 * 12 / double(std::max(last.steps, 1L));
                continue;
            }
            ++attempt;
            CHECK(last.before_the_end);   // else the estimate is the run's own time
            std::vector<double> ratios = {last.estimate / last.actual};
            const int more = last.actual >= 0.25 ? 0 : std::min(8, int(std::ceil(0.25 / std::max(last.actual, 1e-3))));
            for (int k = 0; k < more; ++k) {
                const TimedRun again = timed_run(args);
                ratios.push_back(again.estimate / again.actual);
            }
            std::sort(ratios.begin(), ratios.end());
            const double ratio = ratios[ratios.size() / 2];
            MESSAGE(name << " N = " << n << " t_end = " << time_text(t_end) << ": estimate " << last.estimate
                         << " s, actual " << last.actual << " s, " << last.steps << " steps; middle ratio of "
                         << ratios.size() << ": " << ratio);
            if (ratio >= 0.5 && ratio <= 2.0) return last;
        }
        FAIL_CHECK("the estimate is not within a factor of 2 of the run in 3 tries");
        return last;
    };
    int presets = 0;
    for (const auto& [name, description] : sph::list_presets()) {
        const sph::Scene sc = sph::load_scene(name);
        // At its own N: to its own t_end, or for about `target` where that
        // is longer (a tenth of the way tells, though costs grow later).
        const TimedRun tenth = timed_run(name + " --t-end " + time_text(sc.t_end / 10));
        const double t_own = sc.t_end * std::min(1.0, target / (10 * std::max(tenth.actual, 1e-3)));
        const TimedRun own = check_case(name, sc.n, t_own);
        // At N = 1e5: a run to t costs about (N / n)^2 the time of one to t at
        // n (N / n as many particles, and as many steps).
        check_case(name, 100000, t_own * target / std::max(own.actual, 1e-3) * std::pow(double(sc.n) / 1e5, 2));
        ++presets;
    }
    CHECK(presets == 11);
}

}  // TEST_SUITE
