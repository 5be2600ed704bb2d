// The hard-case measures (scene/measures.hpp) on states whose answer is
// known, and `sph report`, which runs every preset with them.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "checks.hpp"
#include "scene/measures.hpp"
#include "scene/scene.hpp"
#include "scene/scene_run.hpp"

namespace {

// A "run" of the scene whose particles carry the exact solution at time t,
// each at its own lattice position.
sph::Run exact_state(const sph::Scene& sc, const sph::ExactRiemann& exact, double t) {
    sph::Run run;
    run.p = sph::make_particles(sc);
    run.v = run.p.v;
    run.t = t;
    for (sph::Index i = run.p.first; i < run.p.last; ++i) {
        const auto e = exact.sample(run.p.x[i], t);
        run.p.rho[i] = e.rho;
        run.p.P[i] = e.p;
        run.p.eps[i] = e.eps;
        run.v[i] = run.p.v[i] = e.u;
    }
    return run;
}

sph::Index nearest(const sph::Particles& p, double x) {
    sph::Index best = p.first;
    for (sph::Index i = p.first; i < p.last; ++i)
        if (std::abs(p.x[i] - x) < std::abs(p.x[best] - x)) best = i;
    return best;
}

}  // namespace

TEST_SUITE("report") {

TEST_CASE("the measures of the exact solution are zero, and each sees its own defect") {
    const sph::Scene sc = sph::load_scene("sod", {.n = 400});
    const auto exact = sph::exact_solution(sc);
    REQUIRE(exact.has_value());
    const double t = sc.t_end;
    const sph::Run run = exact_state(sc, *exact, t);
    const sph::Measures m = sph::measure(sc, run, *exact);
    CHECK(m.L1_window == 0.0);
    CHECK(m.L1_tube == 0.0);
    CHECK(m.blip < 1e-15);            // P = p* in the star region, to round-off of p*'s own computation
    CHECK(m.eps_post_shock == 0.0);   // sampled eps over itself
    CHECK(std::isnan(m.eps_overshoot));   // Sod's eps jumps at the contact: not measured
    // The shock: rho crosses halfway between the two exact densities between
    // the two particles that straddle it, so the error is at most one
    // spacing (m/rho ahead of the shock) over the distance run.
    const double x_shock = exact->x0() + exact->waves().right_head * t;
    const sph::Index ahead = nearest(run.p, x_shock + 0.01);
    const double spacing = run.p.m[ahead] / run.p.rho[ahead];
    CHECK(std::abs(m.shock_error) <= spacing / (x_shock - exact->x0()));

    SUBCASE("a pressure 5 % high at the contact is a 5 % blip") {
        sph::Run r = run;
        const double contact = exact->x0() + exact->waves().contact * t;
        r.p.P[nearest(r.p, contact)] *= 1.05;
        CHECK_RELATIVE(sph::measure(sc, r, *exact).blip, 0.05, 1e-12);
    }
    SUBCASE("gas 3 % too hot behind the shock is +3 %") {
        sph::Run r = run;
        for (sph::Index i = r.p.first; i < r.p.last; ++i) r.p.eps[i] *= 1.03;
        CHECK_RELATIVE(sph::measure(sc, r, *exact).eps_post_shock, 0.03, 1e-12);
    }
    SUBCASE("a shock 0.01 ahead is 0.01 over the distance run, within a spacing") {
        sph::Run r = run;
        for (sph::Index i = r.p.first; i < r.p.last; ++i)
            if (r.p.x[i] > x_shock && r.p.x[i] <= x_shock + 0.01) r.p.rho[i] = exact->rho_star_right();
        const double want = 0.01 / (x_shock - exact->x0());
        CHECK(std::abs(sph::measure(sc, r, *exact).shock_error - want) <= spacing / (x_shock - exact->x0()));
    }
    SUBCASE("density 2 % high over the whole tube is an L1 of 2 % of the mean") {
        sph::Run r = run;
        for (sph::Index i = r.p.first; i < r.p.last; ++i) r.p.rho[i] *= 1.02;
        // Each particle's spacing m/rho shrinks by 1.02 alike, so the volume
        // weights keep their ratios: the L1 is 0.02 x (particle mean of
        // rho_exact) / (volume mean of rho_exact), the two means computed here.
        double sum = 0, mass = 0, volume = 0;
        long n = 0;
        for (sph::Index i = r.p.first; i < r.p.last; ++i) {
            const double re = exact->sample(r.p.x[i], t).rho;
            sum += re;
            mass += re * r.p.m[i] / r.p.rho[i];
            volume += r.p.m[i] / r.p.rho[i];
            ++n;
        }
        CHECK_RELATIVE(sph::measure(sc, r, *exact).L1_tube, 0.02 * (sum / n) / (mass / volume), 1e-12);
    }
}

TEST_CASE("eps at the centre of a near vacuum, and the gap of a paired lattice") {
    const sph::Scene sc = sph::load_scene("near_vacuum", {.n = 400});
    const auto exact = sph::exact_solution(sc);
    REQUIRE(exact.has_value());
    sph::Run run = exact_state(sc, *exact, sc.t_end);
    CHECK(std::isnan(sph::measure(sc, run, *exact).blip));   // rho*_L = rho*_R: no contact
    run.p.eps[nearest(run.p, exact->x0())] *= 1.08;
    CHECK_RELATIVE(sph::measure(sc, run, *exact).eps_overshoot, 0.08, 1e-12);

    // The lattice at t = 0 has gaps of exactly one spacing; a particle moved
    // halfway to its neighbour leaves a gap of a half.
    sph::Run start;
    start.p = sph::make_particles(sc);
    start.v = start.p.v;
    CHECK_RELATIVE(sph::smallest_gap(start), 1.0, 1e-12);
    const sph::Index k = start.p.first + 100;
    start.p.x[k] += 0.5 * (start.p.x[k + 1] - start.p.x[k]);
    CHECK_RELATIVE(sph::smallest_gap(start), 0.5, 1e-12);
}

TEST_CASE("sph report --n 100: every preset with the five schemes, the default, Godunov SPH and meshless finite mass completing every one") {
    // At n = 100 (the committed report, at each preset's own N, takes far
    // longer, the more so in the sanitizer build; figures/hard_cases.md has
    // each run's wall time).
    const auto dir = std::filesystem::temp_directory_path() / "sph_test_report";
    std::filesystem::remove_all(dir);
    const std::string command = std::string(SPH_COMMAND) + " report --n 100 --out " + dir.string() + " > /dev/null";
    REQUIRE(std::system(command.c_str()) == 0);
    std::ifstream csv(dir / "hard_cases.csv");
    std::string line;
    std::getline(csv, line);
    CHECK(line.rfind("preset,scheme,N,steps,wall_s,completed,", 0) == 0);
    std::vector<std::string> defaults, worksheets, godunovs, pressure_energies, meshless;
    while (std::getline(csv, line)) {
        std::istringstream fields(line);
        std::string preset, scheme, N, steps, wall, completed;
        std::getline(fields, preset, ',');
        std::getline(fields, scheme, ',');
        std::getline(fields, N, ',');
        std::getline(fields, steps, ',');
        std::getline(fields, wall, ',');
        std::getline(fields, completed, ',');
        CAPTURE(line);
        if (scheme == "default") {
            defaults.push_back(preset);
            CHECK(completed == "yes");   // the promise: the default physics runs every preset to t_end
        } else if (scheme == "gsph") {
            godunovs.push_back(preset);
            CHECK(completed == "yes");   // lesson 10's scheme with its defaults runs every preset too
        } else if (scheme == "pe") {
            pressure_energies.push_back(preset);   // lesson 11's: a row for every preset, whether it completes or not
        } else if (scheme == "mfm") {
            meshless.push_back(preset);
            CHECK(completed == "yes");   // lesson 12's nearest faces run every preset too
        } else {
            CHECK(scheme == "worksheet");
            worksheets.push_back(preset);
        }
    }
    const auto presets = sph::list_presets();
    REQUIRE(defaults.size() == presets.size());
    CHECK(worksheets.size() == presets.size());
    CHECK(godunovs.size() == presets.size());
    CHECK(pressure_energies.size() == presets.size());
    CHECK(meshless.size() == presets.size());
    for (std::size_t k = 0; k < presets.size(); ++k) CHECK(defaults[k] == presets[k].first);
    // ndspmhd's figures were measured at the presets' own N: not quoted for
    // another (the committed report, at those N, quotes them).
    std::ifstream md(dir / "hard_cases.md");
    std::stringstream text;
    text << md.rdbuf();
    CHECK(text.str().find("| sod | default | 100 |") != std::string::npos);
    CHECK(text.str().find("2.84e-03") == std::string::npos);
    std::ifstream committed(std::filesystem::path(SPH_SOURCE_DIR) / "figures" / "hard_cases.md");
    std::stringstream quoted;
    quoted << committed.rdbuf();
    CHECK(quoted.str().find("| sod | default | 800 |") != std::string::npos);
    CHECK(quoted.str().find("2.84e-03 / 3.0 %") != std::string::npos);
    // A PNG of the report's size: its signature, then IHDR's width and height.
    std::ifstream png(dir / "hard_cases.png", std::ios::binary);
    unsigned char head[24] = {};
    png.read(reinterpret_cast<char*>(head), 24);
    REQUIRE(png.gcount() == 24);
    CHECK(std::string(reinterpret_cast<char*>(head) + 1, 3) == "PNG");
    const auto be32 = [&](int at) { return (head[at] << 24) | (head[at + 1] << 16) | (head[at + 2] << 8) | head[at + 3]; };
    CHECK(be32(16) == 1800);
    CHECK(be32(20) == 100 + 440 * 6);   // six rows of two panels for eleven presets
    std::filesystem::remove_all(dir);
}

TEST_CASE("sph report with a bad --set: exit 2, one line naming the key, nothing created") {
    const auto dir = std::filesystem::temp_directory_path() / "sph_test_report_bad";
    std::filesystem::remove_all(dir);
    const auto err = std::filesystem::temp_directory_path() / "sph_test_report_bad.err";
    const std::string command = std::string(SPH_COMMAND) + " report --set physics.alpha=-1 --out " + dir.string() +
                                " > /dev/null 2> " + err.string();
    const int status = std::system(command.c_str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 2);
    CHECK_FALSE(std::filesystem::exists(dir));
    std::ifstream in(err);
    std::string line, more;
    std::getline(in, line);
    CHECK(line.find("physics.alpha") != std::string::npos);
    CHECK_FALSE(std::getline(in, more));   // one line
    std::filesystem::remove(err);
}

}  // TEST_SUITE
