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

namespace sph {

// Which scheme a key belongs to: a key of one scheme set with the other is
// refused, rather than quietly ignored.
enum class KeyScheme { both, sph, gsph };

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

// The keys' names, of one scheme or (KeyScheme::both) of all.
std::vector<std::string> physics_key_names();
std::vector<std::string> physics_key_names(KeyScheme only);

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

// scenes/README.md's table of the [physics] keys, with the defaults of a
// scene (scene_default_model(), and godunov_default_model() for Godunov
// SPH's own keys).
std::string physics_keys_markdown();

}  // namespace sph
