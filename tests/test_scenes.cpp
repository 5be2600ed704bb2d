// The presets under the stability contract: every one, at a small N, reaches
// t_end with finite values, rho > 0, eps >= 0 and the particles in order,
// and matches its exact solution (where it has one) within a stated bound.
#include <doctest/doctest.h>

#include <cmath>
#include <iterator>
#include <fstream>
#include <filesystem>
#include <string>
#include <vector>

#include "checks.hpp"
#include "course/plain_steps.hpp"
#include "course/worksheet_runs.hpp"
#include "sph/conserved.hpp"
#include "sph/errors.hpp"
#include "sph/integrate.hpp"
#include "sph/leapfrog.hpp"
#include "sph/model_names.hpp"
#include "sph/models.hpp"
#include "sph/parallel.hpp"
#include "scene/measures.hpp"
#include "io/text.hpp"
#include "scene/physics_keys.hpp"
#include "scene/scene.hpp"
#include "scene/scene_run.hpp"

namespace {

constexpr int small_n = 200;

struct Outcome {
    sph::Scene scene;
    sph::Run run;
    double L1 = NAN;
};

// A preset at n = 200, with the --set overrides given.
Outcome run_preset(const std::string& name, const std::vector<std::string>& set = {}) {
    sph::SceneOverrides o;
    o.n = small_n;
    o.set = set;
    Outcome out{sph::load_scene(name, o), {}, NAN};
    out.run = sph::run_scene(out.scene);
    if (const auto exact = sph::exact_solution(out.scene)) {
        const auto [lo, hi] = sph::error_window(out.scene, out.run.t);
        out.L1 = sph::l1_density_error(out.run.p, *exact, out.run.t, lo, hi);
    }
    return out;
}

void check_contract(const Outcome& o) {
    INFO(o.scene.name << ": " << o.run.stopped.value_or("reached t_end"));
    REQUIRE_FALSE(o.run.stopped.has_value());
    CHECK(o.run.t == o.scene.t_end);
    CHECK_FALSE(sph::breakdown(o.run.p).has_value());   // finite, rho > 0, eps >= 0, ordered
    CHECK(o.run.p.real_count() == small_n);
}

}  // namespace

namespace {

std::string slurp_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A scene file of the worksheet's tube with the lines of a model.
std::filesystem::path scene_file_with(const std::string& model_lines, const std::string& stem) {
    const auto path = std::filesystem::path(SPH_TEST_OUTPUT_DIR) / (stem + ".toml");
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << "name = \"" << stem << "\"\nt_end = 0.2\ndomain = [-0.5, 0.5]\nx0 = 0.0\nn = 200\n"
                        << "left = { rho = 1.0, eps = 2.5 }\nright = { rho = 0.25, eps = 1.795 }\n"
                        << model_lines;
    return path;
}

}  // namespace

TEST_SUITE("scenes") {

// Each preset at n = 200 with the physics it loads with (every preset but
// the two worksheet ones has no [physics] table: sph::scene_default_model).
// The measures are those of the hard-case report (scene/measures.hpp).
// Bounds: the value measured at n = 200 when the bound was set, plus 25 % of
// it (a failing check prints the run's measures; figures/hard_cases.md has
// them at each preset's own N): round-off and compilers move these by far
// less, a change of method by far more (the shipped adaptive h = 2 m/rho
// gave Sod and the strong shock blips far past their bounds here;
// scenes/README.md, "The default physics", quotes them).
struct Bounds {
    double L1;                  // L1 over the middle 80 %, over the mean exact density
    double blip = NAN;          // the contact blip, where there is a contact
    double shock = NAN;         // |shock position error|, as a share of the distance run
    double eps_centre = NAN;    // |eps at the centre - eps*| / eps*, where eps is level there
    bool gap_checked = true;
};

// The hard-case report's measures of a run against its exact solution.
sph::Measures measures_of(const Outcome& o) {
    const auto exact = sph::exact_solution(o.scene);
    REQUIRE(exact.has_value());
    return sph::measure(o.scene, o.run, *exact);
}

void check_bounds(const Outcome& o, const Bounds& b) {
    const sph::Measures m = measures_of(o);
    INFO(o.scene.name << ": L1 " << m.L1_window << ", blip " << m.blip << ", shock " << m.shock_error
                      << ", eps centre " << m.eps_overshoot << ", gap " << m.min_gap);
    CHECK(m.L1_window < b.L1);
    if (std::isfinite(b.blip)) CHECK(m.blip < b.blip);
    if (std::isfinite(b.shock)) CHECK(std::abs(m.shock_error) < b.shock);
    if (std::isfinite(b.eps_centre)) CHECK(std::abs(m.eps_overshoot) < b.eps_centre);
    // No particles paired up: the smallest gap over the spacing, near 1 in
    // every case here (the report's "smallest gap"). A paired lattice (the
    // hot side of a strong shock at h = 2 m/rho) gives far less (scenes/
    // README.md quotes it); the worksheet's own scheme pairs too (fixed
    // h = 2 dx in the gas the shock compresses), so it is not checked.
    if (b.gap_checked) CHECK(m.min_gap > 0.5);
}

// Each case's bounds, as in Bounds: L1, blip, shock, eps at the centre.
TEST_CASE("worksheet") {   // its own scheme
    const auto o = run_preset("worksheet");
    check_contract(o);
    check_bounds(o, {.L1 = 0.0224, .blip = 0.186, .shock = 0.0100, .gap_checked = false});
}
TEST_CASE("sod") {
    const auto o = run_preset("sod");
    check_contract(o);
    check_bounds(o, {.L1 = 0.0110, .blip = 0.0446, .shock = 0.0055});
}
TEST_CASE("strong_shock") {
    const auto o = run_preset("strong_shock");
    check_contract(o);
    check_bounds(o, {.L1 = 0.121, .blip = 0.164, .shock = 0.00246});
}
TEST_CASE("near_vacuum") {
    const auto o = run_preset("near_vacuum");
    check_contract(o);
    check_bounds(o, {.L1 = 0.0050, .eps_centre = 0.0294});
}
TEST_CASE("colliding_shocks") {
    const auto o = run_preset("colliding_shocks");
    check_contract(o);
    check_bounds(o, {.L1 = 0.0364, .blip = 0.0472, .shock = 0.0135});
}
TEST_CASE("worksheet_accurate") {
    const auto o = run_preset("worksheet_accurate");
    check_contract(o);
    check_bounds(o, {.L1 = 0.0083, .blip = 0.0150, .shock = 0.0069});
}
TEST_CASE("colliding_flows") {   // the shocks, and the wall heating as eps at the centre
    const auto o = run_preset("colliding_flows");
    check_contract(o);
    check_bounds(o, {.L1 = 0.0315, .shock = 0.0159, .eps_centre = 0.412});
}
TEST_CASE("leblanc") {   // the shock lags, less at the preset's own n (figures/hard_cases.md)
    const auto o = run_preset("leblanc");
    check_contract(o);
    check_bounds(o, {.L1 = 0.0771, .shock = 0.183});
}
TEST_CASE("worksheet_godunov") {
    const auto o = run_preset("worksheet_godunov");
    check_contract(o);
    check_bounds(o, {.L1 = 0.00842, .blip = 0.0149, .shock = 0.0080});
}
// Godunov SPH with its defaults on the hardest tube (against the default
// SPH's case above).
TEST_CASE("leblanc with physics.scheme = \"gsph\" and nothing else") {
    const auto o = run_preset("leblanc", {"physics={}", "physics.scheme=\"gsph\""});
    check_contract(o);
    check_bounds(o, {.L1 = 0.0332, .shock = 0.0582});
}
// Guards the project, not a learner's code: Godunov SPH's option
// godunov.sph_in_rarefactions (lesson 10's section "Near vacuum") on the tube
// it is for. Without it each pair of the emptying centre does its work at
// the Riemann pressure P*, below both its particles' pressures, and the
// centre's eps comes out far above the exact value; with it those pairs take
// lesson 06's force and heat and the centre stays near the exact value.
sph::Measures near_vacuum_gsph(bool sph_in_rarefactions) {
    const auto o = run_preset("near_vacuum", {"physics={scheme=\"gsph\"}", std::string("physics.sph_in_rarefactions=") +
                                                                              (sph_in_rarefactions ? "true" : "false")});
    check_contract(o);
    return measures_of(o);
}
// At n = 200 (the suite's N, where it already shows; the message prints both
// runs' measures). Bounds as the presets' above, the value measured when they
// were set and 25 % of it: with the option |eps - eps*| / eps* under 5.55 %
// and L1 under 8.54e-3; without it eps above the exact value by more than
// 164 % (the value measured less 25 % of it), so that the run
// still shows what the option is for (were the scheme to stop heating here
// by itself, this case would have to say why).
TEST_CASE("near_vacuum with physics.scheme = \"gsph\": sph_in_rarefactions keeps the centre's eps near the exact value") {
    const sph::Measures off = near_vacuum_gsph(false), on = near_vacuum_gsph(true);
    MESSAGE("near_vacuum, gsph, n = 200: eps at the centre " << 100 * off.eps_overshoot << " % without, "
            << 100 * on.eps_overshoot << " % with sph_in_rarefactions; L1 " << off.L1_window << " and "
            << on.L1_window);
    CHECK(std::abs(on.eps_overshoot) < 0.0555);
    CHECK(on.L1_window < 8.54e-3);
    CHECK(off.eps_overshoot > 1.64);
}
TEST_CASE("stationary_contact") {
    const auto o = run_preset("stationary_contact");
    check_contract(o);
    check_bounds(o, {.L1 = 0.0177, .blip = 0.0973});
}

// Lesson 11's pressure-energy SPH (sph::pressure_energy_model(), the report's
// `pe` column) on the rows of issue 25, at n = 200: each preset with an empty
// [physics] table and the keys in which that model differs from the default.
// Bounds as the presets' above: the value measured when they were set plus
// 25 %. The stationary contact stays level by construction: its blip is the
// h solve's tolerance at work (h P = x to 1e-9), below it; allowed 1e-9.
Outcome run_pressure_energy(const std::string& name) {
    std::vector<std::string> set = {"physics={}"};
    const sph::Model base = sph::scene_default_model(), pe = sph::pressure_energy_model();
    for (const auto& k : sph::physics_keys())
        if (sph::toml_value(k, pe) != sph::toml_value(k, base)) set.push_back("physics." + k.key + "=" + sph::toml_value(k, pe));
    REQUIRE(set.size() == 4);   // formulation, conductivity and its form
    return run_preset(name, set);
}
TEST_CASE("worksheet, pressure-energy") {
    const auto o = run_pressure_energy("worksheet");
    check_contract(o);
    check_bounds(o, {.L1 = 0.0141, .blip = 0.137, .shock = 0.0065});
}
TEST_CASE("sod, pressure-energy") {
    const auto o = run_pressure_energy("sod");
    check_contract(o);
    check_bounds(o, {.L1 = 0.0106, .blip = 0.0265, .shock = 0.0084});
}
TEST_CASE("strong_shock, pressure-energy") {
    const auto o = run_pressure_energy("strong_shock");
    check_contract(o);
    check_bounds(o, {.L1 = 0.144, .blip = 0.106, .shock = 0.0102});
}
TEST_CASE("stationary_contact, pressure-energy") {
    const auto o = run_pressure_energy("stationary_contact");
    check_contract(o);
    check_bounds(o, {.L1 = 0.00312, .blip = 1e-9});
}
TEST_CASE("leblanc, pressure-energy") {   // and the eps behind the shock
    const auto o = run_pressure_energy("leblanc");
    check_contract(o);
    check_bounds(o, {.L1 = 0.0594, .shock = 0.110});
    CHECK(std::abs(measures_of(o).eps_post_shock) < 0.134);
}

TEST_CASE("conductivity and the switch never break a run: lattices, density and pressure ratios") {
    // Two-state tubes (domain "auto", t = 0.1): both lattices, the right
    // state's density 1 to 1e-3 and pressure 1 to 1e-5 of the left's, with
    // the default physics alone, with the viscosity switch, with
    // conductivity 1 (Price's value) and with both. Every run reaches t_end
    // with finite values, rho > 0, eps >= 0 and its particles in order.
    // n = 100 on equal spacing; 500 with equal masses, where the thin state
    // at a density ratio of 100 needs up to 446 for its 8 particles (a
    // scene's least). At 1000 it would need several thousand, so that corner
    // is run on equal spacing only, where it is a mass ratio of 1000.
    // (With h = 2 m/rho or fixed h = 2 dx instead of the default's grad-h
    // h = m/rho, runs of this grid break down at the 100:1 and 1000:1 mass
    // jumps, with or without the options: particles cross.)
    int runs = 0;
    for (const char* layout : {"equal_spacing", "equal_mass"})
        for (const char* rho_R : {"1.0", "0.25", "0.01", "0.001"})
            for (const char* P_R : {"1.0", "0.1", "0.001", "0.00001"})
                for (int option = 0; option < 4; ++option) {
                    if (std::string(layout) == "equal_mass" && std::string(rho_R) == "0.001") continue;
                    sph::SceneOverrides o;
                    o.n = std::string(layout) == "equal_mass" ? 500 : 100;
                    o.t_end = 0.1;
                    o.set = {std::string("layout=\"") + layout + "\"",
                             std::string("right={rho=") + rho_R + ",P=" + P_R + "}"};
                    sph::Scene sc = sph::load_scene("sod", o);
                    sc.model.viscosity_switch.on = option & 1;
                    if (option & 2) sc.model.conductivity.alpha_u = 1.0;
                    CAPTURE(layout);
                    CAPTURE(rho_R);
                    CAPTURE(P_R);
                    CAPTURE(option);
                    const auto run = sph::run_scene(sc);
                    INFO(run.stopped.value_or("reached t_end"));
                    CHECK_FALSE(run.stopped.has_value());
                    CHECK(run.t == sc.t_end);
                    CHECK_FALSE(sph::breakdown(run.p).has_value());
                    ++runs;
                }
    CHECK(runs == 112);
}

TEST_CASE("a state with fewer than 8 particles is refused, with the n that gives it 8") {
    // Sod with equal masses puts 1/9 of them in the right state (density
    // 0.125 against 1, over a longer stretch): at n = 16 that is 2.
    std::string message;
    try {
        sph::load_scene("sod", {.n = 16});
    } catch (const sph::SceneError& e) {
        message = e.what();
    }
    INFO(message);
    CHECK(message.rfind("--n: the right state gets ", 0) == 0);
    CHECK(message.find("needs at least 8") != std::string::npos);
    const auto at = message.find("raise n to ");
    REQUIRE(at != std::string::npos);
    const int suggested = std::stoi(message.substr(at + 11));
    CHECK_NOTHROW(sph::load_scene("sod", {.n = suggested}));   // enough (it rounds the share up)
    CHECK_THROWS_AS(sph::load_scene("sod", {.n = suggested / 2}), sph::SceneError);   // and it is not far above
}

TEST_CASE("blast_waves: reflecting walls keep the mass and stop the gas at the walls") {
    const auto o = run_preset("blast_waves");
    check_contract(o);
    CHECK_FALSE(sph::exact_solution(o.scene).has_value());   // three states: no exact solution
    // Mass: 200 particles of the initial masses, exactly.
    CHECK_RELATIVE(o.run.p.m.segment(o.run.p.first, small_n).sum(), 1.0, 1e-12);
    // Every particle is still between the walls.
    CHECK(o.run.p.x.segment(o.run.p.first, small_n).minCoeff() > 0.0);
    CHECK(o.run.p.x.segment(o.run.p.first, small_n).maxCoeff() < 1.0);
}

TEST_CASE("the time-step floor stops a run instead of letting it crawl") {
    // A floor above the step the worksheet needs: the first step is refused,
    // with the time, the step and the floor in the diagnosis, and the state
    // is the one it started from.
    sph::Model model = sph::worksheet_model();
    model.dt_min = 0.01;   // the CFL step here is about 0.002
    auto p = sph::make_particles(sph::worksheet_tube, 200, model);
    sph::Pairs pairs = sph::update_density(p, model);
    const sph::Array x0 = p.x;
    sph::LeapFrog clock;
    const auto why = sph::advance_to(p, model, pairs, clock, 0.2);
    REQUIRE(why.has_value());
    CHECK(why->message().find("time step fell") != std::string::npos);
    CHECK(clock.steps == 0);
    CHECK((p.x == x0).all());
}

TEST_CASE("OpenMP threads do not change the results, to the last bit") {
    // The pair loops run even blocks, then odd blocks; blocks of one parity
    // write disjoint particles, so every sum is made in the same order with
    // one thread or two. The passes over particles compute each particle
    // alone, and their minima and counts do not depend on the order. N is
    // large enough for both to start threads (sph::min_particles_per_thread).
    static_assert(16384 >= 2 * sph::min_particles_per_thread);
    struct Case { const char* scene; std::vector<std::string> set; };
    const Case cases[] = {{"worksheet", {}},
                          {"worksheet", {"physics.smoothing=adaptive"}},
                          {"worksheet_accurate", {}},
                          {"worksheet_godunov", {"physics.riemann=hllc"}}};   // lesson 10's pair loops
    for (const auto& [scene, set] : cases) {
        sph::SceneOverrides o;
        o.n = 16384;
        o.t_end = 0.002;   // 80 steps of the worksheet
        o.set = set;
        CAPTURE(std::string(scene));
        auto sc = sph::load_scene(scene, o);
        const auto one = sph::run_scene(sc);
        sc.model.threads = 2;
        const auto two = sph::run_scene(sc);
        REQUIRE_FALSE(one.stopped.has_value());
        CHECK(one.steps == two.steps);
        CHECK((one.p.x == two.p.x).all());
        CHECK((one.p.rho == two.p.rho).all());
        CHECK((one.p.eps == two.p.eps).all());
        CHECK((one.v == two.v).all());
    }
}

TEST_CASE("every preset in scenes/ is covered here") {
    const auto presets = sph::list_presets();
    CHECK(presets.size() == 11);
    for (const auto& [name, description] : presets) CHECK_FALSE(description.empty());
}

// Guards the project: two models the same, every field (Model's
// operator==, so a field added later is compared too); on a failure both are
// printed as the scene lines that give them, to say which key differs (and
// the guards the printer leaves out, dt_min and threads).
void check_same_model(const sph::Model& a, const sph::Model& b) {
    CAPTURE(sph::model_line(a));
    CAPTURE(sph::model_line(b));
    CAPTURE(a.dt_min);
    CAPTURE(b.dt_min);
    CHECK(a == b);
}

TEST_CASE("worksheet_accurate and worksheet_godunov are the models lesson 10 compares") {
    // The scene files say field by field what the course's C++ says
    // (course/worksheet_runs.hpp), so that lesson 10's numbers are the presets'.
    for (const auto& [preset, model] : {std::pair{"worksheet_accurate", sph::accurate_model()},
                                        std::pair{"worksheet_godunov", sph::godunov_model()}}) {
        CAPTURE(preset);
        const sph::Scene sc = sph::load_scene(preset);
        sph::Model m = model;
        m.dt_min = sc.model.dt_min;
        check_same_model(sc.model, m);
        CHECK(sc.layout == sph::Layout::equal_mass);
        CHECK(sc.n == 1000);
    }
}

TEST_CASE("the worksheet preset is lesson 05's model and run") {
    // The scene file says field by field what lesson 05's C++ says, and gives
    // the same particles, steps and error: the steps and the L1 error that
    // the book's lesson 10 table quotes for lesson 05, the L1 to its four
    // figures (half a unit of the last: 5e-7).
    sph::Scene sc = sph::load_scene("worksheet");
    sph::Model lesson05 = sph::worksheet_model();
    lesson05.dt_min = sc.model.dt_min;   // the scenes' guard against a stalled run, which lesson 05 does without
    check_same_model(sc.model, lesson05);
    CHECK(sc.layout == sph::Layout::equal_spacing);
    CHECK(sc.outputs == sph::worksheet_times);
    const auto run = sph::run_scene(sc);
    CHECK(run.steps == 475);
    const auto exact = sph::exact_solution(sc);
    REQUIRE(exact.has_value());
    CHECK_ABSOLUTE(sph::l1_density_error(run.p, *exact, run.t, -0.4, 0.4), 6.768e-3, 5e-7);
}

TEST_CASE("domain = \"auto\" holds just the gas the waves reach") {
    // Sod at t = 0.2: the rarefaction's head reaches x0 - 1.183 t, the shock
    // x0 + 1.752 t; plus 10 % of the span each side.
    // The speeds are Toro's to four decimals (5e-5), so the ends are within
    // 1.2 x 0.2 x 5e-5 = 1.2e-5 of these.
    const auto sc = sph::load_scene("sod");
    const double span = (1.1832 + 1.7522) * 0.2;
    CHECK_ABSOLUTE(sc.x_min, -1.1832 * 0.2 - 0.1 * span, 1.2e-5);
    CHECK_ABSOLUTE(sc.x_max, 1.7522 * 0.2 + 0.1 * span, 1.2e-5);
    // Colliding flows: the gas streams in at speed 1, so the domain reaches
    // back to where the gas that the shocks meet by t_end started.
    const auto cf = sph::load_scene("colliding_flows");
    CHECK(cf.x_min < -1.0 * cf.t_end);
}

TEST_CASE("periodic ends: a uniform flow goes round and comes back") {
    // A uniform gas moving at v = 1 on a ring of length 1: after t = 1 every
    // particle is back where it started (to round-off of the wrap), and the
    // density never changes.
    sph::Scene sc = sph::load_scene("sod");
    sc.left = sc.right = {1.0, 1.0, 2.5};
    sc.x_min = 0.0;
    sc.x_max = 1.0;
    sc.x0 = 0.5;
    sc.model.boundary = sph::Boundary::periodic;
    sc.n = 64;
    sc.t_end = 1.0;
    sc.outputs = {1.0};
    const sph::Particles start = sph::make_particles(sc);
    const auto run = sph::run_scene(sc);
    REQUIRE_FALSE(run.stopped.has_value());
    for (sph::Index k = 0; k < 64; ++k) {
        CHECK(std::abs(run.p.x[run.p.first + k] - start.x[start.first + k]) < 1e-9);
        CHECK_RELATIVE(run.p.rho[run.p.first + k], 1.0, 1e-9);
    }
}

// --- The table of [physics] keys (scene/physics_keys.hpp): these guard the
// project, that the one table and what is made from it agree.


TEST_CASE("every named model, printed as TOML by model_toml, loads back as itself") {
    // The printer and the loader read the same table; a key the printer
    // left out, or one the loader read into another field, would give
    // another model back. The guards dt_min (a scene's own) and threads are
    // not physics keys.
    const std::pair<const char*, sph::Model> named[] = {
        {"worksheet", sph::worksheet_model()},         {"grad_h", sph::grad_h_model()},
        {"accurate", sph::accurate_model()},           {"godunov", sph::godunov_model()},
        {"scene_default", sph::scene_default_model()}, {"godunov_default", sph::godunov_default_model(sph::scene_default_model())},
        {"pressure_energy", sph::pressure_energy_model()},
        {"meshless", sph::meshless_model()},
        {"meshless_default", sph::meshless_default_model(sph::scene_default_model())},
    };
    for (const auto& [label, model] : named) {
        CAPTURE(label);
        const std::string lines = sph::model_toml(model);
        CAPTURE(lines);
        const sph::Scene sc = sph::load_scene(scene_file_with(lines, std::string("model_") + label).string());
        sph::Model expected = model;
        expected.dt_min = sc.model.dt_min;
        check_same_model(sc.model, expected);
        // Every key of the model's scheme is printed, a default one too (a
        // key left out would load back as its default, which these models
        // mostly hold), and none of the other scheme's.
        for (const auto& k : sph::physics_keys()) {
            CAPTURE(k.key);
            const bool of_scheme = k.scheme.of(model.scheme);
            CHECK((lines.find("\n" + k.key + " = " + sph::toml_value(k, model) + "\n") != std::string::npos) == of_scheme);
        }
    }
}

TEST_CASE("each [physics] key sets its own field and no other key's") {
    // For every key and a value other than the default's (each choice's
    // every name, a flipped boolean, another number in its range), the
    // loaded model has that value under that key and every other key's value
    // unchanged: two keys wired to one field, or a key to no field, fail.
    // A key that the default scheme refuses is set with the first scheme
    // that takes it (gsph, then mfm), on top of that scheme's defaults.
    for (const auto& k : sph::physics_keys()) {
        const sph::Scheme scheme = k.scheme.sph ? sph::Scheme::sph : k.scheme.gsph ? sph::Scheme::gsph : sph::Scheme::mfm;
        const sph::Model start = sph::scheme_default_model(scheme);
        std::vector<std::string> values;
        switch (k.type) {
            case sph::PhysicsKey::Type::choice:
                for (const auto& [name, v] : k.choices)
                    if (v != int(k.get(start))) values.push_back("\"" + name + "\"");
                break;
            case sph::PhysicsKey::Type::boolean: values.push_back(k.get(start) != 0.0 ? "false" : "true"); break;
            case sph::PhysicsKey::Type::integer:
                for (const auto& [name, v] : k.choices)
                    if (v != int(k.get(start))) values.push_back(name);
                if (k.choices.empty()) values.push_back("12345");
                break;
            case sph::PhysicsKey::Type::number: {   // 0.61 of the way through its range (the last of its ranges)
                const sph::KeyRange* r = nullptr;
                for (const auto& range : sph::key_ranges)
                    if (range.key == "physics." + k.key) r = &range;
                REQUIRE(r != nullptr);
                const double v = r->lo + 0.61 * (r->hi - r->lo);
                REQUIRE(v != k.get(start));
                values.push_back(sph::shortest(v));
                break;
            }
        }
        REQUIRE_FALSE(values.empty());
        for (const auto& value : values) {
            CAPTURE(k.key);
            CAPTURE(value);
            std::vector<std::string> set = {"physics." + k.key + "=" + value};
            if (scheme != sph::Scheme::sph) set.insert(set.begin(), std::string("physics.scheme=\"") + sph::name(scheme) + "\"");
            if (k.key == "alpha_min") set.push_back("physics.alpha=3.0");   // at most alpha with the switch on
            if (k.key == "alpha") set.push_back("physics.alpha_min=0.0");
            sph::Model m;
            try {
                m = sph::load_scene("sod", {.set = set}).model;
            } catch (const sph::SceneError& e) {
                FAIL_CHECK(std::string(e.what()));
                continue;
            }
            CHECK(sph::toml_value(k, m) == value);
            sph::Model expected = start;
            if (k.key == "scheme") expected = sph::scheme_default_model(m.scheme);   // its own defaults
            if (k.key == "faces" && m.kernel_faces()) expected.cfl = sph::kernel_faces_cfl;   // the kernel faces' step
            for (const auto& other : sph::physics_keys()) {
                if (other.key == k.key || (k.key == "alpha_min" && other.key == "alpha")) continue;
                if (k.key == "alpha" && other.key == "alpha_min") continue;
                CAPTURE(other.key);
                CHECK(other.get(m) == other.get(expected));
            }
        }
    }
}

TEST_CASE("scenes/README's table of [physics] keys is the loader's") {
    const std::string readme = slurp_text(std::filesystem::path(SPH_SOURCE_DIR) / "scenes" / "README.md");
    const std::string begin = "<!-- physics keys: made by sph::physics_keys_markdown() (src/scene/physics_keys.hpp); "
                              "tests/test_scenes.cpp holds them equal -->\n",
                      end = "<!-- end of physics keys -->";
    const auto b = readme.find(begin), e = readme.find(end);
    REQUIRE(b != std::string::npos);
    REQUIRE(e != std::string::npos);
    CHECK_MESSAGE(readme.substr(b + begin.size(), e - b - begin.size()) == sph::physics_keys_markdown(),
                  "scenes/README.md's table of keys should read:\n" << sph::physics_keys_markdown());
}

}  // TEST_SUITE
