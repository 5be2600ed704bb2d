#include "scene/scene_source.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/input_file.hpp"
#include "scene/limits.hpp"
#include "scene/nesting.hpp"

namespace sph {

namespace {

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

}  // namespace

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

// shown: how the messages name the file (a preset as scenes/NAME.toml, not
// by where this machine keeps it).
Source parse(const std::filesystem::path& path, const std::string& shown, const std::vector<std::string>& set,
             const KeySchema& schema) {
    const std::string file = printable(shown);
    std::string content;
    try {
        content = read_text(path, file, {"scene file"}, scene_file_limits);
    } catch (const InputError& e) {
        throw SceneError(e.what());
    }
    if (const std::size_t line = first_line_nested_deeper(content, max_nesting))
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
    Source s(file, std::move(table), schema);
    s.check_file_keys();
    for (const auto& assignment : set) s.add_override(assignment);
    return s;
}

std::string type_name(const toml::node& n) {
    std::ostringstream out;
    out << n.type();
    return out.str();
}

// (toml++ will not convert an integer that a double cannot hold exactly.)
double to_double(const toml::node& n) {
    if (const auto* i = n.as_integer()) return double(i->get());
    return n.as_floating_point()->get();
}

double number(const Source& s, const std::string& key, const std::optional<double>& fallback) {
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

std::string text(const Source& s, const std::string& key, const std::optional<std::string>& fallback) {
    const toml::node* n = s.get(key);
    if (!n) {
        if (fallback) return *fallback;
        s.fail(key, "missing: expected a string");
    }
    if (!n->is_string()) s.fail(key, "expected a string, got " + type_name(*n));
    return n->value<std::string>().value();
}

}  // namespace sph
