// The [physics] keys of a scene, in one table: each key's Model field, its
// type, the names of its choices, the scheme it belongs to and its help
// line. The scene loader reads the keys from it (scene.cpp), the unknown-key
// suggestions and the scheme checks come from it, the fuzz test draws its
// keys from it, scenes/README.md's table of keys is made from it (and a test
// holds the two equal), and model_toml() prints a Model with it. A key's
// range is in the table of limits (scene/limits.hpp, "physics.KEY").
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sph/model.hpp"
#include "sph/models.hpp"

namespace sph {

// Which schemes a key belongs to: a key set with a scheme it does not
// belong to is refused, rather than quietly ignored.
struct KeyScheme {
    bool sph = false, gsph = false, mfm = false;
    bool of(Scheme s) const { return s == Scheme::sph ? sph : s == Scheme::gsph ? gsph : mfm; }
    bool every() const { return sph && gsph && mfm; }
};
inline constexpr KeyScheme every_scheme{.sph = true, .gsph = true, .mfm = true};
inline constexpr KeyScheme sph_only{.sph = true};
inline constexpr KeyScheme gsph_only{.gsph = true};
inline constexpr KeyScheme mfm_only{.mfm = true};
inline constexpr KeyScheme particle_schemes{.sph = true, .gsph = true};   // the leap-frog's: not lesson 12's own step
inline constexpr KeyScheme riemann_schemes{.gsph = true, .mfm = true};    // the schemes with Riemann problems

struct PhysicsKey {
    enum class Type { number, integer, boolean, choice };
    std::string key;     // under [physics]
    std::string field;   // the Model field it sets
    Type type;
    KeyScheme scheme;
    // A choice's names and the enum's values, in the order the messages give
    // them; for an integer, the values it may take if only some (else its
    // range in the table of limits holds).
    std::vector<std::pair<std::string, int>> choices;
    std::string help;    // one line for scenes/README.md
    double (*get)(const Model&);
    void (*set)(Model&, double);
};

// Every [physics] key, in the order the loader reads them: scheme first
// (it picks the defaults of the rest), smoothing before h_over_dx (whose
// range depends on it).
const std::vector<PhysicsKey>& physics_keys();

// The keys' names: all of them, or those a scene with this scheme refuses.
std::vector<std::string> physics_key_names();
std::vector<std::string> physics_key_names_refused_by(Scheme scheme);

// The model a scene with this scheme starts from, its [physics] table
// aside: `from` (scene_default_model() unless given) with the scheme's own
// defaults (godunov_default_model, meshless_default_model, sph/models.hpp).
Model scheme_default_model(Scheme scheme, const Model& from = scene_default_model());

// A key's schemes, as scenes/README.md's table writes them: "all", "sph",
// "gsph, mfm", ...
std::string schemes_text(const KeyScheme& k);

// An integer key's values where it takes only some: "1 or 2".
std::string integer_choices_text(const PhysicsKey& k);

// A key's value in m as TOML: 1.0, 3, true, "grad_h".
std::string toml_value(const PhysicsKey& k, const Model& m);

// m as the lines of a scene that give it: gamma, boundary, and the
// [physics] table with every key of m's scheme. Loaded on any tube, they
// give m back (its guards dt_min and threads aside: a test holds this).
std::string model_toml(const Model& m);
// The same on one line, for messages: "gamma = 1.4, boundary = "fixed", alpha = 1.0, ...".
std::string model_line(const Model& m);

// scenes/README.md's table of the [physics] keys, with each key's default
// in each scheme it belongs to (scheme_default_model), the first scheme's
// and then the others' where they differ.
std::string physics_keys_markdown();

}  // namespace sph
