// A scene: the tube's keys (states, interfaces, domain, layout, outputs) and
// the model's (the boundary and the [physics] table), each read with its type
// and range checked (scene/scene_source.hpp reads the TOML; the keys of
// [physics] are scene/physics_keys.hpp's table; the defaults sph/models.hpp's).
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "io/text.hpp"
#include "scene/limits.hpp"
#include "scene/physics_keys.hpp"
#include "scene/scene_source.hpp"
#include "scene/scene_run.hpp"
#include "sph/model_names.hpp"
#include "sph/particles.hpp"
#include "sph/riemann.hpp"

namespace sph {
namespace {

// The keys a scene may have, table by table: [physics]'s from its table
// (scene/physics_keys.hpp).
const KeySchema& scene_keys() {
    static const std::vector<std::string> state_keys = {"rho", "v", "P", "eps"};
    static const std::vector<std::string> physics = physics_key_names();
    static const KeySchema schema = {
        {"name", "description", "gamma", "t_end", "domain", "x0", "x1", "n", "layout", "left", "middle", "right",
         "outputs", "boundary", "physics"},
        [](const std::string& head) -> const std::vector<std::string>* {
            if (head == "physics") return &physics;
            if (head == "left" || head == "right" || head == "middle") return &state_keys;
            return nullptr;
        }};
    return schema;
}

// A number in its key's range (limits.hpp); the message names the range.
// A state's key, left.rho, has the range of STATE.rho.
double ranged(const Source& s, const std::string& key, double v, const std::string& note = "") {
    const auto dot = key.find('.');
    const std::string head = key.substr(0, dot);
    const std::string table_key =
        dot != std::string::npos && (head == "left" || head == "right" || head == "middle") ? "STATE" + key.substr(dot) : key;
    const KeyRange& r = range_of(table_key, note);
    if (r.lo_open ? !(v > r.lo && v <= r.hi) : !(v >= r.lo && v <= r.hi)) {
        const bool soundless = (table_key == "STATE.P" || table_key == "STATE.eps") && v == 0.0;
        s.fail(key, "must be in " + range_text(r) + ", got " + shortest(v) +
                        (soundless ? ": a gas with no pressure carries no sound (vacuum is not modelled)" : ""));
    }
    return v;
}

GasState state(const Source& s, const std::string& side, double gamma) {
    const toml::node* t = s.get(side);
    if (!t) s.fail(side, "missing: expected a table { rho = .., v = .., P = .. } (or eps instead of P)");
    if (!t->is_table()) s.fail(side, "expected a table { rho = .., v = .., P = .. }");
    GasState g{};
    g.rho = ranged(s, side + ".rho", number(s, side + ".rho"));
    g.v = ranged(s, side + ".v", number(s, side + ".v", 0.0));
    const bool has_P = s.get(side + ".P"), has_eps = s.get(side + ".eps");
    if (has_P == has_eps) s.fail(side, has_P ? "give P or eps, not both" : "missing: expected P or eps");
    if (has_P) {
        const double P = ranged(s, side + ".P", number(s, side + ".P"));
        g.eps = P / ((gamma - 1.0) * g.rho);
    } else {
        g.eps = ranged(s, side + ".eps", number(s, side + ".eps"));
    }
    return g;
}

// A scene's name names its output files: a plain file-name stem, so that no
// output lands outside the folder it is written into, or on another's name.
void check_name(const Source& s, const std::string& name) {
    constexpr std::size_t longest = max_name_length;
    const auto allowed = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
               c == '.';
    };
    const bool ok = !name.empty() && name.size() <= longest && std::all_of(name.begin(), name.end(), allowed) &&
                    name.front() != '.' && name.front() != '-';
    if (!ok)
        s.fail("name", "must be a plain file name: 1 to " + std::to_string(longest) +
                           " letters, digits, '_', '-' or '.', not starting with '.' or '-'; got \"" +
                           printable(name.size() > 80 ? name.substr(0, 80) + "..." : name) + "\"");
}

std::filesystem::path preset_path(const std::string& name) { return std::filesystem::path(SPH_SCENES_DIR) / (name + ".toml"); }

bool looks_like_path(const std::string& s) {
    return s.find('/') != std::string::npos || (s.size() > 5 && s.substr(s.size() - 5) == ".toml");
}

// --- Validation: each key read with its type and range checked.

// The scene's own end time, t_end in the file (which --t-end does not
// change: a run cut short by it is still the scene's tube); absent only
// where --t-end gives the end.
std::optional<double> read_scene_t_end(const Source& s, const SceneOverrides& overrides) {
    if (overrides.t_end && !s.get("t_end")) return std::nullopt;
    const double t_end = number(s, "t_end");
    const KeyRange& r = range_of("t_end");
    if (!(t_end > r.lo && t_end <= r.hi))
        s.fail("t_end", "must be a finite number in " + range_text(r) + ", got " + shortest(t_end));
    return t_end;
}

// --t-end, checked (before the file's t_end: the flag is what was typed).
void check_t_end_flag(const SceneOverrides& overrides) {
    const KeyRange& r = range_of("t_end");
    if (overrides.t_end && !(*overrides.t_end > r.lo && *overrides.t_end <= r.hi))
        throw SceneError("--t-end: must be a finite number in " + range_text(r) + ", got " + shortest(*overrides.t_end));
}

int read_n(const Source& s, const SceneOverrides& overrides) {
    std::int64_t n = 0;
    if (overrides.n) {
        n = *overrides.n;
    } else {
        const toml::node* node = s.get("n");
        if (!node) s.fail("n", "missing: expected an integer number of particles");
        if (!node->is_integer()) s.fail("n", "expected an integer, got " + type_name(*node));
        n = node->value<std::int64_t>().value();
    }
    const KeyRange& r = range_of("n");
    if (!(double(n) >= r.lo && double(n) <= r.hi))
        throw SceneError((overrides.n ? std::string("--n") : s.where("n") + ": n") + ": must be in " + range_text(r) +
                         ", got " + std::to_string(n));
    return int(n);
}

void check_particles_per_state(const Source& s, const Scene& sc, const SceneOverrides& overrides) {
    const std::vector<Region> regions = sph::regions(sc);   // scene/scene_run.hpp: what a run lays out
    const std::vector<const char*> names = sc.middle ? std::vector{"left", "middle", "right"} : std::vector{"left", "right"};
    double total = 0;   // length or mass, as the layout shares out the particles
    for (const auto& r : regions) total += (sc.layout == Layout::equal_mass ? r.state.rho : 1.0) * (r.x_hi - r.x_lo);
    const Lattice lattice = sph::lattice(regions, sc.n, sc.layout);
    for (std::size_t k = 0; k < regions.size(); ++k) {
        const Region& r = regions[k];
        const long count = std::count_if(lattice.x.begin(), lattice.x.end(), [&](double x) { return x > r.x_lo && x <= r.x_hi; });
        if (count >= min_particles_per_state) continue;
        const double share = (sc.layout == Layout::equal_mass ? r.state.rho : 1.0) * (r.x_hi - r.x_lo) / total;
        const double needed = std::ceil(min_particles_per_state / share);
        const std::string layout = sc.layout == Layout::equal_mass ? "equal_mass" : "equal_spacing";
        const std::string other = sc.layout == Layout::equal_mass ? "equal_spacing" : "equal_mass";
        throw SceneError((overrides.n ? std::string("--n") : s.where("n") + ": n") + ": the " + names[k] +
                         " state gets " + std::to_string(count) + " of " + std::to_string(sc.n) + " particles (layout " +
                         layout + "), and a state needs at least " + std::to_string(min_particles_per_state) +
                         ": raise n to " + (needed <= max_particles ? shortest(needed) : "more than allowed") +
                         ", or try layout = \"" + other + "\"");
    }
}

// The states, the interfaces, the domain (or "auto") and the layout.
// Returns whether the domain is to be sized from the waves.
bool read_tube(const Source& s, double gamma, Scene& sc) {
    sc.left = state(s, "left", gamma);
    sc.right = state(s, "right", gamma);
    if (s.get("middle")) sc.middle = state(s, "middle", gamma);
    sc.x0 = ranged(s, "x0", number(s, "x0"));
    if (s.get("x1")) sc.x1 = ranged(s, "x1", number(s, "x1"));
    if (sc.middle.has_value() != sc.x1.has_value())
        s.fail(sc.middle ? "middle" : "x1", "a middle state needs both 'middle' and its right edge 'x1'");

    bool auto_domain = false;
    const toml::node* domain = s.get("domain");
    if (!domain) s.fail("domain", "missing: expected [x_min, x_max] or \"auto\"");
    if (domain->is_string()) {
        if (text(s, "domain") != "auto") s.fail("domain", "expected [x_min, x_max] or \"auto\"");
        auto_domain = true;
    } else if (const toml::array* a = domain->as_array(); a && a->size() == 2 && (*a)[0].is_number() && (*a)[1].is_number()) {
        sc.x_min = to_double((*a)[0]);
        sc.x_max = to_double((*a)[1]);
        if (!std::isfinite(sc.x_min) || !std::isfinite(sc.x_max)) s.fail("domain", "expected finite numbers");
        if (!(sc.x_min < sc.x_max)) s.fail("domain", "x_min must be < x_max");
        const KeyRange& r = range_of("domain");
        if (!(sc.x_min >= r.lo && sc.x_max <= r.hi)) s.fail("domain", "the ends must lie in " + range_text(r));
    } else {
        s.fail("domain", "expected [x_min, x_max] (two numbers) or \"auto\"");
    }
    sc.layout = choice<Layout>(s, "layout", {{"equal_spacing", Layout::equal_spacing}, {"equal_mass", Layout::equal_mass}},
                               Layout::equal_spacing);
    return auto_domain;
}

// One [physics] key, read as its table entry says (scene/physics_keys.hpp),
// with m's value where the scene does not set it.
void read_physics_key(const Source& s, const PhysicsKey& k, Model& m) {
    const std::string key = "physics." + k.key;
    switch (k.type) {
        case PhysicsKey::Type::number: {
            // h_over_dx: its range depends on the smoothing, read before it.
            const std::string note = k.key != "h_over_dx" ? ""
                                     : m.h_follows_rho()   ? "where h follows rho (every other smoothing)"
                                                           : "with smoothing = \"fixed\"";
            k.set(m, ranged(s, key, number(s, key, k.get(m)), note));
            return;
        }
        case PhysicsKey::Type::integer: {
            const toml::node* n = s.get(key);
            if (!n) return;
            if (!k.choices.empty()) {   // one of a few values
                if (n->is_integer())
                    for (const auto& [name, v] : k.choices)
                        if (n->value<std::int64_t>().value() == v) return k.set(m, v);
                s.fail(key, "expected " + integer_choices_text(k));
            }
            if (!n->is_integer()) s.fail(key, "expected an integer, got " + type_name(*n));
            const std::int64_t v = n->value<std::int64_t>().value();
            const KeyRange& r = range_of(key);
            if (!(double(v) >= r.lo && double(v) <= r.hi))
                s.fail(key, "must be in " + range_text(r) + ", got " + std::to_string(v));
            k.set(m, double(v));
            return;
        }
        case PhysicsKey::Type::boolean: {
            const toml::node* b = s.get(key);
            if (!b) return;
            if (!b->is_boolean()) s.fail(key, "expected true or false, got " + type_name(*b));
            k.set(m, b->value<bool>().value() ? 1.0 : 0.0);
            return;
        }
        case PhysicsKey::Type::choice: {
            k.set(m, choice<int>(s, key, k.choices, int(k.get(m))));
            return;
        }
    }
}

// Why a key is refused with this scheme, in the words of the scheme it
// belongs to.
std::string refusal(Scheme scheme, const std::string& key) {
    const PhysicsKey* k = nullptr;
    for (const auto& candidate : physics_keys())
        if (candidate.key == key) k = &candidate;
    switch (scheme) {
        case Scheme::gsph:
            return "has no meaning with scheme = \"gsph\": the pair's Riemann problem takes the place of the "
                   "viscosity, the conductivity and the energy equation (to replace a whole [physics] "
                   "table: --set 'physics={scheme=\"gsph\"}')";
        case Scheme::mfm:
            return "has no meaning with scheme = \"mfm\": the Riemann problems at the faces take the place of the "
                   "viscosity and the conductivity, and the scheme has its own step, volumes and energy equation (to replace a "
                   "whole [physics] table: --set 'physics={scheme=\"mfm\"}')";
        case Scheme::sph: break;
    }
    if (k && k->scheme.gsph && k->scheme.mfm)
        return "belongs to Godunov SPH: set physics.scheme = \"gsph\" with it (or \"mfm\", lesson 12's scheme, "
               "which takes it too)";
    if (k && k->scheme.mfm) return "belongs to meshless finite mass: set physics.scheme = \"mfm\" with it";
    return "belongs to Godunov SPH: set physics.scheme = \"gsph\" with it";
}

// The boundary and the [physics] table, on top of scene_default_model(); a
// key set with a scheme it does not belong to is refused.
Model read_model(const Source& s, double gamma) {
    Model m = scene_default_model();
    m.gamma = gamma;
    std::vector<std::pair<std::string, Boundary>> ends;   // every boundary but lessons 01-02's "none"
    for (const auto& b : names(Boundary{}))
        if (b.value != Boundary::none) ends.emplace_back(b.name, b.value);
    m.boundary = choice<Boundary>(s, "boundary", ends, Boundary::fixed);
    if (const toml::node* p = s.get("physics"); p && !p->is_table()) s.fail("physics", "expected a table");
    for (const PhysicsKey& k : physics_keys()) {
        read_physics_key(s, k, m);
        if (k.key == "scheme") {   // first: it picks the defaults of the rest
            for (const auto& other : physics_key_names_refused_by(m.scheme))
                if (s.get("physics." + other)) s.fail("physics." + other, refusal(m.scheme, other));
            if (m.scheme != Scheme::sph) m = scheme_default_model(m.scheme, m);
        }
        // Lesson 12's kernel faces want a shorter step: they pick cfl's
        // default (read after them) as the scheme picks the rest.
        if (k.key == "faces" && m.kernel_faces()) m.cfl = kernel_faces_cfl;
        // Checked whether or not the switch is on: a value out of range is an
        // error even where it has no effect yet.
        if (k.key == "alpha_min" && m.viscosity_switch.on && !(m.viscosity_switch.alpha_min <= m.viscosity.alpha))
            s.fail("physics.alpha_min", "must be at most alpha (" + shortest(m.viscosity.alpha) +
                                            ") when the switch is on, got " + shortest(m.viscosity_switch.alpha_min));
    }
    return m;
}

// --- The "auto" domain: just the gas that the exact solution's outermost
// waves reach by t (the scene's t_end, or a later --t-end), plus 10 % of
// the span on each side.

void size_domain_from_waves(const Source& s, Scene& sc, double t) {
    if (sc.middle) s.fail("domain", "\"auto\" needs a two-state tube (no middle state)");
    try {
        const ExactRiemann exact = exact_solution(sc.tube(), sc.model.gamma);
        if (!exact_is_finite(exact))
            s.fail("domain", "\"auto\" needs an exact solution, and this one's star state is all but vacuum "
                             "(p* = " + shortest(exact.p_star()) + "): give [x_min, x_max]");
        const auto w = exact.waves();
        // The gas that a wave has reached by t started within (S_L - v_L) t
        // left of x0 (and (S_R - v_R) t right of it): the waves run at S
        // through gas moving at v.
        const double lo = sc.x0 + std::min(0.0, w.left_head - sc.left.v) * t;
        const double hi = sc.x0 + std::max(0.0, w.right_head - sc.right.v) * t;
        const double margin = 0.1 * std::max(hi - lo, 1e-12);
        sc.x_min = lo - margin;
        sc.x_max = hi + margin;
        const KeyRange& r = range_of("domain");
        if (!(sc.x_min >= r.lo && sc.x_max <= r.hi))
            s.fail("domain", "\"auto\" gives [" + shortest(sc.x_min) + ", " + shortest(sc.x_max) +
                                 "], and the ends must lie in " + range_text(r));
    } catch (const std::domain_error& e) {
        s.fail("domain", std::string("\"auto\" needs an exact solution: ") + e.what());
    }
}

// Outputs: ascending times in (0, t_end]; t_end is always the last. Each
// of the file's times lies in (0, its t_end]; those after a shorter
// --t-end are kept aside, not run to (Scene::outputs_cut).
void read_outputs(const Source& s, const std::optional<double>& scene_t_end, Scene& sc) {
    const double bound = scene_t_end.value_or(sc.t_end);
    if (const toml::node* o = s.get("outputs")) {
        const toml::array* a = o->as_array();
        if (!a) s.fail("outputs", "expected an array of times, e.g. [0.1, 0.2]");
        if (a->size() > max_outputs)
            s.fail("outputs", std::to_string(a->size()) + " times, more than the " + std::to_string(max_outputs) +
                                  " a scene may have (each is a CSV and a figure under --out)");
        for (const auto& node : *a) {
            if (!node.is_number()) s.fail("outputs", "expected numbers");
            const double t = to_double(node);
            if (!std::isfinite(t)) s.fail("outputs", "expected finite numbers");
            if (!(t > 0.0 && t <= bound))
                s.fail("outputs", shortest(t) + " is outside (0, t_end = " + shortest(bound) + "]");
            (t > sc.t_end ? sc.outputs_cut : sc.outputs).push_back(t);   // after a shorter --t-end: cut
        }
    }
    std::sort(sc.outputs.begin(), sc.outputs.end());
    sc.outputs.erase(std::unique(sc.outputs.begin(), sc.outputs.end()), sc.outputs.end());
    std::sort(sc.outputs_cut.begin(), sc.outputs_cut.end());
    sc.outputs_cut.erase(std::unique(sc.outputs_cut.begin(), sc.outputs_cut.end()), sc.outputs_cut.end());
    if (sc.outputs.empty() || sc.outputs.back() != sc.t_end) sc.outputs.push_back(sc.t_end);
}

}  // namespace

std::vector<std::pair<std::string, std::string>> list_presets() {
    std::vector<std::pair<std::string, std::string>> out;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(SPH_SCENES_DIR, ec)) {
        if (entry.path().extension() != ".toml") continue;
        std::string description;
        try {
            const auto t = toml::parse_file(entry.path().string());
            description = t["description"].value_or(std::string());
        } catch (const toml::parse_error&) {
            description = "(unreadable)";
        }
        out.emplace_back(entry.path().stem().string(), description);
    }
    std::sort(out.begin(), out.end());
    return out;
}

Scene load_scene(const std::string& name_or_path, const SceneOverrides& overrides) {
    std::filesystem::path path = name_or_path;
    const bool preset = !looks_like_path(name_or_path);
    if (preset) {
        // Looked up among the presets' names, not on the disk: any string
        // the user gives is compared, never made into a path of this machine.
        std::vector<std::string> names;
        for (const auto& [n, d] : list_presets()) names.push_back(n);
        if (std::find(names.begin(), names.end(), name_or_path) != names.end()) {
            path = preset_path(name_or_path);
        } else {
            const std::string guess = nearest(name_or_path.substr(0, 200), names);
            const std::string shown = name_or_path.size() > 80 ? name_or_path.substr(0, 80) + "..." : name_or_path;
            throw SceneError("unknown preset '" + printable(shown) + "'" +
                             (guess.empty() ? "" : " (did you mean '" + guess + "'?)") + "; presets: " + join(names) +
                             "; or give the path of a .toml file");
        }
    }
    const Source s = parse(path, preset ? "scenes/" + name_or_path + ".toml" : path.string(), overrides.set, scene_keys());

    Scene sc;
    sc.source = preset ? "scenes/" + name_or_path + ".toml" : path.filename().string();
    sc.file = path;
    sc.name = text(s, "name");
    check_name(s, sc.name);
    sc.description = text(s, "description", std::string());
    const double gamma = ranged(s, "gamma", number(s, "gamma"));
    check_t_end_flag(overrides);
    const std::optional<double> scene_t_end = read_scene_t_end(s, overrides);
    sc.t_end = overrides.t_end ? *overrides.t_end : *scene_t_end;   // the run's end
    sc.n = read_n(s, overrides);
    const bool auto_domain = read_tube(s, gamma, sc);
    sc.model = read_model(s, gamma);
    sc.model.dt_min = 1e-12 * sc.t_end;   // a step this short means the run has stalled
    // The tube is the scene's whatever --t-end says: sized for its own
    // t_end, so a run cut short is the same tube stopped early (sized for a
    // shorter time it would be the whole run again, scaled down: a Riemann
    // problem is self-similar), and for a later --t-end, so that its waves
    // still reach no end.
    if (auto_domain) size_domain_from_waves(s, sc, std::max(sc.t_end, scene_t_end.value_or(sc.t_end)));
    if (!(sc.x0 > sc.x_min && sc.x0 < sc.x_max))
        s.fail("x0", "must lie inside the domain (" + shortest(sc.x_min) + ", " + shortest(sc.x_max) + ")");
    if (sc.x1 && !(*sc.x1 > sc.x0 && *sc.x1 < sc.x_max)) s.fail("x1", "must lie between x0 and x_max");
    // The particles must be told apart: their spacing well above the
    // rounding of their positions.
    const double size = std::max({1.0, std::abs(sc.x_min), std::abs(sc.x_max)});
    if (!((sc.x_max - sc.x_min) / sc.n > 1e-9 * size))
        s.fail("domain", "too narrow for " + std::to_string(sc.n) + " particles: their spacing would be " +
                             shortest((sc.x_max - sc.x_min) / sc.n) + ", below 1e-9 of the positions' size " +
                             shortest(size));
    check_particles_per_state(s, sc, overrides);
    // The exact solution of two states is part of the run (its error and its
    // figure): states for which it cannot be found are refused here.
    if (sc.has_exact_solution()) {
        try {
            exact_solution(sc.tube(), gamma);
        } catch (const std::domain_error&) {
            // vacuum: a run without an exact solution
        } catch (const std::exception& e) {
            s.fail("left", std::string("with the right state: ") + e.what());
        }
    }
    read_outputs(s, scene_t_end, sc);
    return sc;
}

}  // namespace sph
