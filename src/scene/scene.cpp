#include "scene/scene.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/input_file.hpp"
#include "io/text.hpp"
#include "scene/limits.hpp"
#include "scene/physics_keys.hpp"
#include "scene/scene_run.hpp"
#include "sph/model_names.hpp"
#include "sph/particles.hpp"
#include "sph/riemann.hpp"

namespace sph {
namespace {

// The keys a scene may have, table by table.
const std::vector<std::string> top_keys = {"name", "description", "gamma", "t_end", "domain", "x0", "x1", "n",
                                           "layout", "left", "middle", "right", "outputs", "boundary", "physics"};
const std::vector<std::string> state_keys = {"rho", "v", "P", "eps"};
// (A function: the table is another file's, not ready before main.)
const std::vector<std::string>& physics_key_list() {
    static const std::vector<std::string> names = physics_key_names();   // scene/physics_keys.hpp
    return names;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::string nearest(const std::string& word, const std::vector<std::string>& choices) {
    std::string best;
    std::size_t best_d = 1000;
    for (const auto& c : choices)
        if (const auto d = edit_distance(word, c); d < best_d) { best_d = d; best = c; }
    return best_d <= std::max<std::size_t>(2, word.size() / 3) ? best : "";
}

std::string join(const std::vector<std::string>& words) {
    std::string s;
    for (const auto& w : words) s += (s.empty() ? "" : ", ") + w;
    return s;
}

// --- How deep TOML text nests, found before toml++ reads it (limits.hpp:
// max_nesting). A small pass over TOML's lexical structure: strings (basic,
// literal, multi-line), comments, keys (bare, quoted, dotted), table
// headers, arrays and inline tables. Each part of a key adds a level to
// the table it is in, and each array a level to its elements. Text that is
// not TOML is passed over loosely (toml++ then says what is wrong), but
// nothing is counted shallower than toml++ would nest it, and the pass keeps
// no stack of its own beyond the limit.
class NestingScan {
public:
    NestingScan(std::string_view text, int limit) : t_(text), limit_(limit) {}

    // The line where the nesting first passes the limit, or 0.
    std::size_t first_line_too_deep() {
        int header = 0;   // the parts of the current [table] header
        while (i_ < t_.size() && !found_) {
            const char c = t_[i_];
            if (c == '\n') { ++line_; ++i_; }
            else if (c == ' ' || c == '\t' || c == '\r') ++i_;
            else if (c == '#') skip_comment();
            else if (c == '[') {
                ++i_;
                if (i_ < t_.size() && t_[i_] == '[') ++i_;
                header = key(0);
                while (i_ < t_.size() && t_[i_] == ']') ++i_;
            } else {
                const std::size_t at = i_;
                const int depth = key(header);
                skip_blanks();
                if (i_ < t_.size() && t_[i_] == '=') {
                    ++i_;
                    value(depth);
                } else if (i_ == at) {
                    ++i_;   // not TOML: toml++ will say so
                }
            }
        }
        return found_ ? found_line_ : 0;
    }

private:
    void check(int depth) {
        if (depth > limit_ && !found_) { found_ = true; found_line_ = line_; }
    }
    void skip_blanks() {
        while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\t')) ++i_;
    }
    void skip_comment() {
        while (i_ < t_.size() && t_[i_] != '\n') ++i_;
    }
    // A string starting at i_ ("...", '...', """...""", '''...'''), to just after its end.
    void skip_string() {
        const char q = t_[i_];
        const bool multi = t_.substr(i_, 3) == std::string(3, q);
        i_ += multi ? 3 : 1;
        while (i_ < t_.size()) {
            const char c = t_[i_];
            if (c == '\\' && q == '"') {   // an escape; in a multi-line string it may end the line
                if (i_ + 1 < t_.size() && t_[i_ + 1] == '\n') ++line_;
                i_ += 2;
                continue;
            }
            if (c == '\n') {
                if (!multi) return;   // unterminated: toml++ will say so
                ++line_;
            }
            if (c == q && (!multi || t_.substr(i_, 3) == std::string(3, q))) {
                i_ += multi ? 3 : 1;
                while (multi && i_ < t_.size() && t_[i_] == q) ++i_;   // up to two quotes may end the content
                return;
            }
            ++i_;
        }
    }
    static bool bare(char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    }
    // A key (its dotted parts) starting at i_, in a table at depth base;
    // returns the depth of what it names.
    int key(int base) {
        int parts = 0;
        for (;;) {
            skip_blanks();
            if (i_ < t_.size() && (t_[i_] == '"' || t_[i_] == '\'')) skip_string();
            else if (i_ < t_.size() && bare(t_[i_])) while (i_ < t_.size() && bare(t_[i_])) ++i_;
            else break;
            ++parts;
            check(base + parts);
            if (found_) break;
            skip_blanks();
            if (i_ < t_.size() && t_[i_] == '.') ++i_;
            else break;
        }
        return base + parts;
    }
    // A value at depth d, starting at i_: a scalar, or arrays and inline
    // tables nested in it, to its end. What is open is counted, not kept:
    // the scan fails before more than limit_ levels are open.
    void value(int d) {
        std::string open;      // '[' or '{' for each level open, at most limit_ + 1 of them
        std::vector<int> at;   // the depth of each open level's elements (an array) or of the table (an inline table)
        const auto after_key_in_table = [&] {   // within { }: KEY = VALUE
            skip_blanks();
            if (i_ < t_.size() && t_[i_] == '}') return;
            const int depth = key(at.back());
            skip_blanks();
            if (i_ < t_.size() && t_[i_] == '=') ++i_;
            d = depth;
        };
        while (i_ < t_.size() && !found_) {
            const char c = t_[i_];
            if (c == ' ' || c == '\t' || c == '\r') ++i_;
            else if (c == '\n') {
                if (open.empty()) return;
                ++line_;
                ++i_;
            } else if (c == '#') {
                skip_comment();
            } else if (c == '"' || c == '\'') {
                skip_string();
                if (open.empty()) return;
            } else if (c == '[') {
                ++i_;
                check(d + 1);
                open += '[';
                at.push_back(d + 1);
                d += 1;
            } else if (c == '{') {
                ++i_;
                check(d + 1);
                open += '{';
                at.push_back(d);
                after_key_in_table();
            } else if (c == ']' || c == '}') {
                ++i_;
                if (open.empty()) return;
                open.pop_back();
                at.pop_back();
                if (open.empty()) return;
                d = at.back();
            } else if (c == ',') {
                ++i_;
                if (open.empty()) return;
                d = at.back();
                if (open.back() == '{') after_key_in_table();
            } else {
                // A number, a boolean, a date: to the next separator.
                while (i_ < t_.size() && std::string_view(" \t\r\n,]}#").find(t_[i_]) == std::string_view::npos) ++i_;
                if (open.empty()) return;
            }
        }
    }

    std::string_view t_;
    int limit_;
    std::size_t i_ = 0, line_ = 1, found_line_ = 0;
    bool found_ = false;
};

// The scene's keys, from the file or a --set override, with where each came from.
class Source {
public:
    Source(std::string file, toml::table table) : file_(std::move(file)), table_(std::move(table)) {}

    // KEY=VALUE, VALUE in TOML syntax (a bare word is a string). A table,
    // --set 'left={rho=5, P=1}', replaces the file's whole table.
    void add_override(const std::string& assignment) {
        const std::string shown = "--set " + printable(assignment);
        const auto eq = assignment.find('=');
        if (eq == std::string::npos || eq == 0)
            throw SceneError(shown + ": expected KEY=VALUE, e.g. --set physics.alpha=0.5");
        const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
        check_known(key, shown);
        // One value: a line break would make the rest a document of its own,
        // with keys of its own.
        if (std::any_of(value.begin(), value.end(), [](char c) { return (c >= 0 && c < 0x20 && c != '\t') || c == 0x7f; }))
            throw SceneError(shown + ": the value holds a line break or a control character; a --set value is one TOML value on one line");
        if (NestingScan("value = " + value, max_nesting - int(std::count(key.begin(), key.end(), '.'))).first_line_too_deep())
            throw SceneError(shown + ": the value nests more than " + std::to_string(max_nesting) +
                             " deep (arrays, inline tables, dotted keys); a scene's keys go 2 deep");
        toml::table parsed;
        try {
            parsed = toml::parse("value = " + value);
        } catch (const toml::parse_error& e) {
            // Bare words are strings: --set layout=equal_mass.
            try {
                if (value.find_first_of("\"\\\n\r") != std::string::npos) throw;
                parsed = toml::parse("value = \"" + value + "\"");
            } catch (const toml::parse_error&) {
                throw SceneError(shown + ": the value is not a TOML value: " + std::string(e.description()));
            }
        }
        if (const toml::table* t = parsed.get("value")->as_table())
            for (auto&& [k, node] : *t) {
                (void)node;
                check_known(key + "." + std::string(k.str()), shown);
            }
        overrides_[key] = {assignment, std::move(parsed)};
    }

    // The node at a dotted key, or null: from a --set of the key, or of the
    // table it is in, or else from the file.
    const toml::node* get(const std::string& key) const {
        if (auto it = overrides_.find(key); it != overrides_.end()) return it->second.table.get("value");
        if (const Override* o = table_override(key)) return o->table.get("value")->as_table()->get(key.substr(key.find('.') + 1));
        return table_.at_path(key).node();
    }

    std::string where(const std::string& key) const {
        if (auto it = overrides_.find(key); it != overrides_.end()) return "--set " + printable(it->second.assignment);
        if (const Override* o = table_override(key)) return "--set " + printable(o->assignment);
        if (const toml::node* n = table_.at_path(key).node(); n && n->source().begin.line)
            return file_ + ":" + std::to_string(n->source().begin.line);
        return file_;
    }

    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        throw SceneError(where(key) + ": " + key + ": " + what);
    }

    // Unknown keys anywhere in the file, with the nearest known one.
    void check_file_keys() const {
        for (auto&& [k, node] : table_) {
            const std::string key(k.str());
            check_known(key, file_ + ":" + std::to_string(k.source().begin.line));
            if (const toml::table* t = node.as_table()) {
                for (auto&& [k2, node2] : *t) {
                    (void)node2;
                    check_known(key + "." + std::string(k2.str()),
                                file_ + ":" + std::to_string(k2.source().begin.line ? k2.source().begin.line
                                                                                  : k.source().begin.line));
                }
            }
        }
    }

private:
    static void check_known(const std::string& key, const std::string& where) {
        const auto dot = key.find('.');
        const std::string head = key.substr(0, dot);
        if (std::find(top_keys.begin(), top_keys.end(), head) == top_keys.end()) {
            const std::string guess = nearest(head, top_keys);
            throw SceneError(where + ": unknown key '" + printable(head) + "'" +
                             (guess.empty() ? "; known keys: " + join(top_keys) : " (did you mean '" + guess + "'?)"));
        }
        if (dot == std::string::npos) return;
        const std::string tail = key.substr(dot + 1);
        const auto& allowed = head == "physics" ? physics_key_list()
                              : (head == "left" || head == "right" || head == "middle") ? state_keys
                                                                                         : std::vector<std::string>{};
        if (allowed.empty())
            throw SceneError(where + ": '" + head + "' has no sub-keys, so '" + printable(key) + "' is unknown");
        if (std::find(allowed.begin(), allowed.end(), tail) == allowed.end()) {
            const std::string guess = nearest(tail, allowed);
            throw SceneError(where + ": unknown key '" + printable(key) + "'" +
                             (guess.empty() ? "; " + head + " takes " + join(allowed)
                                            : " (did you mean '" + head + "." + guess + "'?)"));
        }
    }

    struct Override {
        std::string assignment;
        toml::table table;
    };
    // The --set that gave the whole table a dotted key is in, if one did.
    const Override* table_override(const std::string& key) const {
        const auto dot = key.find('.');
        if (dot == std::string::npos) return nullptr;
        const auto it = overrides_.find(key.substr(0, dot));
        if (it == overrides_.end() || !it->second.table.get("value")->is_table()) return nullptr;
        return &it->second;
    }
    std::string file_;
    toml::table table_;
    std::map<std::string, Override> overrides_;
};

// "string", "integer", "table", ...: toml++'s own name of a node's type.
std::string type_name(const toml::node& n) {
    std::ostringstream out;
    out << n.type();
    return out.str();
}

// A number node's value as a double: a float as it is, an integer converted
// (toml++ will not convert one that a double cannot hold exactly).
double to_double(const toml::node& n) {
    if (const auto* i = n.as_integer()) return double(i->get());
    return n.as_floating_point()->get();
}

double number(const Source& s, const std::string& key, const std::optional<double>& fallback = std::nullopt) {
    const toml::node* n = s.get(key);
    if (!n) {
        if (fallback) return *fallback;
        s.fail(key, "missing: expected a number");
    }
    if (!n->is_number()) s.fail(key, "expected a number, got " + type_name(*n));
    const double v = to_double(*n);
    if (!std::isfinite(v)) s.fail(key, "expected a finite number, got " + shortest(v));
    return v;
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

std::string text(const Source& s, const std::string& key, const std::optional<std::string>& fallback = std::nullopt) {
    const toml::node* n = s.get(key);
    if (!n) {
        if (fallback) return *fallback;
        s.fail(key, "missing: expected a string");
    }
    if (!n->is_string()) s.fail(key, "expected a string, got " + type_name(*n));
    return n->value<std::string>().value();
}

template <class E>
E choice(const Source& s, const std::string& key, const std::vector<std::pair<std::string, E>>& options, E fallback) {
    if (!s.get(key)) return fallback;
    const std::string v = text(s, key);
    std::vector<std::string> names;
    for (const auto& [name, e] : options) {
        if (v == name) return e;
        names.push_back("\"" + name + "\"");
    }
    s.fail(key, "\"" + printable(v) + "\" is not one of " + join(names));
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

// --- Parsing: the file, every key known, and the --set overrides on top.

// shown: how the messages name the file (a preset as scenes/NAME.toml, not
// by where this machine keeps it).
Source parse(const std::filesystem::path& path, const std::string& shown, const std::vector<std::string>& set) {
    const std::string file = printable(shown);
    std::string content;
    try {
        content = read_text(path, file, {"scene file"}, scene_file_limits);
    } catch (const InputError& e) {
        throw SceneError(e.what());
    }
    if (const std::size_t line = NestingScan(content, max_nesting).first_line_too_deep())
        throw SceneError(file + ":" + std::to_string(line) + ": keys nest more than " + std::to_string(max_nesting) +
                         " deep here (dotted parts, table headers, arrays and inline tables); a scene's go 2 deep, "
                         "as physics.alpha");
    toml::table table;
    try {
        table = toml::parse(content, path.string());
    } catch (const toml::parse_error& e) {
        throw SceneError(file + ":" + std::to_string(e.source().begin.line) + ": malformed TOML: " +
                         printable(e.description()));
    }
    Source s(file, std::move(table));
    s.check_file_keys();
    for (const auto& assignment : set) s.add_override(assignment);
    return s;
}

// --- Validation: each key read with its type and range checked.

double read_t_end(const Source& s, const SceneOverrides& overrides) {
    const double t_end = overrides.t_end ? *overrides.t_end : number(s, "t_end");
    const KeyRange& r = range_of("t_end");
    if (!(t_end > r.lo && t_end <= r.hi))
        throw SceneError((overrides.t_end ? std::string("--t-end") : s.where("t_end") + ": t_end") +
                         ": must be a finite number in " + range_text(r) + ", got " + shortest(t_end));
    return t_end;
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
    struct Stretch { const char* name; double lo, hi; GasState state; };
    std::vector<Stretch> stretches;
    if (sc.middle)
        stretches = {{"left", sc.x_min, sc.x0, sc.left}, {"middle", sc.x0, *sc.x1, *sc.middle}, {"right", *sc.x1, sc.x_max, sc.right}};
    else
        stretches = {{"left", sc.x_min, sc.x0, sc.left}, {"right", sc.x0, sc.x_max, sc.right}};
    std::vector<Region> regions;
    double total = 0;   // length or mass, as the layout shares out the particles
    for (const auto& r : stretches) {
        regions.push_back({r.lo, r.hi, r.state});
        total += (sc.layout == Layout::equal_mass ? r.state.rho : 1.0) * (r.hi - r.lo);
    }
    const Lattice lattice = sph::lattice(regions, sc.n, sc.layout);
    for (const auto& r : stretches) {
        const long count = std::count_if(lattice.x.begin(), lattice.x.end(), [&](double x) { return x > r.lo && x <= r.hi; });
        if (count >= min_particles_per_state) continue;
        const double share = (sc.layout == Layout::equal_mass ? r.state.rho : 1.0) * (r.hi - r.lo) / total;
        const double needed = std::ceil(min_particles_per_state / share);
        const std::string layout = sc.layout == Layout::equal_mass ? "equal_mass" : "equal_spacing";
        const std::string other = sc.layout == Layout::equal_mass ? "equal_spacing" : "equal_mass";
        throw SceneError((overrides.n ? std::string("--n") : s.where("n") + ": n") + ": the " + r.name +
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
            const std::string note = k.key != "h_over_dx"                ? ""
                                     : m.smoothing == Smoothing::fixed ? "with smoothing = \"fixed\""
                                                                       : "where h follows rho (every other smoothing)";
            k.set(m, ranged(s, key, number(s, key, k.get(m)), note));
            return;
        }
        case PhysicsKey::Type::integer: {
            const toml::node* n = s.get(key);
            if (!n) return;
            if (!k.choices.empty()) {   // one of a few values
                std::vector<std::string> names;
                for (const auto& [name, v] : k.choices) names.push_back(name);
                std::string listed;
                for (std::size_t i = 0; i < names.size(); ++i)
                    listed += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
                if (n->is_integer())
                    for (const auto& [name, v] : k.choices)
                        if (n->value<std::int64_t>().value() == v) return k.set(m, v);
                s.fail(key, "expected " + listed);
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
            std::vector<std::pair<std::string, int>> options(k.choices.begin(), k.choices.end());
            k.set(m, choice<int>(s, key, options, int(k.get(m))));
            return;
        }
    }
}

// The boundary and the [physics] table, on top of scene_default_model(); a
// key of one scheme set with the other is refused.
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
            const bool gsph = m.scheme == Scheme::gsph;
            for (const auto& other : physics_key_names(gsph ? KeyScheme::sph : KeyScheme::gsph))
                if (s.get("physics." + other))
                    s.fail("physics." + other,
                           gsph ? "has no meaning with scheme = \"gsph\": the pair's Riemann problem takes the place of the "
                                  "viscosity, the conductivity and the energy equation (to replace a whole [physics] "
                                  "table: --set 'physics={scheme=\"gsph\"}')"
                                : "belongs to Godunov SPH: set physics.scheme = \"gsph\" with it");
            if (gsph) m = godunov_default_model(m);
        }
        // Checked whether or not the switch is on: a value out of range is an
        // error even where it has no effect yet.
        if (k.key == "alpha_min" && m.viscosity_switch.on && !(m.viscosity_switch.alpha_min <= m.viscosity.alpha))
            s.fail("physics.alpha_min", "must be at most alpha (" + shortest(m.viscosity.alpha) +
                                            ") when the switch is on, got " + shortest(m.viscosity_switch.alpha_min));
    }
    return m;
}

// --- The "auto" domain: just the gas that the exact solution's outermost
// waves reach by t_end, plus 10 % of the span on each side.

void size_domain_from_waves(const Source& s, Scene& sc) {
    if (sc.middle) s.fail("domain", "\"auto\" needs a two-state tube (no middle state)");
    try {
        const ExactRiemann exact = exact_solution(sc.tube(), sc.model.gamma);
        if (!exact_is_finite(exact))
            s.fail("domain", "\"auto\" needs an exact solution, and this one's star state is all but vacuum "
                             "(p* = " + shortest(exact.p_star()) + "): give [x_min, x_max]");
        const auto w = exact.waves();
        // The gas that a wave has reached by t_end started within
        // (S_L - v_L) t_end left of x0 (and (S_R - v_R) t_end right of it):
        // the waves run at S through gas moving at v.
        const double lo = sc.x0 + std::min(0.0, w.left_head - sc.left.v) * sc.t_end;
        const double hi = sc.x0 + std::max(0.0, w.right_head - sc.right.v) * sc.t_end;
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

// Outputs: ascending times in (0, t_end]; t_end is always the last.
void read_outputs(const Source& s, const SceneOverrides& overrides, Scene& sc) {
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
            if (overrides.t_end && t > sc.t_end) continue;   // cut short by --t-end
            if (!(t > 0.0 && t <= sc.t_end))
                s.fail("outputs", shortest(t) + " is outside (0, t_end = " + shortest(sc.t_end) + "]");
            sc.outputs.push_back(t);
        }
    }
    std::sort(sc.outputs.begin(), sc.outputs.end());
    sc.outputs.erase(std::unique(sc.outputs.begin(), sc.outputs.end()), sc.outputs.end());
    if (sc.outputs.empty() || sc.outputs.back() != sc.t_end) sc.outputs.push_back(sc.t_end);
}

}  // namespace

const KeyRange& range_of(const std::string& key, const std::string& note) {
    for (const auto& r : key_ranges)
        if (r.key == key && (note.empty() || r.note == note)) return r;
    throw std::logic_error("no range for the key " + key + (note.empty() ? "" : " (" + note + ")"));
}

std::string range_text(const KeyRange& r) {
    const auto number = [&](double v) { return r.integer ? std::to_string(std::int64_t(v)) : shortest(v); };
    return std::string(r.lo_open ? "(" : "[") + number(r.lo) + ", " + number(r.hi) + "]";
}

std::string limits_markdown() {
    std::string md = "| key | range | where, or what else |\n|---|---|---|\n";
    const auto row = [&](const std::string& key, const std::string& range, const std::string& note) {
        md += "| `" + key + "` | " + range + " |" + (note.empty() ? "" : " " + note) + " |\n";
    };
    for (const auto& r : key_ranges) row(r.key, range_text(r), r.note);
    row("outputs", "at most " + std::to_string(max_outputs) + " times", "each in (0, t_end]");
    row("name", "1 to " + std::to_string(max_name_length) + " characters",
        "letters, digits, `_`, `-` or `.`, not starting with `.` or `-`");
    md += "\n| what | limit |\n|---|---|\n";
    md += "| a scene file | " + size_text(scene_file_limits.max_bytes) + ", " + std::to_string(scene_file_limits.max_lines) +
          " lines; keys nested at most " + std::to_string(max_nesting) + " deep |\n";
    md += "| a CSV that `sph compare` or `--reference` reads | " + size_text(csv_limits.file.max_bytes) + ", " +
          std::to_string(csv_limits.file.max_lines) + " lines of at most " +
          std::to_string(csv_limits.file.max_line_length) + " bytes, " + std::to_string(csv_limits.max_columns) +
          " columns, values within ±" + shortest(csv_limits.max_magnitude) + " |\n";
    md += "| an output's name | at most the file system's NAME_MAX (255 bytes on most) less " +
          std::to_string(temporary_suffix_length()) + ", its temporary's suffix |\n";
    md += "| a `--reference` line on a figure | drawn whole up to " + std::to_string(reference_drawn_whole) +
          " rows, past that from " + std::to_string(reference_drawn_stretches) + " stretches of x |\n";
    md += "| the CSV that `sph bench --replot` reads | " + size_text(bench_csv_limits.max_bytes) + ", " +
          std::to_string(bench_csv_limits.max_lines) + " lines of at most " +
          std::to_string(bench_csv_limits.max_line_length) + " bytes |\n";
    md += "| a run, unless `--yes` | " + std::to_string(max_files_without_yes) + " files written, " +
          size_text(std::uintmax_t(max_bytes_without_yes)) + " written (estimated), " +
          shortest(max_seconds_without_yes / 60) + " minutes (estimated) |\n";
    return md;
}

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
    const Source s = parse(path, preset ? "scenes/" + name_or_path + ".toml" : path.string(), overrides.set);

    Scene sc;
    sc.source = preset ? "scenes/" + name_or_path + ".toml" : path.filename().string();
    sc.file = path;
    sc.name = text(s, "name");
    check_name(s, sc.name);
    sc.description = text(s, "description", std::string());
    const double gamma = ranged(s, "gamma", number(s, "gamma"));
    sc.t_end = read_t_end(s, overrides);
    sc.n = read_n(s, overrides);
    const bool auto_domain = read_tube(s, gamma, sc);
    sc.model = read_model(s, gamma);
    sc.model.dt_min = 1e-12 * sc.t_end;   // a step this short means the run has stalled
    if (auto_domain) size_domain_from_waves(s, sc);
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
    read_outputs(s, overrides, sc);
    return sc;
}

}  // namespace sph
