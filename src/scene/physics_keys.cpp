#include "scene/physics_keys.hpp"

#include <cmath>

#include "io/text.hpp"
#include "scene/limits.hpp"
#include "sph/model_names.hpp"
#include "sph/models.hpp"

namespace sph {

namespace {

using Type = PhysicsKey::Type;

// A choice's names and values (sph/model_names.hpp).
template <class E>
std::vector<std::pair<std::string, int>> choices_of() {
    std::vector<std::pair<std::string, int>> out;
    for (const auto& n : names(E{})) out.emplace_back(n.name, int(n.value));
    return out;
}

// A choice's get and set: the enum as its integer value.
template <class E, E Model::*field>
double get_enum(const Model& m) { return double(int(m.*field)); }
template <class E, E Model::*field>
void set_enum(Model& m, double v) { m.*field = E(int(v)); }

const std::vector<PhysicsKey>& table() {
    static const std::vector<PhysicsKey> keys = {
    {"scheme", "scheme", Type::choice, every_scheme, choices_of<Scheme>(),
     "\"sph\": SPH with artificial viscosity (lesson 04 and the options of the lessons after it); \"gsph\": Godunov SPH (lesson 10), which sets no viscosity or conductivity and "
     "takes the exact solver at second order, the rest as here (below); \"mfm\": meshless finite mass (lesson 12), "
     "particles as cells of fixed mass with Riemann fluxes through their faces, HLLC at second order, CFL 0.8, its "
     "own step",
     get_enum<Scheme, &Model::scheme>, set_enum<Scheme, &Model::scheme>},
    {"faces", "meshless.faces", Type::choice, mfm_only, choices_of<Faces>(),
     "\"nearest\": each particle's faces halfway to its two neighbours, moving with their v* (a Lagrangian "
     "finite-volume scheme); \"kernel\": a face between every pair within the kernel's reach, of the area the "
     "kernel gives it (Hopkins 2015), which also sets cfl 0.4",
     [](const Model& m) { return double(int(m.meshless.faces)); },
     [](Model& m, double v) { m.meshless.faces = Faces(int(v)); }},
    {"riemann", "godunov.solver", Type::choice, riemann_schemes,
     choices_of<RiemannSolver>(),
     "who solves each pair's (each face's) Riemann problem",
     [](const Model& m) { return double(int(m.godunov.solver)); },
     [](Model& m, double v) { m.godunov.solver = RiemannSolver(int(v)); }},
    {"order", "godunov.order", Type::integer, riemann_schemes, {{"1", 1}, {"2", 2}},
     "2: the states carried to the pair's midpoint (mfm: to the face) with limited slopes; 1: each particle's own",
     [](const Model& m) { return double(m.godunov.order); }, [](Model& m, double v) { m.godunov.order = int(v); }},
    {"sph_in_rarefactions", "godunov.sph_in_rarefactions", Type::boolean, gsph_only, {},
     "true: a pair whose Riemann problem is two rarefactions with P* below both particles' P takes lesson 06's "
     "force and heat (each its own P) in place of P*, which heats gas expanding towards vacuum",
     [](const Model& m) { return m.godunov.sph_in_rarefactions ? 1.0 : 0.0; },
     [](Model& m, double v) { m.godunov.sph_in_rarefactions = v != 0.0; }},
    {"alpha", "viscosity.alpha", Type::number, sph_only, {}, "Monaghan's viscosity, its linear term (lesson 04)",
     [](const Model& m) { return m.viscosity.alpha; }, [](Model& m, double v) { m.viscosity.alpha = v; }},
    {"beta", "viscosity.beta", Type::number, sph_only, {}, "... and its quadratic term",
     [](const Model& m) { return m.viscosity.beta; }, [](Model& m, double v) { m.viscosity.beta = v; }},
    {"cfl", "cfl", Type::number, every_scheme, {}, "the time-step factor (mfm: of eq. (12.7), 0.4 with faces = \"kernel\")",
     [](const Model& m) { return m.cfl; }, [](Model& m, double v) { m.cfl = v; }},
    {"timestep", "time_step", Type::choice, particle_schemes,
     choices_of<TimeStep>(),
     "\"sound\": eq. (4), the worksheet's; \"signal\": also sees approaching particles",
     get_enum<TimeStep, &Model::time_step>, set_enum<TimeStep, &Model::time_step>},
    {"energy_update", "energy_update", Type::choice, particle_schemes,
     choices_of<EnergyUpdate>(),
     "\"euler\": eq. (11) as printed; \"trapezoid\": eps by the mean of the step's two rates",
     get_enum<EnergyUpdate, &Model::energy_update>, set_enum<EnergyUpdate, &Model::energy_update>},
    {"energy", "energy", Type::choice, sph_only,
     choices_of<EnergyEquation>(),
     "\"symmetric\": eq. (12), the worksheet's; \"pdv\": each particle its own P dV work",
     get_enum<EnergyEquation, &Model::energy>, set_enum<EnergyEquation, &Model::energy>},
    {"max_steps", "max_steps", Type::integer, every_scheme, {}, "the guard that stops a run which would never end",
     [](const Model& m) { return double(m.max_steps); }, [](Model& m, double v) { m.max_steps = long(v); }},
    {"smoothing", "smoothing", Type::choice, particle_schemes,
     choices_of<Smoothing>(),
     "how h is found: \"fixed\" (the worksheet's), \"adaptive\", \"lagged\", \"grad_h\" (lesson 06)",
     get_enum<Smoothing, &Model::smoothing>, set_enum<Smoothing, &Model::smoothing>},
    {"h_over_dx", "h_over_dx", Type::number, every_scheme, {},
     "h over the particle spacing (m/rho where h follows rho; mfm: h = h_over_dx m/rho, which only its kernel faces use)",
     [](const Model& m) { return m.h_over_dx; }, [](Model& m, double v) { m.h_over_dx = v; }},
    {"conductivity", "conductivity.alpha_u", Type::number, sph_only, {},
     "alpha_u of Price's artificial conductivity, 0 is none, 1 Price's value (lesson 07)",
     [](const Model& m) { return m.conductivity.alpha_u; }, [](Model& m, double v) { m.conductivity.alpha_u = v; }},
    {"conductivity_form", "conductivity.form", Type::choice, sph_only, choices_of<ConductivityForm>(),
     "\"price\": on eps_i - eps_j (lesson 07); \"pressure_levelling\": on the pressure difference, and none between "
     "approaching particles (lesson 11)",
     [](const Model& m) { return double(int(m.conductivity.form)); },
     [](Model& m, double v) { m.conductivity.form = ConductivityForm(int(v)); }},
    {"viscosity_switch", "viscosity_switch.on", Type::boolean, sph_only, {},
     "true: each particle's alpha between alpha_min and alpha (lesson 08)",
     [](const Model& m) { return m.viscosity_switch.on ? 1.0 : 0.0; },
     [](Model& m, double v) { m.viscosity_switch.on = v != 0.0; }},
    {"alpha_min", "viscosity_switch.alpha_min", Type::number, sph_only, {}, "the switch's floor",
     [](const Model& m) { return m.viscosity_switch.alpha_min; },
     [](Model& m, double v) { m.viscosity_switch.alpha_min = v; }},
    {"sigma", "viscosity_switch.sigma", Type::number, sph_only, {},
     "the switch's decay: alpha_i relaxes over h / (sigma c_s)",
     [](const Model& m) { return m.viscosity_switch.sigma; }, [](Model& m, double v) { m.viscosity_switch.sigma = v; }},
    {"kernel", "kernel", Type::choice, every_scheme,
     choices_of<Kernel>(),
     "\"m4\": eq. (10); \"wendland_c2\": lesson 09, wants h_over_dx 3 or more",
     get_enum<Kernel, &Model::kernel>, set_enum<Kernel, &Model::kernel>},
    {"formulation", "formulation", Type::choice, sph_only, choices_of<Formulation>(),
     "\"density_energy\": P = (gamma - 1) rho eps (lesson 03); \"pressure_energy\": P summed over the "
     "neighbours, and h from it with smoothing = \"grad_h\" (lesson 11)",
     get_enum<Formulation, &Model::formulation>, set_enum<Formulation, &Model::formulation>},
    };
    return keys;
}

// A TOML float that reads back as the same double: 1.0, 0.25, 1e-12.
std::string toml_float(double v) {
    std::string s = shortest(v);
    if (std::isfinite(v) && s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

bool of_scheme(const PhysicsKey& k, Scheme scheme) { return k.scheme.of(scheme); }

// Between two marks, appended rather than added: GCC 12's -Wrestrict
// misfires on "literal" + std::string.
std::string between(char mark, const std::string& s) {
    std::string t(1, mark);
    t += s;
    t += mark;
    return t;
}
std::string quoted(const std::string& s) { return between('"', s); }

// Where a choice's value has no name (a Model no scene can give).
std::string choice_name(const PhysicsKey& k, int value) {
    for (const auto& [name, v] : k.choices)
        if (v == value) return name;
    return between('?', std::to_string(value));
}

// A key's ranges from the table of limits: "[0, 10]", or, where it has
// two, each with when it holds.
std::string ranges(const std::string& key) {
    std::vector<const KeyRange*> of_key;
    for (const auto& r : key_ranges)
        if (r.key == "physics." + key) of_key.push_back(&r);
    std::string text;
    for (const KeyRange* r : of_key) {
        if (!text.empty()) text += "; ";
        text += range_text(*r);
        if (of_key.size() > 1) text += " " + r->note;
    }
    return text;
}

}  // namespace

const std::vector<PhysicsKey>& physics_keys() { return table(); }

std::vector<std::string> physics_key_names() {
    std::vector<std::string> names;
    for (const auto& k : table()) names.push_back(k.key);
    return names;
}

std::vector<std::string> physics_key_names_refused_by(Scheme scheme) {
    std::vector<std::string> names;
    for (const auto& k : table())
        if (!k.scheme.of(scheme)) names.push_back(k.key);
    return names;
}

Model scheme_default_model(Scheme scheme, const Model& from) {
    switch (scheme) {
        case Scheme::gsph: return godunov_default_model(from);
        case Scheme::mfm: return meshless_default_model(from);
        case Scheme::sph: break;
    }
    return from;
}

std::string schemes_text(const KeyScheme& k) {
    if (k.every()) return "all";
    std::string text;
    for (const auto& n : names(Scheme{}))
        if (k.of(n.value)) text += (text.empty() ? "" : ", ") + std::string(n.name);
    return text;
}

std::string toml_value(const PhysicsKey& k, const Model& m) {
    const double v = k.get(m);
    switch (k.type) {
        case Type::number: return toml_float(v);
        case Type::integer: return std::to_string(static_cast<long long>(v));
        case Type::boolean: return v != 0.0 ? "true" : "false";
        case Type::choice: return quoted(choice_name(k, int(v)));
    }
    return "";
}

// "KEY = VALUE" for every key of m's scheme, in the table's order.
std::vector<std::string> key_lines(const Model& m) {
    std::vector<std::string> lines;
    for (const auto& k : table())
        if (of_scheme(k, m.scheme)) lines.push_back(k.key + " = " + toml_value(k, m));
    return lines;
}

std::string model_toml(const Model& m) {
    std::string s = "gamma = " + toml_float(m.gamma) + "\nboundary = " + quoted(name(m.boundary)) + "\n\n[physics]\n";
    for (const auto& line : key_lines(m)) s += line + "\n";
    return s;
}

std::string model_line(const Model& m) {
    std::string s = "gamma = " + toml_float(m.gamma) + ", boundary = " + quoted(name(m.boundary));
    for (const auto& line : key_lines(m)) s += ", " + line;
    return s;
}

std::string integer_choices_text(const PhysicsKey& k) {
    std::string text;
    for (std::size_t i = 0; i < k.choices.size(); ++i)
        text += (i == 0 ? "" : i + 1 == k.choices.size() ? " or " : ", ") + k.choices[i].first;
    return text;
}

std::string physics_keys_markdown() {
    std::string md = "| key | default | takes | scheme | what it sets (`sph::Model`) |\n|---|---|---|---|---|\n";
    for (const auto& k : table()) {
        std::string takes;
        switch (k.type) {
            case Type::number: takes = "a number in " + ranges(k.key); break;
            case Type::integer:
                takes = k.choices.empty() ? "an integer in " + ranges(k.key) : integer_choices_text(k);
                break;
            case Type::boolean: takes = "true or false"; break;
            case Type::choice:
                for (const auto& [name, v] : k.choices) {
                    if (!takes.empty()) takes += ", ";
                    takes += between('`', quoted(name));
                }
                break;
        }
        // The default in its first scheme, then in each other whose differs.
        std::string defaults, first;
        for (const auto& n : names(Scheme{})) {
            if (!k.scheme.of(n.value)) continue;
            const std::string v = toml_value(k, scheme_default_model(n.value));
            if (defaults.empty()) {
                defaults = between('`', v);
                first = v;
            } else if (v != first && k.key != "scheme") {   // (the scheme's own "default" is no default)
                defaults += "; " + std::string(n.name) + ": " + between('`', v);
            }
        }
        for (const std::string& cell : {between('`', k.key), defaults, takes, schemes_text(k.scheme),
                                        between('`', k.field) + ": " + k.help}) {
            md += "| ";
            md += cell;
            md += " ";
        }
        md += "|\n";
    }
    return md;
}

}  // namespace sph
