// Reading a scene's TOML: the file (bounded in size and nesting before
// toml++ sees it), the --set overrides on top, every key checked against the
// scene's schema with the nearest known key suggested, and each value read
// with its type checked. The messages name the file and line, or the --set,
// and the key. (Internal to the scene layer: scene.cpp says what the keys
// are and what they mean.)
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/text.hpp"
#include "scene/limits.hpp"
#include "scene/nesting.hpp"
#include "scene/scene.hpp"

namespace sph {

// The keys a scene may have: its top-level keys, and the keys of each that
// is a table (null for one that is not).
struct KeySchema {
    std::vector<std::string> top;
    std::function<const std::vector<std::string>*(const std::string& head)> sub_keys;
};

// The known word nearest to word, or "" if none is near.
std::string nearest(const std::string& word, const std::vector<std::string>& choices);
// "a, b, c".
std::string join(const std::vector<std::string>& words);

// The scene's keys, from the file or a --set override, with where each came
// from; every key is checked against the schema as it is read.
class Source {
public:
    Source(std::string file, toml::table table, const KeySchema& schema)
        : file_(std::move(file)), table_(std::move(table)), schema_(&schema) {}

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
        if (first_line_nested_deeper("value = " + value, max_nesting - int(std::count(key.begin(), key.end(), '.'))))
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
    void check_known(const std::string& key, const std::string& where) const {
        const auto dot = key.find('.');
        const std::string head = key.substr(0, dot);
        const auto& top = schema_->top;
        if (std::find(top.begin(), top.end(), head) == top.end()) {
            const std::string guess = nearest(head, top);
            throw SceneError(where + ": unknown key '" + printable(head) + "'" +
                             (guess.empty() ? "; known keys: " + join(top) : " (did you mean '" + guess + "'?)"));
        }
        if (dot == std::string::npos) return;
        const std::string tail = key.substr(dot + 1);
        const std::vector<std::string>* allowed = schema_->sub_keys(head);
        if (!allowed)
            throw SceneError(where + ": '" + head + "' has no sub-keys, so '" + printable(key) + "' is unknown");
        if (std::find(allowed->begin(), allowed->end(), tail) == allowed->end()) {
            const std::string guess = nearest(tail, *allowed);
            throw SceneError(where + ": unknown key '" + printable(key) + "'" +
                             (guess.empty() ? "; " + head + " takes " + join(*allowed)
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
    const KeySchema* schema_;
    std::map<std::string, Override> overrides_;
};

// The file at path, the --set assignments on top; shown: how the messages
// name the file (a preset as scenes/NAME.toml, not by where this machine
// keeps it).
Source parse(const std::filesystem::path& path, const std::string& shown, const std::vector<std::string>& set,
             const KeySchema& schema);

// "string", "integer", "table", ...: toml++'s own name of a node's type.
std::string type_name(const toml::node& n);
// A number node's value as a double: a float as it is, an integer converted.
double to_double(const toml::node& n);
// A number at key, or fallback if it is missing (an error if there is none).
double number(const Source& s, const std::string& key, const std::optional<double>& fallback = std::nullopt);
// A string at key, or fallback if it is missing (an error if there is none).
std::string text(const Source& s, const std::string& key, const std::optional<std::string>& fallback = std::nullopt);

// One of the named options at key, or fallback if it is missing.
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

}  // namespace sph
